// Issue 14's motion (description version 2): smooth keys, travelling curves (offset, extend),
// the version-2 S formula and the warnings. The expected values come from a small independent
// implementation below, written from the formulas (Hermite blend with Catmull-Rom
// tangents, s − offset(t), periodic and mirrored extension, p' = c + Rz (s ⊙ (p − c)) + t),
// not from the library's key weights.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "anim/animation.h"
#include "anim/key_blend.h"
#include "anim/motion_warnings.h"
#include "core/error.h"
#include "deform/deformer.h"
#include "support/reference.h"

namespace fcd {
namespace {

using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;

// ---- The reference, from the text ----

// A time curve (time_curve or offset) at frame t: points abscissas are frames, values span the
// description's range; both hold outside.
double refTimeCurve(const FactorCurve& c, double t, const FrameRange& r) {
  const double x = c.isPointsForm() ? t : (t - r.start) / (static_cast<double>(r.end) - r.start);
  return c.evaluate(std::clamp(x, c.rangeMin(), c.rangeMax())).value;
}

// A key curve read at x under the extend mode: the end value, periodically, or mirrored.
double refKeyCurve(const FactorCurve& c, Extend mode, double x) {
  const double lo = c.rangeMin(), hi = c.rangeMax(), p = hi - lo;
  if (x >= lo && x <= hi) return c.evaluate(x).value;
  if (mode == Extend::Hold) return c.evaluate(x < lo ? lo : hi).value;
  if (mode == Extend::Repeat) return c.evaluate(x - p * std::floor((x - lo) / p)).value;
  const double y = x - lo - 2 * p * std::floor((x - lo) / (2 * p));  // in [0, 2p)
  return c.evaluate(y <= p ? lo + y : lo + 2 * p - y).value;
}

// keyed(s, t): hold outside the keys; step, linear, or the cubic Hermite blend whose tangents
// are m_k = (f_k+1 − f_k−1) / (t_k+1 − t_k−1) inside and 0 at the first and last key.
double refKeyed(const Channel& ch, double x, double t) {
  const auto& k = ch.keys;
  const int n = static_cast<int>(k.size());
  const auto f = [&](int i) { return refKeyCurve(k[i].curve, ch.extend, x); };
  if (t <= k.front().frame) return f(0);
  if (t >= k.back().frame) return f(n - 1);
  int i = 0;
  while (!(t >= k[i].frame && t < k[i + 1].frame)) ++i;
  const double t0 = k[i].frame, t1 = k[i + 1].frame, h = t1 - t0, u = (t - t0) / h;
  if (ch.interpolation == Interpolation::Step) return f(i);
  if (ch.interpolation == Interpolation::Linear) return (1 - u) * f(i) + u * f(i + 1);
  const auto m = [&](int j) {
    if (j == 0 || j == n - 1) return 0.0;
    return (f(j + 1) - f(j - 1)) / (k[j + 1].frame - k[j - 1].frame);
  };
  const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
  const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
  return h00 * f(i) + h10 * h * m(i) + h01 * f(i + 1) + h11 * h * m(i + 1);
}

double refValue(const Channel& ch, int version, double s, double t, const FrameRange& r) {
  const double tau = ch.time_curve ? refTimeCurve(*ch.time_curve, t, r) : 1.0;
  const double off = ch.offset ? refTimeCurve(*ch.offset, t, r) : 0.0;
  const double keyed = refKeyed(ch, s - off, t);
  if (version >= 2 && ch.target.op == Op::Scale) return 1 + ch.amplitude * tau * (keyed - 1);
  return ch.amplitude * keyed * tau;
}

// p' = c + Rz(r_z) (s ⊙ (p − c)) + t, for descriptions of T, S and Rz channels in degrees.
std::vector<Vec3> refDeform(const Animation& a, const std::vector<Vec3>& rest, double t) {
  Vec3 lo = rest[0], hi = rest[0];
  for (const Vec3& p : rest)
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], p[i]);
      hi[i] = std::max(hi[i], p[i]);
    }
  const DeformerSpec& d = a.deformers[0];
  Vec3 c;
  for (int i = 0; i < 3; ++i) c[i] = lo[i] + d.pivot[i] * (hi[i] - lo[i]);
  std::vector<Vec3> out;
  for (const Vec3& p : rest) {
    Vec3 uvw;
    for (int i = 0; i < 3; ++i) uvw[i] = (p[i] - lo[i]) / (hi[i] - lo[i]);
    Vec3 tr{0, 0, 0}, sc{1, 1, 1};
    double rz = 0;
    for (const Channel& ch : d.channels) {
      const double v = refValue(ch, a.version, uvw[ch.target.coord], t, a.frames);
      if (ch.target.op == Op::Translate) tr[ch.target.axis] += v;
      if (ch.target.op == Op::Scale) sc[ch.target.axis] *= v;
      if (ch.target.op == Op::Rotate) rz += v * kPi / 180;
    }
    const Vec3 q{sc.x * (p.x - c.x), sc.y * (p.y - c.y), sc.z * (p.z - c.z)};
    out.push_back({c.x + std::cos(rz) * q.x - std::sin(rz) * q.y + tr.x,
                   c.y + std::sin(rz) * q.x + std::cos(rz) * q.y + tr.y, c.z + q.z + tr.z});
  }
  return out;
}

