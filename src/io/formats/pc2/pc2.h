// PC2 (3ds Max / Blender point cache): little-endian; "POINTCACHE2\0", int32 version 1,
// int32 points, float32 start frame, float32 sample rate (frames between samples),
// int32 samples, then float32 x, y, z per point per sample.
#pragma once

#include "io/format.h"

namespace fcd {

FormatDescriptor pc2Format();

}  // namespace fcd
