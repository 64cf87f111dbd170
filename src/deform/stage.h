// One deformer of a stack (description version 2), prepared for evaluation. A stage takes its
// input positions into its local space, combines its T, S and R curves there (combine.h),
// bends the result (bend.h), weights the whole by its masks, and maps it back:
//   q = Rᵀ (p − origin),  q' = mask(bend(combine(q))),  p' = origin + R q'.
// Jacobians chain: J = R J_local Rᵀ · J_input. A version-1 description is one stage whose space
// is the identity and that has no bend or mask; it skips every step but the combine, so its
// results are the very doubles of the paper's method. A stage with a lattice applies all of
// this to its control points and moves the vertices with the lattice (deform/lattice.h).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "anim/animation.h"
#include "anim/key_blend.h"
#include "core/diagnostics.h"
#include "deform/bend.h"
#include "deform/combine.h"
#include "deform/domain.h"

namespace fcd {

struct Stage {
  const DeformerSpec* spec = nullptr;
  DomainMap map;                   // on the rest box in local coordinates (or explicit)
  int slot_channel[kTargetCount];  // per T/S/R slot, the channel setting it or -1
  bool active[kTargetCount];       // slot_channel >= 0
  int bend = -1;                   // the bend channel, or -1
  std::vector<int> masks;          // the mask channels
  bool after_combine = false;      // a bend, masks or a space: more than the combine
};

// The bounding box of |points| in |space|'s local coordinates.
Box localBoundingBox(const Space& space, std::span<const Vec3> points);

// |rest| are the rest positions in world coordinates; the stage's default domain is their box
// in its local coordinates. |diag| (when given) hears about flat domain axes.
Stage makeStage(const DeformerSpec& spec, std::span<const Vec3> rest, Diagnostics* diag);

// A stage at one frame: the key blends of each channel and the bend's spine.
struct StageFrame {
  DomainMap map;  // the stage's, or the input's box at this frame ("domain": "input")
  CombinePlan combine;
  std::vector<KeyBlend> blends;  // per channel
  std::optional<BendFrame> bend;
  // With a lattice: its control points' displacements P' − P (local units, i fastest).
  std::vector<Vec3> lattice_delta;
};

// |input_box| is the box of the stage's input at |frame| in its local coordinates, needed (and
// used) only for "domain": "input".
StageFrame planStageFrame(const Stage& stage, const FrameRange& range, double frame,
                          const Box* input_box);

// The steps after the combine, in local coordinates: |q| the stage's local input, |coords| its
// normalised coordinates, |combined| the combine's output and, with |jacobian|, ∂combined/∂q
// on input and the whole stage's local Jacobian on output.
Vec3 finishStage(const Stage& stage, const StageFrame& frame, Vec3 q, Vec3 coords, Vec3 combined,
                 Mat3* jacobian);

// The whole stage on a local point |q| as on a vertex (combine, bend, masks), no lattice; with
// |jacobian|, its local Jacobian.
Vec3 stageLocal(const Stage& stage, const StageFrame& frame, Vec3 q, Mat3* jacobian);

// A lattice stage on a local point |q|: q plus the lattice's displacement there.
Vec3 latticeLocal(const Stage& stage, const StageFrame& frame, Vec3 q, Mat3* jacobian);

// A local result back in world coordinates, its local Jacobian with it: R J Rᵀ.
Vec3 stageToWorld(const Stage& stage, Vec3 local, Mat3* jacobian);

// One world point through the whole stage, straight from the curves. With |jacobian|, the
// stage's Jacobian goes there; with |chain|, it is multiplied onto the ∂p/∂x of the stages
// before that |jacobian| holds on input.
Vec3 stagePoint(const Stage& stage, const StageFrame& frame, Vec3 p, Mat3* jacobian, bool chain);

// stagePoint for every point of |positions| in place, chaining |jacobians| when not empty; the
// same doubles, in batches.
void stageRange(const Stage& stage, const StageFrame& frame, std::span<Vec3> positions,
                std::span<Mat3> jacobians);

}  // namespace fcd
