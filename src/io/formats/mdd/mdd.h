// MDD (LightWave / Blender point cache): big-endian; int32 frames, int32 points, float32 time
// per frame in seconds, then float32 x, y, z per point per frame.
#pragma once

#include "io/format.h"

namespace fcd {

FormatDescriptor mddFormat();

}  // namespace fcd
