// The per-frame kernel on real meshes: Barr's taper and twist closed forms (Barr 1984), rotation
// orders, sums and products of curves, pivot, explicit domain, flat axes, the Jacobian against
// central differences, the table path against the direct path, and normals by cof(J)·n.
#include "deform/deformer.h"

#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>

#include "deform/normals.h"
#include "io/mesh_input.h"
#include "support/golden.h"
#include "support/reference.h"

namespace fcd {
namespace {

using nlohmann::json;
using test::degrees;

Mesh loadTestMesh(const std::string& name) {
  Diagnostics diag;
  return loadMesh(test::testdata("meshes/" + name), "", builtinFormats(), diag);
}

// A description with |channels| (JSON text of the array) over frames 1..48.
Animation anim(const std::string& channels, const std::string& extra = "") {
  return parseAnimation(R"j({"version": 1, "frames": {"start": 1, "end": 48}, )j" + extra +
                            R"j("channels": )j" + channels + "}",
                        "test.json");
}

// One key at frame 1 for |target|.
std::string constant(const std::string& target, const std::string& curve) {
  return R"j({"target": ")j" + target + R"j(", "keys": [{"frame": 1, "curve": )j" + curve + "}]}";
}

std::vector<Vec3> deformAll(const Animation& a, const std::vector<Vec3>& rest, double frame,
                            Diagnostics* diag_out = nullptr) {
  Diagnostics diag;
  const Deformer d(a, rest, {}, diag_out ? *diag_out : diag);
  std::vector<Vec3> out(rest.size());
  d.evaluate(frame, out, {});
  return out;
}

struct Frame {
  Vec3 min, max, centre;
};
Frame frameOf(const std::vector<Vec3>& pts) {
  Frame f{pts[0], pts[0], {}};
  for (const Vec3& p : pts)
    for (int a = 0; a < 3; ++a) {
      f.min[a] = std::min(f.min[a], p[a]);
      f.max[a] = std::max(f.max[a], p[a]);
    }
  f.centre = 0.5 * (f.min + f.max);
  return f;
}

TEST(Deformer, BarrTaperClosedForm) {
  const Mesh mesh = loadTestMesh("spot.obj");
  const std::vector<double> f1{1.0, 0.8, 0.5, 0.3}, f2{1.0, 1.2, 1.6, 0.9};
  const Animation a = anim(R"j([
    {"target": "Sx(w)", "keys": [{"frame": 1, "curve": {"values": [1.0, 0.8, 0.5, 0.3]}},
                                 {"frame": 41, "curve": {"values": [1.0, 1.2, 1.6, 0.9]}}]},
    {"target": "Sy(w)", "keys": [{"frame": 1, "curve": {"values": [1.0, 0.8, 0.5, 0.3]}},
                                 {"frame": 41, "curve": {"values": [1.0, 1.2, 1.6, 0.9]}}]}])j");
  const Frame box = frameOf(mesh.positions);
  for (double t : {1.0, 11.0, 41.0}) {
    const std::vector<Vec3> out = deformAll(a, mesh.positions, t);
    for (size_t i = 0; i < out.size(); ++i) {
      const Vec3 p = mesh.positions[i];
      const double w = (p.z - box.min.z) / (box.max.z - box.min.z);
      // Barr: x' = f(z) x, y' = f(z) y, z' = z, about the axis through the box centre.
      const double f = ((41 - t) * test::bernstein(f1, w) + (t - 1) * test::bernstein(f2, w)) / 40;
      ASSERT_NEAR(out[i].x, box.centre.x + f * (p.x - box.centre.x), 1e-13) << i;
      ASSERT_NEAR(out[i].y, box.centre.y + f * (p.y - box.centre.y), 1e-13) << i;
      ASSERT_NEAR(out[i].z, p.z, 1e-15) << i;
    }
  }
}

TEST(Deformer, BarrTwistClosedForm) {
  const Mesh mesh = loadTestMesh("spot.obj");
  const std::vector<double> th{0, 30, 200, 90};  // degrees, a cubic θ(w)
  const Animation a = anim("[" + constant("Rz(w)", R"j({"values": [0, 30, 200, 90]})j") + "]");
  const Animation lin = anim(R"j([{"target": "Rz(w)", "keys": [
      {"frame": 1, "curve": {"degree": 1, "values": [0, 0]}},
      {"frame": 48, "curve": {"degree": 1, "values": [0, 180]}}]}])j");
  const Frame box = frameOf(mesh.positions);
  const std::vector<Vec3> out = deformAll(a, mesh.positions, 1),
                          half = deformAll(lin, mesh.positions, 24.5);
  for (size_t i = 0; i < out.size(); ++i) {
    const Vec3 p = mesh.positions[i];
    const double w = (p.z - box.min.z) / (box.max.z - box.min.z);
    const double dx = p.x - box.centre.x, dy = p.y - box.centre.y;
    // Barr: x' = x cos θ(z) − y sin θ(z), y' = x sin θ(z) + y cos θ(z), z' = z.
    double t = degrees(test::bernstein(th, w));
    ASSERT_NEAR(out[i].x, box.centre.x + dx * std::cos(t) - dy * std::sin(t), 1e-13) << i;
    ASSERT_NEAR(out[i].y, box.centre.y + dx * std::sin(t) + dy * std::cos(t), 1e-13) << i;
    ASSERT_NEAR(out[i].z, p.z, 1e-15);
    t = degrees(90 * w);  // halfway between keys 0 and 180·w
    ASSERT_NEAR(half[i].x, box.centre.x + dx * std::cos(t) - dy * std::sin(t), 1e-13) << i;
    ASSERT_NEAR(half[i].y, box.centre.y + dx * std::sin(t) + dy * std::cos(t), 1e-13) << i;
  }
}

