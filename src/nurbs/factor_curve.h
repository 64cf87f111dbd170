// A factor curve: a clamped NURBS that maps a coordinate s to a factor f(s).
//
// Two forms (Jin, Bao & Peng 1996, §2):
//  - values form: f(s) = Σ w_i f_i N_i,p(s) / Σ w_i N_i,p(s), the curve's parameter is the
//    coordinate itself, knots over [0, 1];
//  - points form: a planar NURBS (s(t), f(t)) with strictly increasing abscissas s_i; the factor
//    at s is f(t*) where s(t*) = s, t* found by a safeguarded Newton iteration that starts
//    inside a tight bracket taken from a table of samples of s(t) (so a few steps suffice, and
//    the answer is a function of s alone, whoever asks). Strictly
//    increasing abscissas and positive weights make s(t) strictly increasing (the variation
//    diminishing property), so t* exists and is unique.
// Outside the curve's range the end value holds (slope 0).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "nurbs/solve_lanes.h"

namespace fcd {

// Limits on valid but degenerate curves (docs/robustness.md), so that values and slopes stay
// finite: weights within [kMinWeight, kMaxWeight], and consecutive abscissas at least
// kMinRelativeSpacing * max(1, |s_0|, |s_n|) apart (knot spans: see knots.h).
inline constexpr double kMinWeight = 1e-12, kMaxWeight = 1e12;
inline constexpr double kMinRelativeSpacing = 1e-9;

// The curve as written in a description, before checking. Empty |knots|/|weights| mean
// "default" (uniform clamped, all 1). Empty |abscissas| means the values form.
struct CurveSpec {  // (members initialised, so that a designated initializer may omit any)
  int degree = 3;
  std::vector<double> abscissas = {};
  std::vector<double> values = {};
  std::vector<double> weights = {};
  std::vector<double> knots = {};
};

struct CurveSample {
  double value = 0;  // f(s)
  double slope = 0;  // df/ds
};

class FactorCurve {
 public:
  // Checks |spec| and builds the curve. Throws fcd::Error (DataInvalid) naming |where| (and the
  // offending sub-path: /knots/3, /points/2, ...) when it is not a valid curve.
  static FactorCurve build(const CurveSpec& spec, const std::string& where);

  // The factor and its slope at coordinate |s|. Inside the range the slope is the curve's
  // derivative (one-sided at the ends); outside it, 0.
  CurveSample evaluate(double s) const;

  // For the points form: the curve parameter t with s(t) = |s|, |s| within [s0, sn].
  // Converges to |s(t) - s| <= 1e-13 * max(1, |s|) or to adjacent doubles.
  double solveParameter(double s) const;

  // Whether |other| has this curve's parameter solve: the same degree, knots, weights and
  // abscissas, bit for bit (only the values differ). Then solveParameter gives the same t for
  // every s on both, so one solve per coordinate serves every such curve (the heavy keys).
  bool sharesParameter(const FactorCurve& other) const;

  // For the points form, from t = solveParameter(s): evaluate(s) (the same doubles), and its
  // value alone for |t.size()| parameters at once (|out| as large), without the solve.
  CurveSample evaluateSolved(double s, double t) const;
  void valuesAtParameters(std::span<const double> t, std::span<double> out) const;

  // Many coordinates at once, s_i = s[i * stride] for i < out.size(): solveParameter(s_i)
  // (points form) and evaluate(s_i).value (either form) into |out|, the same doubles. |lanes|
  // (1, 2 for SSE2, 4 for AVX2) is how many the solve computes side by side (solve_lanes.h);
  // one the machine lacks runs as 1.
  void solveParameters(const double* s, std::size_t stride, std::span<double> out, int lanes) const;
  void valuesAt(const double* s, std::size_t stride, std::span<double> out, int lanes) const;

  // Samples per non-empty knot span in the table that brackets the parameter solve.
  static constexpr int kSolveSamples = 64;

  int degree() const { return degree_; }
  bool isPointsForm() const { return !abscissas_.empty(); }
  const std::vector<double>& knots() const { return knots_; }
  const std::vector<double>& weights() const { return weights_; }
  const std::vector<double>& abscissas() const { return abscissas_; }
  const std::vector<double>& values() const { return values_; }
  // The range of coordinates the curve covers: [0, 1] for the values form, [s0, sn] otherwise.
  double rangeMin() const { return isPointsForm() ? abscissas_.front() : knots_.front(); }
  double rangeMax() const { return isPointsForm() ? abscissas_.back() : knots_.back(); }

  // Point and first derivative with respect to the curve parameter t (within the knot range).
  struct ParamSample {
    double s, f, ds, df;
  };
  ParamSample atParameter(double t) const;

 private:
  int degree_ = 3;
  std::vector<double> knots_;
  std::vector<double> weights_;
  std::vector<double> abscissas_;
  std::vector<double> values_;
  std::vector<double> weighted_values_;  // weights_[i] * values_[i], as atParameter forms them
  // Points form: samples of s(t) at kSolveSamples points per span (strictly increasing in s),
  // their parameters and ds/dt, to bracket and start the parameter solve.
  std::vector<double> sample_t_, sample_s_, sample_ds_;
  std::vector<int> sample_span_;  // the knot span each sample starts
  // Per knot span (from span p), the power-form coefficients of sum w_i s_i N_i and of
  // sum w_i N_i in the span's local parameter, p + 1 each.
  std::vector<double> poly_;
  void buildSpanPolynomials();
  // For the lane solve: the brackets between samples, a grid of starts for the bracket search,
  // w_i s_i, and the values at the range's ends.
  std::vector<SolveBracket> brackets_;
  std::vector<int> grid_;
  double grid_lo_ = 0, grid_scale_ = 0;
  std::vector<double> weighted_abscissas_;
  double f_lo_ = 0, f_hi_ = 0;
  void buildLaneTables();
  SolveView view() const;
  // solveParameters and valuesAt: |t| always, |f| when not null.
  void solveMany(const double* s, std::size_t stride, std::size_t n, double* t, double* f,
                 int lanes) const;

  struct Solved {
    double t;
    ParamSample at;  // atParameter(t)
  };
  // |sample|: whether |at| is wanted (solveParameter needs t alone).
  Solved solve(double s, bool sample) const;
  double abscissaAt(double t) const;  // atParameter(t).s, without the derivatives
};

}  // namespace fcd
