#include "certificates.h"
#include "measures.h"
#include "nonnegativity.h"

#include <CGAL/FPU.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace phplan {
namespace {

// |kappa(t)| <= K  <=>  f_+(t) = K sigma^2 - n(t) >= 0 and f_-(t) = K sigma^2 + n(t) >= 0,
// n = 2 Im(conj(w) w') (degree 8 after elevation).
template <class T>
std::array<Bernstein<T>, 2> bound_polynomials(const PHQuintic<T>& curve, const T& K) {
  const Bernstein<T> s = curve.sigma();
  const Bernstein<T> ks2 = K * (s * s);
  const Bernstein<T> n = curve.curvature_numerator().elevate(5);
  return {ks2 - n, ks2 + n};
}

struct Decision {
  bool holds = false;
  std::optional<double> witness_t;
  long nodes = 0;
  bool exact = false;
};

// Decides max |kappa| <= K on [0, 1].
Decision decide(const PHQuintic<double>& curve, double K) {
  Decision d;
  CGAL::Protect_FPU_rounding<true> upward;
  const PHQuintic<Interval> ci = curve.convert<Interval>();
  const auto fi = bound_polynomials(ci, Interval(K));
  for (int side = 0; side < 2; ++side) {
    const auto exact_on = [&](double a, double b) {
      const PHQuintic<Rational> cr = curve.convert<Rational>();
      return bound_polynomials(cr, Rational(K))[side].restrict(Rational(a), Rational(b));
    };
    const NonnegativityResult r = prove_nonnegative(fi[side], exact_on);
    d.nodes += r.nodes;
    d.exact = d.exact || r.exact_fallback;
    if (!r.holds) { d.witness_t = r.witness_t; return d; }
  }
  d.holds = true;
  return d;
}

// A certain lower bound of |kappa(t)| at the binary64 parameter t.
double abs_curvature_lower(const PHQuintic<double>& curve, double t) {
  CGAL::Protect_FPU_rounding<true> upward;
  const Interval k = CGAL::abs(curve.convert<Interval>().curvature(Interval(t)));
  return k.inf();
}

}  // namespace

CurvatureDecision decide_curvature(const PHQuintic<double>& curve, double kappa_max) {
  const Decision d = decide(curve, kappa_max);
  return {d.holds, d.witness_t, d.nodes};
}

CurvatureCertificate certify_curvature(const PHQuintic<double>& curve, double kappa_max, double tolerance) {
  CurvatureCertificate c;
  c.limit = kappa_max;
  // Bracket max |kappa|: a floating estimate, proven from below at its argument and from above
  // by the decision at estimate + half the tolerance; a failed upper decision supplies a
  // better argument.
  double t_best = 0;
  const double estimate = max_abs_curvature_estimate(curve, &t_best);
  if (!std::isfinite(estimate)) {  // w vanishes: a cusp, unbounded curvature
    c.lower = std::numeric_limits<double>::max();
    c.upper = std::numeric_limits<double>::infinity();
    c.witness_t = t_best;
    return c;
  }
  c.lower = abs_curvature_lower(curve, t_best);
  double upper = 0;
  for (;;) {
    const double half_width = 0.5 * tolerance * std::max(1.0, c.lower);
    upper = c.lower + half_width;
    const Decision d = decide(curve, upper);
    c.nodes += d.nodes;
    c.exact_fallback = c.exact_fallback || d.exact;
    if (d.holds) break;
    // The witness proves |kappa(witness)| > upper, so upper is a lower bound of the maximum.
    c.lower = std::max({c.lower, upper, abs_curvature_lower(curve, *d.witness_t)});
    t_best = *d.witness_t;
  }
  c.upper = upper;
  if (kappa_max >= c.upper) {
    c.certified = true;
  } else if (kappa_max < c.lower) {
    c.witness_t = t_best;
  } else {
    // The bound lies inside the enclosure: decide it as stated (exactly if need be).
    const Decision d = decide(curve, kappa_max);
    c.nodes += d.nodes;
    c.exact_fallback = c.exact_fallback || d.exact;
    c.certified = d.holds;
    if (d.holds) c.upper = kappa_max;
    else { c.lower = kappa_max; c.witness_t = d.witness_t; }
  }
  return c;
}

}  // namespace phplan
