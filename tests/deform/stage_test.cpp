// Description version 2 in the kernel: deformers in their own space, masks, stacks and bends,
// against closed forms written here from the specification (issue 13), and their Jacobians
// against central differences of positions.
#include "deform/stage.h"

#include <gtest/gtest.h>

#include <cstring>
#include <numbers>

#include "core/error.h"
#include "deform/deformer.h"
#include "io/mesh_input.h"
#include "support/golden.h"
#include "support/reference.h"

namespace fcd {
namespace {

using test::degrees;

Mesh loadTestMesh(const std::string& name) {
  Diagnostics diag;
  return loadMesh(test::testdata("meshes/" + name), "", builtinFormats(), diag);
}

Animation parse(const std::string& text) {
  return parseAnimation(text, "test.json");
}

// A version-2 description of one deformer: |fields| then the channel array |channels|.
Animation one(const std::string& fields, const std::string& channels) {
  return parse(R"j({"version": 2, "frames": {"start": 1, "end": 10}, )j" + fields +
               R"j("channels": )j" + channels + "}");
}

std::vector<Vec3> deformAll(const Animation& a, const std::vector<Vec3>& rest, double frame) {
  Diagnostics diag;
  const Deformer d(a, rest, {}, diag);
  std::vector<Vec3> out(rest.size());
  d.evaluate(frame, out, {});
  return out;
}

double sizeOf(const std::vector<Vec3>& pts) {
  const Box b = boundingBox(pts);
  const Vec3 e = b.max - b.min;
  return std::max({e.x, e.y, e.z});
}

Mat3 transpose(const Mat3& a) {
  Mat3 t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t.m[i][j] = a.m[j][i];
  return t;
}

const char* kTwistTaper = R"j([
  {"target": "Rz(w)", "keys": [{"frame": 1, "curve": {"degree": 1, "values": [0, 0]}},
                               {"frame": 10, "curve": {"degree": 1, "values": [-30, 120]}}]},
  {"target": "Sx(w)", "keys": [{"frame": 1, "curve": {"values": [1, 0.7, 1.3, 0.9]}}]}])j";

TEST(Stage, UpYEqualsTheZUpDescriptionOnTheMeshRotatedIntoZUp) {
  const Mesh mesh = loadTestMesh("spot.obj");
  // Local axes of "up": "y": u along +x, v along −z, w along +y, so q = (x, −z, y).
  std::vector<Vec3> z_up;
  for (const Vec3& p : mesh.positions) z_up.push_back({p.x, -p.z, p.y});
  const Animation v1 = parse(R"j({"version": 1, "frames": {"start": 1, "end": 10}, "channels": )j" +
                             std::string(kTwistTaper) + "}");
  const Animation up = one(R"j("up": "y", )j", kTwistTaper);
  for (double frame : {1.0, 4.5, 10.0}) {
    const std::vector<Vec3> expected = deformAll(v1, z_up, frame);
    const std::vector<Vec3> got = deformAll(up, mesh.positions, frame);
    for (size_t i = 0; i < got.size(); ++i) {
      const Vec3 q = expected[i];
      const Vec3 back{q.x, q.z, -q.y};  // p = R q
      ASSERT_NEAR(got[i].x, back.x, 1e-12) << i;
      ASSERT_NEAR(got[i].y, back.y, 1e-12) << i;
      ASSERT_NEAR(got[i].z, back.z, 1e-12) << i;
    }
  }
}