// testdata/anim/wave.json: a points-form bump in Tx(w) keyed at frames 1, 12, 24, 36, 48.
TEST(Deformer, WaveExampleIsTheBlendOfItsPointsCurves) {
  const Mesh mesh = loadTestMesh("spot.obj");
  const Animation a = loadAnimation(test::testdata("anim/wave.json"));
  const Frame box = frameOf(mesh.positions);
  const std::vector<double> f{0, 0, 0.2, 0, 0}, ones(5, 1.0);
  const auto knots = test::refUniformKnots(5, 3);
  auto bump = [&](double shift, double w) {  // key k's abscissas are the first key's + shift
    const std::vector<double> x{-0.30 + shift, -0.15 + shift, shift, 0.15 + shift, 0.30 + shift};
    return test::refPointsCurve(x, f, ones, 3, knots, w);
  };
  for (double t : {24.0, 18.0}) {
    const std::vector<Vec3> out = deformAll(a, mesh.positions, t);
    for (size_t i = 0; i < out.size(); ++i) {
      const Vec3 p = mesh.positions[i];
      const double w = (p.z - box.min.z) / (box.max.z - box.min.z);
      const double dx = t == 24 ? bump(0.5, w) : (6 * bump(0.25, w) + 6 * bump(0.5, w)) / 12;
      ASSERT_NEAR(out[i].x, p.x + dx, 1e-12) << "frame " << t << " vertex " << i;
      ASSERT_NEAR(out[i].y, p.y, 1e-15);
    }
  }
}

// testdata/anim/hopping_spoon.json: Watt's θ = θ0 f(w) f(t) about y, pivot on the bottom.
TEST(Deformer, HoppingSpoonExampleIsWattsForm) {
  const Mesh mesh = loadTestMesh("spot.obj");
  const Animation a = loadAnimation(test::testdata("anim/hopping_spoon.json"));
  const Frame box = frameOf(mesh.positions);
  const Vec3 c{box.centre.x, box.centre.y, box.min.z};
  const std::vector<double> tx{1, 12, 24, 36, 48}, ty{0, 1, 0, 1, 0}, ones(5, 1.0);
  const auto tk = test::refUniformKnots(5, 2);
  for (double t : {6.0, 12.0, 30.0}) {
    const double ft = test::refPointsCurve(tx, ty, ones, 2, tk, t);
    const std::vector<Vec3> out = deformAll(a, mesh.positions, t);
    for (size_t i = 0; i < out.size(); ++i) {
      const Vec3 p = mesh.positions[i];
      const double w = (p.z - box.min.z) / (box.max.z - box.min.z);
      const double th = degrees(30 * test::bernstein({0.0, 0.1, 0.4, 1.0}, w) * ft);
      const Vec3 e = c + test::refRotY(th) * (p - c);
      for (int k = 0; k < 3; ++k) ASSERT_NEAR(out[i][k], e[k], 1e-12) << "frame " << t;
      if (w == 0) {
        for (int k = 0; k < 3; ++k) ASSERT_NEAR(out[i][k], p[k], 1e-15) << "the bottom stays";
      }
    }
  }
}

