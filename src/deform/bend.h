// The bend targets Ba(c): Barr's length-preserving bend (Barr 1984), driven by a factor curve.
//
// The channel's value θ(s) (radians after angle_scale) turns the cross-section at s about axis
// a, right-handed as the R targets do; the spine, the line through the pivot along e_c, bends so
// that it stays perpendicular to the turned sections and keeps its length:
//   P(s) = pivot + L ∫_{s_c}^{s} R_a(θ(σ)) e_c dσ,
//   p'   = P(s) + R_a(θ(s)) Π (p − pivot),   Π = I − e_c e_cᵀ,
// with L the domain's extent along e_c, s the point's and s_c the pivot's normalised coordinate.
// Beyond the curve's range θ holds, so the mesh there continues straight along the tangent.
// With θ linear between two limits this is Blender's Simple Deform Bend about its origin.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "anim/animation.h"
#include "anim/key_blend.h"
#include "core/vec.h"
#include "deform/domain.h"

namespace fcd {

// The target's name as in a description: "Bz(u)".
std::string bendTargetName(int axis, int coord);

// More sub-spans than this in one frame (about 4 MB of tables; θ turning by some 30,000 rad
// where it is not linear) is refused rather than attempted.
inline constexpr std::size_t kMaxBendSubSpans = std::size_t{1} << 16;

// One frame of a bend target: the integral tables, built once per frame, applied per vertex.
//
// Where θ is linear in s (degree-1 "points" curves, degree-1 "values" curves with equal
// weights, blends of these, and wherever every curve holds its end value) the spine integral is
// in closed form. Elsewhere it is 8-point Gauss–Legendre on sub-spans over which θ turns at most
// 0.5 rad and on which the rule agrees with itself on the two halves to 1e-14 per unit of s (or
// to the rounding noise of θ, where that is larger); a points curve alone is integrated over its
// own parameter t (ds = s'(t) dt), so that the nodes need no parameter solve. A vertex needs one
// binary search and one integral from its span's start, independent of every other vertex, so
// the result does not depend on the thread count.
class BendFrame {
 public:
  // |axis| 0 x, 1 y, 2 z (what the sections turn about), |coord| 0 u, 1 v, 2 w (the spine),
  // different. |channel| must outlive the frame. Throws fcd::Error (DataInvalid) naming the
  // target when the spine axis has zero extent in |map|, or when θ turns so fast that the
  // quadrature would need more than kMaxBendSubSpans sub-spans.
  BendFrame(int axis, int coord, const Channel& channel, const KeyBlend& blend,
            const DomainMap& map);

  // |p| in the deformer's local coordinates (the position after T/S/R). When |jacobian| is not
  // null it holds ∂p/∂x of the steps before on input and the chained Jacobian on output.
  Vec3 apply(Vec3 p, Mat3* jacobian) const;

  // The number of table entries (breaks and quadrature sub-spans): a measure of the frame cost.
  size_t spanCount() const { return spans_.size(); }

 private:
  // A span of s from |start| to the next entry's start; the last entry holds to +∞, and before
  // the first θ holds too.
  struct Span {
    double start;
    double theta;    // θ(start)
    double cos_int;  // ∫ cos θ from the first entry's start to |start|
    double sin_int;  // ∫ sin θ, likewise
    double param;    // t(start) when integrating over a points curve's parameter, else 0
    bool linear;     // θ linear over the span: closed form, else quadrature
  };

  double theta(double s) const;
  [[noreturn]] void failTooFast() const;
  // ∫ cos θ and ∫ sin θ from the first entry's start to |s|; |theta_s| is θ(s).
  void integral(double s, double theta_s, double& cos_int, double& sin_int) const;
  // ∫ cos θ and ∫ sin θ over [a, b] by the 8-point rule, in s or over the parameter from |ta|
  // to |tb|.
  void quadrature(double a, double b, double& cos_int, double& sin_int) const;
  void quadratureInParameter(double ta, double tb, double& cos_int, double& sin_int) const;
  void spanIntegral(double a, double ta, double b, double tb, double& cos_int,
                    double& sin_int) const;
  double paramAt(double s) const;
  void addQuadratureSpans(double a, double b, int depth);

  int axis_, coord_, in_plane_i_, in_plane_j_;
  const Channel* channel_;
  KeyBlend blend_;
  double angle_scale_;
  bool points_form_ = false;                  // θ needs a parameter solve somewhere
  const FactorCurve* param_curve_ = nullptr;  // the one points curve of θ, if so
  double origin_, inv_extent_, length_;
  Vec3 pivot_;
  double pivot_cos_int_ = 0, pivot_sin_int_ = 0;  // the integrals up to s_c
  std::vector<Span> spans_;
  std::vector<double> starts_;  // spans_[i].start, for the binary search
};

}  // namespace fcd
