// Free-form deformation by a deformer's lattice (issue 15), against definitions written here:
// Sederberg and Parry's trivariate Bernstein sum with binomial coefficients, the uniform cubic
// B-spline and hat functions on Blender's index coordinates, trilinear interpolation and affine
// maps; Jacobians against central differences; the fast path against per-point evaluation.
#include "deform/lattice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <random>

#include "deform/deformer.h"
#include "support/reference.h"

namespace fcd {
namespace {

using nlohmann::json;

const char* kKinds[] = {"bernstein", "bspline", "linear"};

// A version-2 description of one deformer with |lattice| and |channels| on the domain
// [-1, 2] × [0, 1] × [0.5, 4.5].
json description(const json& lattice, const json& channels) {
  return {{"version", 2},
          {"frames", {{"start", 1}, {"end", 10}}},
          {"domain", {{"min", {-1, 0, 0.5}}, {"max", {2, 1, 4.5}}}},
          {"lattice", lattice},
          {"channels", channels}};
}

const Vec3 kMin{-1, 0, 0.5}, kExtent{3, 1, 4};

Vec3 fromUnit(Vec3 u) {
  return {kMin.x + u.x * kExtent.x, kMin.y + u.y * kExtent.y, kMin.z + u.z * kExtent.z};
}

std::vector<Vec3> randomPoints(std::size_t n, unsigned seed, double lo, double hi) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(lo, hi);
  std::vector<Vec3> out(n);
  for (Vec3& p : out) p = fromUnit({d(rng), d(rng), d(rng)});
  return out;
}

// Offsets for every control point (i fastest) from |f| of the rest grid point.
template <class F>
json offsetsOf(std::array<int, 3> pts, F f) {
  json o = json::array();
  for (int k = 0; k < pts[2]; ++k)
    for (int j = 0; j < pts[1]; ++j)
      for (int i = 0; i < pts[0]; ++i) {
        const Vec3 p = fromUnit(
            {double(i) / (pts[0] - 1), double(j) / (pts[1] - 1), double(k) / (pts[2] - 1)});
        const Vec3 d = f(p, i, j, k);
        o.push_back({d.x, d.y, d.z});
      }
  return o;
}

json randomOffsets(std::array<int, 3> pts, unsigned seed, double size) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-size, size);
  return offsetsOf(pts, [&](Vec3, int, int, int) { return Vec3{d(rng), d(rng), d(rng)}; });
}

std::vector<Vec3> deformAll(const Animation& a, const std::vector<Vec3>& rest, double frame,
                            DeformerOptions options = {}) {
  Diagnostics diag;
  const Deformer d(a, rest, options, diag);
  std::vector<Vec3> out(rest.size());
  d.evaluate(frame, out, {});
  return out;
}

