// The 27 factor-curve targets of the method: T, S or R along x, y or z, each a function of the
// normalised coordinate u, v or w, named as in the paper: "Tx(u)", "Sy(w)", "Rz(w)", ...
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace fcd {

enum class Op { Translate = 0, Scale = 1, Rotate = 2 };

struct Target {
  Op op = Op::Translate;
  int axis = 0;   // 0 x, 1 y, 2 z: what is moved, scaled or turned about
  int coord = 0;  // 0 u, 1 v, 2 w: the coordinate the curve is a function of

  int index() const { return static_cast<int>(op) * 9 + axis * 3 + coord; }  // 0..26
  std::string name() const {
    return std::string{"TSR"[static_cast<int>(op)], "xyz"[axis], '(', "uvw"[coord], ')'};
  }
  friend bool operator==(const Target&, const Target&) = default;
};

inline constexpr int kTargetCount = 27;

inline std::optional<Target> parseTarget(std::string_view s) {
  if (s.size() != 5 || s[2] != '(' || s[4] != ')') return std::nullopt;
  const std::string_view ops = "TSR", axes = "xyz", coords = "uvw";
  const auto op = ops.find(s[0]), axis = axes.find(s[1]), coord = coords.find(s[3]);
  if (op == std::string_view::npos || axis == std::string_view::npos ||
      coord == std::string_view::npos)
    return std::nullopt;
  return Target{static_cast<Op>(op), static_cast<int>(axis), static_cast<int>(coord)};
}

}  // namespace fcd
