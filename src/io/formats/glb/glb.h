// glTF 2.0 binary (.glb) through tinygltf: the rest mesh, one morph target per frame (the
// frame's positions minus the rest positions) and an animation on the morph weights that
// switches frame k's target on at its time, frame / fps, interpolating linearly between
// frames, so that any glTF viewer plays the deformation. Polygons are split into triangle
// fans; vertex order is kept. glTF is Y-up: coordinates are written as they are.
//
// The weights' output holds frames x frames floats, so long sequences make large files
// (10 000 frames: 400 MB of weights alone).
#pragma once

#include "io/format.h"

namespace fcd {

FormatDescriptor glbFormat();

}  // namespace fcd
