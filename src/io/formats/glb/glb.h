// glTF 2.0 binary (.glb) through tinygltf: the rest mesh, one morph target per frame (the
// frame's positions minus the rest positions) and an animation on the morph weights that
// switches frame k's target on at its time, frame / fps, interpolating linearly between
// frames, so that any glTF viewer plays the deformation. Polygons are split into triangle
// fans. Texture coordinates and normals are kept (TEXCOORD_0, NORMAL, and NORMAL deltas in
// each target); a position used with several of them becomes several glTF vertices after the
// others (glb_vertices.h), so vertex order is kept up to those. glTF is Y-up: coordinates are
// written as they are.
//
// The weights' output holds frames x frames floats, so long sequences make large files
// (10 000 frames: 400 MB of weights alone).
#pragma once

#include "io/format.h"

namespace fcd {

FormatDescriptor glbFormat();

}  // namespace fcd
