// runDeform as a recipe: plan the job, open its output, skip what is whole, run the frames,
// finish the output. Each step is a file of its own (plan, output_target, frame_loop).
#include "job/deform_job.h"

#include "core/error.h"
#include "fsys/dir.h"
#include "job/frame_loop.h"
#include "job/output_target.h"
#include "job/plan.h"

namespace fcd {

std::vector<int> chunkFrames(const std::vector<int>& frames, const Chunk& chunk) {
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

void noteWritten(const JobPlan& plan, std::size_t index, DeformResult& r, std::size_t& last) {
  const std::string& file = plan.to_stdout ? std::string("-") : plan.names[plan.sequence ? 0 : index];
  if (!r.written.empty() && last + 1 == index) {
    r.written.back().last = plan.frames[index];
    r.written.back().last_file = file;
  } else {
    r.written.push_back({plan.frames[index], plan.frames[index], file, file});
  }
  last = index;
}

}  // namespace

DeformResult runDeform(const DeformOptions& o, const FormatRegistry& registry, Diagnostics& diag,
                       const FrameCallback& on_frame) {
  const JobPlan plan = planJob(o, registry, diag);
  DeformResult result;
  result.vertices = plan.rest.positions.size();
  result.faces = plan.rest.faceCount();
  result.frames = plan.frames.size();
  result.sequence = plan.sequence;
  if (plan.frames.empty()) {
    if (o.before_writing) o.before_writing();  // the warning is printed through the log
    diag.warn("chunk " + std::to_string(o.chunk->index) + "/" + std::to_string(o.chunk->count) +
              " of " + std::to_string(plan.all_frames.size()) +
              " frames is empty: nothing to write (use fewer chunks)");
    return result;
  }
  if (o.before_writing) o.before_writing();
  const Dir* dir = plan.dir.get();
  const auto pathOf = [&](std::size_t i) {
    return plan.to_stdout ? std::string("-") : dir->pathOf(plan.names[plan.sequence ? 0 : i]);
  };

  const std::unique_ptr<OutputTarget> target =
      makeOutputTarget(plan, o, dir, diag);
  std::size_t last = 0;
  try {
    const std::vector<bool> done = target->open();
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < plan.frames.size(); ++i) {
      if (!done[i]) {
        todo.push_back(i);
        continue;
      }
      ++result.skipped;
      if (on_frame) on_frame({plan.frames[i], pathOf(i), 0, 0, true, plan.frames.size()});
    }
    runFrameLoop(plan, o, todo, *target, diag, [&](const FrameSlot& s) {
      noteWritten(plan, s.index, result, last);
      if (!plan.sequence && dir) result.files.push_back(pathOf(s.index));
      if (on_frame)
        on_frame({s.frame, pathOf(s.index), s.size, s.seconds, false, plan.frames.size()});
    });
    const std::vector<std::string> completed = target->finish();
    result.files.insert(result.files.end(), completed.begin(), completed.end());
  } catch (...) {
    target->abandon();
    throw;
  }
  if (!plan.manifest_name.empty()) result.manifest = dir->pathOf(plan.manifest_name);
  return result;
}

}  // namespace fcd
