// Subframe jobs end to end (issue 14): names with three decimals decided by the whole job,
// point-cache headers that Blender's Mesh Cache plays at subframes, manifests, resume, compare.
// Header fields are decoded here from the bytes, not with the program's readers.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "compare/compare.h"
#include "core/error.h"
#include "io/format.h"
#include "job/deform_job.h"
#include "support/golden.h"

namespace fcd {
namespace {

namespace fs = std::filesystem;
using test::listDir;
using test::readText;
using test::ScratchDir;
using test::testdata;

DeformOptions job(const std::string& out, const std::string& frames,
                  const std::string& format = "obj") {
  DeformOptions o;
  o.animation_path = testdata("anim/taper_twist.json");
  o.mesh_path = testdata("meshes/cube.obj");
  o.out_dir = out;
  o.format = format;
  o.frames = FrameSelection::parse(frames);
  o.threads = 2;
  return o;
}

std::vector<double> run(const DeformOptions& o) {
  Diagnostics diag;
  std::vector<double> written;
  runDeform(o, builtinFormats(), diag, [&](const FrameWritten& f) {
    if (!f.skipped) written.push_back(f.frame);
  });
  return written;
}

std::vector<std::string> objNames(const fs::path& dir) {
  std::vector<std::string> out;
  for (const std::string& n : listDir(dir))
    if (n.size() > 4 && n.compare(n.size() - 4, 4, ".obj") == 0) out.push_back(n);
  return out;
}

TEST(SubframeJob, NamesCarryThreeDecimalsWhenAnyFrameIsASubframe) {
  ScratchDir out("sf-names");
  run(job(out.str(), "1-2x0.25"));
  EXPECT_EQ(objNames(out.path()),
            (std::vector<std::string>{"cube.0001.000.obj", "cube.0001.250.obj", "cube.0001.500.obj",
                                      "cube.0001.750.obj", "cube.0002.000.obj"}));
  ScratchDir whole("sf-whole");
  run(job(whole.str(), "1-3"));
  EXPECT_EQ(objNames(whole.path()),
            (std::vector<std::string>{"cube.0001.obj", "cube.0002.obj", "cube.0003.obj"}))
      << "a job of whole frames is named as before subframes";
  ScratchDir mixed("sf-mixed");
  run(job(mixed.str(), "2,1,3.5"));
  EXPECT_EQ(
      objNames(mixed.path()),
      (std::vector<std::string>{"cube.0001.000.obj", "cube.0002.000.obj", "cube.0003.500.obj"}));
}

TEST(SubframeJob, ChunksNameFramesAsTheWholeJobDoes) {
  ScratchDir whole("sf-one"), chunked("sf-chunks");
  run(job(whole.str(), "1-2x0.25,5"));
  for (int i = 1; i <= 3; ++i) {
    DeformOptions o = job(chunked.str(), "1-2x0.25,5");
    o.chunk = Chunk{i, 3};
    run(o);
  }
  // Chunk 3 holds 2 and 5 alone, whole frames, and still names them 0002.000 and 0005.000.
  EXPECT_EQ(objNames(chunked.path()), objNames(whole.path()));
  EXPECT_EQ(objNames(whole.path()).back(), "cube.0005.000.obj");
  for (const std::string& n : objNames(whole.path()))
    EXPECT_EQ(readText(chunked / n), readText(whole / n)) << n;
}

std::int32_t le32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(b[at + i]);
  return static_cast<std::int32_t>(v);
}
std::uint32_t be32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(b[at + i]);
  return v;
}
float asFloat(std::uint32_t v) {
  float f;
  std::memcpy(&f, &v, 4);
  return f;
}

// The OBJ's "v x y z" lines.
std::vector<std::array<double, 3>> objVertices(const std::string& path) {
  std::istringstream in(readText(path));
  std::vector<std::array<double, 3>> out;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("v ", 0) == 0) {
      std::istringstream l(line.substr(2));
      std::array<double, 3> p{};
      l >> p[0] >> p[1] >> p[2];
      out.push_back(p);
    }
  return out;
}

