// Frames as users type them: a range "12", "1-48", "1-48x2" (every second frame), "1-12x0.25"
// (four samples per frame), "1.5", or a list of ranges "1-10x2,15,20-22". `deform`, `plot` and
// `preview` all read --frames with parseFrameList.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "anim/animation.h"

namespace fcd {

// Throws fcd::Error: Usage when |spec| is not a range or one of its frames is not a multiple of
// 0.001, DataInvalid when it is one beyond the limits (frame numbers within ±kMaxFrameNumber, at
// most kMaxFramesPerRun frames).
FrameRange parseFrameSpec(const std::string& spec);

// The frames of |range| in order.
std::vector<double> framesOf(const FrameRange& range);

// The frames |text| lists ("1,12,24", each item a range as parseFrameSpec reads it), in the
// order given, duplicates kept out. Throws fcd::Error naming "--frames": Usage when an item is
// not a frame or range, or when more than |max_frames| result (a command's own limit, below
// kMaxFramesPerRun); DataInvalid when an item, or the list, is beyond the limits of
// parseFrameSpec.
std::vector<double> parseFrameList(
    const std::string& text, std::size_t max_frames = static_cast<std::size_t>(kMaxFramesPerRun));

// The frames a run writes: a list (any frames, as parseFrameList reads them) or a range. A
// FrameRange converts to it, so a range can be given wherever a list is taken.
struct FrameSelection {
  std::vector<double> frames;  // in the order given, no duplicates
  std::string spec;            // as typed, for messages ("1-10x2,15")

  FrameSelection() = default;
  FrameSelection(const FrameRange& range);  // NOLINT: implicit on purpose
  static FrameSelection parse(const std::string& text);

  // The one range A-BxK the frames make when sorted (evenly spaced); nullopt when they leave a
  // gap, or there are none.
  std::optional<FrameRange> asRange() const;
};

// "A-BxK" ("A-B" when K is 1, "A" for one frame): the range as parseFrameSpec reads it.
std::string rangeText(const FrameRange& range);

}  // namespace fcd
