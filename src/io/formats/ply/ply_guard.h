// The guard a PLY file passes before OpenMesh 9.0's PLY reader sees it.
//
// That reader trusts the file: an extraction that fails in the header (a version that is not a
// number, a count past 2^32 - 1, the end of the file before end_header) makes it loop forever;
// in the body, a damaged list count makes it read billions of indices past the end of the
// file; it finds a binary body by counting 12 bytes from the end of the line before
// end_header, so a comment or trailing blanks there shift every record; and some property
// types it misreads (integer coordinates, double colours, lists other than vertex_indices),
// printing to stderr. guardPlyFile reads the header and the whole body as that reader will
// and refuses whatever it would misread, naming the line (text) or byte offset (binary).
#pragma once

#include <string>

#include "io/openmesh_reader.h"

namespace fcd {

// Returns what readWithOpenMesh needs, with the declared counts. Throws fcd::Error
// (DataInvalid) naming |label| and the place.
OpenMeshInput guardPlyFile(const std::string& bytes, const std::string& label);

}  // namespace fcd
