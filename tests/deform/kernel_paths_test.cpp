// Every kernel path (scalar, SSE2, AVX2 where the CPU has it) gives the very doubles of the
// reference Deformer::deformPoint on every kind of description, with and without Jacobians,
// key tables and threads; and the lane-wise sinCos equals the scalar one bit for bit.
#include "deform/kernel_simd.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/trig.h"
#include "deform/deformer.h"
#include "io/format.h"
#include "io/mesh_input.h"
#include "support/golden.h"

namespace fcd {
namespace {

bool cpuInfoSaysAvx2() {
  std::ifstream in("/proc/cpuinfo");
  std::string word;
  while (in >> word)
    if (word == "avx2") return true;
  return false;
}

std::vector<KernelPath> vectorPaths() {
  std::vector<KernelPath> paths;
  for (KernelPath p : {KernelPath::sse2, KernelPath::avx2})
    if (kernelAvailable(p)) paths.push_back(p);
  return paths;
}

std::vector<KernelPath> allPaths() {
  std::vector<KernelPath> paths = {KernelPath::scalar};
  for (KernelPath p : vectorPaths()) paths.push_back(p);
  return paths;
}

bool sameBits(const void* a, const void* b, size_t n) {
  return n == 0 || std::memcmp(a, b, n) == 0;  // an empty vector's data() may be null
}

TEST(KernelPaths, TheCpusVectorUnitsAreUsed) {
#if defined(__x86_64__)
  EXPECT_TRUE(kernelAvailable(KernelPath::sse2));
  if (!cpuInfoSaysAvx2()) GTEST_SKIP() << "this CPU has no AVX2";
  EXPECT_TRUE(kernelAvailable(KernelPath::avx2));
  EXPECT_EQ(resolveKernel(KernelPath::automatic), KernelPath::avx2);
#else
  GTEST_SKIP() << "not x86-64";
#endif
}

TEST(KernelPaths, NamesParseAndUnavailablePathsThrow) {
  for (KernelPath p :
       {KernelPath::automatic, KernelPath::scalar, KernelPath::sse2, KernelPath::avx2})
    EXPECT_EQ(parseKernelName(kernelName(p)), p);
  EXPECT_THROW(parseKernelName("avx512"), Error);
  EXPECT_NE(resolveKernel(KernelPath::automatic), KernelPath::automatic);
  for (KernelPath p : {KernelPath::sse2, KernelPath::avx2})
    if (!kernelAvailable(p)) {
      EXPECT_THROW(resolveKernel(p), Error);
    }
}

// Angles where a lane could go wrong: zeros, tiny and subnormal values, quadrant boundaries
// (k·π/2 and its neighbours), the end of the reduced range and beyond, NaN and infinities.
std::vector<double> hardAngles() {
  std::vector<double> x = {0.0,
                           -0.0,
                           std::numeric_limits<double>::denorm_min(),
                           -std::numeric_limits<double>::denorm_min(),
                           1e-300,
                           -1e-300,
                           1e-9,
                           trig::kMaxReduced,
                           -trig::kMaxReduced,
                           std::nextafter(trig::kMaxReduced, 1e9),
                           std::nextafter(-trig::kMaxReduced, -1e9),
                           1e6,
                           -3e7,
                           1e300,
                           -1e300,
                           std::numeric_limits<double>::quiet_NaN(),
                           -std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::max()};
  const double half_pi = 1.5707963267948966;
  for (int k = -40; k <= 40; ++k) {
    double b = k * half_pi;
    for (int u = 0; u < 4; ++u) b = std::nextafter(b, -1e9);
    for (int u = 0; u < 9; ++u, b = std::nextafter(b, 1e9)) x.push_back(b);
    x.push_back(k * half_pi * 0.5);  // octant boundaries: |r| = π/4
  }
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> near(-30.0, 30.0), far(-823549.0, 823549.0);
  for (int i = 0; i < 2000; ++i) x.push_back(near(rng));
  for (int i = 0; i < 2000; ++i) x.push_back(far(rng));
  return x;
}

TEST(KernelPaths, LaneSinCosEqualsScalarBitForBit) {
  const std::vector<double> base = hardAngles();
  for (KernelPath path : vectorPaths()) {
    SCOPED_TRACE(kernelName(path));
    const LaneSinCos lanes = laneSinCos(path);
    ASSERT_NE(lanes, nullptr);
    // Every special angle in every lane of each of the three vectors computed side by side,
    // and the odd tail.
    for (size_t shift = 0; shift < 12; ++shift) {
      std::vector<double> x(shift, 0.5);
      x.insert(x.end(), base.begin(), base.end());
      std::vector<double> s(x.size()), c(x.size());
      lanes(x.data(), x.size(), s.data(), c.data());
      for (size_t i = 0; i < x.size(); ++i) {
        const SinCos ref = sinCos(x[i]);
        ASSERT_TRUE(sameBits(&s[i], &ref.sin, sizeof(double)))
            << "sin(" << x[i] << ") lane " << i % 4 << ": " << s[i] << " vs " << ref.sin;
        ASSERT_TRUE(sameBits(&c[i], &ref.cos, sizeof(double)))
            << "cos(" << x[i] << ") lane " << i % 4 << ": " << c[i] << " vs " << ref.cos;
      }
    }
  }
}

// The reduction alone, without the scalar fallback, as a lane would compute it if the fallback
// were skipped: written out here from trig.h's formula.
double reducedSinWithoutFallback(double x) {
  using namespace trig;
  const double k = (x * kTwoOverPi + kRound) - kRound;
  const double r = ((x - k * kP1) - k * kP2) - k * kP3;
  return r - r * r * r / 6;  // enough to show it is not sin(x)
}

// The comparison above would catch a lane that skipped the fallback: there the reduced value
// is not sin(x) at all, while every path returns the C library's finite value.
TEST(KernelPaths, ASkippedFallbackWouldBeCaught) {
  const double x[4] = {1e300, -3e7, 1e300, 0.25};
  for (int i = 0; i < 2; ++i) {
    const double wrong = reducedSinWithoutFallback(x[i]);
    EXPECT_FALSE(std::isfinite(wrong) && std::fabs(wrong - std::sin(x[i])) < 1e-3) << x[i];
  }
  for (KernelPath path : vectorPaths()) {
    SCOPED_TRACE(kernelName(path));
    double s[4], c[4];
    laneSinCos(path)(x, 4, s, c);
    for (int i = 0; i < 4; ++i) {
      const double ref_s = i < 3 ? std::sin(x[i]) : sinCos(x[i]).sin;
      EXPECT_TRUE(sameBits(&s[i], &ref_s, sizeof(double))) << x[i];
      EXPECT_TRUE(std::isfinite(c[i]));
    }
  }
}

Mesh spot() {
  Diagnostics diag;
  return loadMesh(test::testdata("meshes/spot.obj"), "", builtinFormats(), diag);
}

// fcd_bench's light description: Sx(w), Sy(w) linear from 1 to 2, Rz(w) from 0 to 180°.
const char* kLight = R"json({
  "version": 1, "frames": {"start": 1, "end": 48}, "pivot": [0.1, -0.2, 0],
  "channels": [
    {"target": "Sx(w)", "keys": [{"frame": 1, "curve": {"degree": 1, "values": [1, 1]}},
                                 {"frame": 48, "curve": {"degree": 1, "values": [1, 2]}}]},
    {"target": "Sy(w)", "keys": [{"frame": 1, "curve": {"degree": 1, "values": [1, 1]}},
                                 {"frame": 48, "curve": {"degree": 1, "values": [1, 2]}}]},
    {"target": "Rz(w)", "keys": [{"frame": 1, "curve": {"degree": 1, "values": [0, 0]}},
                                 {"frame": 48, "curve": {"degree": 1, "values": [0, 180]}}]}
  ]
})json";