TEST(Stage, UpZIsTheIdentityAndUpXTurnsWOntoX) {
  const Mesh mesh = loadTestMesh("spot.obj");
  const Animation v1 = parse(R"j({"version": 1, "frames": {"start": 1, "end": 10}, "channels": )j" +
                             std::string(kTwistTaper) + "}");
  const std::vector<Vec3> plain = deformAll(v1, mesh.positions, 7);
  const std::vector<Vec3> z = deformAll(one(R"j("up": "z", )j", kTwistTaper), mesh.positions, 7);
  ASSERT_EQ(std::memcmp(plain.data(), z.data(), plain.size() * sizeof(Vec3)), 0);
  // "up": "x" is rotation [0, 90, 0]: local u = world −z, v = y, w = x, so q = (−z, y, x).
  std::vector<Vec3> local;
  for (const Vec3& p : mesh.positions) local.push_back({-p.z, p.y, p.x});
  const std::vector<Vec3> expected = deformAll(v1, local, 7);
  const std::vector<Vec3> x = deformAll(one(R"j("up": "x", )j", kTwistTaper), mesh.positions, 7);
  for (size_t i = 0; i < x.size(); ++i) {
    const Vec3 q = expected[i];
    ASSERT_NEAR(x[i].x, q.z, 1e-12);
    ASSERT_NEAR(x[i].y, q.y, 1e-12);
    ASSERT_NEAR(x[i].z, -q.x, 1e-12);
  }
}

// Barr's twist about a tilted axis, written out: the local frame from elementary rotations,
// the local box, the angle θ(w) = 90° w, the turn about the local z axis through the box's
// centre line.
TEST(Stage, TwistAboutATiltedAxisIsBarrsTwistInThatFrame) {
  const Mesh mesh = loadTestMesh("fuze.obj");
  const Vec3 origin{0.3, -0.2, 0.5};
  const Animation a = one(R"j("space": {"origin": [0.3, -0.2, 0.5], "rotation": [30, -45, 60]}, )j",
                          R"j([{"target": "Rz(w)", "keys": [{"frame": 1,
                                "curve": {"degree": 1, "values": [0, 90]}}]}])j");
  const Mat3 R =
      test::refRotZ(degrees(60)) * (test::refRotY(degrees(-45)) * test::refRotX(degrees(30)));
  const Mat3 Rt = transpose(R);
  std::vector<Vec3> local;
  for (const Vec3& p : mesh.positions) local.push_back(Rt * (p - origin));
  const Box box = boundingBox(local);
  const Vec3 centre = 0.5 * (box.min + box.max);
  const std::vector<Vec3> got = deformAll(a, mesh.positions, 1);
  const double tol = 1e-12 * sizeOf(mesh.positions);
  for (size_t i = 0; i < got.size(); ++i) {
    const Vec3 q = local[i];
    const double w = (q.z - box.min.z) / (box.max.z - box.min.z);
    const Vec3 turned = centre + test::refRotZ(degrees(90 * w)) *
                                     Vec3{q.x - centre.x, q.y - centre.y, q.z - centre.z};
    const Vec3 expected = origin + R * turned;
    ASSERT_NEAR(got[i].x, expected.x, tol) << i;
    ASSERT_NEAR(got[i].y, expected.y, tol) << i;
    ASSERT_NEAR(got[i].z, expected.z, tol) << i;
  }
}

TEST(Stage, AMaskOfZeroLeavesTheMeshAndAMaskOfOneIsNoMask) {
  const Mesh mesh = loadTestMesh("spot.obj");
  const std::string twist = std::string(kTwistTaper);
  const std::string with_zero = twist.substr(0, twist.size() - 1) +
                                R"j(, {"target": "M(v)", "keys": [{"frame": 1,
                                   "curve": {"degree": 1, "values": [0, 0]}}]}])j";
  const std::string with_one = twist.substr(0, twist.size() - 1) +
                               R"j(, {"target": "M(u)", "keys": [{"frame": 1,
                                   "curve": {"degree": 1, "values": [1, 1]}}]}])j";
  const std::vector<Vec3> none = deformAll(one("", twist), mesh.positions, 8);
  const std::vector<Vec3> zero = deformAll(one("", with_zero), mesh.positions, 8);
  const std::vector<Vec3> full = deformAll(one("", with_one), mesh.positions, 8);
  for (size_t i = 0; i < none.size(); ++i) {
    ASSERT_EQ(zero[i].x, mesh.positions[i].x);
    ASSERT_EQ(zero[i].y, mesh.positions[i].y);
    ASSERT_EQ(zero[i].z, mesh.positions[i].z);
    ASSERT_EQ(full[i].x, none[i].x);
    ASSERT_EQ(full[i].y, none[i].y);
    ASSERT_EQ(full[i].z, none[i].z);
  }
}

