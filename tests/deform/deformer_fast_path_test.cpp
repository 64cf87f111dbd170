// The fast kernel (flat key tables, hoisted rotations, threads, key-table cache) must give the
// very doubles of the reference path, Deformer::deformPoint (curves evaluated directly and
// deformVertex computing every step), on a real mesh.
#include "deform/deformer.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "io/format.h"
#include "io/mesh_input.h"
#include "support/golden.h"

namespace fcd {
namespace {

Mesh spot() {
  Diagnostics diag;
  return loadMesh(test::testdata("meshes/spot.obj"), "", builtinFormats(), diag);
}

// Every channel kind at once: rotations about all three axes in a non-default order, points
// and values curves, step keys, a time curve and radians; 15 keys in 7 channels, of which a
// frame blends at most 13.
const char* kEverything = R"json({
  "version": 1, "frames": {"start": 1, "end": 20}, "angle_unit": "radians",
  "rotation_order": "zxy", "pivot": [0.3, 0.6, 0.1],
  "channels": [
    {"target": "Tx(w)", "keys": [{"frame": 1, "curve": {"values": [0, 0.5, -0.2, 0.1]}},
                                 {"frame": 8, "curve": {"values": [0.1, 0.2, -0.3, 0.1]}},
                                 {"frame": 20, "curve": {"values": [0, -0.5, 0.2, 0.3]}}]},
    {"target": "Ty(w)", "keys": [{"frame": 1, "curve": {"values": [0, 0.2, 0.3, -0.1]}},
                                 {"frame": 20, "curve": {"degree": 2, "values": [0.1, -0.4, 0.2]}}]},
    {"target": "Sy(u)", "interpolation": "step",
     "keys": [{"frame": 1, "curve": {"values": [1, 1.5, 0.5, 1]}},
              {"frame": 9, "curve": {"points": [[-0.1, 1], [0.3, 2], [0.7, 0.7], [1.2, 1.1]]}}]},
    {"target": "Rx(v)", "amplitude": 0.7,
     "time_curve": {"degree": 2, "points": [[1, 0], [10, 1], [20, 0.3]]},
     "keys": [{"frame": 1, "curve": {"points": [[0, 0], [0.4, 1], [0.8, -0.5], [1, 0.2]]}},
              {"frame": 12, "curve": {"values": [0.3, -0.2, 0.9, 0.1]}}]},
    {"target": "Rz(w)", "keys": [{"frame": 3, "curve": {"degree": 1, "values": [0, 2]}},
                                 {"frame": 17, "curve": {"degree": 1, "values": [1, -1]}}]},
    {"target": "Ry(u)", "keys": [{"frame": 1, "curve": {"degree": 1, "values": [0.2, -0.3]}}]},
    {"target": "Sz(v)", "keys": [{"frame": 1, "curve": {"values": [1, 0.8, 1.3, 1]}},
                                 {"frame": 10, "curve": {"values": [1, 1.2, 0.9, 1]}},
                                 {"frame": 20, "curve": {"values": [1.1, 0.8, 1.3, 0.9]}}]}
  ]
})json";

bool sameBits(const void* a, const void* b, size_t n) {
  return std::memcmp(a, b, n) == 0;
}

// Checks evaluate() and evaluateRange() against deformPoint at |frames| for every vertex.
void expectBitIdentical(const Animation& anim, const Mesh& mesh, DeformerOptions options,
                        const std::vector<double>& frames) {
  Diagnostics diag;
  const Deformer deformer(anim, mesh.positions, options, diag);
  const Deformer reference(anim, mesh.positions, {.jacobians = true, .table_budget = 0}, diag);
  ASSERT_FALSE(reference.usesTables());
  const size_t n = mesh.positions.size();
  std::vector<Vec3> pos(n), part(n / 3);
  std::vector<Mat3> jac(options.jacobians ? n : 0), part_jac(options.jacobians ? n / 3 : 0);
  for (double frame : frames) {
    deformer.evaluate(frame, pos, jac);
    deformer.evaluateRange(frame, n / 3, n / 3 + part.size(), part, part_jac);
    size_t moved = 0;
    for (size_t i = 0; i < n; ++i) {
      Mat3 j_ref;
      const Vec3 p_ref = reference.deformPoint(frame, mesh.positions[i], &j_ref);
      ASSERT_TRUE(sameBits(&pos[i], &p_ref, sizeof(Vec3)))
          << "frame " << frame << " vertex " << i << ": " << pos[i].x << " vs " << p_ref.x;
      if (options.jacobians) {
        ASSERT_TRUE(sameBits(&jac[i], &j_ref, sizeof(Mat3)))
            << "frame " << frame << " vertex " << i;
      }
      if (!(p_ref == mesh.positions[i])) ++moved;
    }
    EXPECT_TRUE(sameBits(part.data(), pos.data() + n / 3, part.size() * sizeof(Vec3)));
    if (options.jacobians) {
      EXPECT_TRUE(sameBits(part_jac.data(), jac.data() + n / 3, part_jac.size() * sizeof(Mat3)));
    }
    if (frame > 2) {  // a third: a mask holds part of the mesh still
      EXPECT_GT(moved, n / 3) << "frame " << frame << ": the test deforms too little";
    }
  }
}