// Rotations about all three axes in a non-default order, with translations and scales.
const char* kThreeAxes = R"json({
  "version": 1, "frames": {"start": 1, "end": 20}, "angle_unit": "radians",
  "rotation_order": "zxy", "pivot": [0.3, 0.6, 0.1],
  "channels": [
    {"target": "Tx(w)", "keys": [{"frame": 1, "curve": {"values": [0, 0.5, -0.2, 0.1]}},
                                 {"frame": 20, "curve": {"values": [0, -0.5, 0.2, 0.3]}}]},
    {"target": "Sy(u)", "keys": [{"frame": 1, "curve": {"values": [1, 1.5, 0.5, 1]}}]},
    {"target": "Rx(v)", "keys": [{"frame": 1, "curve": {"values": [0, 1, -0.5, 0.2]}},
                                 {"frame": 12, "curve": {"values": [0.3, -0.2, 0.9, 0.1]}}]},
    {"target": "Rz(w)", "keys": [{"frame": 3, "curve": {"degree": 1, "values": [0, 2]}},
                                 {"frame": 17, "curve": {"degree": 1, "values": [1, -1]}}]},
    {"target": "Ry(u)", "keys": [{"frame": 1, "curve": {"degree": 1, "values": [0.2, -0.3]}}]}
  ]
})json";

