#include "compare/compare.h"

#include <gtest/gtest.h>

#include <cstring>

#include "core/error.h"
#include "fsys/atomic_file.h"
#include "io/formats/obj/obj.h"
#include "support/golden.h"

namespace fcd {
namespace {

using test::ScratchDir;

// Writes |mesh| with its positions moved by |offset| at vertex |moved| as OBJ.
void writeObj(const Mesh& mesh, const std::string& path, size_t moved, Vec3 offset) {
  std::vector<Vec3> p = mesh.positions;
  p[moved] = p[moved] + offset;
  writeFileAtomic(path, encodeFrame(*objFormat().frame_encoder(mesh, objFormat().resolve()),
                                    {1, 0, p, mesh.normals}));
}

TEST(Compare, FindsTheFrameAndVertexOverTheTolerance) {
  Diagnostics diag;
  const Mesh cube = readObj(test::readText(test::testdata("meshes/cube.obj")), "cube.obj", diag);
  ScratchDir a("cmp-a"), b("cmp-b");
  for (int f = 1; f <= 3; ++f) {
    const std::string name = "cube.000" + std::to_string(f) + ".obj";
    writeObj(cube, a / name, 0, {0, 0, 0});
    writeObj(cube, b / name, f == 2 ? 5 : 0, f == 2 ? Vec3{0, 0.25, 0} : Vec3{0, 1e-7, 0});
  }
  CompareOptions o;
  o.tolerance = 1e-3;
  const CompareReport r = compareInputs(a.str(), b.str(), o, builtinFormats(), diag);
  ASSERT_EQ(r.frames.size(), 3u);
  EXPECT_FALSE(r.within());
  const FrameComparison* first = r.firstOver();
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->label, "cube.0002.obj");
  EXPECT_EQ(first->first_over, 5u);
  EXPECT_NEAR(first->max_deviation, 0.25, 1e-6);  // within the file's 6 digits
  EXPECT_NEAR(r.frames[0].max_deviation, 0.0, 1e-6);
  o.tolerance = 0.3;
  EXPECT_TRUE(compareInputs(a.str(), b.str(), o, builtinFormats(), diag).within());
  // Relative: 0.25 over a diagonal of 2*sqrt(3) is about 0.072.
  o.relative = true;
  o.tolerance = 0.05;
  EXPECT_FALSE(compareInputs(a.str(), b.str(), o, builtinFormats(), diag).within());
  o.tolerance = 0.1;
  EXPECT_TRUE(compareInputs(a.str(), b.str(), o, builtinFormats(), diag).within());
}

TEST(Compare, ReportsTopologyApartFromPositions) {
  Diagnostics diag;
  ScratchDir d("cmp-topo");
  const Mesh cube = readObj(test::readText(test::testdata("meshes/cube.obj")), "cube.obj", diag);
  Mesh other = cube;
  std::swap(other.corners[0], other.corners[1]);
  writeObj(cube, d / "a.obj", 0, {});
  writeObj(other, d / "b.obj", 0, {});
  const CompareReport r = compareInputs(d / "a.obj", d / "b.obj", {}, builtinFormats(), diag);
  ASSERT_EQ(r.frames.size(), 1u);
  ASSERT_EQ(r.frames[0].topology.size(), 1u);
  EXPECT_NE(r.frames[0].topology[0].find("face 1"), std::string::npos);
  EXPECT_FALSE(r.within());
}

TEST(Compare, MismatchedKindsAndMissingInputsAreErrors) {
  Diagnostics diag;
  ScratchDir d("cmp-err");
  try {
    compareInputs(d / "nope.obj", d / "nope2.obj", {}, builtinFormats(), diag);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InputMissing);
  }
  try {
    compareInputs(d.str(), test::testdata("meshes/cube.obj"), {}, builtinFormats(), diag);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
  }
}

TEST(PointCacheReader, ReadsPc2AndMddAndRejectsSizeMismatch) {
  // PC2: 2 points, 2 samples, little endian; MDD: the same, big endian.
  auto le32 = [](std::string& s, const void* v) { s.append(static_cast<const char*>(v), 4); };
  auto be32 = [](std::string& s, const void* v) {
    const char* c = static_cast<const char*>(v);
    for (int i = 3; i >= 0; --i) s += c[i];
  };
  const int32_t one = 1, two = 2;
  const float start = 1, rate = 1, t0 = 0, t1 = 0.5f;
  std::string pc2("POINTCACHE2\0", 12), mdd;
  le32(pc2, &one);
  le32(pc2, &two);
  le32(pc2, &start);
  le32(pc2, &rate);
  le32(pc2, &two);
  be32(mdd, &two);
  be32(mdd, &two);
  be32(mdd, &t0);
  be32(mdd, &t1);
  for (int i = 0; i < 12; ++i) {
    const float v = static_cast<float>(i) * 0.5f;
    le32(pc2, &v);
    be32(mdd, &v);
  }
  const FormatRegistry formats = builtinFormats();
  const auto readPc2 = formats.byName("pc2")->read_sequence;
  const auto readMdd = formats.byName("mdd")->read_sequence;
  const FrameSequence a = readPc2(pc2, "a.pc2"), b = readMdd(mdd, "b.mdd");
  ASSERT_EQ(a.frames.size(), 2u);
  ASSERT_EQ(b.frames.size(), 2u);
  EXPECT_EQ(a.frames[1][1], (Vec3{4.5, 5.0, 5.5}));
  EXPECT_EQ(b.frames[1][1], (Vec3{4.5, 5.0, 5.5}));
  EXPECT_DOUBLE_EQ(b.times[1], 0.5);
  EXPECT_THROW(readPc2(pc2.substr(0, pc2.size() - 4), "short.pc2"), Error);
  EXPECT_THROW(readMdd(mdd + "x", "long.mdd"), Error);
}

}  // namespace
}  // namespace fcd
