// STL: read through OpenMesh (binary or ASCII), written by fcdeform as binary STL.
//
// STL stores unshared triangles. OpenMesh welds corners at exactly equal positions into
// vertices numbered in order of first appearance, so a mesh read from STL has OpenMesh's
// welded vertex order, and a mesh written to STL loses its shared vertices.
#pragma once

#include <string>

#include "io/format.h"
#include "io/openmesh_reader.h"

namespace fcd {

FormatDescriptor stlFormat();

// Tells binary from ASCII STL by the size a binary file's triangle count implies. Throws
// fcd::Error (DataInvalid) naming |label| for neither.
OpenMeshInput checkStlHeader(const std::string& bytes, const std::string& label);

}  // namespace fcd