// ---- Helpers ----

std::vector<Vec3> randomMesh(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> x(-1.0, 2.0), y(0.0, 1.5), z(-0.5, 0.5);
  std::vector<Vec3> m;
  for (int i = 0; i < n; ++i) m.push_back({x(rng), y(rng), z(rng)});
  // Corners, so that the box (and the domain) is known: [-1, 2] × [0, 1.5] × [-0.5, 0.5].
  m.push_back({-1, 0, -0.5});
  m.push_back({2, 1.5, 0.5});
  return m;
}

json randomCurve(std::mt19937& rng, double centre, double spread) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  json c;
  if (rng() % 2) {
    std::vector<double> v;
    const int n = 2 + static_cast<int>(rng() % 5);
    for (int i = 0; i < n; ++i) v.push_back(centre + spread * u(rng));
    c["degree"] = std::min(n - 1, 3);
    c["values"] = v;
  } else {
    json pts = json::array();
    double s = -0.3 + 0.2 * u(rng);
    for (int i = 0; i < 4; ++i) {
      pts.push_back({s, centre + spread * u(rng)});
      s += 0.15 + 0.3 * (u(rng) + 1);
    }
    c["degree"] = 1 + static_cast<int>(rng() % 3);
    c["points"] = pts;
  }
  return c;
}

json randomChannel(std::mt19937& rng, const std::string& target) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const bool scale = target[0] == 'S', rotate = target[0] == 'R';
  json ch{{"target", target}};
  const char* modes[] = {"linear", "step", "smooth"};
  ch["interpolation"] = modes[rng() % 3];
  const char* extends[] = {"hold", "repeat", "mirror"};
  ch["extend"] = extends[rng() % 3];
  if (rng() % 3) ch["amplitude"] = 1 + 0.5 * u(rng);
  if (rng() % 2) ch["time_curve"] = randomCurve(rng, 0.8, 0.5);
  if (rng() % 4) {
    // A linear offset in frames (points) or any curve over the range (values).
    if (rng() % 2)
      ch["offset"] = {{"degree", 1}, {"points", {{1, u(rng)}, {20, 2 * u(rng)}}}};
    else
      ch["offset"] = randomCurve(rng, 0, 1.5);
  }
  json keys = json::array();
  double frame = -2 + 4 * u(rng);
  const int n = 1 + static_cast<int>(rng() % 5);
  for (int i = 0; i < n; ++i) {
    keys.push_back(
        {{"frame", frame}, {"curve", randomCurve(rng, scale ? 1 : 0, rotate ? 40 : 0.3)}});
    frame += 1.5 + 6 * (u(rng) + 1);
  }
  ch["keys"] = keys;
  return ch;
}

double meshSize(const std::vector<Vec3>& m) {
  Vec3 lo = m[0], hi = m[0];
  for (const Vec3& p : m)
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], p[i]);
      hi[i] = std::max(hi[i], p[i]);
    }
  return std::sqrt((hi.x - lo.x) * (hi.x - lo.x) + (hi.y - lo.y) * (hi.y - lo.y) +
                   (hi.z - lo.z) * (hi.z - lo.z));
}

Animation parse(const json& d) {
  return parseAnimation(d.dump(), "t.json");
}

std::string errorText(const json& d) {
  try {
    parse(d);
  } catch (const Error& e) {
    return e.what();
  }
  return "accepted";
}

// ---- The tests ----

