// Frame ranges as users type them: "12", "1-48", "1-48x2" (every second frame).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "anim/animation.h"

namespace fcd {

// Throws fcd::Error: Usage when |spec| is not a range, DataInvalid when it is one beyond the
// limits (frame numbers within ±kMaxFrameNumber, at most kMaxFramesPerRun frames).
FrameRange parseFrameSpec(const std::string& spec);

// The frames of |range| in order.
std::vector<int> framesOf(const FrameRange& range);

}  // namespace fcd
