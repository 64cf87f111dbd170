// How a channel's keys combine at a frame (Jin, Bao & Peng 1996, §2; Watt's space-time form).
//
// Between keys at t1 < t2 the "linear" keyed factor is ((t2 - t) f1(s) + (t - t1) f2(s)) /
// (t2 - t1); "step" holds the earlier key; "smooth" (version 2) is the cubic Hermite blend
// with non-uniform Catmull-Rom tangents, zero at the end keys, which reads up to four keys.
// Before the first and after the last key the nearest holds. The channel's value is
// amplitude × keyed(s, t) × time_curve(t) (in version 2, for S: 1 + amplitude × time ×
// (keyed − 1)), so a frame's value at any coordinate is bias + Σ w_k · f_key[k](s − shift):
// the blend is linear in the key curves and a frame still blends cached key tables.
#pragma once

#include "anim/animation.h"

namespace fcd {

struct KeyBlend {
  static constexpr int kMaxTerms = 4;
  int count = 1;  // terms in use, at least 1
  int key[kMaxTerms] = {0, 0, 0, 0};
  double weight[kMaxTerms] = {1.0, 0.0, 0.0, 0.0};
  double bias = 0.0;   // added to the value (version 2 S); the slope does not see it
  double shift = 0.0;  // the offset: key curves are read at s - shift

  static KeyBlend single(int k, double w) { return {1, {k, 0, 0, 0}, {w, 0.0, 0.0, 0.0}}; }
  static KeyBlend pair(int k0, int k1, double w0, double w1) {
    return {2, {k0, k1, 0, 0}, {w0, w1, 0.0, 0.0}};
  }
};

// |range| is the description's own frame range, which a "values" time curve spans.
KeyBlend keyBlendAt(const Channel& channel, double frame, const FrameRange& range);

// Watt's time factor: the time curve at |frame| (1 where there is none).
double timeFactor(const Channel& channel, double frame, const FrameRange& range);

// The channel's offset at |frame| (0 where there is none), read like the time curve.
double offsetAt(const Channel& channel, double frame, const FrameRange& range);

// The smooth blend's weights at |frame| in (frames[k], frames[k+1]) over the keys it reads
// (k−1 to k+2): the cubic Hermite blend with non-uniform Catmull–Rom tangents, 0 at the ends.
// Key curves and a lattice's keyed offsets both blend by it.
KeyBlend hermiteKeyWeights(const std::vector<double>& frames, int k, double frame);

// The weights of the keyed factor alone (amplitude and time left out), Σ = 1 between keys.
KeyBlend keyWeightsAt(const Channel& channel, double frame);

// The channel's value and slope at coordinate |s| and |frame|, evaluated from the key curves.
CurveSample sampleChannel(const Channel& channel, const KeyBlend& blend, double s);

// The blend's sum over per-key samples |v| (in term order): the one expression both the
// table path and sampleChannel use, so that they give the same doubles.
inline double blendTerms(const KeyBlend& b, const double* v) {
  double r = b.weight[0] * v[0];
  if (b.count > 1) r = r + b.weight[1] * v[1];
  if (b.count > 2) r = r + b.weight[2] * v[2];
  if (b.count > 3) r = r + b.weight[3] * v[3];
  return r;
}

}  // namespace fcd
