// The check an OFF file passes before OpenMesh 9.0's OFF reader sees it.
//
// That reader trusts the file: it takes counts it cannot parse as uninitialised numbers, and a
// "-1" as 4294967295, then reserves gigabytes or reads on past the end of the file (a face
// count of "-1" is four billion indices); it skips no comments, ignores counts on the first
// line, and reads binary OFF little-endian. guardOffFile reads the whole file as that reader
// will and refuses whatever it would misread, naming the line (or the byte in binary OFF).
#pragma once

#include <string>

#include "io/openmesh_reader.h"

namespace fcd {

// Returns what readWithOpenMesh needs, with the declared counts. Throws fcd::Error
// (DataInvalid) naming |label| and the place.
OpenMeshInput guardOffFile(const std::string& bytes, const std::string& label);

}  // namespace fcd