TEST(Deformer, NoChannelsLeaveTheMeshUnchanged) {
  const Mesh mesh = loadTestMesh("fuze.obj");
  const Animation a = anim("[]");
  const std::vector<Vec3> out = deformAll(a, mesh.positions, 5);
  for (size_t i = 0; i < out.size(); ++i)
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(out[i][k], mesh.positions[i][k], 1e-15);
}

TEST(Deformer, RadiansAndAllSixRotationOrders) {
  const Mesh mesh = loadTestMesh("cube.obj");
  const std::string channels =
      "[" + constant("Rx(u)", R"j({"degree": 1, "values": [0.3, 0.3]})j") + "," +
      constant("Ry(v)", R"j({"degree": 1, "values": [-0.7, -0.7]})j") + "," +
      constant("Rz(w)", R"j({"degree": 1, "values": [1.1, 1.1]})j") + "]";
  const char* names[] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx"};
  const Vec3 c{1, 1, 1};  // the cube's centre
  for (const char* name : names) {
    const Animation a = anim(
        channels, std::string(R"j("angle_unit": "radians", "rotation_order": ")j") + name + "\", ");
    const auto rot = [&](char axis) {
      return axis == 'x'   ? test::refRotX(0.3)
             : axis == 'y' ? test::refRotY(-0.7)
                           : test::refRotZ(1.1);
    };
    const Mat3 R = rot(name[2]) * (rot(name[1]) * rot(name[0]));
    const std::vector<Vec3> out = deformAll(a, mesh.positions, 1);
    for (size_t i = 0; i < out.size(); ++i) {
      const Vec3 e = c + R * (mesh.positions[i] - c);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(out[i][k], e[k], 1e-14) << name << " vertex " << i;
    }
  }
}

TEST(Deformer, TranslationsSumAndScalesMultiplyAcrossCoordinates) {
  const Mesh mesh = loadTestMesh("fuze.obj");
  const Animation a = anim("[" + constant("Tx(u)", R"j({"degree": 1, "values": [0, 1]})j") + "," +
                           constant("Tx(v)", R"j({"degree": 1, "values": [0, 2]})j") + "," +
                           constant("Tx(w)", R"j({"degree": 1, "values": [0.5, 0.5]})j") + "," +
                           constant("Sz(u)", R"j({"degree": 1, "values": [1, 2]})j") + "," +
                           constant("Sz(v)", R"j({"degree": 1, "values": [1, 3]})j") + "," +
                           constant("Sz(w)", R"j({"degree": 1, "values": [2, 2]})j") + "]");
  const Frame box = frameOf(mesh.positions);
  const std::vector<Vec3> out = deformAll(a, mesh.positions, 1);
  for (size_t i = 0; i < out.size(); ++i) {
    const Vec3 p = mesh.positions[i];
    const double u = (p.x - box.min.x) / (box.max.x - box.min.x);
    const double v = (p.y - box.min.y) / (box.max.y - box.min.y);
    ASSERT_NEAR(out[i].x, p.x + u + 2 * v + 0.5, 1e-13) << i;
    ASSERT_EQ(out[i].y, p.y);
    ASSERT_NEAR(out[i].z, box.centre.z + (1 + u) * (1 + 2 * v) * 2 * (p.z - box.centre.z), 1e-13);
  }
}

TEST(Deformer, PivotIsInNormalisedCoordinates) {
  const Mesh mesh = loadTestMesh("cube.obj");  // box [0, 2]^3
  for (const Vec3 pivot : {Vec3{0, 0, 0}, Vec3{-1, 2, 0.5}}) {
    json pj = json::array({pivot.x, pivot.y, pivot.z});
    const Animation a =
        anim("[" + constant("Rz(w)", R"j({"degree": 1, "values": [90, 90]})j") + "," +
                 constant("Sz(u)", R"j({"degree": 1, "values": [3, 3]})j") + "]",
             "\"pivot\": " + pj.dump() + ", ");
    const Vec3 c = 2.0 * pivot;
    const Mat3 R = test::refRotZ(std::numbers::pi / 2);
    const std::vector<Vec3> out = deformAll(a, mesh.positions, 1);
    for (size_t i = 0; i < out.size(); ++i) {
      const Vec3 d = mesh.positions[i] - c;
      const Vec3 e = c + R * Vec3{d.x, d.y, 3 * d.z};
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(out[i][k], e[k], 1e-14);
    }
  }
}

