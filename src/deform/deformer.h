// The per-frame kernel. Built once from a checked animation and the rest positions, it caches
// what does not change between frames: each vertex's normalised coordinates and each key
// curve's value (and slope) at every vertex, a stencil table in the manner of OpenSubdiv, so
// that a frame is a blend of cached flat arrays. Tables are built on first use and held within
// a memory budget (see TableCache in deformer.cpp). Frames are independent: evaluate() may run
// for several frames at once from different threads, and its results never depend on the
// thread count. A version-2 stack runs its first deformer that way and each later one on the
// output of the one before (stage.h); they see moving input, so they read no tables.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "anim/animation.h"
#include "anim/key_blend.h"
#include "core/diagnostics.h"
#include "deform/combine.h"
#include "deform/domain.h"
#include "deform/kernel_simd.h"
#include "deform/stage.h"

namespace fcd {

struct DeformerOptions {
  bool jacobians = false;                 // whether evaluate() may be asked for Jacobians
  std::size_t table_budget = 256u << 20;  // bytes of key tables held at once
  int threads = 1;  // evaluate() splits a frame's vertices over this many threads (TBB)
  // Key tables are built with this many threads (0: as |threads|). A run that evaluates frames
  // in parallel, one thread each, still builds a table with every core while the frames that
  // need it wait for it.
  int table_threads = 0;
  // The vector kernel for the frames it covers (kernel_simd.h); every path gives the same
  // doubles. Asking for one the machine lacks throws fcd::Error.
  KernelPath kernel = KernelPath::automatic;
  // When not 0: frames are asked for in order (each once, this many at a time at most, as the
  // frame loop runs them). Then only the key tables those frames blend are held, even where
  // every table would fit, so that a passed key's buffer serves the next key rather than fresh
  // memory, which the kernel must clear first. Any order still gives the same doubles.
  std::size_t in_order_frames = 0;
};

class Deformer {
 public:
  // |rest| must stay alive and unchanged for the Deformer's lifetime.
  Deformer(const Animation& anim, std::span<const Vec3> rest, const DeformerOptions& options,
           Diagnostics& diag);
  ~Deformer();
  Deformer(Deformer&&) noexcept;
  Deformer& operator=(Deformer&&) = delete;

  // Deformed positions at |frame| into |positions| (size = vertex count), and Jacobians
  // ∂p'/∂p into |jacobians| when it is not empty (needs options.jacobians).
  void evaluate(double frame, std::span<Vec3> positions, std::span<Mat3> jacobians) const;

  // The same for vertices [begin, end) only, in the calling thread: |positions| (and
  // |jacobians| when not empty) hold end - begin entries, for vertex begin first.
  void evaluateRange(double frame, std::size_t begin, std::size_t end, std::span<Vec3> positions,
                     std::span<Mat3> jacobians) const;

  // One point, straight from the curves (no tables), by the reference deformVertex: for
  // tests, plots and single samples. evaluate() gives the same doubles bit for bit.
  Vec3 deformPoint(double frame, Vec3 p, Mat3* jacobian) const;

  // The first deformer's domain map (its local coordinates), and every deformer's.
  const DomainMap& domain() const { return stages_.front().map; }
  const std::vector<Stage>& stages() const { return stages_; }
  // Each deformer's domain map at |frame| (for "domain": "input", measured on its input then).
  std::vector<DomainMap> domainMaps(double frame) const;
  bool usesTables() const;
  // The kernel path in use (never automatic), and whether evaluate() at |frame| without
  // Jacobians runs the first deformer's combine on it (for tests).
  KernelPath kernel() const { return kernel_; }
  bool vectorised(double frame) const;
  // How many key tables have been computed so far (each once unless evicted and needed again).
  std::size_t tablesBuilt() const;
  // How many parameter solves the key tables share (key curves grouped by sharesParameter).
  std::size_t sharedSolves() const;

 private:
  struct FramePlan;
  struct Impl;
  void planFrame(double frame, bool jacobians, FramePlan& plan) const;
  // Groups the key curves that share a parameter solve (Impl::solved); returns the groups.
  std::size_t shareSolves();
  // Group |g|'s solved parameter at every vertex, solved on first use.
  const double* solvedParameters(int g) const;
  // Sets plan.lanes (and plan.lane_frame) when the vector kernel covers the frame.
  void planLanes(FramePlan& plan) const;
  template <bool kJacobian>
  void run(const FramePlan& plan, std::size_t begin, std::size_t end, Vec3* positions,
           Mat3* jacobians) const;
  // The input box of each deformer that measures its input, at |frame| (empty when none does).
  std::vector<Box> inputBoxes(double frame) const;
  StageFrame stageFrame(std::size_t k, double frame, const std::vector<Box>& boxes) const;
  // Deformers after the first, on the whole frame in place; |boxes| (when given) gets the input
  // box of each deformer that measures its input.
  void runLaterStages(double frame, std::span<Vec3> positions, std::span<Mat3> jacobians,
                      std::vector<Box>* boxes) const;

  const Animation& anim_;
  std::span<const Vec3> rest_;
  std::vector<Stage> stages_;
  bool jacobians_ = false;
  KernelPath kernel_ = KernelPath::scalar;
  // The first deformer's input: the rest positions in its local space (|rest_| itself when
  // that is the world) and their normalised (u, v, w), from which the key tables are built.
  std::vector<Vec3> local_rest_storage_;
  std::span<const Vec3> local_rest_;
  std::vector<Vec3> coords_;
  CombinePlan combine_;
  std::unique_ptr<Impl> impl_;  // key table cache and thread arena
};

}  // namespace fcd