TEST(Motion, DeformerAgreesWithTheIndependentImplementation) {
  std::mt19937 rng(14);
  const std::vector<std::string> targets = {"Tx(w)", "Ty(u)", "Tz(v)", "Sx(v)",
                                            "Sy(w)", "Sz(u)", "Rz(w)"};
  int smooth = 0, offsets = 0, extends[3] = {};
  for (int trial = 0; trial < 40; ++trial) {
    json d{{"version", 2}, {"frames", {{"start", 1}, {"end", 20}}}};
    d["pivot"] = {0.3, 0.6, 0.5};
    json chans = json::array();
    for (const std::string& t : targets)
      if (rng() % 2) chans.push_back(randomChannel(rng, t));
    if (chans.empty()) chans.push_back(randomChannel(rng, "Tx(w)"));
    d["channels"] = chans;
    for (const json& c : chans) {
      smooth += c["interpolation"] == "smooth";
      offsets += c.contains("offset");
      extends[c["extend"] == "hold" ? 0 : c["extend"] == "repeat" ? 1 : 2]++;
    }
    const Animation a = parse(d);
    const std::vector<Vec3> rest = randomMesh(rng, 300);
    const double tol = 1e-12 * meshSize(rest);
    Diagnostics diag;
    DeformerOptions options;
    options.table_budget = (trial % 3 == 0) ? 0 : options.table_budget;  // no tables, or tables
    const Deformer deformer(a, rest, options, diag);
    std::vector<Vec3> got(rest.size());
    for (const double t : {-3.0, 1.0, 2.0, 5.0, 7.25, 9.5, 12.0, 13.75, 17.0, 20.0, 30.0}) {
      deformer.evaluate(t, got, {});
      const std::vector<Vec3> want = refDeform(a, rest, t);
      for (size_t i = 0; i < rest.size(); ++i)
        for (int k = 0; k < 3; ++k)
          ASSERT_NEAR(got[i][k], want[i][k], tol)
              << "trial " << trial << " frame " << t << " vertex " << i << "\n"
              << d.dump();
      // The table path and the curves give the same doubles.
      for (size_t i = 0; i < rest.size(); i += 37) {
        const Vec3 p = deformer.deformPoint(t, rest[i], nullptr);
        for (int k = 0; k < 3; ++k) ASSERT_EQ(p[k], got[i][k]) << trial << " " << t << " " << i;
      }
    }
  }
  // The random descriptions did use every feature.
  EXPECT_GT(smooth, 10);
  EXPECT_GT(offsets, 10);
  for (int e : extends) EXPECT_GT(e, 10);
}

TEST(Motion, JacobiansOfTravellingChannelsMatchFiniteDifferences) {
  // Values curves (range [0, 1]) offset by o(t) and read repeated or mirrored: smooth inside,
  // with kinks where s − o(t) crosses an integer, which the sample points stay away from.
  json d{{"version", 2}, {"frames", {{"start", 1}, {"end", 10}}}, {"pivot", {0.4, 0.5, 0.5}}};
  const json offset = {{"degree", 1}, {"points", {{1, 0.1}, {10, 1.9}}}};
  d["channels"] = {{{"target", "Ty(u)"},
                    {"extend", "repeat"},
                    {"interpolation", "smooth"},
                    {"offset", offset},
                    {"keys",
                     {{{"frame", 1}, {"curve", {{"values", {0, 0.3, -0.2, 0}}}}},
                      {{"frame", 4}, {"curve", {{"values", {0.1, -0.3, 0.2, 0.1}}}}},
                      {{"frame", 9}, {"curve", {{"values", {0, 0.2, 0.2, 0}}}}}}}},
                   {{"target", "Sx(u)"},
                    {"extend", "mirror"},
                    {"offset", offset},
                    {"keys", {{{"frame", 1}, {"curve", {{"values", {1, 1.4, 0.7, 1.2}}}}}}}},
                   {{"target", "Rz(u)"},
                    {"extend", "mirror"},
                    {"interpolation", "smooth"},
                    {"offset", offset},
                    {"keys",
                     {{{"frame", 2}, {"curve", {{"values", {0, 30, -20, 10}}}}},
                      {{"frame", 8}, {"curve", {{"values", {10, -30, 20, 0}}}}}}}}};
  const Animation a = parse(d);
  std::mt19937 rng(21);
  const std::vector<Vec3> rest = randomMesh(rng, 400);
  Diagnostics diag;
  DeformerOptions options;
  options.jacobians = true;
  const Deformer deformer(a, rest, options, diag);
  std::vector<Vec3> p(rest.size());
  std::vector<Mat3> J(rest.size());
  int checked = 0;
  for (const double t : {3.5, 7.0}) {
    deformer.evaluate(t, p, J);
    const double o = 0.1 + 1.8 * (t - 1) / 9;
    for (size_t i = 0; i < rest.size(); ++i) {
      const double x = (rest[i].x + 1) / 3 - o;  // u − o, u over the box [-1, 2]
      if (std::fabs(x - std::round(x)) < 1e-3) continue;
      ++checked;
      const double h = 1e-6;
      for (int k = 0; k < 3; ++k) {
        const Vec3 fd = test::centralDifference(
            [&](Vec3 q) { return deformer.deformPoint(t, q, nullptr); }, rest[i], k, h);
        for (int r = 0; r < 3; ++r) ASSERT_NEAR(J[i].m[r][k], fd[r], 1e-5) << t << " " << i;
      }
    }
  }
  EXPECT_GT(checked, 700);
}

