// Point caches: one file holding every frame's positions for a rest mesh loaded beside it.
//
// PC2 (3ds Max / Blender): little-endian; "POINTCACHE2\0", int32 version 1, int32 points,
// float32 start frame, float32 sample rate (frames between samples), int32 samples, then
// float32 x, y, z per point per sample.
// MDD (LightWave / Blender): big-endian; int32 frames, int32 points, float32 time per frame in
// seconds, then float32 x, y, z per point per frame.
//
// The header is fixed by the whole sequence (SequenceInfo), and each frame has its own place
// at header + indexOf(frame) * points * 12, so chunks of one sequence can fill one file.
#pragma once

#include "io/format.h"

namespace fcd {

FormatDescriptor pc2Format();
FormatDescriptor mddFormat();

}  // namespace fcd
