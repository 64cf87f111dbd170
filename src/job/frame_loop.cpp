#include "job/frame_loop.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

#include "core/cancel.h"
#include "core/memory_pages.h"
#include "deform/deformer.h"
#include "deform/normals.h"
#include "job/output_checks.h"

namespace fcd {

namespace {

void computeFrame(const JobPlan& plan, const DeformOptions& o, const Deformer& deformer,
                  FrameSlot& s) {
  deformer.evaluate(s.frame, s.positions, s.jacobians);
  if (plan.analytic)
    transformNormals(plan.rest.normals, plan.rest.normal_vertex, s.jacobians, s.normals);
  else if (o.normals == NormalsMode::Recompute)
    recomputeNormals(plan.rest, s.positions, s.normals);
  checkFrameFinite(s.frame, s.positions, s.normals);
}

// Vertices computed, checked and encoded at a time when the target takes runs: 384 KB of
// positions and 192 KB of point-cache bytes, which stay in a core's L2 cache between the three.
constexpr std::size_t kRunVertices = std::size_t{1} << 14;

// The frame a run of vertices at a time: only where no step needs the frame whole (normals,
// later deformers that see the whole frame), the frames are several, one worker each (a lone
// frame splits its vertices over the cores with evaluate()), and a run's frame plan is a few
// table look-ups (a lattice's control points or a bend's samples are worked out again for each
// run: 1 ms a run for a 16x16x16 lattice).
bool inRuns(const JobPlan& plan, const DeformOptions& o, const Deformer& deformer,
            const OutputTarget& target, std::size_t workers) {
  if (!target.encodesRuns() || workers < 2 || plan.analytic ||
      o.normals == NormalsMode::Recompute || deformer.stages().size() != 1)
    return false;
  const Stage& stage = deformer.stages().front();
  return !stage.spec->lattice && stage.bend < 0;
}

void computeInRuns(const Deformer& deformer, std::size_t vertices, FrameSlot& s,
                   OutputTarget& target) {
  std::vector<Vec3>& run = s.run;
  run.resize(std::min(vertices, kRunVertices));
  target.beginRuns(s);
  for (std::size_t b = 0; b < vertices; b += kRunVertices) {
    const std::span<Vec3> part(run.data(), std::min(kRunVertices, vertices - b));
    deformer.evaluateRange(s.frame, b, b + part.size(), part, {});
    checkFrameFinite(s.frame, part, {}, b);
    target.encodeRun(s, b, part);
  }
  target.endRuns(s);
}

using Work = std::function<void(FrameSlot&, std::size_t)>;

// |workers| threads, this one among them, take the frames of |todo| in order, each computing
// into a slot of its own, and each publishes its frame once the one before it is published:
// while one thread writes its frame out the others compute theirs (publishing a whole batch at
// once left the other cores idle meanwhile), with no more slots than workers. The publishes
// are made one at a time, in frame order. A frame that fails stops the run: no frame is
// started after it, those under way before it in frame order are still published (the later
// ones are not: frames 1-3 and 5 would leave a gap), and the first error is rethrown.
void runInTurn(const std::vector<std::size_t>& todo, std::size_t workers, const Work& work,
               OutputTarget& target, const DeformOptions& o,
               const std::function<void(const FrameSlot&)>& on_written) {
  std::vector<FrameSlot> slots(workers);
  std::mutex m;
  std::condition_variable turn_passed;
  std::size_t next = 0;  // the next place in |todo| to be taken
  std::size_t turn = 0;  // the place whose frame is published next
  // A frame failed, or a publish: no more frames are started, nor published. Set on the
  // failing frame's turn, so a turn that finds it set comes after the failure.
  bool stop = false;
  std::exception_ptr first_error;  // errors are met in turn, so this is the earliest frame's

  auto run = [&](FrameSlot& s) {
    std::unique_lock lock(m);
    while (!stop && next < todo.size()) {
      const std::size_t place = next++;
      lock.unlock();
      std::exception_ptr error;
      try {
        throwIfCancelled(o.cancel);
        work(s, todo[place]);
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      turn_passed.wait(lock, [&] { return turn == place; });
      if (!error && !stop) {
        lock.unlock();  // the turn is this thread's until it passes it on
        try {
          target.publish({&s});
          on_written(s);
        } catch (...) {
          error = std::current_exception();
        }
        lock.lock();
      }
      if (error) {
        stop = true;
        if (!first_error) first_error = error;
      }
      ++turn;
      turn_passed.notify_all();
    }
  };

  std::vector<std::thread> threads;
  try {
    for (std::size_t k = 1; k < workers; ++k) threads.emplace_back(run, std::ref(slots[k]));
  } catch (...) {
    // No thread more: the frames are made by those there are.
  }
  run(slots[0]);
  for (std::thread& t : threads) t.join();
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace

void runFrameLoop(const JobPlan& plan, const DeformOptions& o, const std::vector<std::size_t>& todo,
                  OutputTarget& target, Diagnostics& diag,
                  const std::function<void(const FrameSlot&)>& on_written) {
  // Frames run in parallel; a lone frame (or the table builds) splits its vertices instead.
  const std::size_t cores = o.threads > 0 ? static_cast<std::size_t>(o.threads)
                                          : std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers = std::max<std::size_t>(1, std::min(todo.size(), cores));
  // Key tables: 256 MB, or 64 bytes a vertex on a larger mesh, so that a frame's tables of
  // a few channels still fit at 10M vertices (without them every vertex evaluates its curves).
  const std::size_t table_budget =
      std::max<std::size_t>(std::size_t{256} << 20, plan.rest.positions.size() * 64);
  const Deformer deformer(plan.anim, plan.rest.positions,
                          {.jacobians = plan.analytic,
                           .table_budget = table_budget,
                           .threads = static_cast<int>(workers > 1 ? 1 : cores),
                           .table_threads = static_cast<int>(cores),
                           .kernel = o.kernel,
                           .in_order_frames = workers},
                          diag);
  const bool runs = inRuns(plan, o, deformer, target, workers);
  auto work = [&](FrameSlot& s, std::size_t index) {
    const auto t0 = std::chrono::steady_clock::now();
    s.index = index;
    s.frame = plan.frames[index];
    s.spare_core = workers == 1 && cores > 1;  // a lone frame: one worker, more cores
    if (runs) {
      computeInRuns(deformer, plan.rest.positions.size(), s, target);
    } else {
      if (s.positions.size() != plan.rest.positions.size()) {
        // Each slot is sized by the thread that fills it, the frames' buffers side by side.
        s.positions.assignZeroed(plan.rest.positions.size());
        s.normals.assignZeroed(plan.rest.normals.size());
        s.jacobians.assignZeroed(plan.analytic ? plan.rest.positions.size() : 0);
      }
      computeFrame(plan, o, deformer, s);
      target.encode(s);
    }
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

  runInTurn(todo, workers, work, target, o, on_written);
}

}  // namespace fcd
