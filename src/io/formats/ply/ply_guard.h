// The guard a PLY file passes before OpenMesh 9.0's PLY reader sees it: the path of an ASCII
// file, and of a binary one the direct reader (ply_direct.h) leaves, whose result it defines.
//
// That reader trusts the file: an extraction that fails in the header (a version that is not a
// number, a count past 2^32 - 1, the end of the file before end_header) makes it loop forever;
// in the body, a damaged list count makes it read billions of indices past the end of the
// file; it finds a binary body by counting 12 bytes from the end of the line before
// end_header, so a comment, trailing blanks or a bare-CR line end there shift every record;
// it misreads lists other than the faces' vertex_indices, properties before that list, and
// elements other than vertex and face; and some property types it misreads (integer
// coordinates, double colours), printing to stderr.
//
// So OpenMesh never sees the file itself. guardPlyFile reads the header (lines ending in LF,
// CRLF or a bare CR, comments anywhere) and the whole body, refuses, naming the line (text) or
// byte offset (binary), what is damaged or what OpenMesh would misread among what it keeps, and
// writes a minimal PLY in the file's own encoding: the vertex element with the properties
// OpenMesh reads (coordinates, normals, texture coordinates, colours) and the face element with
// only vertex_indices, values copied unchanged. Other properties and elements are dropped.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "io/openmesh_reader.h"

namespace fcd {

struct GuardedPly {
  OpenMeshInput input;                // what readWithOpenMesh needs, with the declared counts
  std::string bytes;                  // the minimal PLY to give OpenMesh
  std::vector<std::string> warnings;  // for Diagnostics: what was ignored that may matter
};

// Throws fcd::Error (DataInvalid) naming |label| and the place.
GuardedPly guardPlyFile(std::string_view bytes, const std::string& label);

}  // namespace fcd