// One turning axis applied first (step 0 of zyx) with all three kinds of factor: the vector
// kernel's two matrix products.
const char* kFirstStepTurns = R"json({
  "version": 1, "frames": {"start": 1, "end": 20}, "rotation_order": "zyx",
  "channels": [
    {"target": "Rz(v)", "keys": [{"frame": 1, "curve": {"values": [0, 90, -45, 30]}},
                                 {"frame": 20, "curve": {"values": [400, -200, 100, 0]}}]},
    {"target": "Tz(u)", "keys": [{"frame": 1, "curve": {"values": [0, 0.2, -0.1, 0.3]}}]},
    {"target": "Sx(v)", "keys": [{"frame": 1, "curve": {"values": [1, 0.5, 2, 1]}},
                                 {"frame": 20, "curve": {"values": [0.7, 1.5, 1.1, 0.9]}}]}
  ]
})json";

// Ry in the default order xyz: the turning step is the middle one.
const char* kMiddleStepTurns = R"json({
  "version": 1, "frames": {"start": 1, "end": 20}, "pivot": [0, 0.5, 0],
  "channels": [
    {"target": "Ry(u)", "keys": [{"frame": 1, "curve": {"values": [-60, 30, 90, 0]}},
                                 {"frame": 20, "curve": {"values": [45, -90, 10, 270]}}]},
    {"target": "Tx(v)", "keys": [{"frame": 1, "curve": {"values": [0, 0.1, -0.2, 0.05]}}]}
  ]
})json";

// Version 2 S channels with amplitude and time curves (a bias on the blend) and smooth keys
// (four terms) without an offset, so that they are read from key tables.
const char* kSmoothBias = R"json({
  "version": 2, "frames": {"start": 1, "end": 30},
  "channels": [
    {"target": "Sx(w)", "amplitude": 0.6, "time_curve": {"values": [0, 1, 0.4, 1]},
     "keys": [{"frame": 1, "curve": {"values": [1, 1.4, 0.8, 1.2]}},
              {"frame": 30, "curve": {"values": [0.5, 1.1, 1.6, 1]}}]},
    {"target": "Ty(w)", "interpolation": "smooth",
     "keys": [{"frame": 1, "curve": {"values": [0, 0.2, -0.1, 0]}},
              {"frame": 8, "curve": {"values": [0.1, -0.2, 0.3, 0.1]}},
              {"frame": 16, "curve": {"values": [0, 0.3, 0.1, -0.2]}},
              {"frame": 22, "curve": {"values": [0.2, 0, -0.3, 0.1]}},
              {"frame": 30, "curve": {"values": [0, 0.1, 0.2, 0.3]}}]},
    {"target": "Rx(w)", "interpolation": "smooth",
     "keys": [{"frame": 1, "curve": {"values": [0, 30, -20, 10]}},
              {"frame": 10, "curve": {"values": [10, -40, 60, 0]}},
              {"frame": 20, "curve": {"values": [-30, 20, 0, 45]}},
              {"frame": 30, "curve": {"values": [0, 0, 90, -90]}}]}
  ]
})json";

// Which frames the vector kernel takes: none (several turning axes, a lattice, a travelling
// channel), those read from key tables, or all (the first deformer has no factor channels).
enum class Cover { none, tables, always };

struct Case {
  const char* name;
  Animation anim;
  Cover cover;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  out.push_back({"light", parseAnimation(kLight, "light"), Cover::tables});
  out.push_back({"three axes", parseAnimation(kThreeAxes, "three axes"), Cover::none});
  out.push_back(
      {"first step turns", parseAnimation(kFirstStepTurns, "first step turns"), Cover::tables});
  out.push_back(
      {"middle step turns", parseAnimation(kMiddleStepTurns, "middle step turns"), Cover::tables});
  out.push_back(
      {"smooth keys and bias", parseAnimation(kSmoothBias, "smooth keys and bias"), Cover::tables});
  const std::pair<const char*, Cover> files[] = {{"taper.json", Cover::tables},
                                                 {"twist.json", Cover::tables},
                                                 {"taper_twist.json", Cover::tables},
                                                 {"wave.json", Cover::tables},
                                                 {"weighted_knots.json", Cover::tables},
                                                 {"v2_smooth_keys.json", Cover::none},  // offset
                                                 {"v2_bend.json", Cover::always},
                                                 {"v2_masked_taper.json", Cover::tables},
                                                 {"v2_oriented_twist.json", Cover::tables},
                                                 {"v2_stack.json", Cover::always},
                                                 {"hopping_spoon_lattice.json", Cover::none}};
  for (const auto& [file, cover] : files)
    out.push_back({file, loadAnimation(test::testdata(std::string("anim/") + file)), cover});
  return out;
}

