#include "anim/key_blend.h"

#include <algorithm>

#include "anim/extend.h"

namespace fcd {

namespace {

// A time curve at |frame|: "points" abscissas are frames, "values" span the description's range.
double readTimeCurve(const FactorCurve& tc, double frame, const FrameRange& range) {
  if (tc.isPointsForm()) return tc.evaluate(frame).value;
  const double span = static_cast<double>(range.end) - range.start;
  const double s = span > 0 ? (frame - range.start) / span : 0.0;
  return tc.evaluate(s).value;
}

// Smooth key curves: the Hermite weights of their frames.
KeyBlend smoothWeights(const std::vector<Key>& keys, int k, double frame) {
  std::vector<double> frames;
  frames.reserve(keys.size());
  for (const Key& key : keys) frames.push_back(key.frame);
  return hermiteKeyWeights(frames, k, frame);
}

}  // namespace

// Keys k and k+1 at |frame| in (t_k, t_k+1), expanded over the keys the Catmull-Rom tangents
// read: m_j = (f_j+1 − f_j−1) / (t_j+1 − t_j−1) inside, 0 at the ends.
KeyBlend hermiteKeyWeights(const std::vector<double>& frames, int k, double frame) {
  const int last = static_cast<int>(frames.size()) - 1;
  const double t0 = frames[k], t1 = frames[k + 1], h = t1 - t0;
  const double x = (frame - t0) / h, x2 = x * x, x3 = x2 * x;
  const double h00 = 2 * x3 - 3 * x2 + 1, h10 = x3 - 2 * x2 + x;
  const double h01 = -2 * x3 + 3 * x2, h11 = x3 - x2;
  KeyBlend b;
  b.count = 0;
  const auto add = [&](int key, double w) {
    b.key[b.count] = key;
    b.weight[b.count++] = w;
  };
  const bool inner0 = k > 0, inner1 = k + 1 < last;
  const double a = inner0 ? h10 * h / (t1 - frames[k - 1]) : 0.0;
  const double c = inner1 ? h11 * h / (frames[k + 2] - t0) : 0.0;
  if (inner0) add(k - 1, -a);
  add(k, h00 - c);
  add(k + 1, h01 + a);
  if (inner1) add(k + 2, c);
  return b;
}

double timeFactor(const Channel& channel, double frame, const FrameRange& range) {
  return channel.time_curve ? readTimeCurve(*channel.time_curve, frame, range) : 1.0;
}

double offsetAt(const Channel& channel, double frame, const FrameRange& range) {
  return channel.offset ? readTimeCurve(*channel.offset, frame, range) : 0.0;
}

KeyBlend keyWeightsAt(const Channel& channel, double frame) {
  const auto& keys = channel.keys;
  const int last = static_cast<int>(keys.size()) - 1;
  if (frame <= keys.front().frame) return KeyBlend::single(0, 1.0);
  if (frame >= keys.back().frame) return KeyBlend::single(last, 1.0);
  const auto it = std::upper_bound(keys.begin(), keys.end(), frame,
                                   [](double f, const Key& k) { return f < k.frame; });
  const int k1 = static_cast<int>(it - keys.begin());
  const int k0 = k1 - 1;
  if (channel.interpolation == Interpolation::Step) return KeyBlend::single(k0, 1.0);
  if (channel.interpolation == Interpolation::Smooth) return smoothWeights(keys, k0, frame);
  const double t1 = keys[k0].frame, t2 = keys[k1].frame;
  return KeyBlend::pair(k0, k1, (t2 - frame) / (t2 - t1), (frame - t1) / (t2 - t1));
}

KeyBlend keyBlendAt(const Channel& channel, double frame, const FrameRange& range) {
  const double scale = channel.amplitude * timeFactor(channel, frame, range);
  const KeyBlend keyed = keyWeightsAt(channel, frame);
  KeyBlend b;
  b.count = 0;
  // A term of weight 0 is left out (a frame on a key reads that key alone); linear and step
  // keep their first term always, as version 1 always did, so their doubles do not change.
  const bool smooth = channel.interpolation == Interpolation::Smooth;
  for (int i = 0; i < keyed.count; ++i) {
    const double w = scale * keyed.weight[i];
    if (w == 0.0 && (smooth || i > 0)) continue;
    b.key[b.count] = keyed.key[i];
    b.weight[b.count++] = w;
  }
  if (b.count == 0) b = KeyBlend::single(keyed.key[0], scale * keyed.weight[0]);
  if (channel.scales_change) b.bias = 1.0 - scale;
  b.shift = offsetAt(channel, frame, range);
  return b;
}

CurveSample sampleChannel(const Channel& channel, const KeyBlend& blend, double s) {
  const double x = s - blend.shift;
  double value[KeyBlend::kMaxTerms] = {}, slope[KeyBlend::kMaxTerms] = {};
  for (int i = 0; i < blend.count; ++i) {
    const CurveSample c = evaluateExtended(channel.keys[blend.key[i]].curve, channel.extend, x);
    value[i] = c.value;
    slope[i] = c.slope;
  }
  double v = blendTerms(blend, value);
  if (blend.bias != 0.0) v = blend.bias + v;
  return {v, blendTerms(blend, slope)};
}

}  // namespace fcd
