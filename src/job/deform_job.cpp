// runDeform as a recipe: plan the job, open its output, skip what is whole, run the frames,
// finish the output. Each step is a file of its own (plan, output_target, frame_loop).
#include "job/deform_job.h"

#include "core/error.h"
#include "fsys/dir.h"
#include "job/frame_loop.h"
#include "job/material_libraries.h"
#include "job/output_target.h"
#include "job/plan.h"

namespace fcd {

std::vector<double> chunkFrames(const std::vector<double>& frames, const Chunk& chunk) {
  if (chunk.count < 1 || chunk.index < 1 || chunk.index > chunk.count)
    fail(ErrorKind::Usage,
         "--chunk " + std::to_string(chunk.index) + "/" + std::to_string(chunk.count),
         "expected I/N with 1 <= I <= N");
  const size_t n = frames.size(), k = static_cast<size_t>(chunk.count);
  const size_t begin = n * static_cast<size_t>(chunk.index - 1) / k;
  const size_t end = n * static_cast<size_t>(chunk.index) / k;
  return {frames.begin() + static_cast<long>(begin), frames.begin() + static_cast<long>(end)};
}

namespace {

std::string pathOf(const JobPlan& plan, std::size_t index) {
  if (plan.to_stdout) return "-";
  return plan.dir->pathOf(plan.names[plan.sequence ? 0 : index]);
}

DeformResult resultFor(const JobPlan& plan) {
  DeformResult r;
  r.vertices = plan.rest.positions.size();
  r.faces = plan.rest.faceCount();
  r.frames = plan.frames.size();
  r.sequence = plan.sequence;
  if (!plan.manifest_name.empty()) r.manifest = plan.dir->pathOf(plan.manifest_name);
  return r;
}

void warnIfEmpty(const JobPlan& plan, const DeformOptions& o, Diagnostics& diag) {
  if (plan.frames.empty())
    diag.warn("chunk " + std::to_string(o.chunk->index) + "/" + std::to_string(o.chunk->count) +
              " of " + std::to_string(plan.all_frames.size()) +
              " frames is empty: nothing to write (use fewer chunks)");
}

// The frames that are not whole yet; the others are reported as skipped.
std::vector<std::size_t> framesToWrite(const JobPlan& plan, const std::vector<bool>& done,
                                       DeformResult& r, const FrameCallback& on_frame) {
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < plan.frames.size(); ++i) {
    if (!done[i]) {
      todo.push_back(i);
      continue;
    }
    ++r.skipped;
    if (on_frame) on_frame({plan.frames[i], pathOf(plan, i), 0, 0, true, plan.frames.size()});
  }
  return todo;
}

// Adds a written frame to the result, joining it to the run of frames before it.
void noteWritten(const JobPlan& plan, const FrameSlot& s, DeformResult& r,
                 const FrameCallback& on_frame) {
  const std::string path = pathOf(plan, s.index);
  if (!plan.sequence && !plan.to_stdout) r.files.push_back(path);
  const std::string file = plan.to_stdout ? "-" : plan.names[plan.sequence ? 0 : s.index];
  if (s.index > 0 && !r.written.empty() && r.written.back().last == plan.frames[s.index - 1]) {
    r.written.back().last = s.frame;
    r.written.back().last_file = file;
  } else {
    r.written.push_back({s.frame, s.frame, file, file});
  }
  if (on_frame) on_frame({s.frame, path, s.size, s.seconds, false, plan.frames.size()});
}

}  // namespace

DryRunResult planDeform(const DeformOptions& o, const FormatRegistry& registry, Diagnostics& diag) {
  const JobPlan plan = planJob(o, registry, diag);
  const DeformResult summary = resultFor(plan);
  DryRunResult r;
  r.vertices = summary.vertices;
  r.faces = summary.faces;
  r.frames = summary.frames;
  r.sequence = summary.sequence;
  r.manifest = summary.manifest;
  warnIfEmpty(plan, o, diag);
  if (plan.frames.empty()) return r;
  r.outputs = makeOutputTarget(plan, o, plan.dir.get(), diag)->survey();
  return r;
}

DeformResult runDeform(const DeformOptions& o, const FormatRegistry& registry, Diagnostics& diag,
                       const FrameCallback& on_frame) {
  const JobPlan plan = planJob(o, registry, diag);
  DeformResult result = resultFor(plan);
  if (o.before_writing) o.before_writing();
  warnIfEmpty(plan, o, diag);
  if (plan.frames.empty()) return result;
  const std::unique_ptr<OutputTarget> target = makeOutputTarget(plan, o, plan.dir.get(), diag);
  try {
    const std::vector<std::size_t> todo = framesToWrite(plan, target->open(), result, on_frame);
    // Point caches play on the rest mesh, which has its libraries beside it already.
    if (plan.out->carries.material_libraries) copyMaterialLibraries(plan, o, diag);
    runFrameLoop(plan, o, todo, *target, diag,
                 [&](const FrameSlot& s) { noteWritten(plan, s, result, on_frame); });
    const std::vector<std::string> completed = target->finish();
    result.files.insert(result.files.end(), completed.begin(), completed.end());
  } catch (...) {
    target->abandon();
    throw;
  }
  return result;
}

}  // namespace fcd
