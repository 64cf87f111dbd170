// The deformation at one vertex from its factor-curve values (Jin, Bao & Peng 1996, §2):
//   t_a = Σ_c T_a(c),  s_a = Π_c S_a(c),  r_a = Σ_c R_a(c),
//   p' = pivot + R(r) (s ⊙ (p − pivot)) + t,   R = R_third · R_second · R_first.
// With S only this is Barr's taper, with Rz(w) only Barr's twist (Barr 1984).
// The Jacobian J = ∂p'/∂p follows by the chain rule through q = (p − min) / extent.
#pragma once

#include <cstddef>

#include "core/vec.h"
#include "deform/domain.h"

namespace fcd {

// The 27 curve values at a vertex and their slopes d/dq, indexed by Target::index():
// op * 9 + axis * 3 + coord. Absent curves hold 0 (T, R) or 1 (S) with slope 0.
struct VertexFactors {
  double value[27];
  double slope[27];

  void reset() {
    for (int i = 0; i < 27; ++i) {
      value[i] = (i >= 9 && i < 18) ? 1.0 : 0.0;
      slope[i] = 0.0;
    }
  }
};

// The rotation R(r) for angles |r| (radians) applied in |order|, and, when |partials| is not
// null, ∂R/∂r_a for each axis a.
Mat3 rotationMatrix(const double r[3], const std::array<int, 3>& order, Mat3* partials);

// The deformed position of rest point |p|; with |jacobian| not null, also J = ∂p'/∂p.
// The reference form: every step computed at every call.
Vec3 deformVertex(const DomainMap& map, Vec3 p, const VertexFactors& f, Mat3* jacobian);

// What deformVertex computes identically at every vertex of a frame, given which of the 27
// slots hold curves (the others keep their reset() values): a rotation axis without an R curve
// has angle +0, so its factor matrix, its derivative and the products made only of such
// factors are constants. Computing them once yields the very same doubles (IEEE arithmetic
// without contraction is deterministic), so deformVerticesPlanned equals deformVertex bit for
// bit while calling sin/cos only for the axes that turn.
struct CombinePlan {
  bool turns[3] = {false, false, false};  // by application step k (axis rotation_order[k])
  Mat3 factor[3], dfactor[3];             // step k's matrix and derivative, where constant
  bool first_two_constant = false;        // steps 0 and 1 both constant
  Mat3 f10, f1d0, d1f0;                   // F1 F0, F1 dF0, dF1 F0, where constant
  bool all_constant = false;
  int single_turn = -1;   // the one step that turns, when exactly one does
  Mat3 rot, partials[3];  // R and ∂R/∂r_a, where constant
};

// |active[i]| says whether slot i (Target::index()) is set from a curve.
CombinePlan makeCombinePlan(const DomainMap& map, const bool active[27]);

// deformVertex with |plan|'s constants for |n| vertices: out[i] (and jacobians[i] when not
// null) from p[i] and f[i], whose inactive slots must hold reset() values. The kind of rotation
// is chosen once for the batch, so the per-vertex code is inlined.
void deformVerticesPlanned(const CombinePlan& plan, const DomainMap& map, const Vec3* p,
                           const VertexFactors* f, std::size_t n, Vec3* out, Mat3* jacobians);

}  // namespace fcd
