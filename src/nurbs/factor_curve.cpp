#include "nurbs/factor_curve.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/error.h"
#include "nurbs/basis.h"
#include "nurbs/knots.h"

namespace fcd {

namespace {

std::string index(const std::string& where, const char* key, size_t i) {
  return where + "/" + key + "/" + std::to_string(i);
}

}  // namespace

FactorCurve FactorCurve::build(const CurveSpec& spec, const std::string& where) {
  FactorCurve c;
  const int p = spec.degree;
  if (p < 1 || p > kMaxDegree)
    fail(ErrorKind::DataInvalid, where + "/degree",
         "degree must be 1 to " + std::to_string(kMaxDegree) + ", got " + std::to_string(p));
  const bool points = !spec.abscissas.empty();
  const char* key = points ? "points" : "values";
  const size_t count = spec.values.size();
  if (points && spec.abscissas.size() != count)
    fail(ErrorKind::DataInvalid, where + "/points", "every point needs an abscissa and a value");
  if (count < static_cast<size_t>(p + 1))
    fail(ErrorKind::DataInvalid, where + "/" + key,
         std::to_string(count) + " control points are too few for degree " + std::to_string(p) +
             " (need at least " + std::to_string(p + 1) + "; set \"degree\" lower)");
  for (size_t i = 0; i < count; ++i) {
    if (!std::isfinite(spec.values[i]) || (points && !std::isfinite(spec.abscissas[i])))
      fail(ErrorKind::DataInvalid, index(where, key, i), "not a finite number");
    if (points && i > 0 && !(spec.abscissas[i] > spec.abscissas[i - 1]))
      fail(ErrorKind::DataInvalid, index(where, key, i),
           "abscissas must increase strictly (the curve must be single-valued): " +
               std::to_string(spec.abscissas[i]) + " follows " +
               std::to_string(spec.abscissas[i - 1]));
  }
  if (points) {
    // Abscissas closer than this make the slope df/ds overflow.
    const double extent =
        std::max({1.0, std::fabs(spec.abscissas.front()), std::fabs(spec.abscissas.back())});
    for (size_t i = 1; i < count; ++i)
      if (spec.abscissas[i] - spec.abscissas[i - 1] < kMinRelativeSpacing * extent)
        fail(ErrorKind::DataInvalid, index(where, key, i),
             "abscissa is too close to the previous one (they must be at least 1e-9 * "
             "max(1, |first|, |last|) apart)");
  }
  c.degree_ = p;
  c.values_ = spec.values;
  c.abscissas_ = spec.abscissas;
  if (spec.weights.empty()) {
    c.weights_.assign(count, 1.0);
  } else {
    if (spec.weights.size() != count)
      fail(ErrorKind::DataInvalid, where + "/weights",
           "expected " + std::to_string(count) + " weights (one per control point), got " +
               std::to_string(spec.weights.size()));
    for (size_t i = 0; i < count; ++i)
      if (!(spec.weights[i] >= kMinWeight && spec.weights[i] <= kMaxWeight))
        fail(ErrorKind::DataInvalid, index(where, "weights", i),
             "weights must be positive numbers from 1e-12 to 1e12");
    c.weights_ = spec.weights;
  }
  const int n = static_cast<int>(count);
  if (spec.knots.empty()) {
    c.knots_ = uniformClampedKnots(n, p, 0.0, 1.0);
  } else {
    c.knots_ = clampedKnots(spec.knots, n, p, where + "/knots");
    if (!points && (c.knots_.front() != 0.0 || c.knots_.back() != 1.0))
      fail(ErrorKind::DataInvalid, where + "/knots",
           "the knots of a \"values\" curve must run from 0 to 1 (its parameter is the "
           "coordinate)");
  }
  c.weighted_values_.resize(count);
  for (size_t i = 0; i < count; ++i) c.weighted_values_[i] = c.weights_[i] * c.values_[i];
  if (points) {
    // The solve's table. A sample whose computed s does not exceed the previous one (spans so
    // flat that rounding wins) is left out: the table must stay sorted to bracket.
    for (int span = p; span < n; ++span) {
      const double a = c.knots_[span], b = c.knots_[span + 1];
      if (!(b > a)) continue;
      for (int m = 0; m < kSolveSamples; ++m) {
        const double t = a + (b - a) * (static_cast<double>(m) / kSolveSamples);
        const ParamSample ps = c.atParameter(t);
        if (!c.sample_s_.empty() && !(ps.s > c.sample_s_.back())) continue;
        c.sample_t_.push_back(t);
        c.sample_s_.push_back(ps.s);
        c.sample_ds_.push_back(ps.ds);
        c.sample_span_.push_back(span);
      }
    }
    const double t_end = c.knots_.back();
    const ParamSample ps = c.atParameter(t_end);
    if (!c.sample_s_.empty() && !(ps.s > c.sample_s_.back())) {
      c.sample_t_.pop_back();
      c.sample_s_.pop_back();
      c.sample_ds_.pop_back();
      c.sample_span_.pop_back();
    }
    c.sample_t_.push_back(t_end);
    c.sample_s_.push_back(ps.s);
    c.sample_ds_.push_back(ps.ds);
    c.sample_span_.push_back(c.sample_span_.empty() ? p : c.sample_span_.back());
    c.buildSpanPolynomials();
    c.buildLaneTables();
  }
  return c;
}

void FactorCurve::buildLaneTables() {
  // Each double as solve() forms it, so that the lanes start from the same numbers.
  const std::size_t count = sample_s_.size();
  for (std::size_t k = 1; k < count; ++k) {
    SolveBracket b;
    b.lo = sample_t_[k - 1];
    b.hi = sample_t_[k];
    b.sa = sample_s_[k - 1];
    b.h = sample_s_[k] - b.sa;
    b.ma = sample_ds_[k - 1] > 0 ? b.h / sample_ds_[k - 1] : b.hi - b.lo;
    b.mb = sample_ds_[k] > 0 ? b.h / sample_ds_[k] : b.hi - b.lo;
    b.span = sample_span_[k - 1];
    b.a = knots_[b.span];
    b.len = knots_[b.span + 1] - b.a;
    brackets_.push_back(b);
  }
  // A few cells per sample: the search then walks a step or two from the cell's start (any
  // start gives the same bracket, the walk only costs more from a poor one).
  const double extent = sample_s_.back() - sample_s_.front();
  const int cells = static_cast<int>(4 * count);
  grid_lo_ = sample_s_.front();
  grid_scale_ = extent > 0 ? cells / extent : 0.0;
  if (grid_scale_ > 0 && std::isfinite(grid_scale_)) {
    grid_.resize(static_cast<std::size_t>(cells));
    for (int c = 0; c < cells; ++c)
      grid_[static_cast<std::size_t>(c)] = static_cast<int>(
          std::upper_bound(sample_s_.begin(), sample_s_.end(), grid_lo_ + c / grid_scale_) -
          sample_s_.begin());
  } else {
    grid_scale_ = 0;
  }
  weighted_abscissas_.resize(values_.size());
  for (std::size_t i = 0; i < values_.size(); ++i)
    weighted_abscissas_[i] = weights_[i] * abscissas_[i];
  f_lo_ = atParameter(knots_.front()).f;
  f_hi_ = atParameter(knots_.back()).f;
}

SolveView FactorCurve::view() const {
  SolveView v;
  v.degree = degree_;
  v.n = static_cast<int>(values_.size()) - 1;
  v.knots = knots_.data();
  v.weights = weights_.data();
  v.weighted_abscissas = weighted_abscissas_.data();
  v.weighted_values = weighted_values_.data();
  v.sample_s = sample_s_.data();
  v.count = static_cast<int>(sample_s_.size());
  v.brackets = brackets_.data();
  v.grid = grid_.data();
  v.cells = static_cast<int>(grid_.size());
  v.grid_lo = grid_lo_;
  v.grid_scale = grid_scale_;
  v.poly = poly_.data();
  v.s0 = abscissas_.front();
  v.sn = abscissas_.back();
  v.t_lo = knots_.front();
  v.t_hi = knots_.back();
  v.f_lo = f_lo_;
  v.f_hi = f_hi_;
  return v;
}

void FactorCurve::solveMany(const double* s, std::size_t stride, std::size_t n, double* t,
                            double* f, int lanes) const {
  const SolveLanesFn fn = lanes > 1 && sample_s_.size() >= 2 ? solveLanes(lanes) : nullptr;
  std::size_t i = 0;
  if (fn) {
    // In blocks, so that the fallback flags stay in a small buffer.
    constexpr std::size_t kBlock = 256;
    unsigned char fallback[kBlock];
    const std::size_t whole = n / static_cast<std::size_t>(lanes) * static_cast<std::size_t>(lanes);
    const SolveView v = view();
    for (; i < whole; i += kBlock) {
      const std::size_t m = std::min(kBlock, whole - i);
      fn(v, s + i * stride, stride, m, t + i, f ? f + i : nullptr, fallback);
      for (std::size_t j = 0; j < m; ++j) {
        if (!fallback[j]) continue;
        const double x = s[(i + j) * stride];
        if (f) {
          const Solved r = solve(x, true);
          t[i + j] = r.t;
          f[i + j] = r.at.f;
        } else {
          t[i + j] = solve(x, false).t;
        }
      }
    }
    i = whole;
  }
  for (; i < n; ++i) {
    const double x = s[i * stride];
    if (f) {
      const Solved r = solve(x, true);
      t[i] = r.t;
      f[i] = r.at.f;
    } else {
      t[i] = solve(x, false).t;
    }
  }
}

void FactorCurve::solveParameters(const double* s, std::size_t stride, std::span<double> out,
                                  int lanes) const {
  solveMany(s, stride, out.size(), out.data(), nullptr, lanes);
}

void FactorCurve::valuesAt(const double* s, std::size_t stride, std::span<double> out,
                           int lanes) const {
  constexpr std::size_t kBlock = 256;
  if (!isPointsForm()) {
    // evaluate(s).value is atParameter(clamp(s)).f, which valuesAtParameters computes with the
    // same operations, without the derivatives.
    const double lo = knots_.front(), hi = knots_.back();
    double t[kBlock];
    for (std::size_t i = 0; i < out.size(); i += kBlock) {
      const std::size_t m = std::min(kBlock, out.size() - i);
      for (std::size_t k = 0; k < m; ++k) t[k] = std::clamp(s[(i + k) * stride], lo, hi);
      valuesAtParameters(std::span<const double>(t, m), out.subspan(i, m));
    }
    return;
  }
  double t[kBlock];
  for (std::size_t i = 0; i < out.size(); i += kBlock) {
    const std::size_t m = std::min(kBlock, out.size() - i);
    solveMany(s + i * stride, stride, m, t, out.data() + i, lanes);
  }
}

void FactorCurve::buildSpanPolynomials() {
  // X(u) = sum w_i s_i N_i and W(u) = sum w_i N_i on each span, u = (t - a) / (b - a) in
  // [0, 1]: interpolated at p + 1 equally spaced u (Newton's divided differences), then expanded
  // to powers of u. Only the solve's Newton steps use them; every answer is checked with
  // atParameter.
  const int p = degree_;
  const int n = static_cast<int>(values_.size());
  poly_.assign(static_cast<std::size_t>(n - p) * 2 * (p + 1), 0.0);
  for (int span = p; span < n; ++span) {
    const double a = knots_[span], b = knots_[span + 1];
    if (!(b > a)) continue;
    double* out = &poly_[static_cast<std::size_t>(span - p) * 2 * (p + 1)];
    double nodes[kMaxDegree + 1], x[kMaxDegree + 1], w[kMaxDegree + 1];
    for (int m = 0; m <= p; ++m) {
      nodes[m] = static_cast<double>(m) / p;
      double nv[kMaxDegree + 1];
      basisFunctions(span, a + (b - a) * nodes[m], p, knots_, std::span<double>(nv, p + 1), {});
      x[m] = w[m] = 0;
      for (int j = 0; j <= p; ++j) {
        const int i = span - p + j;
        x[m] += weights_[i] * abscissas_[i] * nv[j];
        w[m] += weights_[i] * nv[j];
      }
    }
    for (double* d : {x, w}) {
      for (int j = 1; j <= p; ++j)
        for (int m = p; m >= j; --m) d[m] = (d[m] - d[m - 1]) / (nodes[m] - nodes[m - j]);
      double mono[kMaxDegree + 1] = {d[p]};
      for (int m = p - 1; m >= 0; --m) {
        for (int k = p - m; k >= 1; --k) mono[k] = mono[k - 1] - nodes[m] * mono[k];
        mono[0] = d[m] - nodes[m] * mono[0];
      }
      for (int k = 0; k <= p; ++k) out[k] = mono[k];
      out += p + 1;
    }
  }
}

FactorCurve::ParamSample FactorCurve::atParameter(double t) const {
  const int p = degree_;
  const int n = static_cast<int>(values_.size()) - 1;
  const int span = findSpan(n, p, t, knots_);
  double nv[kMaxDegree + 1], nd[kMaxDegree + 1];
  basisFunctions(span, t, p, knots_, std::span<double>(nv, p + 1), std::span<double>(nd, p + 1));
  double w = 0, dw = 0, wf = 0, dwf = 0, ws = 0, dws = 0;
  const bool points = isPointsForm();
  for (int j = 0; j <= p; ++j) {
    const int i = span - p + j;
    const double wi = weights_[i];
    w += wi * nv[j];
    dw += wi * nd[j];
    wf += wi * values_[i] * nv[j];
    dwf += wi * values_[i] * nd[j];
    if (points) {
      ws += wi * abscissas_[i] * nv[j];
      dws += wi * abscissas_[i] * nd[j];
    }
  }
  ParamSample r;
  r.f = wf / w;
  r.df = (dwf - r.f * dw) / w;
  if (points) {
    r.s = ws / w;
    r.ds = (dws - r.s * dw) / w;
  } else {
    r.s = t;
    r.ds = 1.0;
  }
  return r;
}

double FactorCurve::abscissaAt(double t) const {
  // atParameter's s = Σ w_i s_i N_i / Σ w_i N_i, term by term in its order; the basis values
  // are the same without their derivatives.
  const int p = degree_;
  const int n = static_cast<int>(values_.size()) - 1;
  const int span = findSpan(n, p, t, knots_);
  double nv[kMaxDegree + 1];
  basisFunctions(span, t, p, knots_, std::span<double>(nv, p + 1), {});
  double w = 0, ws = 0;
  for (int j = 0; j <= p; ++j) {
    const int i = span - p + j;
    const double wi = weights_[i];
    w += wi * nv[j];
    ws += wi * abscissas_[i] * nv[j];
  }
  return ws / w;
}

FactorCurve::Solved FactorCurve::solve(double s, bool sample) const {
  double lo = knots_.front(), hi = knots_.back();
  const double s0 = abscissas_.front(), sn = abscissas_.back();
  if (s <= s0) return {lo, sample ? atParameter(lo) : ParamSample{}};
  if (s >= sn) return {hi, sample ? atParameter(hi) : ParamSample{}};
  // The samples around s bracket t (a bracket of the computed s(t), as the table is sorted);
  // where s falls outside the table's first or last sample, the bracket runs to the range's end.
  const std::size_t count = sample_s_.size();
  const std::size_t k = static_cast<std::size_t>(
      std::upper_bound(sample_s_.begin(), sample_s_.end(), s) - sample_s_.begin());
  double t;
  if (k == 0) {
    hi = sample_t_[0];
    t = 0.5 * (lo + hi);
  } else if (k == count) {
    lo = sample_t_[count - 1];
    t = 0.5 * (lo + hi);
  } else {
    lo = sample_t_[k - 1];
    hi = sample_t_[k];
    // Start from the cubic Hermite interpolant of the inverse t(s) through both samples (slopes
    // dt/ds = 1 / (ds/dt)): off by O(h^4), so one or two Newton steps reach the tolerance.
    const double sa = sample_s_[k - 1], sb = sample_s_[k], h = sb - sa;
    const double x = (s - sa) / h, y = 1 - x;
    const double ma = sample_ds_[k - 1] > 0 ? h / sample_ds_[k - 1] : hi - lo;
    const double mb = sample_ds_[k] > 0 ? h / sample_ds_[k] : hi - lo;
    t = lo * (y * y * (1 + 2 * x)) + hi * (x * x * (1 + 2 * y)) + ma * (x * y * y) -
        mb * (x * x * y);
    if (!(t > lo && t < hi)) t = lo + (hi - lo) * x;
    if (!(t >= lo && t <= hi)) t = 0.5 * (lo + hi);
    // Newton steps on X(u) - s W(u) in the span's power form (cheap, no divisions but one):
    // usually the first atParameter below then meets the tolerance.
    const int p = degree_, span = sample_span_[k - 1];
    const double a = knots_[span], len = knots_[span + 1] - a;
    const double* cx = &poly_[static_cast<std::size_t>(span - p) * 2 * (p + 1)];
    const double* cw = cx + p + 1;
    double u = (t - a) / len;
    for (int step = 0; step < 3; ++step) {
      double g = cx[p] - s * cw[p], dg = 0;
      for (int j = p - 1; j >= 0; --j) {
        dg = dg * u + g;
        g = g * u + (cx[j] - s * cw[j]);
      }
      if (!(dg > 0)) break;
      const double du = g / dg, next = a + len * (u - du);
      if (!(next > lo && next < hi)) break;
      u -= du;
      t = next;
      if (std::fabs(du) <= 1e-15) break;
    }
  }
  const double tol = 1e-13 * std::max(1.0, std::fabs(s));
  Solved best{t, {}};
  double best_err = std::numeric_limits<double>::infinity();
  double last_width = hi - lo;
  // Without the sample asked for, the first check needs s(t) alone: computed as atParameter
  // computes it, so when it passes, t is the answer the loop below would give.
  if (!sample && std::fabs(abscissaAt(t) - s) <= tol) return {t, {}};
  for (int iter = 0; iter < 400; ++iter) {
    const ParamSample ps = atParameter(t);
    const double err = ps.s - s;
    if (std::fabs(err) < best_err) {
      best_err = std::fabs(err);
      best = {t, ps};
    }
    if (std::fabs(err) <= tol) return {t, ps};
    if (err < 0)
      lo = t;
    else
      hi = t;
    const double width = hi - lo;
    if (width <= 2 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::fabs(t)))
      return best;
    // Newton inside the bracket; bisect when Newton leaves it or stalls.
    double next = ps.ds > 0 ? t - err / ps.ds : lo - 1;
    const bool stalled = iter % 4 == 3 && width > 0.5 * last_width;
    if (iter % 4 == 3) last_width = width;
    if (!(next > lo && next < hi) || stalled) next = 0.5 * (lo + hi);
    t = next;
  }
  return best;  // unreachable in practice: bisection halves the bracket at least every 4 steps
}

