// The deformation at one vertex from its factor-curve values (Jin, Bao & Peng 1996, §2):
//   t_a = Σ_c T_a(c),  s_a = Π_c S_a(c),  r_a = Σ_c R_a(c),
//   p' = pivot + R(r) (s ⊙ (p − pivot)) + t,   R = R_third · R_second · R_first.
// With S only this is Barr's taper, with Rz(w) only Barr's twist (Barr 1984).
// The Jacobian J = ∂p'/∂p follows by the chain rule through q = (p − min) / extent.
#pragma once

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
Vec3 deformVertex(const DomainMap& map, Vec3 p, const VertexFactors& f, Mat3* jacobian);

}  // namespace fcd
