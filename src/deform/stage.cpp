#include "deform/stage.h"

#include <algorithm>

#include "core/error.h"
#include "deform/lattice.h"

namespace fcd {

namespace {

Mat3 transposed(const Mat3& a) {
  Mat3 t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t.m[i][j] = a.m[j][i];
  return t;
}

}  // namespace

Box localBoundingBox(const Space& space, std::span<const Vec3> points) {
  if (space.identity) return boundingBox(points);
  Box box;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 q = space.toLocal(points[i]);
    if (i == 0) {
      box = {q, q};
      continue;
    }
    for (int a = 0; a < 3; ++a) {
      box.min[a] = std::min(box.min[a], q[a]);
      box.max[a] = std::max(box.max[a], q[a]);
    }
  }
  return box;
}

namespace {

// p_out = q + m (p' − q), J = I + m (J' − I) + (p' − q) ∇mᵀ, m the product of the masks.
Vec3 applyMasks(const Stage& stage, const StageFrame& frame, Vec3 q, Vec3 coords, Vec3 moved,
                Mat3* jacobian) {
  const auto& channels = stage.spec->channels;
  const std::size_t n = stage.masks.size();
  double value[3], slope[3];  // at most one mask per coordinate
  int coord[3];
  double m = 1.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Channel& ch = channels[stage.masks[k]];
    coord[k] = ch.target.coord;
    const CurveSample s = sampleChannel(ch, frame.blends[stage.masks[k]], coords[coord[k]]);
    value[k] = s.value;
    slope[k] = s.slope * frame.map.inv_extent[coord[k]];  // d/dq from d/ds
    m *= value[k];
  }
  const Vec3 d = moved - q;
  if (jacobian) {
    Vec3 grad{0, 0, 0};
    for (std::size_t k = 0; k < n; ++k) {
      double others = 1.0;
      for (std::size_t j = 0; j < n; ++j)
        if (j != k) others *= value[j];
      grad[coord[k]] += slope[k] * others;
    }
    Mat3& J = *jacobian;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double blended =
            m == 1.0 ? J.m[i][j] : (i == j ? 1.0 : 0.0) + m * (J.m[i][j] - (i == j ? 1.0 : 0.0));
        J.m[i][j] = blended + d[i] * grad[j];
      }
  }
  // A weight of exactly 1 or 0 gives the deformer's result or its input exactly.
  return m == 1.0 ? moved : m == 0.0 ? q : q + m * d;
}

}  // namespace

Stage makeStage(const DeformerSpec& spec, std::span<const Vec3> rest, Diagnostics* diag) {
  Stage s;
  s.spec = &spec;
  s.map =
      makeDomainMap(spec, spec.domain ? *spec.domain : localBoundingBox(spec.space, rest), diag);
  std::fill(std::begin(s.slot_channel), std::end(s.slot_channel), -1);
  for (std::size_t c = 0; c < spec.channels.size(); ++c) {
    const Target& t = spec.channels[c].target;
    if (t.isFactor())
      s.slot_channel[t.index()] = static_cast<int>(c);
    else if (t.op == Op::Bend)
      s.bend = static_cast<int>(c);
    else
      s.masks.push_back(static_cast<int>(c));
  }
  for (int i = 0; i < kTargetCount; ++i) s.active[i] = s.slot_channel[i] >= 0;
  s.after_combine = s.bend >= 0 || !s.masks.empty() || !spec.space.identity;
  if (s.bend >= 0) {
    const Target& t = spec.channels[s.bend].target;
    if (!(s.map.extent[t.coord] > 0))
      fail(ErrorKind::DataInvalid, "deformer" + (spec.name.empty() ? "" : " \"" + spec.name + "\""),
           t.name() + ": the bend's spine axis " + "xyz"[t.coord] +
               " has zero extent in the domain; give the deformer a domain that extends along it");
  }
  return s;
}

StageFrame planStageFrame(const Stage& stage, const FrameRange& range, double frame,
                          const Box* input_box) {
  StageFrame f;
  f.map = stage.spec->domain_from_input && input_box
              ? makeDomainMap(*stage.spec, *input_box, nullptr)
              : stage.map;
  f.combine = makeCombinePlan(f.map, stage.active);
  f.blends.reserve(stage.spec->channels.size());
  for (const Channel& ch : stage.spec->channels) f.blends.push_back(keyBlendAt(ch, frame, range));
  if (stage.bend >= 0) {
    const Channel& ch = stage.spec->channels[stage.bend];
    f.bend.emplace(ch.target.axis, ch.target.coord, ch, f.blends[stage.bend], f.map);
  }
  if (stage.spec->lattice) {
    // The control points: the rest grid plus the keyed offsets, then the stage as on a vertex.
    const LatticeSpec& lattice = *stage.spec->lattice;
    latticeOffsetsAt(lattice, frame, f.lattice_delta);
    std::size_t c = 0;
    for (int k = 0; k < lattice.points[2]; ++k)
      for (int j = 0; j < lattice.points[1]; ++j)
        for (int i = 0; i < lattice.points[0]; ++i, ++c) {
          const Vec3 rest = latticeRestPoint(f.map, lattice.points, i, j, k);
          f.lattice_delta[c] = stageLocal(stage, f, rest + f.lattice_delta[c], nullptr) - rest;
        }
  }
  return f;
}

