#include "job/frame_loop.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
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

using Work = std::function<void(FrameSlot&, std::size_t)>;

// Batches of |workers| frames side by side, each published once the whole batch is in.
void runBatches(const std::vector<std::size_t>& todo, std::size_t workers, const Work& work,
                OutputTarget& target, const DeformOptions& o,
                const std::function<void(const FrameSlot&)>& on_written) {
  std::vector<FrameSlot> slots(workers);
  for (std::size_t base = 0; base < todo.size(); base += workers) {
    throwIfCancelled(o.cancel);
    const std::size_t n = std::min(workers, todo.size() - base);
    std::vector<std::exception_ptr> errors(n);
    std::vector<std::thread> threads;
    for (std::size_t k = 1; k < n; ++k)
      threads.emplace_back([&, k] {
        try {
          work(slots[k], todo[base + k]);
        } catch (...) {
          errors[k] = std::current_exception();
        }
      });
    try {
      work(slots[0], todo[base]);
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

// |workers| threads compute the frames in order, each into a free slot of workers + 1, while
// this thread publishes them in order: writing a frame out overlaps computing the next ones
// (the batches above leave a core idle while a batch is published). The one slot more than
// there are workers is what lets a worker start its next frame while this one publishes.
// A frame that fails stops the run once the frames under way are in: those that made it
// are published, the error of the first that failed is rethrown.
void runPipelined(const std::vector<std::size_t>& todo, std::size_t workers, const Work& work,
                  OutputTarget& target, const DeformOptions& o,
                  const std::function<void(const FrameSlot&)>& on_written) {
  struct Done {
    FrameSlot* slot = nullptr;
    std::exception_ptr error;
  };
  std::vector<FrameSlot> slots(workers + 1);
  std::vector<FrameSlot*> free_slots;
  for (FrameSlot& s : slots) free_slots.push_back(&s);
  std::vector<std::optional<Done>> done(todo.size());  // by place in |todo|
  std::size_t next = 0;                                // the next place a worker takes
  bool stop = false;
  std::mutex m;
  std::condition_variable slot_freed, frame_done;

  auto worker = [&] {
    std::unique_lock lock(m);
    for (;;) {
      slot_freed.wait(lock, [&] { return stop || next == todo.size() || !free_slots.empty(); });
      if (stop || next == todo.size()) return;
      const std::size_t place = next++;
      FrameSlot* s = free_slots.back();
      free_slots.pop_back();
      lock.unlock();
      std::exception_ptr error;
      try {
        work(*s, todo[place]);
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      done[place] = Done{s, error};
      if (error) stop = true;  // no frame is started after one failed
      frame_done.notify_one();
      slot_freed.notify_all();
    }
  };
  std::vector<std::thread> threads;
  // Stops the workers and waits for them however this function is left.
  struct Joiner {
    std::vector<std::thread>& threads_;
    std::mutex& mutex_;
    bool& stop_;
    std::condition_variable& wake_;
    ~Joiner() {
      {
        std::lock_guard lock(mutex_);
        stop_ = true;
      }
      wake_.notify_all();
      for (std::thread& t : threads_) t.join();
    }
  } joiner{threads, m, stop, slot_freed};
  for (std::size_t k = 0; k < workers; ++k) threads.emplace_back(worker);

  std::size_t published = 0;
  while (published < todo.size()) {
    throwIfCancelled(o.cancel);
    std::vector<Done> run;  // the frames in order from |published| on that are in
    {
      std::unique_lock lock(m);
      frame_done.wait(lock, [&] { return done[published].has_value(); });
      for (std::size_t p = published; p < todo.size() && done[p]; ++p) run.push_back(*done[p]);
    }
    const auto failed =
        std::find_if(run.begin(), run.end(), [](const Done& d) { return d.error != nullptr; });
    if (failed != run.end()) {
      // The frames under way finish; those that made it are kept, before and after it.
      for (std::thread& t : threads) t.join();
      threads.clear();
      std::vector<FrameSlot*> ready;
      for (std::size_t p = published; p < todo.size(); ++p)
        if (done[p] && !done[p]->error) ready.push_back(done[p]->slot);
      if (!ready.empty()) target.publish(ready);
      for (const FrameSlot* s : ready) on_written(*s);
      std::rethrow_exception(failed->error);
    }
    std::vector<FrameSlot*> ready;
    for (const Done& d : run) ready.push_back(d.slot);
    target.publish(ready);
    for (const FrameSlot* s : ready) on_written(*s);
    published += run.size();
    {
      std::lock_guard lock(m);
      free_slots.insert(free_slots.end(), ready.begin(), ready.end());
    }
    slot_freed.notify_all();
  }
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
  auto work = [&](FrameSlot& s, std::size_t index) {
    const auto t0 = std::chrono::steady_clock::now();
    if (s.positions.size() != plan.rest.positions.size()) {
      // Each slot is sized by the thread that fills it, the frames' buffers side by side.
      sizeOnHugePages(s.positions, plan.rest.positions.size());
      sizeOnHugePages(s.normals, plan.rest.normals.size());
      sizeOnHugePages(s.jacobians, plan.analytic ? plan.rest.positions.size() : 0);
    }
    s.index = index;
    s.frame = plan.frames[index];
    computeFrame(plan, o, deformer, s);
    target.encode(s);
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

  if (workers > 1 && todo.size() > workers)
    runPipelined(todo, workers, work, target, o, on_written);
  else
    runBatches(todo, workers, work, target, o, on_written);
}

}  // namespace fcd