TEST(Deformer, ExplicitDomainHoldsOutside) {
  const Mesh mesh = loadTestMesh("spot.obj");
  const Frame box = frameOf(mesh.positions);
  const double z0 = box.min.z + 0.3 * (box.max.z - box.min.z),
               z1 = box.min.z + 0.6 * (box.max.z - box.min.z);
  json dom = {{"min", {box.min.x, box.min.y, z0}}, {"max", {box.max.x, box.max.y, z1}}};
  const Animation a = anim("[" + constant("Sx(w)", R"j({"degree": 1, "values": [1, 0.5]})j") + "]",
                           "\"domain\": " + dom.dump() + ", ");
  const std::vector<Vec3> out = deformAll(a, mesh.positions, 1);
  int below = 0, above = 0;
  for (size_t i = 0; i < out.size(); ++i) {
    const Vec3 p = mesh.positions[i];
    const double w = std::clamp((p.z - z0) / (z1 - z0), 0.0, 1.0);
    const double f = 1 - 0.5 * w;
    ASSERT_NEAR(out[i].x, box.centre.x + f * (p.x - box.centre.x), 1e-13) << i;
    if (p.z < z0) {
      ++below;
      ASSERT_EQ(out[i].x, p.x) << "below the domain the mesh is undeformed";
    }
    if (p.z > z1) ++above;
  }
  EXPECT_GT(below, 100);
  EXPECT_GT(above, 100);
}

TEST(Deformer, FlatAxisWarnsAndGivesNoNaN) {
  std::vector<Vec3> rest;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) rest.push_back({i * 0.25, j * 0.5, 3.0});
  const Animation a = anim("[" + constant("Sx(w)", R"j({"degree": 1, "values": [0.5, 2]})j") + "," +
                           constant("Rz(w)", R"j({"degree": 1, "values": [90, 0]})j") + "," +
                           constant("Ty(u)", R"j({"values": [0, 1, -1, 0.5]})j") + "]");
  Diagnostics diag;
  const Deformer d(a, rest, {.jacobians = true}, diag);
  ASSERT_EQ(diag.warnings().size(), 1u);
  EXPECT_NE(diag.warnings()[0].find("zero extent along z"), std::string::npos)
      << diag.warnings()[0];
  std::vector<Vec3> out(rest.size());
  std::vector<Mat3> jac(rest.size());
  d.evaluate(1, out, jac);
  const Vec3 c{0.5, 1, 3};
  for (size_t i = 0; i < rest.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(std::isfinite(out[i][k]));
      for (int m = 0; m < 3; ++m) ASSERT_TRUE(std::isfinite(jac[i].m[k][m]));
    }
    // w = 0 everywhere: the curves' values at 0 apply (scale 0.5, a quarter turn).
    const Vec3 q = rest[i] - c;
    const double u = rest[i].x;
    EXPECT_NEAR(out[i].x, c.x - q.y, 1e-14);
    EXPECT_NEAR(out[i].y, c.y + 0.5 * q.x + test::bernstein({0, 1, -1, 0.5}, u), 1e-14);
    EXPECT_EQ(out[i].z, 3.0);
    EXPECT_EQ(jac[i].m[2][2], 1.0) << "the flat axis keeps its unit column";
  }
}