double binomial(int n, int k) {
  double r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

double bernsteinRef(int n, int i, double u) {
  return binomial(n, i) * std::pow(u, i) * std::pow(1 - u, n - i);
}

// The uniform cubic B-spline centred on 0 and the hat function: the weight of index c at
// index coordinate x is N(x − c).
double cubicRef(double s) {
  s = std::fabs(s);
  if (s < 1) return (4 - 6 * s * s + 3 * s * s * s) / 6;
  if (s < 2) return (2 - s) * (2 - s) * (2 - s) / 6;
  return 0;
}
double hatRef(double s) {
  return std::max(0.0, 1 - std::fabs(s));
}

// The displacement at unit coordinates |u| from displacements |delta| (i fastest), by the
// issue's definition of each kind: weights per direction, product, sum.
Vec3 referenceDisplacement(const std::string& kind, std::array<int, 3> pts,
                           const std::vector<Vec3>& delta, Vec3 u) {
  std::vector<double> w[3];
  for (int a = 0; a < 3; ++a) {
    const int n = pts[a];
    w[a].assign(n, 0.0);
    if (kind == "bernstein") {
      const double c = std::clamp(u[a], 0.0, 1.0);
      for (int i = 0; i < n; ++i) w[a][i] = bernsteinRef(n - 1, i, c);
    } else {
      // The nearest 4 (2) indices to x, each clamped to the grid, take the weight of its
      // unclamped self.
      const double x = u[a] * (n - 1);
      const int cell = static_cast<int>(std::floor(x));
      const int lo = kind == "bspline" ? cell - 1 : cell,
                hi = kind == "bspline" ? cell + 2 : cell + 1;
      for (int c = lo; c <= hi; ++c)
        w[a][std::clamp(c, 0, n - 1)] += kind == "bspline" ? cubicRef(x - c) : hatRef(x - c);
    }
  }
  Vec3 d{0, 0, 0};
  for (int k = 0; k < pts[2]; ++k)
    for (int j = 0; j < pts[1]; ++j)
      for (int i = 0; i < pts[0]; ++i)
        d = d + (w[0][i] * w[1][j] * w[2][k]) * delta[(k * pts[1] + j) * pts[0] + i];
  return d;
}

Vec3 unitOf(Vec3 p) {
  return {(p.x - kMin.x) / kExtent.x, (p.y - kMin.y) / kExtent.y, (p.z - kMin.z) / kExtent.z};
}

std::vector<Vec3> asVec3(const json& o) {
  std::vector<Vec3> v;
  for (const json& e : o) v.push_back({e[0].get<double>(), e[1].get<double>(), e[2].get<double>()});
  return v;
}

TEST(Lattice, AnUnmovedLatticeIsTheIdentity) {
  const std::vector<Vec3> rest = randomPoints(500, 1, -0.3, 1.3);
  for (const char* kind : kKinds) {
    const Animation a = parseAnimation(
        description({{"points", {3, 4, 5}}, {"interpolation", kind}}, json::array()).dump(),
        "t.json");
    const std::vector<Vec3> out = deformAll(a, rest, 5);
    for (std::size_t i = 0; i < rest.size(); ++i)
      for (int c = 0; c < 3; ++c)
        ASSERT_LE(std::fabs(out[i][c] - rest[i][c]), 1e-15 * 4) << kind << " vertex " << i;
  }
}

TEST(Lattice, BernsteinReproducesAnAffineMapOfItsPoints) {
  // q ↦ A q + b on the control points (as keyed offsets A P + b − P) moves every point of the
  // box by the same map: Bernstein's linear precision.
  Mat3 A;
  A.m = {{{1.2, 0.3, -0.1}, {0.05, 0.9, 0.2}, {-0.4, 0.1, 1.1}}};
  const Vec3 b{0.3, -2, 0.7};
  const std::array<int, 3> pts{3, 5, 4};
  const json offs = offsetsOf(pts, [&](Vec3 p, int, int, int) { return A * p + b - p; });
  const Animation a = parseAnimation(
      description({{"points", pts}, {"keys", {{{"frame", 1}, {"offsets", offs}}}}}, json::array())
          .dump(),
      "t.json");
  const std::vector<Vec3> rest = randomPoints(300, 2, 0, 1);
  const std::vector<Vec3> out = deformAll(a, rest, 1);
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const Vec3 want = A * rest[i] + b;
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(out[i][c], want[c], 1e-13) << i;
  }
}

TEST(Lattice, ConstantChannelsActingAffinelyMoveTheMeshAffinely) {
  // A constant scale and turn about the pivot is affine, so on the control points it is the
  // same map on the whole box (here checked against the map written out).
  const json channels = {
      {{"target", "Sx(u)"},
       {"keys", {{{"frame", 1}, {"curve", {{"degree", 1}, {"values", {1.5, 1.5}}}}}}}},
      {{"target", "Rz(w)"},
       {"keys", {{{"frame", 1}, {"curve", {{"degree", 1}, {"values", {30, 30}}}}}}}}};
  const Animation a =
      parseAnimation(description({{"points", {2, 3, 4}}}, channels).dump(), "t.json");
  const Vec3 pivot = fromUnit({0.5, 0.5, 0.5});
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  const std::vector<Vec3> rest = randomPoints(200, 3, 0, 1);
  const std::vector<Vec3> out = deformAll(a, rest, 1);
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const Vec3 d = rest[i] - pivot;
    const Vec3 scaled{1.5 * d.x, d.y, d.z};
    const Vec3 want =
        pivot + Vec3{c * scaled.x - s * scaled.y, s * scaled.x + c * scaled.y, scaled.z};
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(out[i][k], want[k], 1e-13) << i;
  }
}

