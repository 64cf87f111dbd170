#include "io/openmesh_reader.h"

#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>

#include "core/error.h"

// OpenMesh's headers raise GCC's -Wmaybe-uninitialized at -O2; the warning is theirs, not ours
// (clang, for the fuzzers, has no such warning).
#pragma GCC diagnostic push
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/reader/OFFReader.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#pragma GCC diagnostic pop

namespace fcd {

namespace {

// Doubles throughout: OpenMesh's default float points would round what a double PLY holds.
struct DoubleTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  using TexCoord2D = OpenMesh::Vec2d;
  using Color = OpenMesh::Vec3f;  // OpenMesh scales 8-bit colours to [0, 1]
};
using OmMesh = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;

// OpenMesh reports through global streams on stderr; the library never prints.
void silenceOpenMesh() {
  static std::once_flag once;
  std::call_once(once, [] {
    omerr().disable();
    omlog().disable();
    omout().disable();
  });
}

// OpenMesh's OFF reader learns the variant (NOFF, COFF, BINARY, ...) only when it checks a
// file by name; reading from a stream it reuses whatever the last check found. So the header
// line goes through a small temporary file first.
void primeOffReader(const std::string& bytes, const std::string& label) {
  const std::string magic = bytes.substr(0, bytes.find('\n')) + "\n";
  std::string name = (std::filesystem::temp_directory_path() / "fcdeform-off-XXXXXX.off").string();
  const int fd = ::mkstemps(name.data(), 4);
  if (fd < 0)
    fail(ErrorKind::IoError, label,
         std::string("cannot create a temporary file: ") + std::strerror(errno));
  const bool written =
      ::write(fd, magic.data(), magic.size()) == static_cast<ssize_t>(magic.size());
  ::close(fd);
  const bool known = written && OpenMesh::IO::OFFReader().can_u_read(name);
  ::unlink(name.c_str());
  if (!written) fail(ErrorKind::IoError, label, "cannot write a temporary file");
  if (!known) fail(ErrorKind::DataInvalid, label + ":1", "OpenMesh does not know this OFF variant");
}

Mesh convert(const OmMesh& om, const OpenMesh::IO::Options& read) {
  Mesh mesh;
  mesh.positions.reserve(om.n_vertices());
  for (const auto vh : om.vertices()) {
    const auto& p = om.point(vh);
    mesh.positions.push_back({p[0], p[1], p[2]});
    if (read.vertex_has_normal()) {
      const auto& n = om.normal(vh);
      mesh.normals.push_back({n[0], n[1], n[2]});
      mesh.normal_vertex.push_back(vh.idx());
    }
    if (read.vertex_has_color()) {
      const auto& c = om.color(vh);
      mesh.colors.push_back({c[0], c[1], c[2]});
    }
    if (read.vertex_has_texcoord()) {
      const auto& t = om.texcoord2D(vh);
      mesh.texcoords.push_back({t[0], t[1]});
    }
  }
  for (const auto fh : om.faces()) {
    for (const auto vh : om.fv_range(fh)) {
      Corner c{vh.idx(), -1, -1};
      if (read.vertex_has_texcoord()) c.vt = vh.idx();
      if (read.vertex_has_normal()) c.vn = vh.idx();
      mesh.corners.push_back(c);
    }
    mesh.face_offsets.push_back(static_cast<std::uint32_t>(mesh.corners.size()));
  }
  return mesh;
}

// Points a copy OpenMesh appended at a non-manifold edge (index >= |file_vertices|) back at a
// file vertex with the same position, and drops the copies, so that the vertex order is the
// file's. Where two file vertices share a position either will do: the deformation is a
// function of position, so they move alike. Returns how many copies found no original.
std::size_t joinDuplicates(Mesh& mesh, std::size_t file_vertices) {
  const auto key = [&](std::size_t i) {
    const Vec3& p = mesh.positions[i];
    return std::array<std::uint64_t, 3>{std::bit_cast<std::uint64_t>(p.x),
                                        std::bit_cast<std::uint64_t>(p.y),
                                        std::bit_cast<std::uint64_t>(p.z)};
  };
  std::map<std::array<std::uint64_t, 3>, std::int32_t> original;
  for (std::size_t i = 0; i < file_vertices; ++i)
    original.emplace(key(i), static_cast<std::int32_t>(i));
  std::vector<std::int32_t> target(mesh.positions.size());
  for (std::size_t i = 0; i < target.size(); ++i) {
    const auto it = i < file_vertices ? original.end() : original.find(key(i));
    target[i] = i < file_vertices      ? static_cast<std::int32_t>(i)
                : it == original.end() ? -1
                                       : it->second;
    if (target[i] < 0) return mesh.positions.size() - file_vertices;  // leave the mesh as it is
  }
  for (Corner& c : mesh.corners) {
    c.v = target[static_cast<std::size_t>(c.v)];
    if (c.vt >= 0) c.vt = c.v;
    if (c.vn >= 0) c.vn = c.v;
  }
  mesh.positions.resize(file_vertices);
  if (!mesh.normals.empty()) {
    mesh.normals.resize(file_vertices);
    mesh.normal_vertex.resize(file_vertices);
  }
  if (!mesh.colors.empty()) mesh.colors.resize(file_vertices);
  if (!mesh.texcoords.empty()) mesh.texcoords.resize(file_vertices);
  return 0;
}

}  // namespace

