// The limits of docs/robustness.md: each refused with exit 65 and a message naming the place,
// before any output is written.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>

#include "anim/animation.h"
#include "anim/frame_spec.h"
#include "core/error.h"
#include "io/mesh_limits.h"
#include "job/output_checks.h"
#include "support/golden.h"

namespace fcd {
namespace {

using test::runCli;
using test::ScratchDir;
using test::testdata;

std::string curveOf(size_t count, bool points) {
  std::string list;
  for (size_t i = 0; i < count; ++i) {
    if (i) list += ",";
    list += points ? "[" + std::to_string(i) + ",1]" : "1";
  }
  return std::string("{\"degree\":1,\"") + (points ? "points" : "values") + "\":[" + list + "]}";
}

std::string withChannel(const std::string& keys) {
  return R"j({"version":1,"frames":{"start":1,"end":2},"channels":[{"target":"Sx(u)","keys":[)j" +
         keys + "]}]}";
}

std::string errorFor(const std::string& text) {
  try {
    parseAnimation(text, "a.json");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
    return e.what();
  }
  return "";
}

TEST(Limits, ControlPointsPerCurve) {
  const auto key = [](const std::string& curve) {
    return R"j({"frame":1,"curve":)j" + curve + "}";
  };
  EXPECT_EQ(errorFor(withChannel(key(curveOf(kMaxControlPoints, false)))), "");
  EXPECT_EQ(errorFor(withChannel(key(curveOf(kMaxControlPoints + 1, false)))),
            "a.json: /channels/0/keys/0/curve/values: 4097 entries exceed the limit of 4096");
  EXPECT_EQ(errorFor(withChannel(key(curveOf(kMaxControlPoints, true)))), "");
  EXPECT_EQ(errorFor(withChannel(key(curveOf(kMaxControlPoints + 1, true)))),
            "a.json: /channels/0/keys/0/curve/points: 4097 points exceed the limit of 4096");
}

TEST(Limits, KeysPerChannel) {
  std::string keys;
  for (size_t i = 0; i <= kMaxKeysPerChannel; ++i)
    keys += (i ? "," : "") + std::string(R"j({"frame":)j") + std::to_string(i) +
            R"j(,"curve":{"degree":1,"values":[1,1]}})j";
  EXPECT_EQ(errorFor(withChannel(keys)),
            "a.json: /channels/0/keys: 100001 keys exceed the limit of 100000");
}

TEST(Limits, FramesPerRunInTheDescription) {
  const std::string head = R"j({"version":1,"channels":[],"frames":)j";
  EXPECT_EQ(errorFor(head + R"j({"start":1,"end":1000000}})j"), "");
  EXPECT_EQ(errorFor(head + R"j({"start":1,"end":1000001}})j"),
            "a.json: /frames: 1000001 frames exceed the limit of 1000000");
  EXPECT_EQ(errorFor(head + R"j({"start":1,"end":3000000,"step":3}})j"), "");
  EXPECT_EQ(errorFor(head + R"j({"start":-1000000000000,"end":1}})j"),
            "a.json: /frames/start: value -1000000000000 is outside -1073741824..1073741824");
  EXPECT_EQ(errorFor(head + R"j({"start":1,"end":18446744073709551615}})j"),
            "a.json: /frames/end: value 4611686018427387904 is outside -1073741824..1073741824");
  EXPECT_NE(errorFor(head + R"j({"start":1,"end":1e12}})j").find("/frames/end"), std::string::npos);
}

TEST(Limits, FramesPerRunOnTheCommandLine) {
  EXPECT_EQ(parseFrameSpec("1-1000000").end, 1000000);
  try {
    parseFrameSpec("1-1000001");
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
    EXPECT_STREQ(e.what(),
                 "--frames 1-1000001: 1000001 frames exceed the limit of 1000000 per run");
  }
  const ScratchDir out("limits");
  const auto r = runCli({"deform", testdata("anim/twist.json"), testdata("meshes/cube.obj"), "-o",
                         out.str(), "--frames", "-1000000000000-1"});
  EXPECT_EQ(r.code, 65) << r.err;
  EXPECT_NE(r.err.find("--frames -1000000000000-1: frame numbers must lie within"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(test::listDir(out.path()).empty());
  // The library call is checked too, whatever the caller passes.
  EXPECT_THROW(checkFrameCount({1, 2000000, 1}), Error);
  EXPECT_THROW(checkFrameCount({5, 1, 1}), Error);
  EXPECT_NO_THROW(checkFrameCount({1, 1000000, 1}));
}

TEST(Limits, NumbersBeyondDoubleAndBeyondTheMagnitudeLimit) {
  const auto values = [](const std::string& v) {
    return withChannel(R"j({"frame":1,"curve":{"degree":1,"values":[1,)j" + v + "]}}");
  };
  EXPECT_EQ(errorFor(values("1e400")),
            "a.json:1:124: invalid JSON: number overflow parsing '1e400'");
  EXPECT_EQ(errorFor(values("-1e400")),
            "a.json:1:124: invalid JSON: number overflow parsing '-1e400'");
  EXPECT_EQ(errorFor(values("1e15")), "");
  EXPECT_EQ(errorFor(values("-1.5e15")),
            "a.json: /channels/0/keys/0/curve/values/1: number -1.5e+15 is too large (the limit "
            "is 1e15 in magnitude)");
  EXPECT_EQ(errorFor(values("1e-400")), "");  // underflows to 0: harmless
  EXPECT_NE(errorFor(values("NaN")).find("invalid JSON"), std::string::npos);
  EXPECT_NE(errorFor(values("Infinity")).find("invalid JSON"), std::string::npos);
  const std::string frame = withChannel(R"j({"frame":2e15,"curve":{"degree":1,"values":[1,1]}})j");
  EXPECT_EQ(errorFor(frame),
            "a.json: /channels/0/keys/0/frame: number 2e+15 is too large (the limit is 1e15 in "
            "magnitude)");
}

TEST(Limits, DegenerateCurvesAreRefused) {
  const auto curve = [](const std::string& c) {
    return withChannel(R"j({"frame":1,"curve":)j" + c + "}");
  };
  EXPECT_NE(errorFor(curve(R"j({"degree":1000000,"values":[0,1]})j")).find("/curve/degree"),
            std::string::npos);
  EXPECT_EQ(errorFor(curve(R"j({"degree":1,"values":[1,1,1],"knots":[0,0,1e-10,1,1]})j")),
            "a.json: /channels/0/keys/0/curve/knots: knots 0 and 1e-10 are too close (a span "
            "narrower than 1e-9 of the knot range)");
  EXPECT_EQ(errorFor(curve(R"j({"degree":1,"values":[1,1,1],"knots":[0,0,0.5,1,1]})j")), "");
  EXPECT_EQ(
      errorFor(
          curve(R"j({"degree":1,"points":[[0,1],[1,1]],"knots":[5,5,5.000000001,5.000000001]})j")),
      "a.json: /channels/0/keys/0/curve/knots: knot vector spans too little for its magnitude");
  EXPECT_EQ(errorFor(curve(R"j({"degree":1,"points":[[0,1],[1,1]],"knots":[3,3,7,7]})j")), "");
  EXPECT_EQ(errorFor(curve(R"j({"degree":1,"values":[1,2],"weights":[1,1e13]})j")),
            "a.json: /channels/0/keys/0/curve/weights/1: weights must be positive numbers from "
            "1e-12 to 1e12");
  EXPECT_EQ(errorFor(curve(R"j({"degree":1,"values":[1,2],"weights":[1e-12,1e12]})j")), "");
}

// A file is held in memory while it is read: one beyond the budget is refused before a byte
// is read. Sparse files cost no disk.
TEST(Limits, FilesTooLargeForMemoryAreRefusedUnread) {
  const ScratchDir dir("limits");
  const std::string big = dir / "big.obj";
  const int fd = ::open(big.c_str(), O_WRONLY | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::ftruncate(fd, static_cast<off_t>(memoryBudgetBytes() / 8 + 1)), 0);
  ::close(fd);
  const auto r = runCli({"deform", testdata("anim/twist.json"), big, "-o", dir.str()});
  EXPECT_EQ(r.code, 65);
  EXPECT_NE(r.err.find(big + ": file is too large"), std::string::npos) << r.err;

  const std::string json = dir / "big.json";
  std::ofstream(json) << "{}";
  ASSERT_EQ(::truncate(json.c_str(), (64 << 20) + 1), 0);
  const auto v = runCli({"validate", json});
  EXPECT_EQ(v.code, 65);
  EXPECT_NE(v.err.find(json + ": file is too large"), std::string::npos) << v.err;
}

TEST(Limits, MeshCountsAgainstFileSizeAndMemory) {
  EXPECT_GT(memoryBudgetBytes(), std::uint64_t{1} << 26);
  EXPECT_NO_THROW(checkMemory(memoryBudgetBytes(), "x", "m.ply"));
  try {
    checkMemory(memoryBudgetBytes() + 1, "reading this mesh", "m.ply");
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
    EXPECT_EQ(std::string(e.what()).rfind("m.ply: reading this mesh needs about ", 0), 0u);
  }
  // A header claiming 10^9 vertices of 12 bytes in a 1 kB file.
  EXPECT_THROW(checkElementCount(1000000000, 12, 1000, "vertices", "m.ply"), Error);
  EXPECT_NO_THROW(checkElementCount(83, 12, 1000, "vertices", "m.ply"));
  EXPECT_THROW(checkElementCount(kMaxMeshElements + 1, 0, 0, "faces", "m.off"), Error);
}

TEST(Limits, NonFiniteFramesAreNeverWritten) {
  const std::vector<Vec3> ok = {{1, 2, 3}}, bad = {{1, NAN, 3}}, inf = {{INFINITY, 0, 0}};
  EXPECT_NO_THROW(checkFrameFinite(7, ok, ok));
  EXPECT_THROW(checkFrameFinite(7, bad, ok), Error);
  EXPECT_THROW(checkFrameFinite(7, ok, inf), Error);
}

}  // namespace
}  // namespace fcd
