// checkMesh decides in parallel, but its message names the first problem from the top, as a
// pass over the mesh in order finds it, wherever the problems sit among a large mesh's ranges.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"
#include "mesh/mesh.h"

namespace fcd {
namespace {

// A strip of quads over |n| positions, with texture coordinates and normal slots.
Mesh strip(std::size_t n) {
  Mesh m;
  for (std::size_t i = 0; i < n; ++i) {
    m.positions.push_back({static_cast<double>(i / 2), static_cast<double>(i % 2), 0});
    m.texcoords.push_back({0.5, 0.5});
    m.normals.push_back({0, 0, 1});
    m.normal_vertex.push_back(static_cast<std::int32_t>(i));
  }
  for (std::size_t i = 0; i + 3 < n; i += 2) {
    for (const std::size_t v : {i, i + 2, i + 3, i + 1}) {
      const auto k = static_cast<std::int32_t>(v);
      m.corners.push_back({k, k, k});
    }
    m.face_offsets.push_back(static_cast<std::uint32_t>(m.corners.size()));
  }
  return m;
}

std::string messageOf(const Mesh& m) {
  try {
    checkMesh(m, "m.obj");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(CheckMesh, TheFirstProblemIsNamedWhereverItIs) {
  const std::size_t n = 200000;
  const Mesh good = strip(n);
  EXPECT_EQ(messageOf(good), "");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const std::size_t at : {std::size_t{0}, std::size_t{77777}, n - 1}) {
    SCOPED_TRACE(at);
    Mesh m = good;
    m.positions[at].y = nan;
    if (at + 1 < n) m.positions[(at + n) / 2 + 1].x = 2e15;  // later: not the one named
    EXPECT_NE(messageOf(m).find("vertex " + std::to_string(at + 1) +
                                " has a coordinate that is not a finite number"),
              std::string::npos)
        << messageOf(m);
    m = good;
    m.positions[at].z = -2e15;
    EXPECT_NE(messageOf(m).find("vertex " + std::to_string(at + 1) + " has a coordinate beyond"),
              std::string::npos)
        << messageOf(m);
    m = good;
    m.normals[at].x = INFINITY;
    EXPECT_NE(messageOf(m).find("normal " + std::to_string(at + 1) + " is not"), std::string::npos);
    m = good;
    m.texcoords[at].y = nan;
    EXPECT_NE(messageOf(m).find("texture coordinate " + std::to_string(at + 1) + " is not"),
              std::string::npos);
    m = good;
    m.normal_vertex[at] = static_cast<std::int32_t>(n);
    EXPECT_NE(messageOf(m).find("a normal belongs to no vertex"), std::string::npos);

    const std::size_t face = at / 2 < good.faceCount() ? at / 2 : good.faceCount() - 1;
    const std::size_t corner = good.face_offsets[face] + 2;
    m = good;
    m.corners[corner].v = static_cast<std::int32_t>(n);
    m.corners.back().v = -5;  // a later face's problem is not the one named
    if (corner + 1 == m.corners.size()) m.corners.back().v = static_cast<std::int32_t>(n);
    EXPECT_NE(messageOf(m).find("face " + std::to_string(face + 1) + ": vertex index " +
                                std::to_string(n + 1) + " is out of range"),
              std::string::npos)
        << messageOf(m);
    m = good;
    m.corners[corner].vt = static_cast<std::int32_t>(n);
    EXPECT_NE(messageOf(m).find("face " + std::to_string(face + 1) + ": texture coordinate index"),
              std::string::npos);
    m = good;
    m.corners[corner].vn = -2;
    EXPECT_NE(messageOf(m).find("face " + std::to_string(face + 1) + ": normal index -1 is out"),
              std::string::npos)
        << messageOf(m);
  }
  Mesh m = good;  // a face of two corners
  m.corners.erase(m.corners.begin() + 4 * 1000, m.corners.begin() + 4 * 1000 + 2);
  for (std::size_t f = 1001; f < m.face_offsets.size(); ++f) m.face_offsets[f] -= 2;
  EXPECT_NE(messageOf(m).find("face 1001 has fewer than 3 corners"), std::string::npos)
      << messageOf(m);
  m = good;
  m.colors.assign(3, Vec3{1, 1, 1});
  EXPECT_NE(messageOf(m).find("vertex colours do not match"), std::string::npos);
}

}  // namespace
}  // namespace fcd
