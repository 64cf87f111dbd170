#include "mesh/mesh.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/error.h"
#include "core/memory_pages.h"

namespace fcd {

void tieNormalsToVertices(Mesh& mesh) {
  if (mesh.normals.empty()) return;
  // Most vertices use one normal: the first is kept per vertex, only others go to the map.
  // Fresh memory, on huge pages: 4 KB pages cost a fault each, dear on a virtual machine.
  std::vector<std::int32_t> first_vn, first_slot;
  sizeOnHugePages(first_vn, mesh.positions.size());
  std::fill(first_vn.begin(), first_vn.end(), -1);
  sizeOnHugePages(first_slot, mesh.positions.size());
  std::unordered_map<std::uint64_t, std::int32_t> other_slot;
  // Each slot's normal index (4 bytes, not a copy of the normal: less memory while reading).
  std::vector<std::int32_t> slot_normal;
  std::vector<std::int32_t> slot_vertex;
  // Usually one slot per normal: reserved so that the arrays are not moved as they grow.
  reserveOnHugePages(slot_normal, mesh.normals.size());
  reserveOnHugePages(slot_vertex, mesh.normals.size());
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

// One of checkMesh's rules: |count| items, item i fine when ok(i); problem(i) names what is
// wrong with a bad one. Each rule is written once and serves both passes.
template <typename Ok, typename Problem>
struct Rule {
  std::size_t count;
  Ok ok;
  Problem problem;
};
template <typename Ok, typename Problem>
Rule(std::size_t, Ok, Problem) -> Rule<Ok, Problem>;

// A rule about the mesh as a whole: one item.
template <typename Ok>
auto whole(Ok ok, const char* problem) {
  return Rule{1, [ok](std::size_t) { return ok(); },
              [problem](std::size_t) { return std::string(problem); }};
}

// Whether every item of |rule| is fine, on every core.
template <typename R>
bool holds(const R& rule) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, rule.count, 1 << 14), true,
      [&](const tbb::blocked_range<std::size_t>& r, bool fine) {
        for (std::size_t i = r.begin(); fine && i < r.end(); ++i) fine = rule.ok(i);
        return fine;
      },
      [](bool a, bool b) { return a && b; });
}

// Throws naming |rule|'s first bad item, if it has one.
template <typename R>
void failAtFirst(const R& rule, const std::string& file) {
  for (std::size_t i = 0; i < rule.count; ++i)
    if (!rule.ok(i)) fail(ErrorKind::DataInvalid, file, rule.problem(i));
}

// The rules in the order their problems are named: a later rule may index what an earlier
// one vouched for (the slots, the face table), so it runs only when they all hold.
template <typename... R>
void checkRules(const std::string& file, const R&... rules) {
  if ((holds(rules) && ...)) return;
  (failAtFirst(rules, file), ...);
}

std::string item(const char* what, std::size_t i) {
  return what + std::string(" ") + std::to_string(i + 1);
}

}  // namespace

void checkMesh(const Mesh& mesh, const std::string& file) {
  const auto nv = static_cast<std::int64_t>(mesh.positions.size());
  const auto nt = static_cast<std::int64_t>(mesh.texcoords.size());
  const auto nn = static_cast<std::int64_t>(mesh.normals.size());
  const auto badCorner = [&](const Corner& c) -> std::string {
    if (c.v < 0 || c.v >= nv)
      return "vertex index " + std::to_string(c.v + 1) + " is out of range (the mesh has " +
             std::to_string(nv) + " vertices)";
    if (c.vt < -1 || c.vt >= nt)
      return "texture coordinate index " + std::to_string(c.vt + 1) + " is out of range";
    if (c.vn < -1 || c.vn >= nn)
      return "normal index " + std::to_string(c.vn + 1) + " is out of range";
    return {};
  };
  const auto cornerOk = [&](const Corner& c) {
    return c.v >= 0 && c.v < nv && c.vt >= -1 && c.vt < nt && c.vn >= -1 && c.vn < nn;
  };
  checkRules(
      file, whole([&] { return !mesh.positions.empty(); }, "the mesh has no vertices"),
      whole([&] { return mesh.faceCount() > 0; }, "the mesh has no faces"),
      Rule{mesh.positions.size(),
           [&](std::size_t i) { return finite(mesh.positions[i]) && bounded(mesh.positions[i]); },
           [&](std::size_t i) {
             return item("vertex", i) + (finite(mesh.positions[i])
                                             ? " has a coordinate beyond 1e15 in magnitude"
                                             : " has a coordinate that is not a finite number");
           }},
      Rule{mesh.normals.size(), [&](std::size_t i) { return finite(mesh.normals[i]); },
           [&](std::size_t i) { return item("normal", i) + " is not made of finite numbers"; }},
      Rule{mesh.texcoords.size(),
           [&](std::size_t i) {
             return std::isfinite(mesh.texcoords[i].x) && std::isfinite(mesh.texcoords[i].y);
           },
           [&](std::size_t i) {
             return item("texture coordinate", i) + " is not made of finite numbers";
           }},
      whole([&] { return mesh.colors.empty() || mesh.colors.size() == mesh.positions.size(); },
            "vertex colours do not match the vertices"),
      whole([&] { return mesh.normal_vertex.size() == mesh.normals.size(); },
            "normal slots are inconsistent"),
      Rule{mesh.normal_vertex.size(),
           [&](std::size_t i) { return mesh.normal_vertex[i] >= 0 && mesh.normal_vertex[i] < nv; },
           [](std::size_t) { return std::string("a normal belongs to no vertex"); }},
      whole(
          [&] {
            return mesh.face_offsets.front() == 0 &&
                   mesh.face_offsets.back() == mesh.corners.size();
          },
          "face table is inconsistent"),
      Rule{mesh.faceCount(),
           [&](std::size_t f) {
             const std::uint32_t b = mesh.face_offsets[f], e = mesh.face_offsets[f + 1];
             if (e < b + 3) return false;
             for (std::uint32_t k = b; k < e; ++k)
               if (!cornerOk(mesh.corners[k])) return false;
             return true;
           },
           [&](std::size_t f) {
             const std::uint32_t b = mesh.face_offsets[f], e = mesh.face_offsets[f + 1];
             if (e < b + 3) return item("face", f) + " has fewer than 3 corners";
             std::uint32_t k = b;
             while (cornerOk(mesh.corners[k])) ++k;
             return item("face", f) + ": " + badCorner(mesh.corners[k]);
           }});
}

}  // namespace fcd