TEST(Lattice, TwoByTwoByTwoIsTrilinearInterpolation) {
  const json offs = randomOffsets({2, 2, 2}, 4, 0.5);
  const std::vector<Vec3> corner = asVec3(offs);
  const Animation a = parseAnimation(
      description({{"points", {2, 2, 2}}, {"keys", {{{"frame", 1}, {"offsets", offs}}}}},
                  json::array())
          .dump(),
      "t.json");
  const std::vector<Vec3> rest = randomPoints(300, 5, 0, 1);
  const std::vector<Vec3> out = deformAll(a, rest, 1);
  for (std::size_t n = 0; n < rest.size(); ++n) {
    const Vec3 u = unitOf(rest[n]);
    Vec3 want = rest[n];
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i)
          want = want + ((i ? u.x : 1 - u.x) * (j ? u.y : 1 - u.y) * (k ? u.z : 1 - u.z)) *
                            corner[k * 4 + j * 2 + i];
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(out[n][c], want[c], 1e-14) << n;
  }
}

TEST(Lattice, RandomBernsteinLatticesMatchSederbergParry) {
  // X(u, v, w) = Σ B_i^{l−1}(u) B_j^{m−1}(v) B_k^{n−1}(w) P'_ijk, P' = P + offset.
  std::mt19937 rng(6);
  for (int trial = 0; trial < 6; ++trial) {
    const std::array<int, 3> pts{2 + int(rng() % 6), 2 + int(rng() % 6), 2 + int(rng() % 6)};
    const json offs = randomOffsets(pts, 100 + trial, 0.4);
    const std::vector<Vec3> off = asVec3(offs);
    const Animation a = parseAnimation(
        description({{"points", pts}, {"keys", {{{"frame", 1}, {"offsets", offs}}}}}, json::array())
            .dump(),
        "t.json");
    const std::vector<Vec3> rest = randomPoints(100, 7 + trial, 0, 1);
    const std::vector<Vec3> out = deformAll(a, rest, 3);
    for (std::size_t n = 0; n < rest.size(); ++n) {
      const Vec3 u = unitOf(rest[n]);
      Vec3 want{0, 0, 0};
      for (int k = 0; k < pts[2]; ++k)
        for (int j = 0; j < pts[1]; ++j)
          for (int i = 0; i < pts[0]; ++i) {
            const Vec3 P = fromUnit(
                {double(i) / (pts[0] - 1), double(j) / (pts[1] - 1), double(k) / (pts[2] - 1)});
            const double W = bernsteinRef(pts[0] - 1, i, u.x) * bernsteinRef(pts[1] - 1, j, u.y) *
                             bernsteinRef(pts[2] - 1, k, u.z);
            want = want + W * (P + off[(k * pts[1] + j) * pts[0] + i]);
          }
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(out[n][c], want[c], 1e-12) << trial << " " << n;
    }
  }
}

TEST(Lattice, BernsteinOutsideTheBoxTakesTheFacesDisplacement) {
  const std::array<int, 3> pts{3, 3, 3};
  const json offs = randomOffsets(pts, 8, 0.3);
  const std::vector<Vec3> off = asVec3(offs);
  const Animation a = parseAnimation(
      description({{"points", pts}, {"keys", {{{"frame", 1}, {"offsets", offs}}}}}, json::array())
          .dump(),
      "t.json");
  const std::vector<Vec3> rest = {fromUnit({1.7, 0.3, 0.4}), fromUnit({-2, -1, 3}),
                                  fromUnit({0.5, 1.25, -0.5})};
  const std::vector<Vec3> out = deformAll(a, rest, 1);
  for (std::size_t n = 0; n < rest.size(); ++n) {
    const Vec3 want = rest[n] + referenceDisplacement("bernstein", pts, off, unitOf(rest[n]));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(out[n][c], want[c], 1e-14) << n;
  }
}

