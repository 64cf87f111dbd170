// The check an OFF file passes before OpenMesh 9.0's OFF reader sees it.
//
// That reader trusts the file: it takes counts it cannot parse as uninitialised numbers, and a
// "-1" as 4294967295, then reserves gigabytes or reads on past the end of the file (a face
// count of "-1" is four billion indices); it skips no comments, reads a face's colour as the
// next face, ignores counts on the first line, and reads binary OFF little-endian.
// guardOffFile reads the whole file as the OFF format has it (comments from '#' to the end of
// a line anywhere, a colour after a face's indices in any variant) and refuses whatever is
// damaged or OpenMesh would misread, naming the line (or the byte in binary OFF). An ASCII
// file is then rewritten for OpenMesh without comments and face colours, its numbers copied
// unchanged.
#pragma once

#include <string>

#include "io/openmesh_reader.h"

namespace fcd {

struct GuardedOff {
  OpenMeshInput input;  // what readWithOpenMesh needs, with the declared counts
  std::string bytes;    // the ASCII OFF to give OpenMesh; empty: the file itself (binary OFF)
};

// Throws fcd::Error (DataInvalid) naming |label| and the place.
GuardedOff guardOffFile(const std::string& bytes, const std::string& label);

}  // namespace fcd
