// Reading PLY, OFF and STL through OpenMesh, shared by the three format units.
//
// OpenMesh keeps the file's vertex order, except that it duplicates a vertex at a non-manifold
// edge or vertex (appending the copy): fcdeform points the faces back at the file's vertex of
// the same position and drops the copies, so the order and count stay the file's. STL's
// unshared triangle corners are welded by OpenMesh, by exact position, into vertices in order
// of first appearance. Faces OpenMesh cannot add (degenerate ones) are dropped, with a warning.
// OpenMesh 9.0's readers parse coordinates as float32 (even a PLY's double properties, even into
// this reader's double mesh), so a mesh read through them has float32 precision.
#pragma once

#include <cstddef>
#include <cstdint>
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

// OpenMesh's importer compares every pair of a face's corners to refuse repeated vertices,
// k(k-1)/2 comparisons for a face of k corners: a file of a few huge faces keeps it busy for
// minutes. Readers add each face's corner count here while they check a file, then call check().
class FaceCornerPairs {
 public:
  // |place| is the face's line in a text file, or its byte offset in a binary one.
  void add(std::uint64_t corners, std::uint64_t face, std::uint64_t place) {
    corners_ += corners;
    pairs_ += corners * (corners > 0 ? corners - 1 : 0) / 2;
    if (corners > widest_) widest_ = corners, widest_face_ = face, widest_place_ = place;
  }
  // Throws fcd::Error (DataInvalid) naming |label| and the widest face when the pairs exceed
  // max(2^30, 8 per corner): about a second of OpenMesh's time at most, or no more per corner
  // than faces of 17 corners cost.
  void check(const std::string& label, bool place_is_line) const;

 private:
  std::uint64_t corners_ = 0, pairs_ = 0, widest_ = 0, widest_face_ = 0, widest_place_ = 0;
};

// Reads |bytes| (whose header the caller has checked) through OpenMesh. Throws fcd::Error
// (DataInvalid) naming |label| when OpenMesh rejects the file.
Mesh readWithOpenMesh(const std::string& bytes, const OpenMeshInput& input,
                      const std::string& label, Diagnostics& diag);

}  // namespace fcd