double FactorCurve::solveParameter(double s) const {
  return solve(s, false).t;
}

namespace {

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// One parameter: atParameter's f = Σ w_i f_i N_i / Σ w_i N_i, term by term in its order (w_i f_i
// formed first, as there).
template <int P>
double valueOf(double t, int n, std::span<const double> knots, const double* weights,
               const double* weighted_values) {
  const int span = findSpan(n, P, t, knots);
  double nv[P + 1];
  basis_detail::basisFunctionsOf<P>(span, t, knots.data(), nv, nullptr);
  double w = 0, wf = 0;
  for (int j = 0; j <= P; ++j) {
    const int i = span - P + j;
    w += weights[i] * nv[j];
    wf += weighted_values[i] * nv[j];
  }
  return wf / w;
}

// valueOf for many parameters, two at a time in SSE2 lanes (the x86-64 baseline): each lane
// does basisFunctionsOf's and valueOf's operations in their order, with IEEE results per
// lane, so the doubles are the same; the divisions, most of the cost, go two by two.
template <int P>
void valuesOf(std::span<const double> ts, double* out, int n, std::span<const double> knots,
              const double* weights, const double* weighted_values) {
  std::size_t k = 0;
#if defined(__SSE2__)
  const double* kn = knots.data();
  for (; k + 2 <= ts.size(); k += 2) {
    const int s0 = findSpan(n, P, ts[k], knots), s1 = findSpan(n, P, ts[k + 1], knots);
    const __m128d t = _mm_loadu_pd(ts.data() + k);
    __m128d ndu[P + 1][P + 1];
    __m128d left[P + 1], right[P + 1];
    ndu[0][0] = _mm_set1_pd(1.0);
    for (int j = 1; j <= P; ++j) {
      left[j] = _mm_sub_pd(t, _mm_set_pd(kn[s1 + 1 - j], kn[s0 + 1 - j]));
      right[j] = _mm_sub_pd(_mm_set_pd(kn[s1 + j], kn[s0 + j]), t);
      __m128d saved = _mm_setzero_pd();
      for (int r = 0; r < j; ++r) {
        ndu[j][r] = _mm_add_pd(right[r + 1], left[j - r]);
        const __m128d temp = _mm_div_pd(ndu[r][j - 1], ndu[j][r]);
        ndu[r][j] = _mm_add_pd(saved, _mm_mul_pd(right[r + 1], temp));
        saved = _mm_mul_pd(left[j - r], temp);
      }
      ndu[j][j] = saved;
    }
    __m128d w = _mm_setzero_pd(), wf = _mm_setzero_pd();
    for (int j = 0; j <= P; ++j) {
      const int i0 = s0 - P + j, i1 = s1 - P + j;
      w = _mm_add_pd(w, _mm_mul_pd(_mm_set_pd(weights[i1], weights[i0]), ndu[j][P]));
      wf = _mm_add_pd(wf,
                      _mm_mul_pd(_mm_set_pd(weighted_values[i1], weighted_values[i0]), ndu[j][P]));
    }
    _mm_storeu_pd(out + k, _mm_div_pd(wf, w));
  }
#endif
  for (; k < ts.size(); ++k) out[k] = valueOf<P>(ts[k], n, knots, weights, weighted_values);
}

}  // namespace