TEST(Lattice, BSplineAndLinearMatchTheirDefinitionInAndAroundTheBox) {
  for (const char* kind : {"bspline", "linear"}) {
    for (const std::array<int, 3> pts :
         {std::array{2, 2, 2}, std::array{3, 3, 7}, std::array{5, 2, 4}, std::array{8, 6, 3}}) {
      const json offs = randomOffsets(pts, 9, 0.3);
      const std::vector<Vec3> off = asVec3(offs);
      const Animation a =
          parseAnimation(description({{"points", pts},
                                      {"interpolation", kind},
                                      {"keys", {{{"frame", 1}, {"offsets", offs}}}}},
                                     json::array())
                             .dump(),
                         "t.json");
      std::vector<Vec3> rest = randomPoints(300, 10, -0.6, 1.6);
      rest.push_back(fromUnit({0, 0, 0}));
      rest.push_back(fromUnit({1, 1, 1}));
      rest.push_back(fromUnit({0.5, 0.25, 1.0 / 3}));
      const std::vector<Vec3> out = deformAll(a, rest, 1);
      for (std::size_t n = 0; n < rest.size(); ++n) {
        const Vec3 want = rest[n] + referenceDisplacement(kind, pts, off, unitOf(rest[n]));
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(out[n][c], want[c], 1e-14) << kind << " " << n;
      }
    }
  }
}

TEST(Lattice, FactorCurvesMoveTheControlPointsAsVertices) {
  // With linear weights a vertex on a grid node takes that node's motion only, so it moves
  // exactly as the same deformer without a lattice moves it.
  const json channels = {
      {{"target", "Ry(w)"},
       {"keys", {{{"frame", 1}, {"curve", {{"degree", 2}, {"values", {0, 40, -25}}}}}}}},
      {{"target", "Sx(w)"},
       {"keys", {{{"frame", 1}, {"curve", {{"degree", 1}, {"values", {1, 0.5}}}}}}}}};
  const std::array<int, 3> pts{3, 3, 7};
  json lat = description({{"points", pts}, {"interpolation", "linear"}}, channels);
  json direct = lat;
  direct.erase("lattice");
  const Animation a = parseAnimation(lat.dump(), "t.json");
  const Animation b = parseAnimation(direct.dump(), "t.json");
  std::vector<Vec3> nodes;
  for (int k = 0; k < 7; ++k)
    for (int i = 0; i < 3; ++i) nodes.push_back(fromUnit({i / 2.0, 0.5, k / 6.0}));
  const std::vector<Vec3> out = deformAll(a, nodes, 1), want = deformAll(b, nodes, 1);
  for (std::size_t n = 0; n < nodes.size(); ++n)
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(out[n][c], want[n][c], 1e-13) << n;
  // Between the nodes it differs from the vertex-direct deformer (the lattice smooths it).
  const std::vector<Vec3> mid = {fromUnit({0.25, 0.5, 0.3})};
  EXPECT_GT(std::fabs(deformAll(a, mid, 1)[0].x - deformAll(b, mid, 1)[0].x), 1e-6);
}

