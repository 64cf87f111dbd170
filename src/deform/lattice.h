// Free-form deformation by a deformer's lattice (anim/lattice_spec.h). With (u, v, w) a point's
// normalised coordinates and P_ijk the rest grid of the domain, the point moves by the
// lattice's displacement, p' = p + Σ W_ijk(u, v, w) (P'_ijk − P_ijk), so an unmoved lattice
// moves nothing whatever the weights. W is a tensor product of one basis per direction:
//   bernstein: B_i^{l−1}(u), u clamped to [0, 1] (Sederberg and Parry 1986);
//   bspline, linear: Blender's Lattice modifier, the uniform cubic B-spline or the hat function
//     on the index coordinate u·(l−1), over the 4 (or 2) nearest points, indices clamped.
// The Jacobian is I + Σ (P' − P) ∇Wᵀ, ∇W through the normalisation by the domain's extent.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "anim/animation.h"
#include "anim/lattice_spec.h"
#include "core/vec.h"
#include "deform/domain.h"
#include "deform/kernel_simd.h"

namespace fcd {

// Basis values per direction and point: at most 64 (Bernstein on 64 points).
inline constexpr int kMaxLatticeSupport = kMaxLatticePointsPerAxis;

// How many basis values a point has along a direction of |points| control points.
int latticeSupport(LatticeInterpolation kind, int points);

// The basis along one direction at normalised coordinate |u|: latticeSupport() values into |w|
// and their derivatives d/du into |dw| (when not null), for the control points first, first + 1,
// ... (indices outside 0..points−1 stand for the nearest edge point). Returns first.
int latticeBasis(LatticeInterpolation kind, int points, double u, double* w, double* dw);

// The rest grid point (i, j, k) of |map|'s domain, in local coordinates.
Vec3 latticeRestPoint(const DomainMap& map, const std::array<int, 3>& points, int i, int j, int k);

// The keyed offsets at |frame|, blended (all zero without keys), into |out| (l·m·n entries).
void latticeOffsetsAt(const LatticeSpec& spec, double frame, std::vector<Vec3>& out);

// One point's basis along the three directions, as latticeBasis gives them.
struct LatticePointBasis {
  int first[3];
  int count[3];
  const double* w[3];
  const double* dw[3];  // null without Jacobians
};

// Σ W (P' − P) for control-point displacements |delta| (l·m·n, i fastest); with |jacobian|,
// I + Σ (P' − P) ∇Wᵀ there (needs the dw), |inv_extent| the map's 1 / extent.
Vec3 latticeDisplacement(const std::array<int, 3>& points, std::span<const Vec3> delta,
                         const LatticePointBasis& basis, Vec3 inv_extent, Mat3* jacobian);

// The same at normalised coordinates |coords|, the basis computed on the spot.
Vec3 latticeDisplacementAt(const LatticeSpec& spec, std::span<const Vec3> delta, Vec3 coords,
                           Vec3 inv_extent, Mat3* jacobian);

// latticeDisplacementAt without a Jacobian for a Bernstein lattice at every point of |coords|,
// into |out|, several vertices at a time on |path| (kernel_simd.h: 4 with AVX2, 2 with SSE2; it
// must be available), the rest one at a time. The very doubles latticeDisplacementAt gives.
void bernsteinDisplacements(const LatticeSpec& spec, std::span<const Vec3> delta,
                            std::span<const Vec3> coords, std::span<Vec3> out, KernelPath path);

// Every vertex's basis, computed once per job from its rest coordinates (they do not change
// between frames): per direction, latticeSupport() values per vertex, and their derivatives
// when |slopes|. latticeDisplacement on these gives the very doubles of latticeDisplacementAt.
class LatticeWeights {
 public:
  // Bytes the weights of |vertices| points take, to check against a budget before building.
  static std::size_t bytes(const LatticeSpec& spec, std::size_t vertices, bool slopes);
  LatticeWeights(const LatticeSpec& spec, std::span<const Vec3> coords, bool slopes);
  // Fills a part [begin, end) of the table (for building it over several threads).
  void fill(std::span<const Vec3> coords, std::size_t begin, std::size_t end);
  LatticePointBasis at(std::size_t vertex) const;

 private:
  LatticeInterpolation kind_;
  std::array<int, 3> points_;
  int count_[3];
  bool slopes_;
  std::vector<int> first_[3];
  std::vector<double> w_[3], dw_[3];
};

}  // namespace fcd
