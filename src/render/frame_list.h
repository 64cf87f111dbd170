// Frame lists as the picture commands take them: "1,12,24", each item also a range as
// `--frames` of `deform` takes it ("1-48x12"). The parser is anim/frame_spec.h's, shared with
// `deform`.
#pragma once

#include <string>
#include <vector>

#include "anim/animation.h"
#include "anim/frame_spec.h"

namespace fcd {

// |count| frames spread evenly over |range|, first and last included (fewer when the range
// has fewer frames).
std::vector<double> spreadFrames(const FrameRange& range, int count);

}  // namespace fcd
