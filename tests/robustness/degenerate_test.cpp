// Degenerate geometry has defined behaviour: a flat mesh, a single point, unreferenced
// vertices, zero-area faces and a mesh larger than the domain all deform to finite positions
// that match closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "support/golden.h"

namespace fcd::test {
namespace {

const std::string kTwist = testdata("anim/twist.json");  // Rz(w): 0 at w = 0, 180° at w = 1

struct DeformRun {
  CliResult cli;
  std::vector<Vec3> positions;  // of the one frame written
  std::string text;
};

DeformRun deformOne(const ScratchDir& dir, const std::string& obj, const std::string& anim,
                    const std::vector<std::string>& extra = {}) {
  std::ofstream(dir / "m.obj") << obj;
  std::vector<std::string> args = {"deform",    anim,       dir / "m.obj", "-o",
                                   dir / "out", "--frames", "48"};
  args.insert(args.end(), extra.begin(), extra.end());
  std::filesystem::create_directories(dir / "out");
  DeformRun r{runCli(args), {}, {}};
  r.positions = objPositions(dir / "out/m.0048.obj");
  r.text = readText(dir / "out/m.0048.obj");
  return r;
}

void expectNear(Vec3 a, Vec3 b) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 1e-6) << "axis " << k;
}

TEST(Degenerate, FlatMeshKeepsItsFlatAxisAtCoordinateZero) {
  const ScratchDir dir("degen");
  // Flat in z: w = 0 everywhere, so the twist angle is 0 and nothing moves.
  const DeformRun r = deformOne(dir, "v 0 0 3\nv 2 0 3\nv 2 1 3\nv 0 1 3\nf 1 2 3 4\n", kTwist);
  ASSERT_EQ(r.cli.code, 0) << r.cli.err;
  EXPECT_NE(r.cli.err.find("zero extent along z"), std::string::npos) << r.cli.err;
  ASSERT_EQ(r.positions.size(), 4u);
  expectNear(r.positions[2], {2, 1, 3});
}

TEST(Degenerate, SinglePointStaysPut) {
  const ScratchDir dir("degen");
  const DeformRun r = deformOne(dir, "v 1 2 3\nf 1 1 1\n", kTwist);
  ASSERT_EQ(r.cli.code, 0) << r.cli.err;
  ASSERT_EQ(r.positions.size(), 1u);
  expectNear(r.positions[0], {1, 2, 3});
}

TEST(Degenerate, UnreferencedVerticesAreDeformedAndKept) {
  const ScratchDir dir("degen");
  // Box 0..2 in x and y, 0..1 in z; vertex 5 (1.5, 0.5, 1) is in no face. At w = 1 the
  // twist is 180° about the pivot (1, 1): (x, y) -> (2 - x, 2 - y).
  const DeformRun r = deformOne(dir, "v 0 0 0\nv 2 0 0\nv 2 2 1\nv 0 2 1\nv 1.5 0.5 1\nf 1 2 3 4\n",
                                kTwist, {"--normals", "recompute"});
  ASSERT_EQ(r.cli.code, 0) << r.cli.err;
  ASSERT_EQ(r.positions.size(), 5u);
  expectNear(r.positions[4], {0.5, 1.5, 1});
  expectNear(r.positions[2], {0, 0, 1});
  // Its recomputed normal has no face to come from: a fixed unit vector, not NaN.
  EXPECT_EQ(r.text.find("nan"), std::string::npos);
  EXPECT_NE(r.text.find("vn 0.000000 0.000000 1.000000"), std::string::npos) << r.text;
}

TEST(Degenerate, ZeroAreaFacesGetFiniteNormals) {
  const ScratchDir dir("degen");
  // Collinear corners and a repeated corner: no area, so no normal direction.
  const DeformRun r = deformOne(dir, "v 0 0 0\nv 1 1 1\nv 2 2 2\nf 1 2 3\nf 1 1 2\n", kTwist,
                                {"--normals", "recompute"});
  ASSERT_EQ(r.cli.code, 0) << r.cli.err;
  ASSERT_EQ(r.positions.size(), 3u);
  EXPECT_EQ(r.text.find("nan"), std::string::npos) << r.text;
  EXPECT_EQ(r.text.find("inf"), std::string::npos) << r.text;
  expectNear(r.positions[2], {0, 0, 2});  // w = 1: (x, y) -> (2 - x, 2 - y) about (1, 1)
}

TEST(Degenerate, MeshLargerThanTheDomainHoldsTheEndValues) {
  const ScratchDir dir("degen");
  std::ofstream(dir / "a.json")
      << R"j({"version":1,"frames":{"start":1,"end":48},"domain":{"min":[0,0,0],"max":[2,2,1]},)j"
         R"j("channels":[{"target":"Rz(w)","keys":[{"frame":1,"curve":{"degree":1,"values":[0,0]}},)j"
         R"j({"frame":48,"curve":{"degree":1,"values":[0,180]}}]}]})j";
  // z = 5 is w = 5, beyond the curve: it holds its end value, 180°; z = -3 holds 0°.
  const DeformRun r =
      deformOne(dir, "v 0.5 0 5\nv 2 0.25 -3\nv 1.5 1.5 0.5\nf 1 2 3\n", dir / "a.json");
  ASSERT_EQ(r.cli.code, 0) << r.cli.err;
  ASSERT_EQ(r.positions.size(), 3u);
  expectNear(r.positions[0], {1.5, 2, 5});
  expectNear(r.positions[1], {2, 0.25, -3});
  // w = 0.5: 90° about (1, 1): (x, y) -> (1 - (y - 1), 1 + (x - 1)).
  expectNear(r.positions[2], {0.5, 1.5, 0.5});
}

}  // namespace
}  // namespace fcd::test