// For every path, thread count, Jacobians or not and key tables or not: evaluate() equals
// deformPoint at every vertex, bit for bit.
TEST(KernelPaths, EveryPathEqualsDeformPointOnEveryKindOfDescription) {
  const Mesh mesh = spot();
  const size_t n = mesh.positions.size();
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    Diagnostics diag;
    const Deformer reference(c.anim, mesh.positions, {.jacobians = true, .table_budget = 0}, diag);
    const double first = c.anim.frames.start, last = c.anim.frames.end;
    for (double frame : {first, first + 1.5, 0.5 * (first + last) + 0.25, last - 1, last + 3}) {
      SCOPED_TRACE("frame " + std::to_string(frame));
      std::vector<Vec3> ref(n);
      std::vector<Mat3> ref_j(n);
      size_t moved = 0;
      for (size_t i = 0; i < n; ++i) {
        ref[i] = reference.deformPoint(frame, mesh.positions[i], &ref_j[i]);
        if (!(ref[i] == mesh.positions[i])) ++moved;
      }
      if (frame > first + 1 && frame < last) {
        EXPECT_GT(moved, n / 4) << "the description deforms too little";
      }
      for (KernelPath path : allPaths()) {
        for (int threads : {1, 2}) {
          for (bool jacobians : {false, true}) {
            for (size_t budget : {size_t{256} << 20, size_t{0}}) {
              SCOPED_TRACE(std::string(kernelName(path)) + " threads " + std::to_string(threads) +
                           (jacobians ? " jacobians" : "") + (budget ? " tables" : " no tables"));
              const Deformer d(c.anim, mesh.positions,
                               {.jacobians = jacobians,
                                .table_budget = budget,
                                .threads = threads,
                                .kernel = path},
                               diag);
              ASSERT_EQ(d.kernel(), path);
              const bool vector =
                  path != KernelPath::scalar &&
                  (c.cover == Cover::always || (c.cover == Cover::tables && budget));
              EXPECT_EQ(d.vectorised(frame), vector);
              std::vector<Vec3> pos(n);
              std::vector<Mat3> jac(jacobians ? n : 0);
              d.evaluate(frame, pos, jac);
              for (size_t i = 0; i < n; ++i) {
                ASSERT_TRUE(sameBits(&pos[i], &ref[i], sizeof(Vec3)))
                    << "vertex " << i << ": " << pos[i].x << " vs " << ref[i].x;
                if (jacobians) {
                  ASSERT_TRUE(sameBits(&jac[i], &ref_j[i], sizeof(Mat3))) << i;
                }
              }
              if (jacobians) {  // positions alone from a deformer that could give Jacobians
                std::vector<Vec3> alone(n);
                d.evaluate(frame, alone, {});
                ASSERT_TRUE(sameBits(alone.data(), ref.data(), n * sizeof(Vec3)));
              }
              // A range that starts and ends off the lane boundaries: the scalar tail.
              if (c.anim.deformers.size() == 1) {
                const size_t b = n / 3 + 1, e = n - 2;
                std::vector<Vec3> part(e - b);
                d.evaluateRange(frame, b, e, part, {});
                ASSERT_TRUE(sameBits(part.data(), ref.data() + b, part.size() * sizeof(Vec3)));
              }
            }
          }
        }
      }
    }
  }
}

// The kernel runs three groups of lanes side by side, then single groups, then the scalar loop
// takes what is left: ranges of every length up to several steps, from starts off and on the
// lane boundaries, reach every mix of the three and must equal deformPoint.
TEST(KernelPaths, RangesOfEveryLengthEqualDeformPoint) {
  const Mesh mesh = spot();
  const Animation anim = parseAnimation(kLight, "light");
  Diagnostics diag;
  const Deformer reference(anim, mesh.positions, {.table_budget = 0}, diag);
  const double frame = 30.25;
  const size_t longest = 3 * 3 * 8 + 9;  // three steps of the widest loop and a bit
  std::vector<Vec3> ref(longest + 8);
  for (size_t i = 0; i < ref.size(); ++i)
    ref[i] = reference.deformPoint(frame, mesh.positions[i], nullptr);
  for (KernelPath path : vectorPaths()) {
    SCOPED_TRACE(kernelName(path));
    const Deformer d(anim, mesh.positions, {.table_budget = size_t{256} << 20, .kernel = path},
                     diag);
    ASSERT_TRUE(d.vectorised(frame));
    for (size_t b = 0; b < 6; ++b) {
      for (size_t len = 0; len <= longest; ++len) {
        SCOPED_TRACE("begin " + std::to_string(b) + " length " + std::to_string(len));
        std::vector<Vec3> part(len);
        d.evaluateRange(frame, b, b + len, part, {});
        ASSERT_TRUE(sameBits(part.data(), ref.data() + b, len * sizeof(Vec3)));
      }
    }
  }
}

}  // namespace
}  // namespace fcd
