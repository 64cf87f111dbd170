#include "mesh/mesh.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <cmath>
#include <unordered_map>

#include "core/error.h"

namespace fcd {

void tieNormalsToVertices(Mesh& mesh) {
  if (mesh.normals.empty()) return;
  // Most vertices use one normal: the first is kept per vertex, only others go to the map.
  std::vector<std::int32_t> first_vn(mesh.positions.size(), -1), first_slot(mesh.positions.size());
  std::unordered_map<std::uint64_t, std::int32_t> other_slot;
  // Each slot's normal index (4 bytes, not a copy of the normal: less memory while reading).
  std::vector<std::int32_t> slot_normal;
  std::vector<std::int32_t> slot_vertex;
  // Usually one slot per normal: reserved so that the arrays are not moved as they grow.
  slot_normal.reserve(mesh.normals.size());
  slot_vertex.reserve(mesh.normals.size());
  for (Corner& c : mesh.corners) {
    if (c.vn < 0) continue;
    const auto fresh = [&] {
      slot_normal.push_back(c.vn);
      slot_vertex.push_back(c.v);
      return static_cast<std::int32_t>(slot_normal.size() - 1);
    };
    if (first_vn[c.v] < 0) {
      first_vn[c.v] = c.vn;
      c.vn = first_slot[c.v] = fresh();
    } else if (first_vn[c.v] == c.vn) {
      c.vn = first_slot[c.v];
    } else {
      const std::uint64_t key =
          (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.v)) << 32) |
          static_cast<std::uint32_t>(c.vn);
      const auto it = other_slot.find(key);
      c.vn = it != other_slot.end() ? it->second : other_slot[key] = fresh();
    }
  }
  first_vn = {};
  first_slot = {};
  // Slot k is normal k for every k in files written one normal per vertex in face order: the
  // normals stay where they are.
  bool same = slot_normal.size() == mesh.normals.size();
  for (size_t k = 0; same && k < slot_normal.size(); ++k)
    same = slot_normal[k] == static_cast<std::int32_t>(k);
  if (!same) {
    std::vector<Vec3> slots(slot_normal.size());
    for (size_t k = 0; k < slots.size(); ++k) slots[k] = mesh.normals[slot_normal[k]];
    mesh.normals = std::move(slots);
  }
  mesh.normal_vertex = std::move(slot_vertex);
}

Mesh withVertexNormalSlots(Mesh m) {
  m.normals.assign(m.positions.size(), Vec3{});
  m.normal_vertex.resize(m.positions.size());
  for (size_t i = 0; i < m.normal_vertex.size(); ++i)
    m.normal_vertex[i] = static_cast<std::int32_t>(i);
  for (Corner& c : m.corners) c.vn = c.v;
  return m;
}

Mesh withoutNormals(Mesh m) {
  m.normals.clear();
  m.normals.shrink_to_fit();
  m.normal_vertex.clear();
  m.normal_vertex.shrink_to_fit();
  for (Corner& c : m.corners) c.vn = -1;
  return m;
}

namespace {

bool finite(Vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool bounded(Vec3 v) {
  return std::fabs(v.x) <= kMaxCoordinate && std::fabs(v.y) <= kMaxCoordinate &&
         std::fabs(v.z) <= kMaxCoordinate;
}

// Whether every element of |n| passes |ok|, on every core.
template <typename Ok>
bool allOf(std::size_t n, const Ok& ok) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, 1 << 14), true,
      [&](const tbb::blocked_range<std::size_t>& r, bool fine) {
        for (std::size_t i = r.begin(); fine && i < r.end(); ++i) fine = ok(i);
        return fine;
      },
      [](bool a, bool b) { return a && b; });
}