TEST(Lattice, KeyedOffsetsBlendLinearlyOrStepInTime) {
  const std::array<int, 3> pts{2, 3, 2};
  const json o1 = randomOffsets(pts, 11, 0.5), o2 = randomOffsets(pts, 12, 0.5);
  const std::vector<Vec3> v1 = asVec3(o1), v2 = asVec3(o2);
  const Vec3 p = fromUnit({0.3, 0.6, 0.8});
  for (const char* blend : {"linear", "step"}) {
    const Animation a = parseAnimation(
        description({{"points", pts},
                     {"interpolation", "linear"},
                     {"blend", blend},
                     {"keys", {{{"frame", 2}, {"offsets", o1}}, {{"frame", 6}, {"offsets", o2}}}}},
                    json::array())
            .dump(),
        "t.json");
    for (double frame : {1.0, 2.0, 3.0, 5.5, 6.0, 9.0}) {
      const double t = std::clamp((frame - 2) / 4, 0.0, 1.0);
      const double w = std::string(blend) == "step" ? (frame >= 6 ? 1.0 : 0.0) : t;
      std::vector<Vec3> off;
      for (std::size_t i = 0; i < v1.size(); ++i) off.push_back((1 - w) * v1[i] + w * v2[i]);
      const Vec3 want = p + referenceDisplacement("linear", pts, off, unitOf(p));
      const Vec3 got = deformAll(a, {p}, frame)[0];
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(got[c], want[c], 1e-14) << blend << " " << frame;
    }
  }
}

// "smooth": the keyed offsets follow the cubic Hermite blend with Catmull–Rom tangents (the
// middle key's m = (o3 − o1) / (t3 − t1), the ends' m = 0), written out here.
TEST(Lattice, KeyedOffsetsBlendSmoothly) {
  const std::array<int, 3> pts{2, 2, 3};
  const json o1 = randomOffsets(pts, 21, 0.5), o2 = randomOffsets(pts, 22, 0.5),
             o3 = randomOffsets(pts, 23, 0.5);
  const std::vector<Vec3> v1 = asVec3(o1), v2 = asVec3(o2), v3 = asVec3(o3);
  const Animation a = parseAnimation(description({{"points", pts},
                                                  {"interpolation", "linear"},
                                                  {"blend", "smooth"},
                                                  {"keys",
                                                   {{{"frame", 2}, {"offsets", o1}},
                                                    {{"frame", 6}, {"offsets", o2}},
                                                    {{"frame", 12}, {"offsets", o3}}}}},
                                                 json::array())
                                         .dump(),
                                     "t.json");
  const Vec3 p = fromUnit({0.3, 0.6, 0.8});
  for (double frame : {1.0, 3.0, 5.5, 6.0, 7.25, 11.0, 13.0}) {
    std::vector<Vec3> off;
    for (std::size_t i = 0; i < v1.size(); ++i) {
      const Vec3 m2 = (1.0 / 10) * (v3[i] - v1[i]);  // the tangent at the middle key
      Vec3 o;
      if (frame <= 2) {
        o = v1[i];
      } else if (frame >= 12) {
        o = v3[i];
      } else {
        const bool first = frame < 6;
        const double t0 = first ? 2 : 6, h = first ? 4 : 6, x = (frame - t0) / h;
        const double h00 = 2 * x * x * x - 3 * x * x + 1, h10 = x * x * x - 2 * x * x + x;
        const double h01 = -2 * x * x * x + 3 * x * x, h11 = x * x * x - x * x;
        const Vec3 f0 = first ? v1[i] : v2[i], f1 = first ? v2[i] : v3[i];
        const Vec3 m0 = first ? Vec3{0, 0, 0} : m2, m1 = first ? m2 : Vec3{0, 0, 0};
        o = h00 * f0 + (h10 * h) * m0 + h01 * f1 + (h11 * h) * m1;
      }
      off.push_back(o);
    }
    const Vec3 want = p + referenceDisplacement("linear", pts, off, unitOf(p));
    const Vec3 got = deformAll(a, {p}, frame)[0];
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(got[c], want[c], 1e-14) << frame;
  }
}