// A mix of values and points curves (with weights and knots), rotation, scale and translation
// on every coordinate, blended between keys and scaled by a time curve.
Animation mixed(const std::string& extra) {
  return anim(R"j([
    {"target": "Sx(w)", "keys": [{"frame": 1, "curve": {"values": [1.0, 0.8, 0.5, 0.3, 0.9]}},
                                 {"frame": 30, "curve": {"values": [1.2, 1.0, 0.4, 0.6, 1.1]}}]},
    {"target": "Sy(u)", "keys": [{"frame": 1, "curve": {"degree": 2,
        "points": [[-0.2, 1], [0.3, 1.4], [0.6, 0.7], [1.1, 1.2]], "weights": [1, 3, 0.5, 1]}}]},
    {"target": "Sz(v)", "keys": [{"frame": 1, "curve": {"values": [1, 1.3, 0.8, 1.1]}}]},
    {"target": "Rz(w)", "keys": [{"frame": 1, "curve": {"values": [0, 40, 90, 120]}},
                                 {"frame": 30, "curve": {"values": [10, -30, 45, 60]}}]},
    {"target": "Rx(v)", "amplitude": 0.5, "time_curve": {"points": [[1, 0], [10, 1], [20, 2], [48, 1]]},
     "keys": [{"frame": 1, "curve": {"degree": 3, "points": [[0, 0], [0.2, 30], [0.7, -20], [1, 10]],
        "weights": [1, 2, 0.5, 1], "knots": [0, 0, 0, 0, 1, 1, 1, 1]}}]},
    {"target": "Ry(u)", "keys": [{"frame": 1, "curve": {"degree": 2, "values": [0, 20, -10]}}]},
    {"target": "Tx(v)", "keys": [{"frame": 1, "curve": {"values": [0, 0.2, -0.1, 0.3]}}]},
    {"target": "Ty(w)", "keys": [{"frame": 1, "curve": {"degree": 4,
        "points": [[0, 0], [0.1, 0.3], [0.4, -0.2], [0.8, 0.1], [1, 0.05]]}}]},
    {"target": "Tz(u)", "keys": [{"frame": 1, "curve": {"degree": 2, "values": [0, 0.5, 0.1]}}]}
  ])j",
              extra);
}

TEST(Deformer, JacobianMatchesCentralDifferences) {
  const Mesh mesh = loadTestMesh("fuze.obj");
  for (const std::string& extra :
       {std::string(), std::string(R"j("rotation_order": "zyx", "pivot": [0.1, 1.5, -0.2], )j")}) {
    const Animation a = mixed(extra);
    Diagnostics diag;
    const Deformer d(a, mesh.positions, {.jacobians = true}, diag);
    const Frame box = frameOf(mesh.positions);
    const Vec3 ext = box.max - box.min;
    for (double frame : {1.0, 13.5, 40.0}) {
      for (size_t i = 0; i < mesh.positions.size(); i += 7) {
        const Vec3 p = mesh.positions[i];
        Mat3 J;
        d.deformPoint(frame, p, &J);
        double scale = 0;
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) scale = std::max(scale, std::fabs(J.m[r][c]));
        for (int b = 0; b < 3; ++b) {
          const double h = 1e-6 * ext[b];
          // Skip samples whose stencil crosses the box (the curves hold outside: a kink).
          if (p[b] + h > box.max[b] || p[b] - h < box.min[b]) continue;
          const Vec3 fd = test::centralDifference(
              [&](Vec3 q) { return d.deformPoint(frame, q, nullptr); }, p, b, h);
          for (int r = 0; r < 3; ++r)
            ASSERT_NEAR(J.m[r][b], fd[r], 1e-6 * scale)
                << "vertex " << i << " frame " << frame << " d"
                << "xyz"[r] << "/d"
                << "xyz"[b];
        }
      }
    }
  }
}

// Bit-for-bit equality of doubles (EXPECT_EQ on doubles would pass -0.0 == 0.0).
bool sameBits(const Vec3& a, const Vec3& b) {
  return std::memcmp(&a, &b, sizeof(Vec3)) == 0;
}

TEST(Deformer, TablePathEqualsDirectPathBitForBit) {
  const Mesh mesh = loadTestMesh("fuze.obj");
  const Animation a = mixed("");
  Diagnostics diag;
  const Deformer tabled(a, mesh.positions, {.jacobians = true}, diag);
  const Deformer direct(a, mesh.positions, {.jacobians = true, .table_budget = 0}, diag);
  ASSERT_TRUE(tabled.usesTables());
  ASSERT_FALSE(direct.usesTables());
  const size_t n = mesh.positions.size();
  std::vector<Vec3> p1(n), p2(n);
  std::vector<Mat3> j1(n), j2(n);
  for (double frame : {0.0, 1.0, 7.0, 29.5, 30.0, 48.0}) {
    tabled.evaluate(frame, p1, j1);
    direct.evaluate(frame, p2, j2);
    for (size_t i = 0; i < n; ++i) {
      Mat3 J;
      const Vec3 q = tabled.deformPoint(frame, mesh.positions[i], &J);
      ASSERT_TRUE(sameBits(p1[i], q)) << "vertex " << i << " frame " << frame;
      ASSERT_TRUE(sameBits(p2[i], q)) << "vertex " << i << " frame " << frame;
      ASSERT_EQ(std::memcmp(&j1[i], &J, sizeof(Mat3)), 0) << "vertex " << i;
      ASSERT_EQ(std::memcmp(&j2[i], &J, sizeof(Mat3)), 0) << "vertex " << i;
    }
    // Without Jacobians the positions are the same too.
    std::vector<Vec3> p3(n);
    tabled.evaluate(frame, p3, {});
    for (size_t i = 0; i < n; ++i) ASSERT_TRUE(sameBits(p1[i], p3[i]));
  }
}

