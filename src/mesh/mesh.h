// The mesh every reader produces and every writer consumes.
//
// Faces are polygons of corners; a corner names a position and, optionally, a texture
// coordinate and a normal slot. Normals are held per slot, and each slot belongs to one
// position (normal_vertex), so that a deformation can carry it along with the Jacobian at that
// vertex while face-corner normals (hard edges) survive.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/vec.h"

namespace fcd {

struct Corner {
  std::int32_t v = -1;   // position index
  std::int32_t vt = -1;  // texture coordinate index, -1 for none
  std::int32_t vn = -1;  // normal slot index, -1 for none
};

// A grouping statement of an OBJ file (o, g, s, usemtl, mtllib), kept verbatim and placed
// before face |before_face| so that a re-written OBJ keeps its groups and materials.
struct MeshStatement {
  std::uint32_t before_face = 0;
  std::string text;
};

struct Mesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> colors;  // per position, or empty
  std::vector<Vec2> texcoords;
  std::vector<Vec3> normals;                   // per normal slot
  std::vector<std::int32_t> normal_vertex;     // slot -> position index
  std::vector<std::uint32_t> face_offsets{0};  // face f has corners [offsets[f], offsets[f+1])
  std::vector<Corner> corners;
  std::vector<MeshStatement> statements;

  std::size_t faceCount() const { return face_offsets.size() - 1; }
  bool hasNormals() const { return !normals.empty(); }
  bool hasTexcoords() const { return !texcoords.empty(); }
};

// Re-indexes independent OBJ-style normals (|normals| indexed by corner.vn) into slots, one per
// distinct (position, normal) pair in order of first use. Every corner's indices must be in
// range.
void tieNormalsToVertices(Mesh& mesh);

// |mesh| with normals that are one slot per position (corner.vn = corner.v), for
// normals recomputed from the deformed faces; the slot values are left zero.
Mesh withVertexNormalSlots(Mesh mesh);

// |mesh| without normals.
Mesh withoutNormals(Mesh mesh);

// Positions whose magnitude exceeds this are refused, so that the domain's extent and the
// deformation's products stay finite.
inline constexpr double kMaxCoordinate = 1e15;

// Throws fcd::Error (DataInvalid) naming |file| when the mesh is unusable: no faces, a face of
// fewer than 3 corners, an index out of range, a non-finite number or a position beyond
// kMaxCoordinate.
void checkMesh(const Mesh& mesh, const std::string& file);

}  // namespace fcd