Vec3 finishStage(const Stage& stage, const StageFrame& frame, Vec3 q, Vec3 coords, Vec3 combined,
                 Mat3* jacobian) {
  Vec3 out = combined;
  if (frame.bend) out = frame.bend->apply(out, jacobian);
  if (!stage.masks.empty()) out = applyMasks(stage, frame, q, coords, out, jacobian);
  return out;
}

Vec3 stageToWorld(const Stage& stage, Vec3 local, Mat3* jacobian) {
  const Space& space = stage.spec->space;
  if (space.identity) return local;
  if (jacobian) *jacobian = space.rotation * (*jacobian * transposed(space.rotation));
  return space.toWorld(local);
}

Vec3 stageLocal(const Stage& stage, const StageFrame& frame, Vec3 q, Mat3* jacobian) {
  const Vec3 coords = frame.map.normalise(q);
  VertexFactors f;
  f.reset();
  for (int slot = 0; slot < kTargetCount; ++slot) {
    const int c = stage.slot_channel[slot];
    if (c < 0) continue;
    const Channel& ch = stage.spec->channels[c];
    const CurveSample s = sampleChannel(ch, frame.blends[c], coords[ch.target.coord]);
    f.value[slot] = s.value;
    f.slope[slot] = s.slope;
  }
  Vec3 out = deformVertex(frame.map, q, f, jacobian);
  if (stage.after_combine) out = finishStage(stage, frame, q, coords, out, jacobian);
  return out;
}

Vec3 latticeLocal(const Stage& stage, const StageFrame& frame, Vec3 q, Mat3* jacobian) {
  return q + latticeDisplacementAt(*stage.spec->lattice, frame.lattice_delta,
                                   frame.map.normalise(q), frame.map.inv_extent, jacobian);
}

Vec3 stagePoint(const Stage& stage, const StageFrame& frame, Vec3 p, Mat3* jacobian, bool chain) {
  const Space& space = stage.spec->space;
  const Vec3 q = space.identity ? p : space.toLocal(p);
  Mat3 local;
  Vec3 out = stage.spec->lattice ? latticeLocal(stage, frame, q, jacobian ? &local : nullptr)
                                 : stageLocal(stage, frame, q, jacobian ? &local : nullptr);
  out = stageToWorld(stage, out, jacobian ? &local : nullptr);
  if (jacobian) *jacobian = chain ? local * *jacobian : local;
  return out;
}

void stageRange(const Stage& stage, const StageFrame& frame, std::span<Vec3> positions,
                std::span<Mat3> jacobians) {
  // Batches as the first deformer's kernel has them: factors gathered, then combined by the
  // planned path, which gives deformVertex's doubles (combine.h), so this equals stagePoint.
  if (stage.spec->lattice) {
    // A lattice's curves act on its control points; each vertex takes the lattice's sum.
    for (std::size_t i = 0; i < positions.size(); ++i)
      positions[i] =
          stagePoint(stage, frame, positions[i], jacobians.empty() ? nullptr : &jacobians[i], true);
    return;
  }
  constexpr std::size_t kBatch = 32;
  const Space& space = stage.spec->space;
  VertexFactors f[kBatch];
  for (VertexFactors& v : f) v.reset();
  Vec3 q[kBatch], coords[kBatch], out[kBatch];
  Mat3 local[kBatch];
  const bool jac = !jacobians.empty();
  for (std::size_t b = 0; b < positions.size(); b += kBatch) {
    const std::size_t n = std::min(kBatch, positions.size() - b);
    for (std::size_t k = 0; k < n; ++k) {
      q[k] = space.identity ? positions[b + k] : space.toLocal(positions[b + k]);
      coords[k] = frame.map.normalise(q[k]);
    }
    for (int slot = 0; slot < kTargetCount; ++slot) {
      const int c = stage.slot_channel[slot];
      if (c < 0) continue;
      const Channel& ch = stage.spec->channels[c];
      for (std::size_t k = 0; k < n; ++k) {
        const CurveSample cs = sampleChannel(ch, frame.blends[c], coords[k][ch.target.coord]);
        f[k].value[slot] = cs.value;
        f[k].slope[slot] = cs.slope;
      }
    }
    deformVerticesPlanned(frame.combine, frame.map, q, f, n, out, jac ? local : nullptr);
    for (std::size_t k = 0; k < n; ++k) {
      Mat3* J = jac ? &local[k] : nullptr;
      Vec3 p = out[k];
      if (stage.after_combine) p = finishStage(stage, frame, q[k], coords[k], p, J);
      positions[b + k] = stageToWorld(stage, p, J);
      if (jac) jacobians[b + k] = local[k] * jacobians[b + k];
    }
  }
}

}  // namespace fcd
