#include "deform/bend.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/trig.h"

namespace fcd {

namespace {

// 8-point Gauss–Legendre on [−1, 1]: nodes ±x_k, weights w_k (exact to degree 15).
constexpr double kNodes[4] = {0.1834346424956498049394761, 0.5255324099163289858177390,
                              0.7966664774136267395915539, 0.9602898564975362316835609};
constexpr double kWeights[4] = {0.3626837833783619829651504, 0.3137066458778872873379622,
                                0.2223810344533744705443560, 0.1012285362903762591525314};

// Sub-span acceptance: θ turns at most this much, and the 8-point rule on the whole sub-span
// agrees with it on the two halves to this much per unit of s (the halves are far more
// accurate, so this bounds the error of the rule the vertices use).
constexpr double kMaxTurnPerSubSpan = 0.5;
constexpr double kQuadratureTolerance = 1e-14;
// Halvings of a knot span before a sub-span is accepted as it is (a width of 2^-48 of the span;
// only a pathological curve gets there).
constexpr int kMaxDepth = 48;

// sin(x)/x, 1 at 0; the series where sin x / x would lose bits.
double sinc(double x) {
  if (std::fabs(x) < 0.125) {
    const double z = x * x;
    // Truncated after x^10: the next term is below 1.5e-20.
    return 1.0 + z * (-1.0 / 6 + z * (1.0 / 120 + z * (-1.0 / 5040 +
                                                       z * (1.0 / 362880 - z * (1.0 / 39916800)))));
  }
  return sinCos(x).sin / x;
}

// ∫ cos θ and ∫ sin θ over [σ0, σ0 + Δσ] for θ linear from θ0 to θ1: Δσ cos(θm) sinc(Δθ/2) and
// Δσ sin(θm) sinc(Δθ/2), free of the cancellation in (sin θ1 − sin θ0) / θ'.
void linearIntegral(double delta, double theta0, double theta1, double& cos_int, double& sin_int) {
  const SinCos mid = sinCos(0.5 * (theta0 + theta1));
  const double factor = delta * sinc(0.5 * (theta1 - theta0));
  cos_int = factor * mid.cos;
  sin_int = factor * mid.sin;
}

// θ is linear in s over [a, b] as far as |curve| is concerned: it holds its end value there,
// or it is a degree-1 points curve (a rational line segment is still the segment), or a
// degree-1 values curve with equal weights.
bool linearOn(const FactorCurve& curve, double a, double b) {
  if (b <= curve.rangeMin() || a >= curve.rangeMax()) return true;
  if (curve.degree() != 1) return false;
  if (curve.isPointsForm()) return true;
  const auto& w = curve.weights();
  return std::all_of(w.begin(), w.end(), [&](double x) { return x == w.front(); });
}

// The s at which |curve|'s smoothness may change: its knots (values form), its abscissas
// (degree-1 points form) or the images s(t) of its knots (points form), and its range ends.
void addBreaks(const FactorCurve& curve, std::vector<double>& out) {
  if (!curve.isPointsForm()) {
    out.insert(out.end(), curve.knots().begin(), curve.knots().end());
    return;
  }
  const auto& s = curve.abscissas();
  if (curve.degree() == 1) {
    out.insert(out.end(), s.begin(), s.end());
    return;
  }
  out.push_back(s.front());
  out.push_back(s.back());
  const auto& k = curve.knots();
  for (double t : k)
    if (t > k.front() && t < k.back())
      out.push_back(std::clamp(curve.atParameter(t).s, s.front(), s.back()));
}

// Where a repeated or mirrored curve's copies of its breaks |own| fall, in curve coordinates,
// for coordinates s = x + |shift| in [kExtendedMin, kExtendedMax].
constexpr double kExtendedMin = -1.0, kExtendedMax = 2.0;
void addExtendedImages(const FactorCurve& curve, Extend mode, double shift,
                       std::vector<double>& own) {
  const double lo = curve.rangeMin(), hi = curve.rangeMax(), period = hi - lo;
  if (!(period > 0)) return;
  const double step = mode == Extend::Mirror ? 2 * period : period;
  const double first = std::floor((kExtendedMin - shift - hi) / step) - 1;
  const double last = std::ceil((kExtendedMax - shift - lo) / step) + 1;
  if ((last - first) * static_cast<double>(own.size() + 2) > static_cast<double>(kMaxBendSubSpans))
    fail(ErrorKind::DataInvalid, "",
         "a bend's repeated curve is too short for the domain (its copies would need more than " +
             std::to_string(kMaxBendSubSpans) + " spans)");
  const std::vector<double> base = own;
  for (double n = first; n <= last; ++n)
    for (const double b : base) {
      own.push_back(b + n * step);
      if (mode == Extend::Mirror) own.push_back(2 * hi - b + n * step);
    }
  std::erase_if(own,
                [&](double x) { return x + shift < kExtendedMin || x + shift > kExtendedMax; });
}

}  // namespace

std::string bendTargetName(int axis, int coord) {
  return std::string{'B', "xyz"[axis], '(', "uvw"[coord], ')'};
}

BendFrame::BendFrame(int axis, int coord, const Channel& channel, const KeyBlend& blend,
                     const DomainMap& map)
    : axis_(axis),
      coord_(coord),
      in_plane_i_((axis + 1) % 3),
      in_plane_j_((axis + 2) % 3),
      channel_(&channel),
      blend_(blend),
      angle_scale_(map.angle_scale) {
  if (axis < 0 || axis > 2 || coord < 0 || coord > 2 || axis == coord)
    fail(ErrorKind::Internal, "",
         "a bend needs a rotation axis and a different spine axis, got axis " +
             std::to_string(axis) + " and coordinate " + std::to_string(coord));
  const std::string name = bendTargetName(axis, coord);
  const char spine = "xyz"[coord];
  if (map.extent[coord] == 0.0)
    fail(ErrorKind::DataInvalid, name,
         std::string("the bend's spine axis ") + spine +
             " has zero extent in the domain; give the deformer a domain with extent along " +
             spine);
  origin_ = map.origin[coord];
  inv_extent_ = map.inv_extent[coord];
  length_ = map.extent[coord];
  pivot_ = map.pivot;

  // The curves that shape θ: the blend's terms. An offset shifts their breaks; an extension
  // repeats them (over s in [kExtendedMin, kExtendedMax]; beyond, θ holds) and makes θ no
  // longer linear where the curve is, so every span takes the quadrature.
  const double shift = blend.shift;
  const bool extended = channel.extend != Extend::Hold;
  std::vector<double> breaks;
  for (int i = 0; i < blend.count; ++i) {
    const FactorCurve& c = channel.keys[blend.key[i]].curve;
    std::vector<double> own;
    addBreaks(c, own);
    points_form_ = points_form_ || c.isPointsForm();
    if (extended) addExtendedImages(c, channel.extend, shift, own);
    for (const double x : own) breaks.push_back(x + shift);
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());

  // One points curve alone: integrate over its parameter t, ds = s'(t) dt, so that the nodes
  // need no parameter solve (θ is then w0 f(t) exactly as sampleChannel makes it).
  // (Not with an offset or an extension, which read the curve elsewhere than at s.)
  const FactorCurve& first = channel.keys[blend.key[0]].curve;
  if (blend.count == 1 && first.isPointsForm() && shift == 0.0 && !extended && blend.bias == 0.0)
    param_curve_ = &first;
  std::vector<char> linear(breaks.size() - 1, 1);
  // A sub-span turns by at most half a radian, so the turns between breaks bound the count
  // from below: refuse at once what would take long to refuse later.
  double least_sub_spans = 0;
  for (size_t b = 0; b + 1 < breaks.size(); ++b) {
    const double lo = breaks[b], hi = breaks[b + 1];
    if (extended) linear[b] = 0;
    for (int k = 0; k < blend.count && linear[b]; ++k)
      if (blend.weight[k] != 0.0 &&
          !linearOn(channel.keys[blend.key[k]].curve, lo - shift, hi - shift))
        linear[b] = 0;
    if (!linear[b]) least_sub_spans += std::fabs(theta(hi) - theta(lo)) / kMaxTurnPerSubSpan;
  }
  if (least_sub_spans > static_cast<double>(kMaxBendSubSpans)) failTooFast();
  for (size_t b = 0; b + 1 < breaks.size(); ++b) {
    if (linear[b])
      spans_.push_back({breaks[b], theta(breaks[b]), 0, 0, paramAt(breaks[b]), true});
    else
      addQuadratureSpans(breaks[b], breaks[b + 1], 0);
  }
  // Beyond the last break every curve holds its end value.
  spans_.push_back({breaks.back(), theta(breaks.back()), 0, 0, paramAt(breaks.back()), true});

  starts_.reserve(spans_.size());
  for (const Span& sp : spans_) starts_.push_back(sp.start);
  // Cumulative integrals with the very rule a vertex uses within the span, so that positions are
  // continuous where one span ends and the next starts.
  for (size_t i = 0; i + 1 < spans_.size(); ++i) {
    const Span& sp = spans_[i];
    double c = 0, s = 0;
    if (sp.linear)
      linearIntegral(spans_[i + 1].start - sp.start, sp.theta, spans_[i + 1].theta, c, s);
    else
      spanIntegral(sp.start, sp.param, spans_[i + 1].start, spans_[i + 1].param, c, s);
    spans_[i + 1].cos_int = sp.cos_int + c;
    spans_[i + 1].sin_int = sp.sin_int + s;
  }
  const double pivot_s = (pivot_[coord] - origin_) * inv_extent_;
  integral(pivot_s, theta(pivot_s), pivot_cos_int_, pivot_sin_int_);
}

void BendFrame::failTooFast() const {
  fail(ErrorKind::DataInvalid, bendTargetName(axis_, coord_),
       "the bend's angle turns too fast to integrate (more than " +
           std::to_string(kMaxBendSubSpans) +
           " sub-spans of half a radian in one frame); lower its amplitude");
}

double BendFrame::theta(double s) const {
  return angle_scale_ * sampleChannel(*channel_, blend_, s).value;
}

void BendFrame::quadrature(double a, double b, double& cos_int, double& sin_int) const {
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double c = 0, s = 0;
  for (int k = 0; k < 4; ++k) {
    const SinCos lo = sinCos(theta(mid - half * kNodes[k]));
    const SinCos hi = sinCos(theta(mid + half * kNodes[k]));
    c += kWeights[k] * (lo.cos + hi.cos);
    s += kWeights[k] * (lo.sin + hi.sin);
  }
  cos_int = half * c;
  sin_int = half * s;
}

void BendFrame::quadratureInParameter(double ta, double tb, double& cos_int,
                                      double& sin_int) const {
  const double half = 0.5 * (tb - ta), mid = 0.5 * (ta + tb);
  double c = 0, s = 0;
  for (int k = 0; k < 4; ++k) {
    const FactorCurve::ParamSample lo = param_curve_->atParameter(mid - half * kNodes[k]);
    const FactorCurve::ParamSample hi = param_curve_->atParameter(mid + half * kNodes[k]);
    const SinCos a = sinCos(angle_scale_ * (blend_.weight[0] * lo.f));
    const SinCos b = sinCos(angle_scale_ * (blend_.weight[0] * hi.f));
    c += kWeights[k] * (a.cos * lo.ds + b.cos * hi.ds);
    s += kWeights[k] * (a.sin * lo.ds + b.sin * hi.ds);
  }
  cos_int = half * c;
  sin_int = half * s;
}

double BendFrame::paramAt(double s) const {
  return param_curve_ ? param_curve_->solveParameter(s) : 0.0;
}

void BendFrame::spanIntegral(double a, double ta, double b, double tb, double& cos_int,
                             double& sin_int) const {
  if (param_curve_)
    quadratureInParameter(ta, tb, cos_int, sin_int);
  else
    quadrature(a, b, cos_int, sin_int);
}

void BendFrame::addQuadratureSpans(double a, double b, int depth) {
  bool accept = depth >= kMaxDepth;
  if (!accept) {
    // The turn, estimated from the ends and the nodes, and the size of θ and θ' for the
    // rounding noise below.
    double lo = theta(a), hi = lo, size = 0, steep = 0;
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    for (double x : {a, b, mid - half * kNodes[0], mid + half * kNodes[0], mid - half * kNodes[1],
                     mid + half * kNodes[1], mid - half * kNodes[2], mid + half * kNodes[2],
                     mid - half * kNodes[3], mid + half * kNodes[3]}) {
      const CurveSample cs = sampleChannel(*channel_, blend_, x);
      const double t = angle_scale_ * cs.value;
      lo = std::min(lo, t);
      hi = std::max(hi, t);
      size = std::max(size, std::fabs(t));
      steep = std::max(steep, std::fabs(angle_scale_ * cs.slope));
    }
    if (hi - lo <= kMaxTurnPerSubSpan) {
      double c, s, c0, s0, c1, s1;
      const double ta = paramAt(a), tm = paramAt(mid), tb = paramAt(b);
      spanIntegral(a, ta, b, tb, c, s);
      spanIntegral(a, ta, mid, tm, c0, s0);
      spanIntegral(mid, tm, b, tb, c1, s1);
      // Below the noise of θ itself no subdivision helps: the rounding of a large θ, and a
      // points curve's parameter solve (|s(t) − s| up to 1e-13 max(1, |s|)).
      const double noise = 16 * std::numeric_limits<double>::epsilon() * size +
                           (points_form_ && !param_curve_
                                ? 1e-13 * std::max({1.0, std::fabs(a), std::fabs(b)}) * steep
                                : 0.0);
      const double tol = std::max(kQuadratureTolerance, noise) * (b - a);
      accept = std::fabs(c - (c0 + c1)) <= tol && std::fabs(s - (s0 + s1)) <= tol;
    }
    if (!accept) {
      addQuadratureSpans(a, mid, depth + 1);
      addQuadratureSpans(mid, b, depth + 1);
      return;
    }
  }
  if (spans_.size() >= kMaxBendSubSpans) failTooFast();
  spans_.push_back({a, theta(a), 0, 0, paramAt(a), false});
}

void BendFrame::integral(double s, double theta_s, double& cos_int, double& sin_int) const {
  const Span& first = spans_.front();
  if (s <= first.start) {
    // Before every curve's range θ holds at its first value.
    const SinCos sc = sinCos(first.theta);
    cos_int = (s - first.start) * sc.cos;
    sin_int = (s - first.start) * sc.sin;
    return;
  }
  const size_t i =
      static_cast<size_t>(std::upper_bound(starts_.begin(), starts_.end(), s) - starts_.begin()) -
      1;
  const Span& sp = spans_[i];
  double c, si;
  if (i + 1 == spans_.size()) {
    const SinCos sc = sinCos(sp.theta);
    c = (s - sp.start) * sc.cos;
    si = (s - sp.start) * sc.sin;
  } else if (sp.linear) {
    linearIntegral(s - sp.start, sp.theta, theta_s, c, si);
  } else {
    spanIntegral(sp.start, sp.param, s, paramAt(s), c, si);
  }
  cos_int = sp.cos_int + c;
  sin_int = sp.sin_int + si;
}

Vec3 BendFrame::apply(Vec3 p, Mat3* jacobian) const {
  const int i = in_plane_i_, j = in_plane_j_;
  const double s = (p[coord_] - origin_) * inv_extent_;
  const CurveSample cs = sampleChannel(*channel_, blend_, s);
  const double th = angle_scale_ * cs.value;
  double cos_int, sin_int;
  integral(s, th, cos_int, sin_int);
  cos_int -= pivot_cos_int_;
  sin_int -= pivot_sin_int_;

  // The spine: L (C e_c + S K e_c), where K e_i = e_j and K e_j = −e_i turn by a quarter.
  Vec3 out = pivot_;
  if (coord_ == i) {
    out[i] += length_ * cos_int;
    out[j] += length_ * sin_int;
  } else {
    out[j] += length_ * cos_int;
    out[i] -= length_ * sin_int;
  }
  // The section: R_a(θ) Π (p − pivot).
  Vec3 g = p - pivot_;
  g[coord_] = 0.0;
  const SinCos sc = sinCos(th);
  out[axis_] += g[axis_];
  out[i] += sc.cos * g[i] - sc.sin * g[j];
  out[j] += sc.sin * g[i] + sc.cos * g[j];

  if (jacobian) {
    // J = R_a(θ) + (θ'/L) R_a'(θ) Π (p − pivot) e_cᵀ.
    Mat3 jb = Mat3::identity();
    jb.m[i][i] = sc.cos;
    jb.m[i][j] = -sc.sin;
    jb.m[j][i] = sc.sin;
    jb.m[j][j] = sc.cos;
    const double k = angle_scale_ * cs.slope * inv_extent_;
    jb.m[i][coord_] += k * (-sc.sin * g[i] - sc.cos * g[j]);
    jb.m[j][coord_] += k * (sc.cos * g[i] - sc.sin * g[j]);
    *jacobian = jb * *jacobian;
  }
  return out;
}

}  // namespace fcd