const std::vector<double> kFrames = {1, 2.5, 7, 9, 13.25, 20, 30};

TEST(Deformer, FastPathEqualsDeformPointOnEveryBundledDescription) {
  const Mesh mesh = spot();
  // Version 2 too: a stack whose second deformer measures its input (evaluateRange runs the
  // first deformer on the range alone), a bend, a mask, a tilted space, smooth keys, a lattice.
  for (const char* name :
       {"taper.json", "twist.json", "taper_twist.json", "wave.json", "hopping_spoon.json",
        "weighted_knots.json", "v2_stack.json", "v2_bend.json", "v2_masked_taper.json",
        "v2_oriented_twist.json", "v2_smooth_keys.json", "hopping_spoon_lattice.json"}) {
    SCOPED_TRACE(name);
    const Animation anim = loadAnimation(test::testdata(std::string("anim/") + name));
    expectBitIdentical(anim, mesh, {.jacobians = false}, kFrames);
    expectBitIdentical(anim, mesh, {.jacobians = true}, kFrames);
  }
}

TEST(Deformer, FastPathEqualsDeformPointWithEveryChannelKind) {
  const Mesh mesh = spot();
  const Animation anim = parseAnimation(kEverything, "everything");
  expectBitIdentical(anim, mesh, {.jacobians = true}, kFrames);
  expectBitIdentical(anim, mesh, {.jacobians = false}, kFrames);
}

TEST(Deformer, ThreadsAndTableBudgetsDoNotChangeABit) {
  const Mesh mesh = spot();
  const Animation anim = parseAnimation(kEverything, "everything");
  const size_t table = mesh.positions.size() * sizeof(double) * 2;
  // Two threads split a frame into tasks of 4096 vertices: twelve shifted copies of spot.
  Mesh big;
  for (int k = 0; k < 12; ++k)
    for (const Vec3& p : mesh.positions) big.positions.push_back(p + Vec3{0.01 * k, 0, 0.02 * k});
  expectBitIdentical(anim, big, {.jacobians = true, .threads = 2}, {1, 9.5, 20});
  // Only a frame's own tables fit: the cache evicts and rebuilds as frames go back and forth.
  Diagnostics diag;
  const Deformer tight(anim, mesh.positions, {.jacobians = true, .table_budget = 13 * table}, diag);
  EXPECT_TRUE(tight.usesTables());
  expectBitIdentical(anim, mesh, {.jacobians = true, .table_budget = 13 * table},
                     {1, 20, 2.5, 30, 7, 13.25, 1});
  // Not even that: curves on the fly.
  const Deformer none(anim, mesh.positions, {.jacobians = true, .table_budget = 12 * table}, diag);
  EXPECT_FALSE(none.usesTables());
  expectBitIdentical(anim, mesh, {.jacobians = true, .table_budget = 12 * table}, kFrames);
}

