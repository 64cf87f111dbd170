// The lane solve (solve_lanes.h) written once over a lane type, for solve_sse2.cpp and
// solve_avx2.cpp. The including file defines `struct V` (the vector type D, its lane count N
// and its operations) and FCD_SOLVE_NS, a namespace of its own so that nothing compiled here
// with wider instructions is shared with the rest of the program.
//
// Every expression is FactorCurve::solve's, abscissaAt's and atParameter's (with
// basisFunctionsOf's) with its operands in the same order; comparisons are the ordered ones of
// the scalar code (false for NaN), and a lane's branch becomes a select.
#pragma once

#include <cstddef>

#include "nurbs/solve_lanes.h"

namespace fcd::solve_detail {
namespace FCD_SOLVE_NS {
namespace {

using D = V::D;
constexpr int N = V::N;

// findSpan (basis.h), copied so that no inline function of the library is compiled here.
int spanOf(int n, int p, double t, const double* knots) {
  if (t >= knots[n + 1]) {
    int span = n;
    while (span > p && knots[span] >= knots[span + 1]) --span;
    return span;
  }
  if (t <= knots[p]) {
    int span = p;
    while (span < n && knots[span + 1] <= knots[p]) ++span;
    return span;
  }
  int low = p, high = n + 1;
  int mid = (low + high) / 2;
  while (t < knots[mid] || t >= knots[mid + 1]) {
    if (t < knots[mid])
      high = mid;
    else
      low = mid;
    mid = (low + high) / 2;
  }
  return mid;
}

// std::upper_bound over the samples, started from the grid's guess: the walk ends at the same
// index whatever the guess, as the samples are sorted.
int bracketOf(const SolveView& v, double s) {
  double c = (s - v.grid_lo) * v.grid_scale;
  int k = 0;
  if (c >= static_cast<double>(v.cells))
    k = v.count;
  else if (c > 0)
    k = v.grid[static_cast<int>(c)];
  while (k > 0 && v.sample_s[k - 1] > s) --k;
  while (k < v.count && !(v.sample_s[k] > s)) ++k;
  return k;
}

enum Kind : unsigned char { kInside, kBelow, kAbove, kScalar };

template <int P>
void lanesOf(const SolveView& v, const double* s, std::size_t stride, std::size_t n, double* t_out,
             double* f_out, unsigned char* fallback) {
  const D zero = V::set1(0.0), one = V::set1(1.0), two = V::set1(2.0), half = V::set1(0.5);
  for (std::size_t g = 0; g < n; g += N) {
    double sl[N];
    Kind kind[N];
    const SolveBracket* br[N];
    const SolveBracket* any = nullptr;
    for (int l = 0; l < N; ++l) {
      const double x = s[(g + l) * stride];
      sl[l] = x;
      br[l] = nullptr;
      if (x <= v.s0) {
        kind[l] = kBelow;
      } else if (x >= v.sn) {
        kind[l] = kAbove;
      } else if (x > v.s0 && x < v.sn) {
        const int k = bracketOf(v, x);
        if (k == 0 || k == v.count) {
          kind[l] = kScalar;
        } else {
          kind[l] = kInside;
          br[l] = &v.brackets[k - 1];
          any = br[l];
        }
      } else {
        kind[l] = kScalar;  // NaN
      }
    }
    if (any) {
      // Lanes outside any bracket compute the first inside lane's bracket at its start (results
      // dropped below), so that every lane's arithmetic stays in range.
      for (int l = 0; l < N; ++l)
        if (!br[l]) {
          br[l] = any;
          sl[l] = any->sa;
        }
      double lo_[N], hi_[N], sa_[N], h_[N], ma_[N], mb_[N], a_[N], len_[N];
      double cx_[P + 1][N], cw_[P + 1][N];
      for (int l = 0; l < N; ++l) {
        const SolveBracket& b = *br[l];
        lo_[l] = b.lo;
        hi_[l] = b.hi;
        sa_[l] = b.sa;
        h_[l] = b.h;
        ma_[l] = b.ma;
        mb_[l] = b.mb;
        a_[l] = b.a;
        len_[l] = b.len;
        const double* cx = v.poly + static_cast<std::size_t>(b.span - P) * 2 * (P + 1);
        for (int j = 0; j <= P; ++j) {
          cx_[j][l] = cx[j];
          cw_[j][l] = cx[P + 1 + j];
        }
      }
      const D S = V::gather(sl), lo = V::gather(lo_), hi = V::gather(hi_), a = V::gather(a_),
              len = V::gather(len_);
      // The cubic Hermite start.
      const D x = V::div(V::sub(S, V::gather(sa_)), V::gather(h_)), y = V::sub(one, x);
      D t = V::add(V::mul(lo, V::mul(V::mul(y, y), V::add(one, V::mul(two, x)))),
                   V::mul(hi, V::mul(V::mul(x, x), V::add(one, V::mul(two, y)))));
      t = V::add(t, V::mul(V::gather(ma_), V::mul(V::mul(x, y), y)));
      t = V::sub(t, V::mul(V::gather(mb_), V::mul(V::mul(x, x), y)));
      t = V::select(V::andm(V::gt(t, lo), V::lt(t, hi)), t, V::add(lo, V::mul(V::sub(hi, lo), x)));
      t = V::select(V::andm(V::ge(t, lo), V::le(t, hi)), t, V::mul(half, V::add(lo, hi)));
      // Newton steps on the power form; a lane stops where the scalar loop breaks.
      D cx[P + 1], cw[P + 1];
      for (int j = 0; j <= P; ++j) {
        cx[j] = V::gather(cx_[j]);
        cw[j] = V::gather(cw_[j]);
      }
      D u = V::div(V::sub(t, a), len);
      D active = V::eq(S, S);  // all lanes
      const D tiny = V::set1(1e-15);
      for (int step = 0; step < 3; ++step) {
        D gv = V::sub(cx[P], V::mul(S, cw[P])), dg = zero;
        for (int j = P - 1; j >= 0; --j) {
          dg = V::add(V::mul(dg, u), gv);
          gv = V::add(V::mul(gv, u), V::sub(cx[j], V::mul(S, cw[j])));
        }
        active = V::andm(active, V::gt(dg, zero));
        const D du = V::div(gv, dg), ud = V::sub(u, du), next = V::add(a, V::mul(len, ud));
        active = V::andm(active, V::andm(V::gt(next, lo), V::lt(next, hi)));
        u = V::select(active, ud, u);
        t = V::select(active, next, t);
        active = V::andnot(V::le(V::abs(du), tiny), active);
        if (V::movemask(active) == 0) break;
      }
      // The check: s(t) as abscissaAt computes it, and the value f(t) as atParameter does, from
      // the same basis values.
      double t_[N];
      V::store(t_, t);
      double kl_[P + 1][N], kr_[P + 1][N], w_[P + 1][N], wa_[P + 1][N], wv_[P + 1][N];
      for (int l = 0; l < N; ++l) {
        const double tl = t_[l];
        const int hint = br[l]->span;
        const int span = tl > v.knots[P] && tl < v.knots[v.n + 1] && v.knots[hint] <= tl &&
                                 tl < v.knots[hint + 1]
                             ? hint
                             : spanOf(v.n, P, tl, v.knots);
        for (int j = 1; j <= P; ++j) {
          kl_[j][l] = v.knots[span + 1 - j];
          kr_[j][l] = v.knots[span + j];
        }
        for (int j = 0; j <= P; ++j) {
          const int i = span - P + j;
          w_[j][l] = v.weights[i];
          wa_[j][l] = v.weighted_abscissas[i];
          wv_[j][l] = v.weighted_values[i];
        }
      }
      D ndu[P + 1][P + 1], left[P + 1], right[P + 1];
      ndu[0][0] = one;
      for (int j = 1; j <= P; ++j) {
        left[j] = V::sub(t, V::gather(kl_[j]));
        right[j] = V::sub(V::gather(kr_[j]), t);
        D saved = zero;
        for (int r = 0; r < j; ++r) {
          ndu[j][r] = V::add(right[r + 1], left[j - r]);
          const D temp = V::div(ndu[r][j - 1], ndu[j][r]);
          ndu[r][j] = V::add(saved, V::mul(right[r + 1], temp));
          saved = V::mul(left[j - r], temp);
        }
        ndu[j][j] = saved;
      }
      D w = zero, ws = zero, wf = zero;
      for (int j = 0; j <= P; ++j) {
        w = V::add(w, V::mul(V::gather(w_[j]), ndu[j][P]));
        ws = V::add(ws, V::mul(V::gather(wa_[j]), ndu[j][P]));
        if (f_out) wf = V::add(wf, V::mul(V::gather(wv_[j]), ndu[j][P]));
      }
      const D err = V::sub(V::div(ws, w), S), as = V::abs(S);
      const D tol = V::mul(V::set1(1e-13), V::select(V::lt(one, as), as, one));
      const int pass = V::movemask(V::le(V::abs(err), tol));
      double f_[N];
      if (f_out) V::store(f_, V::div(wf, w));
      for (int l = 0; l < N; ++l) {
        if (kind[l] != kInside) continue;
        const bool ok = (pass >> l) & 1;
        fallback[g + l] = ok ? 0 : 1;
        t_out[g + l] = t_[l];
        if (f_out) f_out[g + l] = f_[l];
      }
    }
    for (int l = 0; l < N; ++l) {
      switch (kind[l]) {
        case kInside:
          break;
        case kBelow:
          fallback[g + l] = 0;
          t_out[g + l] = v.t_lo;
          if (f_out) f_out[g + l] = v.f_lo;
          break;
        case kAbove:
          fallback[g + l] = 0;
          t_out[g + l] = v.t_hi;
          if (f_out) f_out[g + l] = v.f_hi;
          break;
        default:
          fallback[g + l] = 1;
      }
    }
  }
}

void lanes(const SolveView& v, const double* s, std::size_t stride, std::size_t n, double* t,
           double* f, unsigned char* fallback) {
  switch (v.degree) {
    case 1:
      return lanesOf<1>(v, s, stride, n, t, f, fallback);
    case 2:
      return lanesOf<2>(v, s, stride, n, t, f, fallback);
    case 3:
      return lanesOf<3>(v, s, stride, n, t, f, fallback);
    case 4:
      return lanesOf<4>(v, s, stride, n, t, f, fallback);
    default:
      return lanesOf<5>(v, s, stride, n, t, f, fallback);
  }
}

}  // namespace
}  // namespace FCD_SOLVE_NS
}  // namespace fcd::solve_detail