void FaceCornerPairs::check(const std::string& label, bool place_is_line) const {
  const std::uint64_t limit = std::max<std::uint64_t>(std::uint64_t{1} << 30, 8 * corners_);
  if (pairs_ <= limit) return;
  fail(ErrorKind::DataInvalid,
       place_is_line ? label + ":" + std::to_string(widest_place_)
                     : label + ": byte " + std::to_string(widest_place_),
       "face " + std::to_string(widest_face_) + " has " + std::to_string(widest_) +
           " corners: OpenMesh compares every pair of corners in a face, and the faces of this "
           "file make " +
           std::to_string(pairs_) + " pairs, more than the limit of " + std::to_string(limit));
}

Mesh readWithOpenMesh(const std::string& bytes, const OpenMeshInput& input,
                      const std::string& label, Diagnostics& diag) {
  silenceOpenMesh();
  // OpenMesh's readers are process-wide singletons with state: one read at a time.
  static std::mutex one_at_a_time;
  const std::lock_guard<std::mutex> lock(one_at_a_time);
  if (input.extension == ".off") primeOffReader(bytes, label);
  OmMesh om;
  om.request_vertex_normals();
  om.request_vertex_colors();
  om.request_vertex_texcoords2D();
  OpenMesh::IO::Options opt;
  if (input.attributes)
    opt = OpenMesh::IO::Options::VertexNormal | OpenMesh::IO::Options::VertexColor |
          OpenMesh::IO::Options::VertexTexCoord;
  if (input.binary) opt += OpenMesh::IO::Options::Binary;
  std::istringstream in(bytes);
  if (!OpenMesh::IO::read_mesh(om, in, input.extension, opt))
    fail(ErrorKind::DataInvalid, label,
         "OpenMesh could not read this " + input.extension.substr(1) + " file");
  if (om.n_faces() == 0) fail(ErrorKind::DataInvalid, label, "the file has no faces");
  Mesh mesh = convert(om, opt);
  if (input.vertices && mesh.positions.size() > *input.vertices) {
    const std::size_t left = joinDuplicates(mesh, *input.vertices);
    if (left > 0)
      diag.warn(label + ": OpenMesh duplicated " + std::to_string(left) +
                " vertices at non-manifold edges; outputs have more vertices than the file");
  }
  if (input.faces && om.n_faces() < *input.faces)
    diag.warn(label + ": OpenMesh dropped " + std::to_string(*input.faces - om.n_faces()) +
              " faces it could not add (degenerate or repeated)");
  return mesh;
}

}  // namespace fcd
