// The one frame of `-o -`: encoded into memory, written to the stream; no manifest.
#include <ostream>

#include "core/error.h"
#include "job/deform_job.h"
#include "job/plan.h"
#include "job/targets.h"

namespace fcd {

namespace {

class StdoutTarget final : public OutputTarget {
 public:
  StdoutTarget(const JobPlan& plan, const DeformOptions& o)
      : plan_(plan),
        out_(*o.stdout_sink),
        encoder_(plan.out->frame_encoder(plan.rest, plan.options)) {}

  std::vector<bool> open() override { return std::vector<bool>(plan_.frames.size(), false); }
  std::vector<PlannedOutput> survey() override {
    return {{"-", plan_.frames, OutputAction::New, "written to standard output", {}}};
  }

  void encode(FrameSlot& s) override {
    s.bytes = encodeFrame(*encoder_, frameView(s, plan_.anim.fps));
    s.size = s.bytes.size();
  }

  void publish(const std::vector<FrameSlot*>& slots) override {
    for (const FrameSlot* s : slots) {
      out_.write(s->bytes.data(), static_cast<std::streamsize>(s->bytes.size()));
      out_.flush();
      if (!out_) fail(ErrorKind::IoError, "<stdout>", "write failed");
    }
  }

  std::vector<std::string> finish() override { return {}; }
  void abandon() noexcept override {}

 private:
  const JobPlan& plan_;
  std::ostream& out_;
  std::unique_ptr<FrameEncoder> encoder_;
};

}  // namespace

std::unique_ptr<OutputTarget> makeStdoutTarget(const JobPlan& plan, const DeformOptions& o) {
  return std::make_unique<StdoutTarget>(plan, o);
}

}  // namespace fcd
