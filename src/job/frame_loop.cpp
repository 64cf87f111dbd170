#include "job/frame_loop.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <thread>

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
                           .kernel = o.kernel},
                          diag);
  std::vector<FrameSlot> slots(workers);
  auto work = [&](FrameSlot& s, std::size_t index, bool alone) {
    const auto t0 = std::chrono::steady_clock::now();
    if (s.positions.size() != plan.rest.positions.size()) {
      // Each slot is sized by the thread that fills it, the frames' buffers side by side.
      s.positions.assignZeroed(plan.rest.positions.size());
      s.normals.assignZeroed(plan.rest.normals.size());
      s.jacobians.assignZeroed(plan.analytic ? plan.rest.positions.size() : 0);
    }
    s.index = index;
    s.frame = plan.frames[index];
    s.spare_core = alone && cores > 1;
    computeFrame(plan, o, deformer, s);
    target.encode(s);
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

  for (std::size_t base = 0; base < todo.size(); base += workers) {
    throwIfCancelled(o.cancel);
    const std::size_t n = std::min(workers, todo.size() - base);
    std::vector<std::exception_ptr> errors(n);
    std::vector<std::thread> threads;
    for (std::size_t k = 1; k < n; ++k)
      threads.emplace_back([&, k] {
        try {
          work(slots[k], todo[base + k], false);
        } catch (...) {
          errors[k] = std::current_exception();
        }
      });
    try {
      work(slots[0], todo[base], n == 1);
    } catch (...) {
      errors[0] = std::current_exception();
    }
    for (std::thread& t : threads) t.join();
    // The frames that made it are kept, whatever happened to the others.
    std::vector<FrameSlot*> ready;
    for (std::size_t k = 0; k < n; ++k)
      if (!errors[k]) ready.push_back(&slots[k]);
    if (!ready.empty()) target.publish(ready);
    for (const FrameSlot* s : ready) on_written(*s);
    for (const std::exception_ptr& e : errors)
      if (e) std::rethrow_exception(e);
  }
}

}  // namespace fcd
