// PLY (Stanford polygon file): read through OpenMesh, written by fcdeform as binary
// little-endian (default) or ASCII (--ascii) with float32 positions, vertex normals and 8-bit
// vertex colours.
#pragma once

#include <string>

#include "io/format.h"
#include "io/openmesh_reader.h"

namespace fcd {

FormatDescriptor plyFormat();

// Checks the header against the file size before OpenMesh sees it (OpenMesh 9.0 loops forever
// on a header without end_header) and returns the declared counts. Throws fcd::Error
// (DataInvalid) naming |label|.
OpenMeshInput checkPlyHeader(const std::string& bytes, const std::string& label);

}  // namespace fcd