// Keys of points curves whose abscissas recur (as in the heavy benchmark description): the key
// tables share each pattern's parameter solve, on two coordinates.
std::string sharedSolveChannel(const std::string& target, int phase, double scale) {
  const char* patterns[3] = {"[[-0.05, %V0], [0.18, %V1], [0.41, %V2], [0.61, %V3], [1.07, %V4]]",
                             "[[-0.04, %V0], [0.19, %V1], [0.39, %V2], [0.62, %V3], [1.05, %V4]]",
                             "[[0.0, %V0], [0.2, %V1], [0.5, %V2], [0.5000001, %V3], [1.0, %V4]]"};
  std::string keys;
  for (int k = 0; k < 5; ++k) {
    std::string pts = patterns[(k + phase) % 3];
    for (int i = 0; i < 5; ++i) {
      const std::string tag = "%V" + std::to_string(i);
      const double v = scale * (k * 0.1 + 0.05 * ((i * 7 + k) % 5));
      pts.replace(pts.find(tag), tag.size(), std::to_string(v));
    }
    const std::string weights =
        (k + phase) % 3 == 2 ? R"j(, "weights": [1, 1e4, 1, 1e-4, 1])j" : "";
    keys += std::string(k ? ", " : "") + R"j({"frame": )j" + std::to_string(1 + 10 * k) +
            R"j(, "curve": {"degree": 3, "points": )j" + pts + weights + "}}";
  }
  return R"j({"target": ")j" + target + R"j(", "keys": [)j" + keys + "]}";
}

TEST(Deformer, SharedParameterSolvesGiveTheReferenceBitForBit) {
  const Mesh mesh = loadTestMesh("fuze.obj");
  const Animation a = anim(
      "[" + sharedSolveChannel("Sx(w)", 0, 1) + ", " + sharedSolveChannel("Rz(w)", 1, 40) + ", " +
      sharedSolveChannel("Ty(w)", 2, 0.1) + ", " + sharedSolveChannel("Tz(u)", 0, 0.1) + "]");
  Diagnostics diag;
  const size_t n = mesh.positions.size();
  // Room for every table, for a frame's only (evicted and rebuilt), and for none.
  const size_t per_key = n * sizeof(double) * 2;
  const Deformer all(a, mesh.positions, {.jacobians = true, .threads = 2}, diag);
  const Deformer few(a, mesh.positions,
                     {.jacobians = true, .table_budget = 6 * n * sizeof(double) + 9 * per_key},
                     diag);
  ASSERT_TRUE(all.usesTables());
  ASSERT_TRUE(few.usesTables());
  // Three patterns on w; on u (keys 0, 1, 2, 0, 1) the third serves one key and is not shared.
  EXPECT_EQ(all.sharedSolves(), 5u);
  EXPECT_EQ(few.sharedSolves(), 5u);
  std::vector<Vec3> p1(n), p2(n), p3(n);
  std::vector<Mat3> j1(n);
  for (double frame : {48.0, 1.0, 5.5, 11.0, 23.25, 30.0, 41.0, 12.0}) {
    all.evaluate(frame, p1, j1);
    few.evaluate(frame, p2, {});
    all.evaluate(frame, p3, {});
    for (size_t i = 0; i < n; ++i) {
      Mat3 J;
      const Vec3 q = all.deformPoint(frame, mesh.positions[i], &J);
      ASSERT_TRUE(sameBits(p1[i], q)) << "vertex " << i << " frame " << frame;
      ASSERT_TRUE(sameBits(p2[i], q)) << "vertex " << i << " frame " << frame;
      ASSERT_TRUE(sameBits(p3[i], q)) << "vertex " << i << " frame " << frame;
      ASSERT_EQ(std::memcmp(&j1[i], &J, sizeof(Mat3)), 0) << "vertex " << i;
    }
  }
  EXPECT_GT(few.tablesBuilt(), 20u);  // it evicted and rebuilt, from the shared solves
}

