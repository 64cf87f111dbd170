// Point-cache frames made a run of vertices at a time (frame_loop.cpp, OutputTarget::encodeRun):
// on a mesh of several runs and a part of one, the file holds each vertex's float32 position as
// the reference deformPoint gives it, in the format's byte order, and the journal's checksum of
// each frame is that of its bytes.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "anim/animation.h"
#include "core/checksum.h"
#include "core/error.h"
#include "deform/deformer.h"
#include "io/format.h"
#include "io/mesh_input.h"
#include "job/deform_job.h"
#include "job/output_checks.h"
#include "record/journal.h"
#include "support/golden.h"

namespace fcd {
namespace {

using test::readText;
using test::ScratchDir;
using test::testdata;

// A w x h grid of vertices in the unit square (z a gentle bump), two triangles a cell: more
// vertices than two runs of 16384, and not a whole number of runs.
std::string writeGrid(const ScratchDir& dir, int w, int h) {
  const std::string path = dir / "grid.obj";
  std::ofstream out(path);
  out.precision(17);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const double x = i / (w - 1.0), y = j / (h - 1.0);
      out << "v " << x << ' ' << y << ' ' << 0.1 * std::sin(3 * x) * std::cos(2 * y) << '\n';
    }
  for (int j = 0; j + 1 < h; ++j)
    for (int i = 0; i + 1 < w; ++i) {
      const int a = j * w + i + 1, b = a + 1, c = a + w, d = c + 1;
      out << "f " << a << ' ' << b << ' ' << d << "\nf " << a << ' ' << d << ' ' << c << '\n';
    }
  return path;
}

// The float32 bytes of |v|, little- or big-endian, written out by hand.
void appendFloat(std::string& s, double v, bool big_endian) {
  const auto bits = std::bit_cast<std::uint32_t>(static_cast<float>(v));
  for (int k = 0; k < 4; ++k) {
    const int shift = big_endian ? 8 * (3 - k) : 8 * k;
    s.push_back(static_cast<char>((bits >> shift) & 0xff));
  }
}

TEST(FrameRuns, PointCacheFramesAreTheReferencePositions) {
  ScratchDir dir("frame-runs");
  const std::string mesh_path = writeGrid(dir, 211, 181);  // 38,191 vertices
  const std::string anim_path = testdata("anim/taper_twist.json");
  Diagnostics diag;
  const Mesh mesh = loadMesh(mesh_path, "", builtinFormats(), diag);
  ASSERT_EQ(mesh.positions.size(), 211u * 181u);
  const Animation anim = loadAnimation(anim_path);
  const Deformer reference(anim, mesh.positions, {}, diag);
  const std::vector<double> frames = {1, 2, 3, 4, 5};

  for (const bool mdd : {false, true}) {
    const std::string format = mdd ? "mdd" : "pc2";
    std::string want;  // the frames' bytes, from deformPoint, one vertex at a time
    for (double f : frames)
      for (const Vec3& p : mesh.positions) {
        const Vec3 q = reference.deformPoint(f, p, nullptr);
        appendFloat(want, q.x, mdd);
        appendFloat(want, q.y, mdd);
        appendFloat(want, q.z, mdd);
      }
    for (const int threads : {2, 3}) {
      ScratchDir out("frame-runs-out");
      DeformOptions o;
      o.animation_path = anim_path;
      o.mesh_path = mesh_path;
      o.out_dir = out.str();
      o.format = format;
      o.frames = FrameRange{1, 5, 1};
      o.threads = threads;
      runDeform(o, builtinFormats(), diag);
      const std::string name = "grid." + format;
      const std::string bytes = readText(out / name);
      ASSERT_GE(bytes.size(), want.size()) << format;
      const std::size_t header = bytes.size() - want.size();
      EXPECT_EQ(header, mdd ? 8 + 4 * frames.size() : 32) << format;
      EXPECT_TRUE(bytes.compare(header, want.size(), want) == 0) << format << ", " << threads;
      // Each frame's claim is the checksum of its bytes in the file.
      const Manifest m = readJobRecord(out / (name + ".manifest.json"));
      ASSERT_EQ(m.frames.size(), frames.size()) << format;
      const std::size_t frame_bytes = mesh.positions.size() * 12;
      for (const ManifestEntry& e : m.frames) {
        ASSERT_TRUE(e.offset) << format;
        EXPECT_EQ(e.checksum, checksumHex(std::string_view(bytes).substr(*e.offset, frame_bytes)))
            << format << " frame " << e.frame;
      }
      ASSERT_TRUE(m.complete) << format;
      EXPECT_EQ(m.complete->checksum, checksumHex(bytes)) << format;
    }
  }
}

// A run's check names the vertex by its number in the whole mesh.
TEST(FrameRuns, ANonFiniteVertexIsNamedByItsPlaceInTheMesh) {
  const std::vector<Vec3> run = {{1, 2, 3}, {4, 5, 6}, {7, NAN, 9}};
  try {
    checkFrameFinite(7, run, {}, 100);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 103 "), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fcd