json oneChannelDoc(const std::string& interpolation, const std::vector<double>& frames,
                   const std::vector<std::vector<double>>& values) {
  json keys = json::array();
  for (size_t i = 0; i < frames.size(); ++i)
    keys.push_back({{"frame", frames[i]}, {"curve", {{"degree", 2}, {"values", values[i]}}}});
  return {{"version", 2},
          {"frames", {{"start", 1}, {"end", 40}}},
          {"channels", {{{"target", "Tx(w)"}, {"interpolation", interpolation}, {"keys", keys}}}}};
}

double keyedAt(const Channel& ch, double t, double s) {
  return sampleChannel(ch, keyBlendAt(ch, t, {1, 40, 1}), s).value;
}

TEST(Motion, SmoothVelocityIsContinuousAtInnerKeys) {
  const std::vector<double> frames = {1, 4, 11, 13, 30};
  const std::vector<std::vector<double>> values = {
      {0, 1, 0.5}, {2, -1, 0.3}, {-0.5, 0.7, 1.5}, {1, 1, -2}, {0.2, 0.1, 0}};
  const Animation smooth = parse(oneChannelDoc("smooth", frames, values));
  const Animation linear = parse(oneChannelDoc("linear", frames, values));
  const Channel& cs = smooth.deformers[0].channels[0];
  const Channel& cl = linear.deformers[0].channels[0];
  const double e = 1e-6;
  bool linear_kinks = false;
  for (size_t k = 1; k + 1 < frames.size(); ++k)
    for (const double s : {0.1, 0.45, 0.8}) {
      const double t = frames[k];
      const double left = (keyedAt(cs, t, s) - keyedAt(cs, t - e, s)) / e;
      const double right = (keyedAt(cs, t + e, s) - keyedAt(cs, t, s)) / e;
      EXPECT_NEAR(left, right, 1e-4 * std::max(1.0, std::fabs(left))) << "key " << k << " s " << s;
      const double l2 = (keyedAt(cl, t, s) - keyedAt(cl, t - e, s)) / e;
      const double r2 = (keyedAt(cl, t + e, s) - keyedAt(cl, t, s)) / e;
      linear_kinks = linear_kinks || std::fabs(l2 - r2) > 1e-2;
    }
  EXPECT_TRUE(linear_kinks) << "the check must see linear keys' kinks";
  // The tangent at an inner key is the Catmull-Rom one: (f_k+1 − f_k−1) / (t_k+1 − t_k−1).
  const double s = 0.3;
  const double m = (keyedAt(cs, 11, s) - keyedAt(cs, 1, s)) / (11 - 1);
  EXPECT_NEAR((keyedAt(cs, 4 + e, s) - keyedAt(cs, 4 - e, s)) / (2 * e), m, 1e-6);
  // Zero at the first and last key.
  EXPECT_NEAR((keyedAt(cs, 1 + e, s) - keyedAt(cs, 1, s)) / e, 0, 1e-5);
  EXPECT_NEAR((keyedAt(cs, 30, s) - keyedAt(cs, 30 - e, s)) / e, 0, 1e-5);
}

