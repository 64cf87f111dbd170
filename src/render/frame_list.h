// Frame lists as the picture commands take them: "1,12,24", each item also a range as
// `--frames` of `deform` takes it ("1-48x12").
#pragma once

#include <string>
#include <vector>

#include "anim/animation.h"

namespace fcd {

// The frames |text| lists, in the order given, duplicates kept out. Throws fcd::Error (Usage)
// naming "--frames" when an item is not a frame or range, or when more than |max_frames| result.
std::vector<int> parseFrameList(const std::string& text, std::size_t max_frames);

// |count| frames spread evenly over |range|, first and last included (fewer when the range
// has fewer frames).
std::vector<int> spreadFrames(const FrameRange& range, int count);

}  // namespace fcd
