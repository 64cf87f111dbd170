#include "io/formats/ply/ply_fans.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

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
    Faces f(1 + trial % 6);
    for (auto& face : f) {
      std::vector<int> v(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = i;
      std::shuffle(v.begin(), v.end(), rng);
      face.assign(v.begin(), v.begin() + 3 + (trial % 7 == 0));
    }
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
