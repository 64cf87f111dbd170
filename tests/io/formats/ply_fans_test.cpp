#include "io/formats/ply/ply_fans.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#pragma GCC diagnostic pop

#include "io/format_test_util.h"

namespace fcd::test {
namespace {

using Faces = std::vector<std::vector<int>>;

Mesh meshOf(const Faces& faces) {
  Mesh m;
  for (const auto& f : faces) {
    for (int v : f) m.corners.push_back({v, -1, -1});
    m.face_offsets.push_back(static_cast<std::uint32_t>(m.corners.size()));
  }
  return m;
}

bool joins(const Faces& faces, std::size_t vertices) {
  const Mesh m = meshOf(faces);
  std::vector<std::uint32_t> v;
  for (const Corner& c : m.corners) v.push_back(static_cast<std::uint32_t>(c.v));
  return facesJoinAsGiven(m.face_offsets, v, vertices);
}

// The reference: OpenMesh's own half-edge mesh, adding the faces in order; true when it adds
// every one (no face refused, which its importer would drop or split).
bool openMeshAddsAll(const Faces& faces, std::size_t vertices) {
  OpenMesh::PolyMesh_ArrayKernelT<> om;
  std::vector<OpenMesh::VertexHandle> vh;
  for (std::size_t i = 0; i < vertices; ++i) vh.push_back(om.add_vertex({0.0f, 0.0f, 0.0f}));
  for (const auto& f : faces) {
    std::vector<OpenMesh::VertexHandle> h;
    for (int v : f) h.push_back(vh[static_cast<std::size_t>(v)]);
    for (std::size_t i = 0; i < h.size(); ++i)
      for (std::size_t j = i + 1; j < h.size(); ++j)
        if (h[i] == h[j]) return false;  // the importer refuses it before add_face
    if (h.size() < 3 || !om.add_face(h).is_valid()) return false;
  }
  return true;
}

// Soup |trial|: 1 to 6 faces of distinct corners among |n| vertices, triangles and now and
// then a quad.
Faces soup(int trial, int n, std::mt19937& rng) {
  Faces f(static_cast<std::size_t>(1 + trial % 6));
  for (auto& face : f) {
    std::vector<int> v(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = i;
    std::shuffle(v.begin(), v.end(), rng);
    face.assign(v.begin(), v.begin() + 3 + (trial % 7 == 0));
  }
  return f;
}

Faces facesOf(const Mesh& m) {
  Faces out;
  for (std::size_t f = 0; f < m.faceCount(); ++f) {
    std::vector<int> face;
    for (std::uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k)
      face.push_back(m.corners[k].v);
    out.push_back(face);
  }
  return out;
}

TEST(PlyFans, ClosedAndOpenManifoldsJoin) {
  // A tetrahedron (closed), one triangle, a strip of two, a quad fan.
  EXPECT_TRUE(joins({{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}}, 4));
  EXPECT_TRUE(joins({{0, 1, 2}}, 3));
  EXPECT_TRUE(joins({{0, 1, 2}, {2, 1, 3}}, 4));
  EXPECT_TRUE(joins({{0, 1, 2, 3}, {0, 3, 4, 5}}, 6));
  EXPECT_TRUE(joins({{0, 1, 2}}, 10));  // unused vertices are fine
}

TEST(PlyFans, WhatOpenMeshWouldRefuseOrSplitDoesNot) {
  EXPECT_FALSE(joins({{0, 1, 1}}, 2));                        // a repeated corner
  EXPECT_FALSE(joins({{0, 1, 2}, {0, 1, 3}}, 4));             // a directed edge used twice
  EXPECT_FALSE(joins({{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}, 5));  // three faces on an edge
  EXPECT_FALSE(joins({{0, 1, 2}, {0, 3, 4}}, 5));             // a bowtie: two fans at 0
  EXPECT_FALSE(joins({{0, 1}}, 2));                           // fewer than 3 corners
}

TEST(PlyFans, AHighValenceVertexTakesTheSortedPath) {
  // A fan of 40 triangles round vertex 0: open, then closed, then broken in two.
  Faces open, closed;
  for (int i = 1; i <= 40; ++i) open.push_back({0, i, i + 1});
  EXPECT_TRUE(joins(open, 42));
  for (int i = 1; i <= 40; ++i) closed.push_back({0, i, i % 40 + 1});
  EXPECT_TRUE(joins(closed, 41));
  Faces broken = open;
  broken.erase(broken.begin() + 20);
  EXPECT_FALSE(joins(broken, 42));
  Faces twice = closed;
  twice.push_back({0, 5, 6});
  EXPECT_FALSE(joins(twice, 41));
}

// The condition itself, spelled out slowly: around every vertex, every wedge's previous
// vertex (a) and next vertex (b) distinct from the other wedges', and one chain following b to
// the wedge whose a it is, from the one wedge whose a is no b (an open fan) or round (closed).
bool oneFanEverywhere(const Faces& faces, std::size_t vertices) {
  std::vector<std::vector<std::pair<int, int>>> around(vertices);
  for (const auto& f : faces) {
    const std::size_t n = f.size();
    if (n < 3) return false;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j)
        if (f[i] == f[j]) return false;
      around[static_cast<std::size_t>(f[i])].push_back({f[(i + n - 1) % n], f[(i + 1) % n]});
    }
  }
  for (const auto& w : around) {
    const std::size_t k = w.size();
    if (k == 0) continue;
    std::size_t start = 0, starts = 0;
    for (std::size_t i = 0; i < k; ++i) {
      bool a_is_some_b = false;
      for (std::size_t j = 0; j < k; ++j) {
        if (j != i && (w[i].first == w[j].first || w[i].second == w[j].second)) return false;
        a_is_some_b = a_is_some_b || w[i].first == w[j].second;
      }
      if (!a_is_some_b) start = i, ++starts;
    }
    if (starts > 1) return false;
    std::size_t at = start, seen = 1;
    for (;;) {
      std::size_t next = k;
      for (std::size_t j = 0; j < k; ++j)
        if (w[j].first == w[at].second) next = j;
      if (next == k || next == start) break;
      at = next;
      ++seen;
    }
    if (seen != k) return false;
  }
  return true;
}

// The check decides exactly that condition (the fast per-vertex test of up to 16 wedges and
// the sorted one of more), however the faces are split into parts.
TEST(PlyFans, DecidesExactlyTheOneFanCondition) {
  std::mt19937 rng(29);
  int yes = 0, no = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    // A fan of |k| triangles round vertex 0 (closed or open), then damage: faces dropped,
    // duplicated, flipped or rewired, and now and then a quad.
    const int k = 3 + trial % 30;
    const bool closed = trial % 2 == 0;
    Faces f;
    for (int i = 1; i <= k; ++i) f.push_back({0, i, closed ? i % k + 1 : i + 1});
    const std::size_t vertices = static_cast<std::size_t>(k) + 3;
    std::uniform_int_distribution<int> any(0, static_cast<int>(vertices) - 1);
    switch (trial % 5) {
      case 0:
        break;
      case 1:
        f.erase(f.begin() + trial % k);
        break;
      case 2:
        f.push_back(f[static_cast<std::size_t>(trial % k)]);
        break;
      case 3:
        std::swap(f[static_cast<std::size_t>(trial % k)][1],
                  f[static_cast<std::size_t>(trial % k)][2]);
        break;
      case 4:
        f[static_cast<std::size_t>(trial % k)][2] = any(rng);
        break;
    }
    if (trial % 7 == 0) f.push_back({k + 1, k + 2, 1, 2});
    std::shuffle(f.begin(), f.end(), rng);
    const bool want = oneFanEverywhere(f, vertices);
    (want ? yes : no)++;
    EXPECT_EQ(joins(f, vertices), want) << "trial " << trial;
  }
  for (int trial = 0; trial < 3000; ++trial) {  // random soups
    const int n = 4 + trial % 5;
    const Faces f = soup(trial, n, rng);
    const bool want = oneFanEverywhere(f, static_cast<std::size_t>(n));
    (want ? yes : no)++;
    EXPECT_EQ(joins(f, static_cast<std::size_t>(n)), want) << "soup " << trial;
  }
  EXPECT_GT(yes, 500);
  EXPECT_GT(no, 500);
}

// Soundness, against OpenMesh itself: whenever the check says yes, OpenMesh adds every face,
// for subsets of real meshes in random orders (bowties and holes appear) and random soups.
TEST(PlyFans, WheneverItSaysYesOpenMeshAddsEveryFaceInAnyOrder) {
  std::mt19937 rng(17);
  int yes = 0, no = 0;
  for (const char* name : {"spot.obj", "test_sphere.obj", "cube.obj", "fuze.obj"}) {
    const Mesh mesh = loadTestMesh(name);
    const Faces all = facesOf(mesh);
    for (int trial = 0; trial < 12; ++trial) {
      Faces f = all;
      std::shuffle(f.begin(), f.end(), rng);
      if (trial % 3 == 1) f.resize(f.size() * 3 / 4);  // holes, maybe bowties
      if (trial % 3 == 2) f.resize(std::max<std::size_t>(1, f.size() / 10));
      const bool says = joins(f, mesh.positions.size());
      (says ? yes : no)++;
      if (says) {
        EXPECT_TRUE(openMeshAddsAll(f, mesh.positions.size())) << name << " trial " << trial;
      }
    }
  }
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 4 + trial % 5;
    const Faces f = soup(trial, n, rng);
    const bool says = joins(f, static_cast<std::size_t>(n));
    (says ? yes : no)++;
    if (says) {
      EXPECT_TRUE(openMeshAddsAll(f, static_cast<std::size_t>(n))) << "soup " << trial;
    }
  }
  EXPECT_GT(yes, 100);
  EXPECT_GT(no, 100);
}

}  // namespace
}  // namespace fcd::test