TEST(Motion, TwoSmoothKeysAreAnEaseInOut) {
  const Animation a = parse(oneChannelDoc("smooth", {3, 19}, {{0, 1, 0.5}, {2, -1, 0.3}}));
  const Channel& ch = a.deformers[0].channels[0];
  for (double t = 3; t <= 19; t += 0.37)
    for (const double s : {0.0, 0.2, 0.5, 0.9, 1.0}) {
      const double x = (t - 3) / 16, ease = 3 * x * x - 2 * x * x * x;
      const double f0 = ch.keys[0].curve.evaluate(s).value, f1 = ch.keys[1].curve.evaluate(s).value;
      EXPECT_NEAR(keyedAt(ch, t, s), f0 + ease * (f1 - f0), 1e-14) << t << " " << s;
    }
  // A key's frame gives that key exactly, and the ends hold.
  EXPECT_EQ(keyedAt(ch, 19, 0.2), ch.keys[1].curve.evaluate(0.2).value);
  EXPECT_EQ(keyedAt(ch, -5, 0.2), ch.keys[0].curve.evaluate(0.2).value);
}

TEST(Motion, SmoothReadsAtMostFourKeysWhoseWeightsSumToOne) {
  const Animation a =
      parse(oneChannelDoc("smooth", {1, 2, 5, 9, 10, 20},
                          {{0, 1, 0}, {1, 1, 1}, {2, 0, 1}, {0, 0, 3}, {1, 2, 3}, {3, 2, 1}}));
  const Channel& ch = a.deformers[0].channels[0];
  for (double t = 1; t <= 20; t += 0.25) {
    const KeyBlend b = keyBlendAt(ch, t, {1, 40, 1});
    ASSERT_GE(b.count, 1);
    ASSERT_LE(b.count, 4);
    double sum = 0;
    for (int i = 0; i < b.count; ++i) sum += b.weight[i];
    EXPECT_NEAR(sum, 1.0, 1e-14) << t;
  }
  EXPECT_EQ(keyBlendAt(ch, 5.5, {1, 40, 1}).count, 4);
  EXPECT_EQ(keyBlendAt(ch, 1.5, {1, 40, 1}).count, 3);  // no key before the first
}

// A degree-1 bump g over [0, 1] with equal ends, read periodically.
double bump(double x) {
  const double s[] = {0, 0.2, 0.45, 0.7, 1}, f[] = {0, 0.3, -0.1, 0.2, 0};
  x -= std::floor(x);
  for (int i = 0; i < 4; ++i)
    if (x <= s[i + 1]) return f[i] + (f[i + 1] - f[i]) * (x - s[i]) / (s[i + 1] - s[i]);
  return 0;
}

TEST(Motion, RepeatWithALinearOffsetIsTheWaveKeyedEveryFrame) {
  const double speed = 0.137;  // coordinate units per frame
  json wave{{"version", 2}, {"frames", {{"start", 1}, {"end", 16}}}};
  wave["channels"] = {
      {{"target", "Ty(u)"},
       {"extend", "repeat"},
       {"offset", {{"degree", 1}, {"points", {{1, 0}, {16, 15 * speed}}}}},
       {"keys",
        {{{"frame", 1},
          {"curve",
           {{"degree", 1},
            {"points", {{0, 0}, {0.2, 0.3}, {0.45, -0.1}, {0.7, 0.2}, {1, 0}}}}}}}}}};
  // The same wave, one key per frame: the bump moved by speed × (t − 1), as a polyline.
  json keys = json::array();
  for (int t = 1; t <= 16; ++t) {
    const double o = speed * (t - 1);
    std::vector<double> xs = {0, 1};
    for (const double b : {0.0, 0.2, 0.45, 0.7}) xs.push_back(b + o - std::floor(b + o));
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end(), [](double a, double b) { return b - a < 1e-9; }),
             xs.end());
    json pts = json::array();
    for (const double x : xs) pts.push_back({x, bump(x - o)});
    keys.push_back({{"frame", t}, {"curve", {{"degree", 1}, {"points", pts}}}});
  }
  json keyed{{"version", 2}, {"frames", {{"start", 1}, {"end", 16}}}};
  keyed["channels"] = {{{"target", "Ty(u)"}, {"keys", keys}}};
  const Animation a = parse(wave), b = parse(keyed);
  std::mt19937 rng(3);
  const std::vector<Vec3> rest = randomMesh(rng, 500);
  Diagnostics diag;
  const Deformer da(a, rest, {}, diag), db(b, rest, {}, diag);
  EXPECT_TRUE(db.usesTables());
  std::vector<Vec3> pa(rest.size()), pb(rest.size());
  const double tol = 1e-12 * meshSize(rest);
  for (int t = 1; t <= 16; ++t) {
    da.evaluate(t, pa, {});
    db.evaluate(t, pb, {});
    for (size_t i = 0; i < rest.size(); ++i)
      for (int k = 0; k < 3; ++k) ASSERT_NEAR(pa[i][k], pb[i][k], tol) << t << " " << i;
  }
  // It moves: frame 5 is not frame 1.
  da.evaluate(5, pb, {});
  da.evaluate(1, pa, {});
  double moved = 0;
  for (size_t i = 0; i < rest.size(); ++i) moved = std::max(moved, std::fabs(pa[i].y - pb[i].y));
  EXPECT_GT(moved, 0.05);
}

