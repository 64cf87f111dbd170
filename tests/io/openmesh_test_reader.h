// OpenMesh used directly, from a file on disk, as the independent reader of what fcdeform's
// PLY, OFF and STL writers produce (fcdeform's own readers go through OpenMesh's streams).
#pragma once

#include <string>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#pragma GCC diagnostic pop

#include "core/vec.h"

namespace fcd::test {

struct OmRead {
  bool ok = false;
  std::vector<Vec3> positions, normals, colors;
  std::vector<std::vector<int>> faces;
};

inline OmRead readWithOpenMeshFile(const std::string& path) {
  OpenMesh::PolyMesh_ArrayKernelT<> mesh;  // OpenMesh's defaults: float points
  mesh.request_vertex_normals();
  mesh.request_vertex_colors();
  OpenMesh::IO::Options opt =
      OpenMesh::IO::Options::VertexNormal | OpenMesh::IO::Options::VertexColor;
  OmRead r;
  r.ok = OpenMesh::IO::read_mesh(mesh, path, opt);
  for (const auto vh : mesh.vertices()) {
    const auto p = mesh.point(vh);
    r.positions.push_back({p[0], p[1], p[2]});
    if (opt.vertex_has_normal()) {
      const auto n = mesh.normal(vh);
      r.normals.push_back({n[0], n[1], n[2]});
    }
    if (opt.vertex_has_color()) {
      const auto c = mesh.color(vh);
      r.colors.push_back({c[0] / 255.0, c[1] / 255.0, c[2] / 255.0});
    }
  }
  for (const auto fh : mesh.faces()) {
    std::vector<int> f;
    for (const auto vh : mesh.fv_range(fh)) f.push_back(vh.idx());
    r.faces.push_back(f);
  }
  return r;
}

}  // namespace fcd::test
