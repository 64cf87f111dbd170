// PLY (Stanford polygon file): a binary body read straight into the mesh (ply_direct.h), the
// rest through the guard and OpenMesh, with the same result; written by fcdeform as binary
// little-endian (default) or ASCII (--ascii) with float32 positions, vertex normals and 8-bit
// vertex colours.
#pragma once

#include <string>
#include <string_view>

#include "core/diagnostics.h"
#include "mesh/mesh.h"

#include "io/format.h"

namespace fcd {

FormatDescriptor plyFormat();

// The format's reader (FormatDescriptor::read). Throws fcd::Error (DataInvalid) naming |label|.
Mesh readPly(std::string_view bytes, const std::string& label, Diagnostics& diag,
             const MappedBytes& mapped = {});

// The old path alone, the guard and then OpenMesh's reader: the reference the tests compare
// readPly with.
Mesh readPlyThroughOpenMesh(std::string_view bytes, const std::string& label, Diagnostics& diag);

}  // namespace fcd
