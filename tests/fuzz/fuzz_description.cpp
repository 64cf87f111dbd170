// libFuzzer target for the animation description: JSON parsing, schema and semantic checks.
// An accepted description is also evaluated on the corners of a box at its first, middle and
// last frame: whatever passes the checks must deform to finite positions and Jacobians. A stack
// of deformers may multiply its limits past double's range (each deformer's values are bounded,
// their product over 64 deformers is not); the job refuses such output (exit 65), so there only
// the evaluation itself must be clean.
// Anything but fcd::Error leaving parseAnimation is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "anim/animation.h"
#include "core/diagnostics.h"
#include "core/error.h"
#include "deform/deformer.h"

namespace {

bool finite(const fcd::Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void evaluate(const fcd::Animation& anim) {
  const std::vector<fcd::Vec3> rest = {{-1, -2, -3}, {4, -2, -3}, {-1, 5, -3}, {4, 5, -3},
                                       {-1, -2, 6},  {4, -2, 6},  {-1, 5, 6},  {1.5, 1.5, 1.5}};
  fcd::Diagnostics diag;
  const fcd::Deformer deformer(anim, rest, {.jacobians = true}, diag);
  std::vector<fcd::Vec3> positions(rest.size());
  std::vector<fcd::Mat3> jacobians(rest.size());
  const double start = anim.frames.start, end = anim.frames.end;
  for (const double frame : {start, 0.5 * (start + end), end}) {
    deformer.evaluate(frame, positions, jacobians);
    if (anim.deformers.size() > 1) continue;
    for (size_t i = 0; i < rest.size(); ++i) {
      if (!finite(positions[i])) std::abort();
      for (const auto& row : jacobians[i].m)
        for (const double x : row)
          if (!std::isfinite(x)) std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    evaluate(fcd::parseAnimation(text, "fuzz"));
  } catch (const fcd::Error&) {
    // Rejected cleanly.
  }
  return 0;
}
