// The animation description: keyframed factor curves, checked and ready to evaluate.
// Its JSON form is specified by schemas/animation.schema.json and documented in docs/format.md.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "anim/lattice_spec.h"
#include "anim/space.h"
#include "anim/target.h"
#include "core/frame_number.h"
#include "core/geometry.h"
#include "core/vec.h"
#include "nurbs/factor_curve.h"

namespace fcd {

// Frames start + i * step (i = 0, 1, ...) that do not pass |end| by more than 1e-9 * step.
// Subframes are allowed: any of the three may be non-integer (core/frame_number.h).
struct FrameRange {
  double start = 1;
  double end = 1;
  double step = 1;
  std::size_t count() const { return frameCountOf(start, end, step); }
  double at(std::size_t i) const { return frameAt(start, step, i); }
  friend bool operator==(const FrameRange&, const FrameRange&) = default;
};

enum class Interpolation { Linear, Step, Smooth };

// How a channel's key curves are read outside their range (version 2): the end value, the
// curve periodically, or periodically mirrored.
enum class Extend { Hold, Repeat, Mirror };

struct Key {
  double frame = 0;
  FactorCurve curve;
};

struct Channel {
  Target target;
  std::string name;
  Interpolation interpolation = Interpolation::Linear;
  double amplitude = 1.0;                 // Watt's θ0
  std::optional<FactorCurve> time_curve;  // Watt's f(t); absent = 1
  std::optional<FactorCurve> offset;      // key curves read at s - offset(t); absent = 0
  Extend extend = Extend::Hold;
  // Version 2 S: amplitude and time curve scale the change, 1 + amplitude × time × (keyed − 1).
  bool scales_change = false;
  std::vector<Key> keys;  // frames strictly increasing, at least one

  // Where the key curves are read changes with the frame (or leaves their range): the cached
  // per-vertex key tables do not apply.
  bool travels() const { return offset.has_value() || extend != Extend::Hold; }
};

// What a version-1 description holds at its top level: one set of factor curves acting on one
// domain. Version 2 stacks several, each in its own space.
struct DeformerSpec {
  std::string name;
  Space space;                     // identity in version 1
  std::optional<Box> domain;       // absent: the rest mesh's bounding box in local coordinates
  bool domain_from_input = false;  // "domain": "input": the input's box, at each frame
  Vec3 pivot{0.5, 0.5, 0.5};       // normalised coordinates
  bool radians = false;
  std::array<int, 3> rotation_order{0, 1, 2};  // axes in the order the rotations apply
  std::vector<Channel> channels;               // T, S, R; B and M in version 2
  std::optional<LatticeSpec> lattice;          // version 2: the channels move its points
};

struct Animation {
  int version = 1;
  std::string name;
  FrameRange frames;
  double fps = 24.0;
  std::vector<DeformerSpec> deformers;  // applied in order; version 1 has exactly one

  // Every channel of every deformer, in order (for plots and summaries).
  std::vector<const Channel*> allChannels() const {
    std::vector<const Channel*> out;
    for (const DeformerSpec& d : deformers)
      for (const Channel& c : d.channels) out.push_back(&c);
    return out;
  }
};

// At most this many deformers in a stack.
inline constexpr size_t kMaxDeformers = 64;

// Limits that keep absurd but valid JSON from being attempted (docs/robustness.md).
inline constexpr size_t kMaxControlPoints = 4096;
inline constexpr size_t kMaxKeysPerChannel = 100000;
inline constexpr long long kMaxFramesPerRun = 1000000;
inline constexpr int kMaxFrameNumber = 1 << 30;  // |frame| in frames.start/end, --frames
// Every number in a description has a magnitude of at most kMaxMagnitude, so that products
// of a few of them (amplitude * value * time factor * coordinate) stay far from overflow.
inline constexpr double kMaxMagnitude = 1e15;
// A description file (or standard input) larger than this is refused unread.
inline constexpr std::uint64_t kMaxDescriptionBytes = 64ull << 20;
// The label of a description read from standard input, in messages.
inline constexpr const char* kStdinLabel = "<stdin>";

// Parses and checks a description: JSON syntax (errors "file:line:col: ..."), the JSON Schema,
// then the semantics (errors "file: /json/pointer: ..."). |file| labels the messages.
// Throws fcd::Error (DataInvalid).
Animation parseAnimation(std::string_view text, const std::string& file);

// Reads |path| and parses it; "-" is not accepted here. Throws fcd::Error (InputMissing when the
// file cannot be read, DataInvalid when it is not a valid description).
Animation loadAnimation(const std::string& path);

}  // namespace fcd