// A lattice with channels and keys, in a turned space, at frame 4.
Animation busyLattice(const std::string& kind, std::array<int, 3> pts) {
  json d = description(
      {{"points", pts},
       {"interpolation", kind},
       {"keys",
        {{{"frame", 1}, {"offsets", randomOffsets(pts, 13, 0.2)}},
         {{"frame", 8}, {"offsets", randomOffsets(pts, 14, 0.2)}}}}},
      {{{"target", "Rz(w)"}, {"keys", {{{"frame", 1}, {"curve", {{"values", {0, 60, -20, 45}}}}}}}},
       {{"target", "Sy(u)"},
        {"keys", {{{"frame", 1}, {"curve", {{"values", {1, 1.4, 0.8, 1.1}}}}}}}},
       {{"target", "M(w)"},
        {"keys", {{{"frame", 1}, {"curve", {{"degree", 1}, {"values", {0.2, 1}}}}}}}}});
  d["space"] = {{"origin", {0.1, 0.2, -0.3}}, {"rotation", {10, -20, 35}}};
  return parseAnimation(d.dump(), "t.json");
}

TEST(Lattice, AnalyticJacobiansMatchCentralDifferences) {
  for (const char* kind : kKinds) {
    const Animation a = busyLattice(kind, {3, 4, 5});
    // Bernstein has kinks on the box's faces; Blender's weights are smooth outside it too.
    const bool smooth_outside = std::string(kind) != "bernstein";
    const std::vector<Vec3> rest =
        randomPoints(60, 15, smooth_outside ? -0.7 : 0.05, smooth_outside ? 1.7 : 0.95);
    Diagnostics diag;
    DeformerOptions opt;
    opt.jacobians = true;
    const Deformer d(a, rest, opt, diag);
    std::vector<Vec3> out(rest.size());
    std::vector<Mat3> jac(rest.size());
    d.evaluate(4, out, jac);
    const double h = 1e-6;
    for (std::size_t n = 0; n < rest.size(); ++n)
      for (int c = 0; c < 3; ++c) {
        const Vec3 fd = test::centralDifference(
            [&](Vec3 q) { return d.deformPoint(4, q, nullptr); }, rest[n], c, h);
        for (int r = 0; r < 3; ++r)
          ASSERT_NEAR(jac[n].m[r][c], fd[r], 2e-7) << kind << " " << n << " " << r << c;
      }
  }
}

TEST(Lattice, EvaluateEqualsPerPointBitForBitWithOneAndTwoThreads) {
  const std::vector<Vec3> rest = randomPoints(10000, 16, -0.2, 1.2);
  for (const char* kind : kKinds) {
    const Animation a = busyLattice(kind, {3, 3, 7});
    for (std::size_t budget : {std::size_t{256} << 20, std::size_t{0}}) {  // cached, on the fly
      for (int threads : {1, 2}) {
        Diagnostics diag;
        DeformerOptions opt;
        opt.jacobians = true;
        opt.threads = threads;
        opt.table_budget = budget;
        const Deformer d(a, rest, opt, diag);
        std::vector<Vec3> out(rest.size());
        std::vector<Mat3> jac(rest.size());
        d.evaluate(5.5, out, jac);
        std::vector<Vec3> plain(rest.size());
        d.evaluate(5.5, plain, {});
        for (std::size_t n = 0; n < rest.size(); n += 7) {
          Mat3 J;
          const Vec3 p = d.deformPoint(5.5, rest[n], &J);
          ASSERT_EQ(out[n], p) << kind << " " << threads << " " << n;
          ASSERT_EQ(plain[n], p) << kind << " " << n;
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) ASSERT_EQ(jac[n].m[r][c], J.m[r][c]);
        }
      }
    }
  }
}

