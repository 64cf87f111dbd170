// The whole deform job on a mesh with normals: the written normals are Barr's n' ∝ J^-T n with
// J the twist's Jacobian worked out here by hand, read back with tinyobjloader.
#include <gtest/gtest.h>
#include <tiny_obj_loader.h>

#include <numbers>

#include "support/golden.h"
#include "support/reference.h"

namespace fcd {
namespace {

tinyobj::ObjReader readBack(const std::string& path) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;
  tinyobj::ObjReader reader;
  EXPECT_TRUE(reader.ParseFromFile(path, config)) << reader.Error();
  return reader;
}

TEST(DeformJob, AnalyticNormalsAreInverseTransposeJacobianTimesNormal) {
  test::ScratchDir out("job-normals");
  const std::string mesh = test::testdata("meshes/fuze.obj");
  const auto r = test::runCli({"deform", test::testdata("anim/twist.json"), mesh, "-o", out.str(),
                               "--frames", "48", "--precision", "9"});
  ASSERT_EQ(r.code, 0) << r.err;
  const tinyobj::ObjReader rest = readBack(mesh), def = readBack(out / "fuze.0048.obj");
  const auto& rv = rest.GetAttrib().vertices;
  Vec3 lo{rv[0], rv[1], rv[2]}, hi = lo;
  for (size_t i = 0; i < rv.size(); i += 3)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], rv[i + a]);
      hi[a] = std::max(hi[a], rv[i + a]);
    }
  const Vec3 c = 0.5 * (lo + hi);
  const double extent = hi.z - lo.z;
  ASSERT_EQ(rest.GetShapes().size(), def.GetShapes().size());
  size_t checked = 0;
  for (size_t s = 0; s < rest.GetShapes().size(); ++s) {
    const auto& ri = rest.GetShapes()[s].mesh.indices;
    const auto& di = def.GetShapes()[s].mesh.indices;
    ASSERT_EQ(ri.size(), di.size());
    for (size_t k = 0; k < ri.size(); ++k) {
      ASSERT_EQ(ri[k].vertex_index, di[k].vertex_index);
      const int v = ri[k].vertex_index;
      const Vec3 p{rv[3 * v], rv[3 * v + 1], rv[3 * v + 2]};
      const auto& rn = rest.GetAttrib().normals;
      const auto& dn = def.GetAttrib().normals;
      const Vec3 n{rn[3 * ri[k].normal_index], rn[3 * ri[k].normal_index + 1],
                   rn[3 * ri[k].normal_index + 2]};
      const Vec3 m{dn[3 * di[k].normal_index], dn[3 * di[k].normal_index + 1],
                   dn[3 * di[k].normal_index + 2]};
      // Twist at frame 48: p' = c + Rz(θ)(p − c), θ = π w, w = (z − zmin) / extent.
      const double th = std::numbers::pi * (p.z - lo.z) / extent, dth = std::numbers::pi / extent;
      const double co = std::cos(th), si = std::sin(th), dx = p.x - c.x, dy = p.y - c.y;
      Mat3 J;
      J.m = {
          {{co, -si, dth * (-si * dx - co * dy)}, {si, co, dth * (co * dx - si * dy)}, {0, 0, 1}}};
      // n' ∝ J^-T n  ⇔  J^T n' ∝ n, with the same orientation.
      const Vec3 jt{J.m[0][0] * m.x + J.m[1][0] * m.y + J.m[2][0] * m.z,
                    J.m[0][1] * m.x + J.m[1][1] * m.y + J.m[2][1] * m.z,
                    J.m[0][2] * m.x + J.m[1][2] * m.y + J.m[2][2] * m.z};
      ASSERT_NEAR(length(m), 1.0, 1e-8);
      ASSERT_LT(length(cross(jt, n)), 1e-7 * length(jt) * length(n)) << "corner " << k;
      ASSERT_GT(dot(jt, n), 0.0);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 3000u);
}

}  // namespace
}  // namespace fcd