// A bend whose angle curve travels (offset, repeat) equals the bend keyed with the moved
// curve itself, a polyline through the same corners.
TEST(Motion, TravellingBendEqualsTheBendOfTheMovedCurve) {
  std::mt19937 rng(8);
  const std::vector<Vec3> rest = randomMesh(rng, 400);
  const double tol = 1e-12 * meshSize(rest);
  for (const char* extend : {"hold", "repeat"}) {
    const double o = 0.3;
    json moving{{"version", 2}, {"frames", {{"start", 1}, {"end", 4}}}};
    moving["channels"] = {
        {{"target", "Bx(w)"},
         {"extend", extend},
         {"offset", {{"degree", 1}, {"values", {o, o}}}},
         {"keys",
          {{{"frame", 1},
            {"curve",
             {{"degree", 1}, {"points", {{0, 0}, {0.2, 30}, {0.45, -10}, {0.7, 20}, {1, 0}}}}}}}}}};
    const bool repeat = std::string(extend) == "repeat";
    // The moved curve over [0, 1]: corners at b + o (mod 1 when repeated), ends held or wrapped.
    std::vector<double> xs = {0, 1};
    for (const double b : {0.0, 0.2, 0.45, 0.7, 1.0}) {
      const double x = repeat ? b + o - std::floor(b + o) : b + o;
      if (x >= 0 && x <= 1) xs.push_back(x);
    }
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end(), [](double a, double b) { return b - a < 1e-9; }),
             xs.end());
    json pts = json::array();
    for (const double x : xs) {
      const double y = x - o;
      pts.push_back({x, repeat ? 100 * bump(y) : (y <= 0 ? 0.0 : 100 * bump(y))});
    }
    json fixed{{"version", 2}, {"frames", {{"start", 1}, {"end", 4}}}};
    fixed["channels"] = {{{"target", "Bx(w)"},
                          {"keys", {{{"frame", 1}, {"curve", {{"degree", 1}, {"points", pts}}}}}}}};
    const Animation a = parse(moving), b = parse(fixed);
    Diagnostics diag;
    const Deformer da(a, rest, {}, diag), db(b, rest, {}, diag);
    std::vector<Vec3> pa(rest.size()), pb(rest.size());
    da.evaluate(2, pa, {});
    db.evaluate(2, pb, {});
    for (size_t i = 0; i < rest.size(); ++i)
      for (int k = 0; k < 3; ++k) ASSERT_NEAR(pa[i][k], pb[i][k], tol) << extend << " " << i;
    double moved = 0;  // the bend does bend
    for (size_t i = 0; i < rest.size(); ++i)
      moved = std::max(moved, std::fabs(pa[i].y - rest[i].y) + std::fabs(pa[i].z - rest[i].z));
    EXPECT_GT(moved, 0.05) << extend;
  }
}

TEST(Motion, MirrorFlipsTheSlope) {
  json d{{"version", 2}, {"frames", {{"start", 1}, {"end", 10}}}};
  d["channels"] = {{{"target", "Tx(w)"},
                    {"extend", "mirror"},
                    {"offset", {{"degree", 1}, {"values", {1.25, 1.25}}}},
                    {"keys", {{{"frame", 1}, {"curve", {{"degree", 1}, {"values", {0, 2}}}}}}}}};
  const Animation a = parse(d);
  const Channel& ch = a.deformers[0].channels[0];
  const KeyBlend b = keyBlendAt(ch, 3, a.frames);
  // s = 0.5: x = −0.75, mirrored to 0.75 (f = 1.5, slope −2); s = 0.1: x = −1.15 → 0.85 (1.7, 2).
  EXPECT_NEAR(sampleChannel(ch, b, 0.5).value, 1.5, 1e-15);
  EXPECT_NEAR(sampleChannel(ch, b, 0.5).slope, -2, 1e-15);
  EXPECT_NEAR(sampleChannel(ch, b, 0.1).value, 2 * (2 - 1.15), 1e-14);
  EXPECT_NEAR(sampleChannel(ch, b, 0.1).slope, 2, 1e-15);
}