// Whether checkMesh passes |mesh|, decided in parallel; checkMesh's own pass, from the top,
// runs only to name the first problem.
bool passes(const Mesh& mesh) {
  const auto nv = static_cast<std::int64_t>(mesh.positions.size());
  const auto nt = static_cast<std::int64_t>(mesh.texcoords.size());
  const auto nn = static_cast<std::int64_t>(mesh.normals.size());
  if (mesh.positions.empty() || mesh.faceCount() == 0 ||
      (!mesh.colors.empty() && mesh.colors.size() != mesh.positions.size()) ||
      mesh.normal_vertex.size() != mesh.normals.size() || mesh.face_offsets.front() != 0 ||
      mesh.face_offsets.back() != mesh.corners.size())
    return false;
  return allOf(mesh.positions.size(),
               [&](std::size_t i) {
                 return finite(mesh.positions[i]) && bounded(mesh.positions[i]);
               }) &&
         allOf(mesh.normals.size(), [&](std::size_t i) { return finite(mesh.normals[i]); }) &&
         allOf(mesh.texcoords.size(),
               [&](std::size_t i) {
                 return std::isfinite(mesh.texcoords[i].x) && std::isfinite(mesh.texcoords[i].y);
               }) &&
         allOf(mesh.normal_vertex.size(),
               [&](std::size_t i) {
                 return mesh.normal_vertex[i] >= 0 && mesh.normal_vertex[i] < nv;
               }) &&
         allOf(mesh.faceCount(), [&](std::size_t f) {
           const std::uint32_t b = mesh.face_offsets[f], e = mesh.face_offsets[f + 1];
           if (e < b + 3) return false;
           for (std::uint32_t k = b; k < e; ++k) {
             const Corner& c = mesh.corners[k];
             if (c.v < 0 || c.v >= nv || c.vt < -1 || c.vt >= nt || c.vn < -1 || c.vn >= nn)
               return false;
           }
           return true;
         });
}

}  // namespace

void checkMesh(const Mesh& mesh, const std::string& file) {
  if (passes(mesh)) return;
  auto bad = [&](const std::string& message) { fail(ErrorKind::DataInvalid, file, message); };
  if (mesh.positions.empty()) bad("the mesh has no vertices");
  if (mesh.faceCount() == 0) bad("the mesh has no faces");
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    if (!finite(mesh.positions[i]))
      bad("vertex " + std::to_string(i + 1) + " has a coordinate that is not a finite number");
    else if (!bounded(mesh.positions[i]))
      bad("vertex " + std::to_string(i + 1) + " has a coordinate beyond 1e15 in magnitude");
  for (size_t i = 0; i < mesh.normals.size(); ++i)
    if (!finite(mesh.normals[i]))
      bad("normal " + std::to_string(i + 1) + " is not made of finite numbers");
  for (size_t i = 0; i < mesh.texcoords.size(); ++i)
    if (!std::isfinite(mesh.texcoords[i].x) || !std::isfinite(mesh.texcoords[i].y))
      bad("texture coordinate " + std::to_string(i + 1) + " is not made of finite numbers");
  if (!mesh.colors.empty() && mesh.colors.size() != mesh.positions.size())
    bad("vertex colours do not match the vertices");
  if (mesh.normal_vertex.size() != mesh.normals.size()) bad("normal slots are inconsistent");
  const auto nv = static_cast<std::int64_t>(mesh.positions.size());
  for (std::int32_t v : mesh.normal_vertex)
    if (v < 0 || v >= nv) bad("a normal belongs to no vertex");
  if (mesh.face_offsets.front() != 0 || mesh.face_offsets.back() != mesh.corners.size())
    bad("face table is inconsistent");
  for (size_t f = 0; f < mesh.faceCount(); ++f) {
    const std::uint32_t b = mesh.face_offsets[f], e = mesh.face_offsets[f + 1];
    if (e < b + 3) bad("face " + std::to_string(f + 1) + " has fewer than 3 corners");
    for (std::uint32_t k = b; k < e; ++k) {
      const Corner& c = mesh.corners[k];
      // The message is built only for a bad corner: this loop runs over millions.
      const auto at = [f] { return "face " + std::to_string(f + 1) + ": "; };
      if (c.v < 0 || c.v >= nv)
        bad(at() + "vertex index " + std::to_string(c.v + 1) + " is out of range (the mesh has " +
            std::to_string(nv) + " vertices)");
      if (c.vt >= static_cast<std::int64_t>(mesh.texcoords.size()) || c.vt < -1)
        bad(at() + "texture coordinate index " + std::to_string(c.vt + 1) + " is out of range");
      if (c.vn >= static_cast<std::int64_t>(mesh.normals.size()) || c.vn < -1)
        bad(at() + "normal index " + std::to_string(c.vn + 1) + " is out of range");
    }
  }
}

}  // namespace fcd
