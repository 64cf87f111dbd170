// PLY (Stanford polygon file): read through OpenMesh, written by fcdeform as binary
// little-endian (default) or ASCII (--ascii) with float32 positions, vertex normals and 8-bit
// vertex colours.
#pragma once

#include <string>

#include "io/format.h"

namespace fcd {

FormatDescriptor plyFormat();

}  // namespace fcd