TEST(Deformer, FramesInOrderHoldOnlyTheTablesTheyBlend) {
  // Room for every table, but frames promised in order: each key's table is built once, the
  // passed ones are let go (a frame asked for again out of order rebuilds), and every frame
  // is deformPoint's doubles, one frame at a time or two.
  const Mesh mesh = loadTestMesh("fuze.obj");
  const Animation a = anim("[" + sharedSolveChannel("Sx(w)", 0, 1) + ", " +
                           sharedSolveChannel("Rz(w)", 1, 40) + "]");
  Diagnostics diag;
  const size_t n = mesh.positions.size();
  for (const std::size_t at_once : {std::size_t{1}, std::size_t{2}}) {
    SCOPED_TRACE(at_once);
    const Deformer d(a, mesh.positions, {.threads = 2, .in_order_frames = at_once}, diag);
    ASSERT_TRUE(d.usesTables());
    std::vector<Vec3> p(n);
    for (int f = 1; f <= 41; f += 2) {
      d.evaluate(f, p, {});
      for (size_t i = 0; i < n; ++i)
        ASSERT_TRUE(sameBits(p[i], d.deformPoint(f, mesh.positions[i], nullptr)))
            << "vertex " << i << " frame " << f;
    }
    EXPECT_EQ(d.tablesBuilt(), 10u);  // 2 channels x 5 keys, each once
    d.evaluate(1, p, {});
    EXPECT_EQ(d.tablesBuilt(), 12u);  // the first key of both was let go
  }
  const Deformer any(a, mesh.positions, {.threads = 2}, diag);  // any order: all are held
  std::vector<Vec3> p(n);
  for (double f : {1.0, 41.0, 1.0}) any.evaluate(f, p, {});
  EXPECT_EQ(any.tablesBuilt(), 4u);
}

// Keys whose abscissas are each their own (no shared solve), as a real rig's: the values-only
// tables solve in lanes on the vector paths. Every path, with and without evictions, gives
// deformPoint's doubles.
std::string ownSolveChannel(const std::string& target, double scale) {
  std::string keys;
  for (int k = 0; k < 6; ++k) {
    std::string pts;
    for (int i = 0; i < 6; ++i) {
      const double x = -0.05 + 0.22 * i + 0.013 * ((i * 5 + k * 3) % 7) * (i > 0 && i < 5);
      const double v = scale * (k * 0.1 + 0.05 * ((i * 7 + k) % 5));
      pts += std::string(i ? ", " : "") + "[" + std::to_string(x) + ", " + std::to_string(v) + "]";
    }
    const std::string weights = k % 3 == 2 ? R"j(, "weights": [1, 1e4, 1, 1e-4, 1, 1])j" : "";
    keys += std::string(k ? ", " : "") + R"j({"frame": )j" + std::to_string(1 + 9 * k) +
            R"j(, "curve": {"degree": )j" + std::to_string(1 + k % 5) + R"j(, "points": [)j" + pts +
            "]" + weights + "}}";
  }
  return R"j({"target": ")j" + target + R"j(", "keys": [)j" + keys + "]}";
}

TEST(Deformer, LaneSolvedTablesGiveTheReferenceBitForBitOnEveryPath) {
  const Mesh mesh = loadTestMesh("fuze.obj");
  const Animation a =
      anim("[" + ownSolveChannel("Sx(w)", 1) + ", " + ownSolveChannel("Rz(w)", 40) + ", " +
           sharedSolveChannel("Ty(w)", 2, 0.1) + ", " + ownSolveChannel("Tz(u)", 0.1) + "]");
  Diagnostics diag;
  const size_t n = mesh.positions.size();
  for (KernelPath path : {KernelPath::scalar, KernelPath::sse2, KernelPath::avx2}) {
    if (!kernelAvailable(path)) continue;
    for (size_t budget : {size_t{256} << 20, 9 * n * sizeof(double)}) {
      const Deformer d(a, mesh.positions, {.table_budget = budget, .threads = 2, .kernel = path},
                       diag);
      ASSERT_TRUE(d.usesTables());
      std::vector<Vec3> p(n);
      for (double frame : {1.0, 5.5, 10.0, 23.25, 46.0, 12.0}) {
        d.evaluate(frame, p, {});
        for (size_t i = 0; i < n; ++i)
          ASSERT_TRUE(sameBits(p[i], d.deformPoint(frame, mesh.positions[i], nullptr)))
              << "vertex " << i << " frame " << frame << " path " << kernelName(path);
      }
    }
  }
}