json scaleDoc(int version) {
  json d{{"version", version}, {"frames", {{"start", 1}, {"end", 10}}}};
  d["channels"] = {
      {{"target", "Sx(w)"},
       {"amplitude", 1.5},
       {"time_curve", {{"degree", 1}, {"points", {{1, 0}, {10, 1}}}}},
       {"keys", {{{"frame", 1}, {"curve", {{"degree", 2}, {"values", {0.5, 2, 1.25}}}}}}}}};
  return d;
}

TEST(Motion, Version2ScaleWithTimeZeroLeavesTheMesh) {
  const Animation a = parse(scaleDoc(2));
  std::mt19937 rng(9);
  const std::vector<Vec3> rest = randomMesh(rng, 200);
  Diagnostics diag;
  const Deformer d(a, rest, {}, diag);
  std::vector<Vec3> p(rest.size());
  d.evaluate(1, p, {});
  for (size_t i = 0; i < rest.size(); ++i)
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(p[i][k], rest[i][k], 1e-15 * meshSize(rest)) << i;
  // At frame 4 (time 1/3): 1 + 1.5 · (1/3) · (keyed − 1), by the reference.
  d.evaluate(4, p, {});
  const std::vector<Vec3> want = refDeform(a, rest, 4);
  for (size_t i = 0; i < rest.size(); ++i)
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(p[i][k], want[i][k], 1e-12 * meshSize(rest));
  const Channel& ch = a.deformers[0].channels[0];
  const double keyed = ch.keys[0].curve.evaluate(0.3).value;
  EXPECT_NEAR(sampleChannel(ch, keyBlendAt(ch, 4, a.frames), 0.3).value,
              1 + 1.5 * (1.0 / 3) * (keyed - 1), 1e-15);
  // The slope is the scaled change's: 1.5 · (1/3) · keyed'.
  EXPECT_NEAR(sampleChannel(ch, keyBlendAt(ch, 4, a.frames), 0.3).slope,
              0.5 * ch.keys[0].curve.evaluate(0.3).slope, 1e-14);
}

TEST(Motion, Version1KeepsItsScaleFormula) {
  const Animation a = parse(scaleDoc(1));
  const Channel& ch = a.deformers[0].channels[0];
  const double keyed = ch.keys[0].curve.evaluate(0.3).value;
  EXPECT_NEAR(sampleChannel(ch, keyBlendAt(ch, 4, a.frames), 0.3).value, 1.5 * keyed / 3, 1e-15);
  // Time 0 scales x to nothing: every vertex on the pivot's plane.
  std::mt19937 rng(10);
  const std::vector<Vec3> rest = randomMesh(rng, 50);
  Diagnostics diag;
  const Deformer d(a, rest, {}, diag);
  std::vector<Vec3> p(rest.size());
  d.evaluate(1, p, {});
  for (const Vec3& q : p) EXPECT_NEAR(q.x, 0.5, 1e-15);  // pivot 0.5 of [-1, 2]
}

TEST(Motion, Version1RefusesTheVersion2Fields) {
  json d = scaleDoc(1);
  d["channels"][0]["interpolation"] = "smooth";
  EXPECT_NE(errorText(d).find("/channels/0/interpolation: \"smooth\" needs \"version\": 2 (smooth "
                              "keys are new in version 2)"),
            std::string::npos)
      << errorText(d);
  d = scaleDoc(1);
  d["channels"][0]["offset"] = {{"values", {0, 1}}};
  EXPECT_NE(errorText(d).find("/channels/0/offset: \"offset\" needs \"version\": 2"),
            std::string::npos)
      << errorText(d);
  d = scaleDoc(1);
  d["channels"][0]["extend"] = "repeat";
  EXPECT_NE(errorText(d).find("/channels/0/extend: \"extend\" needs \"version\": 2"),
            std::string::npos)
      << errorText(d);
  d = scaleDoc(2);
  d["channels"][0]["extend"] = "wrap";
  EXPECT_NE(errorText(d).find("extend"), std::string::npos) << errorText(d);
  EXPECT_NE(errorText(d).find("\"repeat\""), std::string::npos) << errorText(d);
  // A number for an offset: the message shows the constant curve.
  d = scaleDoc(2);
  d["channels"][0]["offset"] = 0.25;
  EXPECT_NE(errorText(d).find("/channels/0/offset: expected a curve, not the number 0.25; a "
                              "constant curve is {\"degree\": 1, \"values\": [0.25, 0.25]}"),
            std::string::npos)
      << errorText(d);
}

