#include "anim/key_blend.h"

#include <algorithm>

namespace fcd {

double timeFactor(const Channel& channel, double frame, const FrameRange& range) {
  if (!channel.time_curve) return 1.0;
  const FactorCurve& tc = *channel.time_curve;
  if (tc.isPointsForm()) return tc.evaluate(frame).value;
  const double span = static_cast<double>(range.end) - range.start;
  const double s = span > 0 ? (frame - range.start) / span : 0.0;
  return tc.evaluate(s).value;
}

KeyBlend keyBlendAt(const Channel& channel, double frame, const FrameRange& range) {
  const double scale = channel.amplitude * timeFactor(channel, frame, range);
  const auto& keys = channel.keys;
  const int last = static_cast<int>(keys.size()) - 1;
  KeyBlend b;
  if (frame <= keys.front().frame) {
    b.k0 = b.k1 = 0;
  } else if (frame >= keys.back().frame) {
    b.k0 = b.k1 = last;
  } else {
    const auto it = std::upper_bound(keys.begin(), keys.end(), frame,
                                     [](double f, const Key& k) { return f < k.frame; });
    const int k1 = static_cast<int>(it - keys.begin());
    b.k0 = k1 - 1;
    b.k1 = k1;
    if (channel.interpolation == Interpolation::Step) {
      b.k1 = b.k0;
    } else {
      const double t1 = keys[b.k0].frame, t2 = keys[b.k1].frame;
      b.w0 = scale * ((t2 - frame) / (t2 - t1));
      b.w1 = scale * ((frame - t1) / (t2 - t1));
      return b;
    }
  }
  b.w0 = scale;
  b.w1 = 0.0;
  return b;
}

CurveSample sampleChannel(const Channel& channel, const KeyBlend& blend, double s) {
  const CurveSample a = channel.keys[blend.k0].curve.evaluate(s);
  if (blend.w1 == 0.0) return {blend.w0 * a.value, blend.w0 * a.slope};
  const CurveSample b = channel.keys[blend.k1].curve.evaluate(s);
  return {blend.w0 * a.value + blend.w1 * b.value, blend.w0 * a.slope + blend.w1 * b.slope};
}

}  // namespace fcd
