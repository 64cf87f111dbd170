// OFF (Object File Format): read through OpenMesh (OFF, NOFF, COFF, ... and binary OFF), written
// by fcdeform as ASCII OFF, or NOFF when the frame has normals.
#pragma once

#include <string>

#include "io/format.h"
#include "io/openmesh_reader.h"

namespace fcd {

FormatDescriptor offFormat();

// Checks the header's counts against the file size before OpenMesh sees it (OpenMesh 9.0
// aborts on huge counts). Throws fcd::Error (DataInvalid) naming |label|.
OpenMeshInput checkOffHeader(const std::string& bytes, const std::string& label);

}  // namespace fcd
