// The points-form parameter solve (FactorCurve::solve) for many coordinates at once, in SIMD
// lanes: SSE2 (2 lanes, the x86-64 baseline) and AVX2 (4, chosen at run time). Each lane does
// the scalar solve's operations in their order (IEEE +, −, ×, ÷ per lane, no contraction), so
// a lane's t and value are the scalar doubles. A lane the fast path does not settle (the
// Newton answer fails its first check, a coordinate in no bracket, NaN) is flagged, and the
// caller recomputes it with the scalar solve.
//
// The lane files see the curve as plain data (SolveView) and include no inline code of the rest
// of the library, so that nothing compiled with wider instructions is shared with other code.
#pragma once

#include <cstddef>

namespace fcd {

// One bracket [sample k-1, sample k] of the solve's table, with what its Hermite start and
// Newton steps read (each the double the scalar solve forms from the table).
struct SolveBracket {
  double lo, hi;  // sample_t[k - 1], sample_t[k]
  double sa, h;   // sample_s[k - 1], sample_s[k] - sample_s[k - 1]
  double ma, mb;  // the Hermite slopes h / ds (or hi - lo)
  double a, len;  // the span's first knot and its length
  int span = 0;   // sample_span[k - 1]
  int pad = 0;
};

struct SolveView {
  int degree = 3;
  int n = 0;  // control points − 1
  const double* knots = nullptr;
  const double* weights = nullptr;
  const double* weighted_abscissas = nullptr;  // w_i s_i
  const double* weighted_values = nullptr;     // w_i f_i
  const double* sample_s = nullptr;
  int count = 0;                           // samples
  const SolveBracket* brackets = nullptr;  // [k - 1] for k = 1 .. count - 1
  const int* grid = nullptr;               // a start for the bracket search, by cell of s
  int cells = 0;
  double grid_lo = 0, grid_scale = 0;
  const double* poly = nullptr;  // per span, the power forms of X(u) and W(u)
  double s0 = 0, sn = 0;         // the abscissa range
  double t_lo = 0, t_hi = 0;     // the knot range
  double f_lo = 0, f_hi = 0;     // the value at either end
};

// For i < n: t[i] = solveParameter(s[i * stride]) and, when |f| is not null,
// f[i] = evaluate(s[i * stride]).value; fallback[i] = 1 where the scalar solve must redo it
// (t[i], f[i] then unspecified), 0 otherwise. |n| must be a multiple of the lanes.
using SolveLanesFn = void (*)(const SolveView& view, const double* s, std::size_t stride,
                              std::size_t n, double* t, double* f, unsigned char* fallback);

// The lane function for 2 (SSE2) or 4 (AVX2) lanes, or null when not built in or the CPU lacks
// it (and for any other count).
SolveLanesFn solveLanes(int lanes);

namespace solve_detail {
SolveLanesFn sse2Lanes();
SolveLanesFn avx2Lanes();
}  // namespace solve_detail

}  // namespace fcd