TEST(Lattice, BernsteinLanesGiveThePerPointDoublesOnEveryPath) {
  // Coordinates in, on and outside the box, signed zeros among them at every lane position,
  // for lattices from the smallest to the largest support (every size along u the lanes
  // specialise, 2 to 4, and others), counts that leave every possible tail, and offsets that
  // are random, all +0, all −0 or mixed with signed zeros (the lanes' sums start from their
  // first product, and must still give +0 where the scalar sums do).
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> d(-0.3, 1.3);
  const std::vector<std::array<int, 3>> sizes = {{2, 2, 2}, {3, 3, 7}, {4, 3, 2}, {3, 2, 5},
                                                 {2, 5, 3}, {5, 2, 4}, {6, 8, 9}, {64, 2, 3}};
  const double edges[] = {-0.0, 0.0, 1.0, -1e-300, 1.0 + 1e-16};
  for (const auto& pts : sizes) {
    LatticeSpec spec;
    spec.points = pts;
    spec.interpolation = LatticeInterpolation::Bernstein;
    for (int offsets = 0; offsets < 4; ++offsets) {
      std::vector<Vec3> delta(spec.count());
      for (std::size_t c = 0; c < delta.size(); ++c) {
        const double zero = offsets == 2 || (offsets == 3 && c % 2 == 0) ? -0.0 : 0.0;
        delta[c] = offsets == 0 || (offsets == 3 && c % 3 == 0) ? Vec3{d(rng), d(rng), d(rng)}
                                                                : Vec3{zero, zero, zero};
      }
      for (std::size_t n : {0, 1, 2, 3, 5, 8, 9, 103}) {
        std::vector<Vec3> coords(n);
        for (std::size_t i = 0; i < n; ++i) {
          coords[i] = {d(rng), d(rng), d(rng)};
          if (i % 2 == 0) coords[i] = {edges[i % 5], edges[(i / 2 + 1) % 5], coords[i].z};
          if (i % 3 == 0) coords[i].z = edges[(i / 3) % 5];
        }
        for (KernelPath path : {KernelPath::scalar, KernelPath::sse2, KernelPath::avx2}) {
          if (!kernelAvailable(path)) continue;
          std::vector<Vec3> out(n, Vec3{7, 7, 7});
          bernsteinDisplacements(spec, delta, coords, out, path);
          for (std::size_t i = 0; i < n; ++i) {
            const Vec3 want = latticeDisplacementAt(spec, delta, coords[i], Vec3{1, 1, 1}, nullptr);
            ASSERT_EQ(std::memcmp(&out[i], &want, sizeof(Vec3)), 0)
                << kernelName(path) << " lattice " << pts[0] << "x" << pts[1] << "x" << pts[2]
                << " offsets " << offsets << " point " << i << " of " << n;
          }
        }
      }
    }
  }
}

TEST(Lattice, ALatticeLaterInAStackFollowsItsInput) {
  // A first deformer translates by Tx = 1; a second, an unmoved-but-offset lattice on the
  // input's box, adds its displacement there: against the reference at the moved points.
  const std::array<int, 3> pts{3, 2, 2};
  const json offs = randomOffsets(pts, 17, 0.3);
  const json d = {
      {"version", 2},
      {"frames", {{"start", 1}, {"end", 3}}},
      {"deformers",
       {{{"channels",
          {{{"target", "Tx(u)"},
            {"keys", {{{"frame", 1}, {"curve", {{"degree", 1}, {"values", {1, 1}}}}}}}}}}},
        {{"domain", {{"min", {0, 0, 0.5}}, {"max", {3, 1, 4.5}}}},
         {"lattice",
          {{"points", pts},
           {"interpolation", "bspline"},
           {"keys", {{{"frame", 1}, {"offsets", offs}}}}}},
         {"channels", json::array()}}}}};
  const Animation a = parseAnimation(d.dump(), "t.json");
  const std::vector<Vec3> rest = randomPoints(50, 18, 0, 1);
  const std::vector<Vec3> out = deformAll(a, rest, 2);
  const std::vector<Vec3> off = asVec3(offs);
  for (std::size_t n = 0; n < rest.size(); ++n) {
    const Vec3 moved = rest[n] + Vec3{1, 0, 0};
    const Vec3 u{moved.x / 3, moved.y, (moved.z - 0.5) / 4};
    const Vec3 want = moved + referenceDisplacement("bspline", pts, off, u);
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(out[n][c], want[c], 1e-14) << n;
  }
}

}  // namespace
}  // namespace fcd