TEST(SubframeJob, Pc2HeaderHasTheFirstFrameAndTheStepAndItsSamplesAreTheSubframes) {
  ScratchDir out("sf-pc2");
  run(job(out.str(), "1-12x0.25", "pc2"));
  run(job(out.str(), "1-12x0.25", "obj"));
  const std::string b = readText(out / "cube.pc2");
  const std::size_t points = objVertices(testdata("meshes/cube.obj")).size();
  ASSERT_EQ(b.size(), 32 + 45 * points * 12);
  EXPECT_EQ(std::string(b.data(), 12), std::string("POINTCACHE2\0", 12));
  EXPECT_EQ(le32(b, 12), 1);
  EXPECT_EQ(le32(b, 16), static_cast<std::int32_t>(points));
  EXPECT_EQ(asFloat(static_cast<std::uint32_t>(le32(b, 20))), 1.0f) << "startFrame";
  EXPECT_EQ(asFloat(static_cast<std::uint32_t>(le32(b, 24))), 0.25f) << "sampleRate";
  EXPECT_EQ(le32(b, 28), 45) << "samples";
  // Sample k is frame 1 + k / 4, as the OBJ of that frame has it.
  for (int k : {0, 1, 5, 43, 44}) {
    char name[32];
    std::snprintf(name, sizeof name, "cube.%08.3f.obj", 1 + k * 0.25);
    const auto v = objVertices(out / name);
    ASSERT_EQ(v.size(), points) << name;
    for (std::size_t p = 0; p < points; ++p)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(
            asFloat(static_cast<std::uint32_t>(le32(b, 32 + (k * points + p) * 12 + 4 * c))),
            v[p][c], 1e-5)
            << name << " vertex " << p;
  }
  // The subframes are evaluated, not copies of their neighbours.
  EXPECT_NE(readText(out / "cube.0001.250.obj"), readText(out / "cube.0001.000.obj"));
}

TEST(SubframeJob, OneSamplePc2HasRateOne) {
  ScratchDir out("sf-one-pc2");
  run(job(out.str(), "3.5", "pc2"));
  const std::string b = readText(out / "cube.pc2");
  ASSERT_GE(b.size(), 32u);
  EXPECT_EQ(asFloat(static_cast<std::uint32_t>(le32(b, 20))), 3.5f);
  EXPECT_EQ(asFloat(static_cast<std::uint32_t>(le32(b, 24))), 1.0f);
  EXPECT_EQ(le32(b, 28), 1);
}

TEST(SubframeJob, MddTimesAreEachSampleInSeconds) {
  ScratchDir out("sf-mdd");
  run(job(out.str(), "1-3x0.5", "mdd"));
  const std::string b = readText(out / "cube.mdd");
  ASSERT_GE(b.size(), 8u + 5 * 4);
  EXPECT_EQ(be32(b, 0), 5u);
  for (std::size_t i = 0; i < 5; ++i)  // taper_twist.json plays at 24 fps
    EXPECT_EQ(asFloat(be32(b, 8 + 4 * i)), static_cast<float>((1 + 0.5 * i) / 24.0)) << i;
}

TEST(SubframeJob, ManifestRecordsSubframesAndResumeRewritesOnlyTheMissingOne) {
  ScratchDir out("sf-resume");
  run(job(out.str(), "1-2x0.25"));
  const nlohmann::json m = nlohmann::json::parse(readText(out / "cube.obj.manifest.json"));
  ASSERT_EQ(m.at("frames").size(), 5u);
  EXPECT_EQ(m["frames"][1]["frame"].get<double>(), 1.25);
  EXPECT_EQ(m["frames"][1]["file"], "cube.0001.250.obj");
  EXPECT_TRUE(m["frames"][0]["frame"].is_number_integer()) << "a whole frame stays an integer";
  const std::string before = readText(out / "cube.0001.500.obj");
  fs::remove(out / "cube.0001.500.obj");
  DeformOptions again = job(out.str(), "1-2x0.25");
  again.resume = true;
  EXPECT_EQ(run(again), (std::vector<double>{1.5}));
  EXPECT_EQ(readText(out / "cube.0001.500.obj"), before);
}

