// The per-frame kernel. Built once from a checked animation and the rest positions, it caches
// what does not change between frames: each vertex's normalised coordinates and, within a
// memory budget, every key curve's value and slope at every vertex (a stencil table in the
// manner of OpenSubdiv), so that a frame is a blend of cached arrays. Frames are independent:
// evaluate() may run for several frames at once from different threads.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "anim/animation.h"
#include "anim/key_blend.h"
#include "core/diagnostics.h"
#include "deform/combine.h"
#include "deform/domain.h"

namespace fcd {

struct DeformerOptions {
  bool jacobians = false;                  // whether evaluate() may be asked for Jacobians
  std::size_t table_budget = 512u << 20;   // bytes of key tables; above it, evaluate on the fly
};

class Deformer {
 public:
  // |rest| must stay alive and unchanged for the Deformer's lifetime.
  Deformer(const Animation& anim, std::span<const Vec3> rest, const DeformerOptions& options,
           Diagnostics& diag);

  // Deformed positions at |frame| into |positions| (size = vertex count), and Jacobians
  // ∂p'/∂p into |jacobians| when it is not empty (needs options.jacobians).
  void evaluate(double frame, std::span<Vec3> positions, std::span<Mat3> jacobians) const;

  // One point, straight from the curves (no tables): for tests, plots and single samples.
  Vec3 deformPoint(double frame, Vec3 p, Mat3* jacobian) const;

  const DomainMap& domain() const { return map_; }
  std::size_t vertexCount() const { return rest_.size(); }
  bool usesTables() const { return !tables_.empty(); }

 private:
  struct KeyTable {
    std::vector<double> value, slope;  // per vertex
  };
  void blendsAt(double frame, std::vector<KeyBlend>& out) const;
  template <bool kJacobian>
  void evaluateRange(const std::vector<KeyBlend>& blends, size_t begin, size_t end,
                     std::span<Vec3> positions, std::span<Mat3> jacobians) const;

  const Animation& anim_;
  std::span<const Vec3> rest_;
  DomainMap map_;
  bool jacobians_ = false;
  std::vector<Vec3> coords_;                   // normalised (u, v, w) per vertex
  std::vector<std::vector<KeyTable>> tables_;  // [channel][key], empty when over budget
};

}  // namespace fcd
