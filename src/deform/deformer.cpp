#include "deform/deformer.h"

#include <cassert>

namespace fcd {

Deformer::Deformer(const Animation& anim, std::span<const Vec3> rest,
                   const DeformerOptions& options, Diagnostics& diag)
    : anim_(anim), rest_(rest), jacobians_(options.jacobians) {
  map_ = makeDomainMap(anim, boundingBox(rest), diag);
  coords_.resize(rest.size());
  for (size_t i = 0; i < rest.size(); ++i) coords_[i] = map_.normalise(rest[i]);

  std::size_t keys = 0;
  for (const Channel& c : anim.channels) keys += c.keys.size();
  const std::size_t per_key = rest.size() * sizeof(double) * (jacobians_ ? 2 : 1);
  if (keys == 0 || per_key == 0 || keys > options.table_budget / per_key) return;

  // The exact curve evaluation (and parameter solve, for points curves) happens here once.
  tables_.resize(anim.channels.size());
  for (size_t c = 0; c < anim.channels.size(); ++c) {
    const Channel& ch = anim.channels[c];
    tables_[c].resize(ch.keys.size());
    for (size_t k = 0; k < ch.keys.size(); ++k) {
      KeyTable& t = tables_[c][k];
      t.value.resize(rest.size());
      if (jacobians_) t.slope.resize(rest.size());
      const FactorCurve& curve = ch.keys[k].curve;
      const int coord = ch.target.coord;
      for (size_t i = 0; i < rest.size(); ++i) {
        const CurveSample s = curve.evaluate(coords_[i][coord]);
        t.value[i] = s.value;
        if (jacobians_) t.slope[i] = s.slope;
      }
    }
  }
}

void Deformer::blendsAt(double frame, std::vector<KeyBlend>& out) const {
  out.resize(anim_.channels.size());
  for (size_t c = 0; c < anim_.channels.size(); ++c)
    out[c] = keyBlendAt(anim_.channels[c], frame, anim_.frames);
}

template <bool kJacobian>
void Deformer::evaluateRange(const std::vector<KeyBlend>& blends, size_t begin, size_t end,
                             std::span<Vec3> positions, std::span<Mat3> jacobians) const {
  VertexFactors f;
  const size_t channels = anim_.channels.size();
  for (size_t i = begin; i < end; ++i) {
    f.reset();
    for (size_t c = 0; c < channels; ++c) {
      const KeyBlend& b = blends[c];
      const int slot = anim_.channels[c].target.index();
      if (!tables_.empty()) {
        const KeyTable& t0 = tables_[c][b.k0];
        const KeyTable& t1 = tables_[c][b.k1];
        if (b.w1 == 0.0) {
          f.value[slot] = b.w0 * t0.value[i];
          if constexpr (kJacobian) f.slope[slot] = b.w0 * t0.slope[i];
        } else {
          f.value[slot] = b.w0 * t0.value[i] + b.w1 * t1.value[i];
          if constexpr (kJacobian) f.slope[slot] = b.w0 * t0.slope[i] + b.w1 * t1.slope[i];
        }
      } else {
        const CurveSample s =
            sampleChannel(anim_.channels[c], b, coords_[i][anim_.channels[c].target.coord]);
        f.value[slot] = s.value;
        f.slope[slot] = s.slope;
      }
    }
    if constexpr (kJacobian)
      positions[i] = deformVertex(map_, rest_[i], f, &jacobians[i]);
    else
      positions[i] = deformVertex(map_, rest_[i], f, nullptr);
  }
}

void Deformer::evaluate(double frame, std::span<Vec3> positions,
                        std::span<Mat3> jacobians) const {
  assert(positions.size() == rest_.size());
  assert(jacobians.empty() || (jacobians_ && jacobians.size() == rest_.size()));
  std::vector<KeyBlend> blends;
  blendsAt(frame, blends);
  if (jacobians.empty())
    evaluateRange<false>(blends, 0, rest_.size(), positions, jacobians);
  else
    evaluateRange<true>(blends, 0, rest_.size(), positions, jacobians);
}

Vec3 Deformer::deformPoint(double frame, Vec3 p, Mat3* jacobian) const {
  std::vector<KeyBlend> blends;
  blendsAt(frame, blends);
  const Vec3 q = map_.normalise(p);
  VertexFactors f;
  f.reset();
  for (size_t c = 0; c < anim_.channels.size(); ++c) {
    const Channel& ch = anim_.channels[c];
    const CurveSample s = sampleChannel(ch, blends[c], q[ch.target.coord]);
    f.value[ch.target.index()] = s.value;
    f.slope[ch.target.index()] = s.slope;
  }
  return deformVertex(map_, p, f, jacobian);
}

}  // namespace fcd
