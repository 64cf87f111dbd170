// The factor-curve targets. The paper's 27: T, S or R along x, y or z, each a function of the
// normalised coordinate u, v or w, named as in the paper: "Tx(u)", "Sy(w)", "Rz(w)", ...
// Description version 2 adds Barr's bend Ba(c) (a the axis the sections turn about, c the spine
// coordinate, a ≠ c: six of them) and the masks M(u), M(v), M(w) that weight a whole deformer.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace fcd {

enum class Op { Translate = 0, Scale = 1, Rotate = 2, Bend = 3, Mask = 4 };

struct Target {
  Op op = Op::Translate;
  int axis = 0;   // 0 x, 1 y, 2 z: what is moved, scaled or turned about (unused for masks)
  int coord = 0;  // 0 u, 1 v, 2 w: the coordinate the curve is a function of

  bool isFactor() const { return op == Op::Translate || op == Op::Scale || op == Op::Rotate; }
  // 0..26 for T, S and R (the combine's slots), 27..35 for B, 36..38 for M.
  int index() const {
    return op == Op::Mask ? 36 + coord : static_cast<int>(op) * 9 + axis * 3 + coord;
  }
  std::string name() const {
    if (op == Op::Mask) return std::string{'M', '(', "uvw"[coord], ')'};
    return std::string{"TSRB"[static_cast<int>(op)], "xyz"[axis], '(', "uvw"[coord], ')'};
  }
  friend bool operator==(const Target&, const Target&) = default;
};

inline constexpr int kTargetCount = 27;     // the T, S and R slots
inline constexpr int kAnyTargetCount = 39;  // every index() value

inline std::optional<Target> parseTarget(std::string_view s) {
  const std::string_view coords = "uvw";
  if (s.size() == 4 && s[0] == 'M' && s[1] == '(' && s[3] == ')') {
    const auto coord = coords.find(s[2]);
    if (coord == std::string_view::npos) return std::nullopt;
    return Target{Op::Mask, 0, static_cast<int>(coord)};
  }
  if (s.size() != 5 || s[2] != '(' || s[4] != ')') return std::nullopt;
  const std::string_view ops = "TSRB", axes = "xyz";
  const auto op = ops.find(s[0]), axis = axes.find(s[1]), coord = coords.find(s[3]);
  if (op == std::string_view::npos || axis == std::string_view::npos ||
      coord == std::string_view::npos)
    return std::nullopt;
  if (op == 3 && axis == coord) return std::nullopt;  // a bend's spine is not its own axis
  return Target{static_cast<Op>(op), static_cast<int>(axis), static_cast<int>(coord)};
}

}  // namespace fcd
