// How a channel's keys combine at a frame (Jin, Bao & Peng 1996, §2; Watt's space-time form).
//
// Between keys at t1 < t2 the keyed factor is ((t2 - t) f1(s) + (t - t1) f2(s)) / (t2 - t1);
// "step" holds the earlier key; before the first and after the last key the nearest holds.
// The channel's value is amplitude × keyed(s, t) × time_curve(t), so a frame's value at any
// coordinate is w0 · f_k0(s) + w1 · f_k1(s) with the weights below.
#pragma once

#include "anim/animation.h"

namespace fcd {

struct KeyBlend {
  int k0 = 0, k1 = 0;
  double w0 = 1.0, w1 = 0.0;
};

// |range| is the description's own frame range, which a "values" time curve spans.
KeyBlend keyBlendAt(const Channel& channel, double frame, const FrameRange& range);

// Watt's time factor: the time curve at |frame| (1 where there is none).
double timeFactor(const Channel& channel, double frame, const FrameRange& range);

// The channel's value and slope at coordinate |s| and |frame|, evaluated from the key curves.
CurveSample sampleChannel(const Channel& channel, const KeyBlend& blend, double s);

}  // namespace fcd
