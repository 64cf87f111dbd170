// Reading PLY, OFF and STL through OpenMesh, shared by the three format units.
//
// OpenMesh keeps the file's vertex order, except that it duplicates a vertex at a non-manifold
// edge or vertex (appending the copy): fcdeform points the faces back at the file's vertex of
// the same position and drops the copies, so the order and count stay the file's. STL's
// unshared triangle corners are welded by OpenMesh, by exact position, into vertices in order
// of first appearance. Faces OpenMesh cannot add (degenerate ones) are dropped, with a warning. OpenMesh 9.0's readers parse coordinates as float32 (even a PLY's double properties,
// even into this reader's double mesh), so a mesh read through them has float32 precision.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "core/diagnostics.h"
#include "mesh/mesh.h"

namespace fcd {

struct OpenMeshInput {
  std::string extension;   // ".ply", ".off" or ".stl"
  bool binary = false;     // tells OpenMesh's STL stream reader which kind it has
  bool attributes = true;  // read vertex normals, colours and texture coordinates
  std::optional<std::size_t> vertices, faces;  // counts the header declares, when it does
};

// Reads |bytes| (whose header the caller has checked) through OpenMesh. Throws fcd::Error
// (DataInvalid) naming |label| when OpenMesh rejects the file.
Mesh readWithOpenMesh(const std::string& bytes, const OpenMeshInput& input,
                      const std::string& label, Diagnostics& diag);

}  // namespace fcd