std::vector<std::string> warningsOf(const json& d) {
  Diagnostics diag;
  const Animation a = parse(d);
  warnAboutMotion(a, a.frames.start, a.frames.end, diag);
  return diag.warnings();
}

json warnDoc(const json& channel) {
  json d{{"version", 2}, {"frames", {{"start", 1}, {"end", 24}}}};
  d["channels"] = json::array({channel});
  return d;
}

TEST(Motion, Warnings) {
  const json curve = {{"degree", 1}, {"values", {0, 0.5}}};
  // A key beyond the output frames.
  json c{{"target", "Tx(w)"},
         {"name", "sway"},
         {"keys", {{{"frame", 1}, {"curve", curve}}, {{"frame", 30}, {"curve", curve}}}}};
  EXPECT_EQ(warningsOf(warnDoc(c)),
            std::vector<std::string>{"channel Tx(w) (\"sway\"): the key at frame 30 lies outside "
                                     "the output frames 1-24, which never reach it"});
  c["keys"].push_back({{"frame", 40.5}, {"curve", curve}});
  EXPECT_EQ(warningsOf(warnDoc(c)),
            std::vector<std::string>{"channel Tx(w) (\"sway\"): the key at frame 30 (and 1 more) "
                                     "lies outside the output frames 1-24, which never reach it"});
  // Radians under degrees.
  json r{{"target", "Rz(w)"},
         {"keys", {{{"frame", 1}, {"curve", {{"degree", 1}, {"values", {0, 3.1416, 1.5708}}}}}}}};
  EXPECT_EQ(warningsOf(warnDoc(r)),
            std::vector<std::string>{
                "channel Rz(w): its values look like radians (3.1416 is a multiple of pi/8) but "
                "angle_unit is degrees; write degrees or set \"angle_unit\": \"radians\""});
  json rd = warnDoc(r);
  rd["angle_unit"] = "radians";
  EXPECT_TRUE(warningsOf(rd).empty());
  r["keys"][0]["curve"]["values"] = {0, 45, 90};  // degrees, some of them multiples of π/8? no
  EXPECT_TRUE(warningsOf(warnDoc(r)).empty());
  r["keys"][0]["curve"]["values"] = {0, 3.1416, 2.0};  // not all multiples
  EXPECT_TRUE(warningsOf(warnDoc(r)).empty());
  // Channels that can have no effect.
  json t{{"target", "Ty(u)"}, {"amplitude", 0}, {"keys", {{{"frame", 1}, {"curve", curve}}}}};
  EXPECT_EQ(warningsOf(warnDoc(t)),
            std::vector<std::string>{"channel Ty(u): can have no effect (its amplitude is 0)"});
  json z{{"target", "Rx(v)"},
         {"keys", {{{"frame", 1}, {"curve", {{"degree", 1}, {"values", {0, 0}}}}}}}};
  EXPECT_EQ(warningsOf(warnDoc(z)),
            std::vector<std::string>{"channel Rx(v): can have no effect (every key curve is 0)"});
  json s{{"target", "Sz(w)"},
         {"keys", {{{"frame", 1}, {"curve", {{"degree", 1}, {"values", {1, 1}}}}}}}};
  EXPECT_EQ(warningsOf(warnDoc(s)),
            std::vector<std::string>{"channel Sz(w): can have no effect (every key curve is 1)"});
  s["keys"][0]["curve"]["values"] = {1, 2};
  s["time_curve"] = {{"degree", 1}, {"values", {0, 0}}};
  EXPECT_EQ(warningsOf(warnDoc(s)),
            std::vector<std::string>{
                "channel Sz(w): can have no effect (its time curve is 0 throughout)"});
  // In version 1 a zero time curve collapses an S channel: an effect, not none.
  json v1 = warnDoc(s);
  v1["version"] = 1;
  EXPECT_TRUE(warningsOf(v1).empty());
  // A deformer's name leads.
  json named{{"version", 2}, {"frames", {{"start", 1}, {"end", 24}}}};
  named["deformers"] = {{{"name", "arm"}, {"channels", json::array({t})}}};
  EXPECT_EQ(warningsOf(named), std::vector<std::string>{"deformer \"arm\": channel Ty(u): can have "
                                                        "no effect (its amplitude is 0)"});
}

}  // namespace
}  // namespace fcd
