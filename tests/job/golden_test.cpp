// Golden sequences: frames of `fcdeform deform` pinned in testdata/golden/ (compared with a
// tolerance; FCD_REGENERATE_GOLDEN=1 rewrites them), and the golden files themselves checked
// against Barr's taper and twist computed here, so the goldens are justified independently.
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>

#include "support/golden.h"
#include "support/reference.h"

namespace fcd {
namespace {

struct GoldenCase {
  const char* dir;   // under testdata/golden/
  const char* anim;  // under testdata/anim/
  const char* mesh;  // under testdata/meshes/
  bool taper;        // taper_twist.json (else twist.json)
};

const GoldenCase kCases[] = {
    {"taper_twist_cube", "taper_twist.json", "cube", true},
    {"taper_twist_octagon", "taper_twist.json", "octagon", true},
    {"twist_octagon", "twist.json", "octagon", false},
};
const int kFrames[] = {1, 24, 48};

std::string frameName(const std::string& stem, int frame) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s.%04d.obj", stem.c_str(), frame);
  return buf;
}

// Everything but the "v" lines and the frame comment: the file's topology as text.
std::string withoutPositions(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind("v ", 0) != 0) out += line + "\n";
  return out;
}

TEST(Golden, SequencesMatchTheirGoldens) {
  for (const GoldenCase& c : kCases) {
    SCOPED_TRACE(c.dir);
    test::ScratchDir out("golden");
    const auto r =
        test::runCli({"deform", test::testdata(std::string("anim/") + c.anim),
                      test::testdata(std::string("meshes/") + c.mesh + ".obj"), "-o", out.str()});
    ASSERT_EQ(r.code, 0) << r.err;
    for (int f : kFrames) {
      const std::string name = frameName(c.mesh, f);
      const std::string golden = test::testdata(std::string("golden/") + c.dir + "/" + name);
      EXPECT_EQ(test::compareWithGolden(out / name, golden, 1e-6), "");
      EXPECT_EQ(withoutPositions(test::readText(out / name)),
                withoutPositions(test::readText(golden)));
    }
  }
}

// Barr 1984 with the curves of testdata/anim/taper_twist.json and twist.json written out:
// between the keys at frames 1 and 48, with α = (t − 1) / 47,
//   f(w) = (1 − α) · 1 + α · g(w),  g the cubic B-spline of [1, 0.9, 0.7, 0.5, 0.4],
//   θ(w) = α · 180° · w,
//   x' = cx + f (x − cx) cos θ − f (y − cy) sin θ,  y' = cy + f (x − cx) sin θ + f (y − cy) cos θ.
TEST(Golden, GoldensAreBarrsTaperAndTwist) {
  const std::vector<double> g{1.0, 0.9, 0.7, 0.5, 0.4};
  const std::vector<double> knots = test::refUniformKnots(5, 3), ones(5, 1.0);
  for (const GoldenCase& c : kCases) {
    SCOPED_TRACE(c.dir);
    const auto rest = test::objPositions(test::testdata(std::string("meshes/") + c.mesh + ".obj"));
    ASSERT_FALSE(rest.empty());
    Vec3 lo = rest[0], hi = rest[0];
    for (const Vec3& p : rest)
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
    const Vec3 centre = 0.5 * (lo + hi);
    for (int frame : kFrames) {
      const auto golden = test::objPositions(
          test::testdata(std::string("golden/") + c.dir + "/" + frameName(c.mesh, frame)));
      ASSERT_EQ(golden.size(), rest.size()) << "frame " << frame;
      const double alpha = (frame - 1) / 47.0;
      for (size_t i = 0; i < rest.size(); ++i) {
        const Vec3 p = rest[i];
        const double w = (p.z - lo.z) / (hi.z - lo.z);
        const double f =
            c.taper ? (1 - alpha) + alpha * test::refRational(g, ones, 3, knots, w) : 1.0;
        const double th = test::degrees(alpha * 180 * w);
        const double dx = f * (p.x - centre.x), dy = f * (p.y - centre.y);
        EXPECT_NEAR(golden[i].x, centre.x + dx * std::cos(th) - dy * std::sin(th), 1e-6)
            << "frame " << frame << " vertex " << i + 1;
        EXPECT_NEAR(golden[i].y, centre.y + dx * std::sin(th) + dy * std::cos(th), 1e-6)
            << "frame " << frame << " vertex " << i + 1;
        EXPECT_NEAR(golden[i].z, p.z, 1e-6);
      }
    }
  }
}

}  // namespace
}  // namespace fcd