TEST(Stage, MasksMultiplyAndBlendTheDeformerLinearly) {
  const Mesh mesh = loadTestMesh("spot.obj");
  const std::string twist = std::string(kTwistTaper);
  // m = w (1.5 − u): a mask that overshoots past 1 is not clamped.
  const std::string masked = twist.substr(0, twist.size() - 1) +
                             R"j(, {"target": "M(w)", "keys": [{"frame": 1,
                                   "curve": {"degree": 1, "values": [0, 1]}}]},
                                   {"target": "M(u)", "keys": [{"frame": 1,
                                   "curve": {"degree": 1, "values": [1.5, 0.5]}}]}])j";
  const std::vector<Vec3> none = deformAll(one("", twist), mesh.positions, 6);
  const std::vector<Vec3> got = deformAll(one("", masked), mesh.positions, 6);
  const Box box = boundingBox(mesh.positions);
  for (size_t i = 0; i < got.size(); ++i) {
    const Vec3 p = mesh.positions[i];
    const double u = (p.x - box.min.x) / (box.max.x - box.min.x);
    const double w = (p.z - box.min.z) / (box.max.z - box.min.z);
    const Vec3 expected = p + (w * (1.5 - u)) * (none[i] - p);
    ASSERT_NEAR(got[i].x, expected.x, 1e-13) << i;
    ASSERT_NEAR(got[i].y, expected.y, 1e-13) << i;
    ASSERT_NEAR(got[i].z, expected.z, 1e-13) << i;
  }
}

const char* kFirst = R"j({"name": "tilted twist", "space": {"origin": [0.1, 0, 0.2],
    "rotation": [0, -35, 10]}, "pivot": [0.5, 0.5, 0],
    "channels": [{"target": "Rz(w)", "keys": [{"frame": 1, "curve": {"degree": 1, "values": [0, 0]}},
                 {"frame": 10, "curve": {"values": [0, 40, 10, 80]}}]}]})j";
const char* kSecondChannels = R"j([{"target": "Sx(v)", "keys": [{"frame": 1,
    "curve": {"degree": 2, "values": [1, 1.4, 0.8]}}]},
    {"target": "Ty(u)", "keys": [{"frame": 1, "curve": {"degree": 1, "values": [0, 0]}},
                                 {"frame": 10, "curve": {"degree": 1, "values": [0.3, -0.2]}}]}])j";

std::string stack(const std::string& second_fields) {
  return R"j({"version": 2, "frames": {"start": 1, "end": 10}, "deformers": [)j" +
         std::string(kFirst) + ", {" + second_fields + R"j("channels": )j" + kSecondChannels +
         "}]}";
}

