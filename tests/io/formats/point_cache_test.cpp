// PC2 and MDD read back by byte-level readers written here from the format descriptions (the
// Blender interop test reads them with Blender's Mesh Cache modifier).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "io/byte_order.h"
#include "io/format_test_util.h"
#include "io/formats/mdd/mdd.h"
#include "io/formats/pc2/pc2.h"

namespace fcd::test {
namespace {

struct PointCache {
  int points = 0, frames = 0;
  float start = 0, rate = 0;  // PC2
  std::vector<float> times;   // MDD
  std::vector<std::vector<Vec3>> positions;
};

std::vector<Vec3> readPoints(const std::string& b, size_t at, int points, bool big) {
  std::vector<Vec3> out;
  for (int i = 0; i < points; ++i, at += 12)
    out.push_back({readF32(&b[at], big), readF32(&b[at + 4], big), readF32(&b[at + 8], big)});
  return out;
}

PointCache readPc2(const std::string& b) {
  PointCache c;
  EXPECT_EQ(b.substr(0, 12), std::string("POINTCACHE2\0", 12));
  EXPECT_EQ(readU32(&b[12]), 1u);
  c.points = static_cast<int>(readU32(&b[16]));
  c.start = readF32(&b[20]);
  c.rate = readF32(&b[24]);
  c.frames = static_cast<int>(readU32(&b[28]));
  EXPECT_EQ(b.size(), 32 + 12ull * c.points * c.frames);
  for (int f = 0; f < c.frames; ++f)
    c.positions.push_back(readPoints(b, 32 + 12ull * c.points * f, c.points, false));
  return c;
}

PointCache readMdd(const std::string& b) {
  PointCache c;
  c.frames = static_cast<int>(readU32(&b[0], true));
  c.points = static_cast<int>(readU32(&b[4], true));
  EXPECT_EQ(b.size(), 8 + 4ull * c.frames + 12ull * c.points * c.frames);
  for (int f = 0; f < c.frames; ++f) c.times.push_back(readF32(&b[8 + 4 * f], true));
  const size_t data = 8 + 4ull * c.frames;
  for (int f = 0; f < c.frames; ++f)
    c.positions.push_back(readPoints(b, data + 12ull * c.points * f, c.points, true));
  return c;
}

// |cached| is |exact| rounded to float32; the OBJ text carries 9 decimals.
void expectFloatOf(const std::vector<Vec3>& cached, const std::vector<Vec3>& exact, int frame) {
  ASSERT_EQ(cached.size(), exact.size());
  for (size_t i = 0; i < exact.size(); ++i)
    for (int k = 0; k < 3; ++k)
      ASSERT_NEAR(cached[i][k], exact[i][k], std::ldexp(std::fabs(exact[i][k]), -24) + 0.5e-9)
          << "frame " << frame << " vertex " << i;
}

class PointCacheRun : public ::testing::Test {
 protected:
  void run(const std::string& format, const std::string& frames) {
    std::vector<std::string> args{"deform",
                                  testdata("anim/taper_twist.json"),
                                  testdata("meshes/test_sphere.obj"),
                                  "-o",
                                  dir_.str(),
                                  "--format",
                                  format,
                                  "--frames",
                                  frames};
    if (format == "obj") args.insert(args.end(), {"--precision", "9"});  // the reference
    const CliResult r = runCli(args);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  std::vector<Vec3> objFrame(int f) {
    char name[64];
    std::snprintf(name, sizeof name, "test_sphere.%04d.obj", f);
    return objPositions(dir_ / name);
  }
  ScratchDir dir_{"cache"};
};

TEST_F(PointCacheRun, Pc2ForFrames1To48AgreesWithTheObjSequenceAtEveryFrame) {
  run("pc2", "1-48");
  run("obj", "1-48");
  const PointCache c = readPc2(readText(dir_ / "test_sphere.pc2"));
  EXPECT_EQ(c.points, 114);
  EXPECT_EQ(c.frames, 48);
  EXPECT_EQ(c.start, 1.0f);
  EXPECT_EQ(c.rate, 1.0f);
  for (int f = 1; f <= 48; ++f)
    expectFloatOf(c.positions[static_cast<size_t>(f - 1)], objFrame(f), f);
  // The frames really move: frame 48 is not frame 1.
  EXPECT_GT(std::fabs(c.positions[47][0].x - c.positions[0][0].x) +
                std::fabs(c.positions[47][0].y - c.positions[0][0].y),
            0.1);
}

TEST_F(PointCacheRun, MddForFrames1To48AgreesWithTheObjSequenceAtEveryFrame) {
  run("mdd", "1-48");
  run("obj", "1-48");
  const PointCache c = readMdd(readText(dir_ / "test_sphere.mdd"));
  EXPECT_EQ(c.points, 114);
  ASSERT_EQ(c.frames, 48);
  for (int f = 1; f <= 48; ++f) {
    EXPECT_FLOAT_EQ(c.times[static_cast<size_t>(f - 1)], static_cast<float>(f / 24.0));
    expectFloatOf(c.positions[static_cast<size_t>(f - 1)], objFrame(f), f);
  }
}

TEST_F(PointCacheRun, EveryKthFrameSetsTheSampleRateAndTimes) {
  run("pc2", "2-46x4");
  run("mdd", "2-46x4");
  run("obj", "2-46x4");
  const PointCache pc2 = readPc2(readText(dir_ / "test_sphere.pc2"));
  const PointCache mdd = readMdd(readText(dir_ / "test_sphere.mdd"));
  EXPECT_EQ(pc2.frames, 12);
  EXPECT_EQ(pc2.start, 2.0f);
  EXPECT_EQ(pc2.rate, 4.0f);
  ASSERT_EQ(mdd.frames, 12);
  for (int k = 0; k < 12; ++k) {
    const int f = 2 + 4 * k;
    EXPECT_FLOAT_EQ(mdd.times[static_cast<size_t>(k)], static_cast<float>(f / 24.0));
    expectFloatOf(pc2.positions[static_cast<size_t>(k)], objFrame(f), f);
    expectFloatOf(mdd.positions[static_cast<size_t>(k)], objFrame(f), f);
  }
}

// Each frame has its own place, header + k * frameBytes, whatever order frames are encoded in
// (what chunked runs rely on): a file assembled that way reads back frame by frame.
TEST(PointCacheEncoder, FramesHaveFixedPlacesInAnyOrder) {
  const Mesh mesh = loadTestMesh("cube.obj");
  const SequenceInfo info{10, 16, 2, 24};  // frames 10, 12, 14, 16
  for (const char* format : {"pc2", "mdd"}) {
    auto encoder = builtinFormats().byName(format)->fixed_frame_encoder(mesh, {});
    const std::string header = encoder->header(info);
    const std::size_t each = encoder->frameBytes();
    EXPECT_EQ(each, mesh.positions.size() * 12);
    std::string file = header + std::string(4 * each, '\0');
    std::string bytes;
    for (int f : {14, 10, 16, 12}) {
      const std::vector<Vec3> p = movedPositions(mesh, f);
      encoder->encode({static_cast<double>(f), f / 24.0, p, {}}, bytes);
      ASSERT_EQ(bytes.size(), each);
      file.replace(header.size() + info.indexOf(f) * each, each, bytes);
    }
    const PointCache c = std::string(format) == "pc2" ? readPc2(file) : readMdd(file);
    ASSERT_EQ(c.frames, 4) << format;
    for (int k = 0; k < 4; ++k)
      expectFloatOf(c.positions[static_cast<size_t>(k)], movedPositions(mesh, 10 + 2 * k),
                    10 + 2 * k);
  }
}

}  // namespace
}  // namespace fcd::test