bool FactorCurve::sharesParameter(const FactorCurve& other) const {
  return degree_ == other.degree_ && sameBits(knots_, other.knots_) &&
         sameBits(weights_, other.weights_) && sameBits(abscissas_, other.abscissas_);
}

void FactorCurve::valuesAtParameters(std::span<const double> t, std::span<double> out) const {
  const int n = static_cast<int>(values_.size()) - 1;
  const double* w = weights_.data();
  const double* wv = weighted_values_.data();
  static_assert(kMaxDegree == 5, "one case per degree below");
  switch (degree_) {
    case 1:
      return valuesOf<1>(t, out.data(), n, knots_, w, wv);
    case 2:
      return valuesOf<2>(t, out.data(), n, knots_, w, wv);
    case 3:
      return valuesOf<3>(t, out.data(), n, knots_, w, wv);
    case 4:
      return valuesOf<4>(t, out.data(), n, knots_, w, wv);
    default:
      return valuesOf<5>(t, out.data(), n, knots_, w, wv);
  }
}

CurveSample FactorCurve::evaluateSolved(double s, double t) const {
  const bool outside = s < abscissas_.front() || s > abscissas_.back();
  const ParamSample ps = atParameter(t);
  return {ps.f, outside ? 0.0 : ps.df / ps.ds};
}

CurveSample FactorCurve::evaluate(double s) const {
  if (!isPointsForm()) {
    const double lo = knots_.front(), hi = knots_.back();
    const bool outside = s < lo || s > hi;
    const ParamSample ps = atParameter(std::clamp(s, lo, hi));
    return {ps.f, outside ? 0.0 : ps.df};
  }
  const bool outside = s < abscissas_.front() || s > abscissas_.back();
  const ParamSample ps = solve(s, true).at;
  return {ps.f, outside ? 0.0 : ps.df / ps.ds};
}

}  // namespace fcd