// Version 2 motion (issue 14): smooth keys (four tables a frame), an S channel scaled by its
// time curve (the blend's bias), and two travelling channels read from the curves.
const char* kMotion = R"json({
  "version": 2, "frames": {"start": 1, "end": 20}, "pivot": [0.3, 0.6, 0.1],
  "channels": [
    {"target": "Tx(w)", "interpolation": "smooth",
     "keys": [{"frame": 1, "curve": {"values": [0, 0.5, -0.2, 0.1]}},
              {"frame": 4, "curve": {"values": [0.1, 0.2, -0.3, 0.1]}},
              {"frame": 9, "curve": {"points": [[-0.1, 0], [0.4, 0.3], [0.8, -0.2], [1.1, 0]]}},
              {"frame": 13.5, "curve": {"values": [0, -0.5, 0.2, 0.3]}},
              {"frame": 20, "curve": {"values": [0.2, 0.1, 0.2, 0.3]}}]},
    {"target": "Sy(u)", "interpolation": "smooth", "amplitude": 0.8,
     "time_curve": {"degree": 1, "points": [[1, 0], [20, 1]]},
     "keys": [{"frame": 1, "curve": {"values": [1, 1.5, 0.5, 1]}},
              {"frame": 8, "curve": {"values": [1, 0.7, 1.3, 1]}},
              {"frame": 15, "curve": {"values": [1.2, 0.9, 1.1, 1]}}]},
    {"target": "Rz(w)", "keys": [{"frame": 3, "curve": {"degree": 1, "values": [0, 40]}},
                                 {"frame": 17, "curve": {"degree": 1, "values": [10, -30]}}]},
    {"target": "Ty(u)", "extend": "repeat", "interpolation": "smooth",
     "offset": {"degree": 1, "points": [[1, 0], [20, 1.7]]},
     "keys": [{"frame": 1, "curve": {"values": [0, 0.2, -0.1, 0]}},
              {"frame": 10, "curve": {"values": [0, -0.2, 0.3, 0]}}]},
    {"target": "Sz(v)", "extend": "mirror",
     "keys": [{"frame": 1, "curve": {"points": [[0.2, 1], [0.5, 1.3], [0.7, 0.8], [0.9, 1]]}}]}
  ]
})json";

TEST(Deformer, MotionFastPathEqualsDeformPointWhateverTheThreadsAndBudget) {
  const Mesh mesh = spot();
  const Animation anim = parseAnimation(kMotion, "motion");
  expectBitIdentical(anim, mesh, {.jacobians = true}, {1, 2.5, 4, 6.75, 9, 12, 13.5, 17, 20, 25});
  expectBitIdentical(anim, mesh, {.jacobians = false}, {1, 2.5, 6.75, 13.5, 25});
  Mesh big;
  for (int k = 0; k < 12; ++k)
    for (const Vec3& p : mesh.positions) big.positions.push_back(p + Vec3{0.01 * k, 0, 0.02 * k});
  expectBitIdentical(anim, big, {.jacobians = true, .threads = 2}, {1, 7.5, 20});
  // A frame's own tables: four for Tx (smooth, 5 keys), three for Sy, two for Rz; none for the
  // travelling Ty and Sz.
  const size_t table = mesh.positions.size() * sizeof(double) * 2;
  Diagnostics diag;
  const Deformer tight(anim, mesh.positions, {.jacobians = true, .table_budget = 9 * table}, diag);
  EXPECT_TRUE(tight.usesTables());
  expectBitIdentical(anim, mesh, {.jacobians = true, .table_budget = 9 * table},
                     {1, 20, 2.5, 30, 7, 13.25, 1});
  const Deformer none(anim, mesh.positions, {.jacobians = true, .table_budget = 8 * table}, diag);
  EXPECT_FALSE(none.usesTables());
}

TEST(Deformer, BuildsEachKeyTableOnceInFrameOrder) {
  const Mesh mesh = spot();
  const Animation anim = parseAnimation(kEverything, "everything");
  Diagnostics diag;
  const size_t table = mesh.positions.size() * sizeof(double);
  std::vector<Vec3> pos(mesh.positions.size());
  // Room for all 15 keys: each is built once, whatever the order.
  const Deformer all(anim, mesh.positions, {.table_budget = 15 * table}, diag);
  for (int f = 1; f <= 20; ++f) all.evaluate(f, pos, {});
  for (int f = 20; f >= 1; --f) all.evaluate(f, pos, {});
  EXPECT_EQ(all.tablesBuilt(), 15u);
  // Room for 13: in frame order still once each, since a key left behind is never needed again.
  const Deformer tight(anim, mesh.positions, {.table_budget = 13 * table}, diag);
  for (int f = 1; f <= 20; ++f) tight.evaluate(f, pos, {});
  EXPECT_EQ(tight.tablesBuilt(), 15u);
  // Back again, some of the evicted keys are rebuilt.
  for (int f = 20; f >= 1; --f) tight.evaluate(f, pos, {});
  EXPECT_GT(tight.tablesBuilt(), 15u);
}

}  // namespace
}  // namespace fcd