TEST(Stage, AStackAppliesItsDeformersInOrderOnTheOutputOfTheOneBefore) {
  const Mesh mesh = loadTestMesh("spot.obj");
  const Animation first = parse(R"j({"version": 2, "frames": {"start": 1, "end": 10},
                                     "deformers": [)j" +
                                std::string(kFirst) + "]}");
  // The second deformer's default domain is the rest mesh's box in its space (here "up": "y"),
  // which does not move with the frame: given to a lone deformer explicitly, it must agree.
  std::vector<Vec3> local;
  for (const Vec3& p : mesh.positions) local.push_back({p.x, -p.z, p.y});
  const Box rest = boundingBox(local);
  char domain[256];
  std::snprintf(domain, sizeof domain,
                R"j("domain": {"min": [%.17g, %.17g, %.17g], "max": [%.17g, %.17g, %.17g]}, )j",
                rest.min.x, rest.min.y, rest.min.z, rest.max.x, rest.max.y, rest.max.z);
  const Animation second_alone = one(std::string(R"j("up": "y", )j") + domain, kSecondChannels);
  const Animation both = parse(stack(R"j("up": "y", )j"));
  // With "domain": "input" the second deformer measures the first one's output instead.
  const Animation measured_alone = one(R"j("up": "y", )j", kSecondChannels);
  const Animation both_measured = parse(stack(R"j("up": "y", "domain": "input", )j"));
  for (double frame : {1.0, 5.0, 10.0}) {
    const std::vector<Vec3> mid = deformAll(first, mesh.positions, frame);
    const std::vector<Vec3> expected = deformAll(second_alone, mid, frame);
    const std::vector<Vec3> got = deformAll(both, mesh.positions, frame);
    const std::vector<Vec3> expected_measured = deformAll(measured_alone, mid, frame);
    const std::vector<Vec3> got_measured = deformAll(both_measured, mesh.positions, frame);
    for (size_t i = 0; i < got.size(); ++i) {
      for (int a = 0; a < 3; ++a) {
        ASSERT_NEAR(got[i][a], expected[i][a], 1e-13) << i;
        ASSERT_NEAR(got_measured[i][a], expected_measured[i][a], 1e-13) << i;
      }
    }
    bool differ = false;
    for (size_t i = 0; i < got.size(); ++i) differ = differ || got[i].x != got_measured[i].x;
    EXPECT_TRUE(differ || frame == 1.0) << "the input's box should differ from the rest's";
  }
}

// The description every new piece appears in: a tilted space, T/S/R, a bend, masks and a
// stack whose second deformer measures its input.
Animation everything() {
  return parse(R"j({"version": 2, "frames": {"start": 1, "end": 10}, "deformers": [
    {"space": {"origin": [0.2, 0.1, -0.1], "rotation": [20, 35, -50]}, "pivot": [0.3, 0.5, 0.5],
     "channels": [
      {"target": "Bz(u)", "keys": [{"frame": 1, "curve": {"values": [0, 30, -40, 90]}},
                                   {"frame": 10, "curve": {"degree": 1,
                                    "points": [[0.2, -20], [0.5, 0], [0.9, 120]]}}]},
      {"target": "Sy(u)", "keys": [{"frame": 1, "curve": {"degree": 2, "values": [1, 1.2, 0.9]}}]},
      {"target": "Rx(u)", "keys": [{"frame": 1, "curve": {"degree": 2, "values": [0, 25, -10]}}]},
      {"target": "M(w)", "keys": [{"frame": 1, "curve": {"values": [0.2, 1.3, 0.6, 1]}}]}]},
    {"up": "y", "domain": "input", "channels": [
      {"target": "Rz(w)", "keys": [{"frame": 1, "curve": {"degree": 2, "values": [0, 60, 20]}}]},
      {"target": "Tx(v)", "keys": [{"frame": 1, "curve": {"degree": 2, "values": [0, 0.2, -0.1]}}]},
      {"target": "By(w)", "keys": [{"frame": 1, "curve": {"degree": 1, "values": [-45, 45]}}]},
      {"target": "M(u)", "keys": [{"frame": 1, "curve": {"degree": 2, "values": [1, 0.4, 1.1]}}]}]}]})j");
}

TEST(Stage, JacobiansOfSpacesBendsMasksAndStacksMatchCentralDifferences) {
  const Mesh mesh = loadTestMesh("spot.obj");
  const Animation a = everything();
  Diagnostics diag;
  const Deformer d(a, mesh.positions, {.jacobians = true}, diag);
  const double h = 1e-6 * sizeOf(mesh.positions);
  for (double frame : {1.0, 6.5}) {
    for (size_t i = 0; i < mesh.positions.size(); i += 37) {
      const Vec3 p = mesh.positions[i];
      Mat3 J;
      d.deformPoint(frame, p, &J);
      double scale = 0;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) scale = std::max(scale, std::fabs(J.m[r][c]));
      for (int b = 0; b < 3; ++b) {
        const Vec3 fd = test::centralDifference(
            [&](Vec3 q) { return d.deformPoint(frame, q, nullptr); }, p, b, h);
        for (int r = 0; r < 3; ++r)
          ASSERT_NEAR(J.m[r][b], fd[r], 2e-6 * scale)
              << "vertex " << i << " frame " << frame << " d"
              << "xyz"[r] << "/d"
              << "xyz"[b];
      }
    }
  }
}

