// Warnings about a description that is valid but probably not what its author meant: keys the
// output frames never reach, rotations in radians under "angle_unit": "degrees", and channels
// that cannot change the mesh. `validate` and `deform` both give them (once each, naming the
// channel).
#pragma once

#include "anim/animation.h"
#include "core/diagnostics.h"

namespace fcd {

// |first| and |last| are the output frames' span (the description's range for `validate`).
void warnAboutMotion(const Animation& anim, double first, double last, Diagnostics& diag);

}  // namespace fcd