TEST(Normals, PureScaleGivesInverseScaledNormal) {
  const Mesh mesh = loadTestMesh("test_sphere.obj");
  ASSERT_TRUE(mesh.hasNormals());
  const Animation a = anim("[" + constant("Sx(u)", R"j({"degree": 1, "values": [2, 2]})j") + "," +
                           constant("Sy(v)", R"j({"degree": 1, "values": [3, 3]})j") + "," +
                           constant("Sz(w)", R"j({"degree": 1, "values": [0.5, 0.5]})j") + "]");
  Diagnostics diag;
  const Deformer d(a, mesh.positions, {.jacobians = true}, diag);
  std::vector<Vec3> pos(mesh.positions.size()), normals(mesh.normals.size());
  std::vector<Mat3> jac(mesh.positions.size());
  d.evaluate(1, pos, jac);
  transformNormals(mesh.normals, mesh.normal_vertex, jac, normals);
  for (size_t k = 0; k < normals.size(); ++k) {
    const Vec3 n = mesh.normals[k];
    Vec3 e{n.x / 2, n.y / 3, n.z / 0.5};
    e = (1.0 / length(e)) * e;
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(normals[k][c], e[c], 1e-14) << "slot " << k;
  }
}

TEST(Normals, StayPerpendicularToDeformedTangents) {
  const Mesh mesh = loadTestMesh("fuze.obj");
  const Animation a = mixed("");
  Diagnostics diag;
  const Deformer d(a, mesh.positions, {.jacobians = true}, diag);
  std::vector<Vec3> pos(mesh.positions.size()), normals(mesh.normals.size());
  std::vector<Mat3> jac(mesh.positions.size());
  d.evaluate(17, pos, jac);
  transformNormals(mesh.normals, mesh.normal_vertex, jac, normals);
  for (size_t k = 0; k < normals.size(); ++k) {
    const Vec3 n = mesh.normals[k];
    const Mat3& J = jac[mesh.normal_vertex[k]];
    // Two tangents t ⟂ n: cof(J) n · J t = det(J) n · t = 0.
    const Vec3 helper = std::fabs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    const Vec3 t1 = cross(n, helper), t2 = cross(n, t1);
    ASSERT_NEAR(length(normals[k]), 1.0, 1e-14);
    ASSERT_NEAR(dot(normals[k], J * t1), 0.0, 1e-12 * length(J * t1)) << k;
    ASSERT_NEAR(dot(normals[k], J * t2), 0.0, 1e-12 * length(J * t2)) << k;
    ASSERT_GT(dot(normals[k], cross(J * t1, J * t2)) * dot(n, cross(t1, t2)), 0.0)
        << "orientation kept";
  }
}

TEST(Normals, CollapsedJacobianKeepsTheRestNormal) {
  Mat3 zero;  // all zero: cof(J) n = 0
  std::vector<Vec3> out(1);
  const std::vector<std::int32_t> slot{0};
  transformNormals(std::vector<Vec3>{{0, 0, 2}}, slot, std::vector<Mat3>{zero}, out);
  EXPECT_EQ(out[0], (Vec3{0, 0, 1}));
}

TEST(Normals, RecomputedFromFacesOfAUnitCube) {
  const Mesh mesh = withVertexNormalSlots(loadTestMesh("cube.obj"));
  std::vector<Vec3> normals(mesh.positions.size());
  recomputeNormals(mesh, mesh.positions, normals);
  const Vec3 c{1, 1, 1};
  for (size_t i = 0; i < normals.size(); ++i) {
    // Each corner touches three faces of equal area: the normal is along the diagonal, outward.
    const Vec3 d = mesh.positions[i] - c;
    const Vec3 e = (1.0 / length(d)) * d;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(normals[i][k], e[k], 1e-15) << "vertex " << i;
  }
}

}  // namespace
}  // namespace fcd