TEST(Stage, EvaluateEqualsDeformPointBitForBitWithAndWithoutTables) {
  const Mesh mesh = loadTestMesh("spot.obj");
  const Animation a = everything();
  Diagnostics diag;
  const Deformer tabled(a, mesh.positions, {.jacobians = true, .threads = 2}, diag);
  const Deformer direct(a, mesh.positions, {.jacobians = true, .table_budget = 0}, diag);
  ASSERT_TRUE(tabled.usesTables());
  const size_t n = mesh.positions.size();
  std::vector<Vec3> p1(n), p2(n);
  std::vector<Mat3> j1(n), j2(n);
  for (double frame : {1.0, 3.25, 10.0}) {
    tabled.evaluate(frame, p1, j1);
    direct.evaluate(frame, p2, j2);
    for (size_t i = 0; i < n; i += 11) {
      Mat3 J;
      const Vec3 q = tabled.deformPoint(frame, mesh.positions[i], &J);
      ASSERT_EQ(std::memcmp(&p1[i], &q, sizeof(Vec3)), 0) << "vertex " << i;
      ASSERT_EQ(std::memcmp(&p2[i], &q, sizeof(Vec3)), 0) << "vertex " << i;
      ASSERT_EQ(std::memcmp(&j1[i], &J, sizeof(Mat3)), 0) << "vertex " << i;
      ASSERT_EQ(std::memcmp(&j2[i], &J, sizeof(Mat3)), 0) << "vertex " << i;
    }
  }
}

// A bar along x, 4 long, 0.5 across: 41 stations of a 3 × 3 section.
std::vector<Vec3> bar() {
  std::vector<Vec3> pts;
  for (int i = 0; i <= 40; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) pts.push_back({0.1 * i, 0.25 * j, 0.25 * k});
  return pts;
}

TEST(Stage, AFullCircleBendClosesTheSpineIntoACircleOfItsLength) {
  const std::vector<Vec3> rest = bar();
  const Animation a = one(R"j("pivot": [0, 0.5, 0.5], )j",
                          R"j([{"target": "Bz(u)", "keys": [{"frame": 1,
                                "curve": {"degree": 1, "values": [0, 360]}}]}])j");
  const std::vector<Vec3> out = deformAll(a, rest, 1);
  const double radius = 4 / (2 * std::numbers::pi);
  for (size_t i = 0; i < rest.size(); ++i) {
    const double theta = degrees(360 * rest[i].x / 4);
    // Barr: the section at arc length x sits on the circle through the pivot whose centre is
    // (0, R); its offset y turns with it.
    const double r = radius - rest[i].y;
    ASSERT_NEAR(out[i].x, r * std::sin(theta), 1e-12) << i;
    ASSERT_NEAR(out[i].y, radius - r * std::cos(theta), 1e-12) << i;
    ASSERT_EQ(out[i].z, rest[i].z);
  }
  // The spine's ends meet.
  ASSERT_NEAR(out[4].x, out[40 * 9 + 4].x, 1e-12);
  ASSERT_NEAR(out[4].y, out[40 * 9 + 4].y, 1e-12);
}

TEST(Stage, ABendSpineWithoutExtentIsRefused) {
  const std::vector<Vec3> flat{{0, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const Animation a = one("", R"j([{"target": "By(u)", "keys": [{"frame": 1,
                                "curve": {"degree": 1, "values": [0, 90]}}]}])j");
  Diagnostics diag;
  try {
    const Deformer d(a, flat, {}, diag);
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
    EXPECT_NE(std::string(e.what()).find("By(u): the bend's spine axis x has zero extent"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace fcd