TEST(SubframeJob, DryRunNamesTheFilesTheRunWritesAndTheOneMissing) {
  ScratchDir out("sf-dry");
  run(job(out.str(), "1-2x0.5"));
  fs::remove(out / "cube.0001.500.obj");
  DeformOptions o = job(out.str(), "1-2x0.5");
  o.resume = true;
  Diagnostics diag;
  const DryRunResult r = planDeform(o, builtinFormats(), diag);
  ASSERT_EQ(r.outputs.size(), 3u);
  EXPECT_EQ(r.outputs[1].file, out / "cube.0001.500.obj");
  EXPECT_EQ(r.outputs[1].frames, (std::vector<double>{1.5}));
  EXPECT_EQ(r.outputs[1].action, OutputAction::Missing);
  EXPECT_EQ(r.outputs[0].action, OutputAction::Skip);
  EXPECT_EQ(r.outputs[2].action, OutputAction::Skip);
}

TEST(SubframeJob, CompareMatchesSubframeFolders) {
  ScratchDir a("sf-cmp-a"), b("sf-cmp-b"), c("sf-cmp-c");
  run(job(a.str(), "1-3x0.5"));
  run(job(b.str(), "1-3x0.5"));
  DeformOptions other = job(c.str(), "1-3x0.5");
  other.animation_path = testdata("anim/twist.json");
  run(other);
  Diagnostics diag;
  const CompareReport same = compareInputs(a.str(), b.str(), {}, builtinFormats(), diag);
  EXPECT_EQ(same.frames.size(), 5u);
  EXPECT_TRUE(same.missing.empty());
  EXPECT_TRUE(same.within());
  const CompareReport differ = compareInputs(a.str(), c.str(), {}, builtinFormats(), diag);
  EXPECT_EQ(differ.frames.size(), 5u);
  EXPECT_FALSE(differ.within());
  const CompareReport manifests = compareInputs(
      a / "cube.obj.manifest.json", b / "cube.obj.manifest.json", {}, builtinFormats(), diag);
  EXPECT_EQ(manifests.frames.size(), 5u);
  EXPECT_TRUE(manifests.within());
}

TEST(SubframeJob, RefusalsExitAsUsageOnTheCommandLineAndDataForADescription) {
  ScratchDir out("sf-refuse");
  const test::CliResult cli =
      test::runCli({"deform", testdata("anim/taper_twist.json"), testdata("meshes/cube.obj"), "-o",
                    out.str(), "--frames", "1-2x0.0005"});
  EXPECT_EQ(cli.code, 2) << cli.err;
  EXPECT_NE(cli.err.find("multiple of 0.001"), std::string::npos) << cli.err;
  const std::string desc = out / "off_grid.json";
  std::string text = readText(testdata("anim/taper_twist.json"));
  const std::string was = R"("frames": { "start": 1, "end": 48, "fps": 24 })";
  ASSERT_NE(text.find(was), std::string::npos);
  text.replace(text.find(was), was.size(), R"("frames": { "start": 1, "end": 2, "step": 0.0004 })");
  std::ofstream(desc) << text;
  ScratchDir out2("sf-refuse2");
  const test::CliResult data =
      test::runCli({"deform", desc, testdata("meshes/cube.obj"), "-o", out2.str()});
  EXPECT_EQ(data.code, 65) << data.err;
  EXPECT_NE(data.err.find("multiple of 0.001"), std::string::npos) << data.err;
}

}  // namespace
}  // namespace fcd
