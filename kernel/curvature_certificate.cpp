#include "certificates.h"
#include "curvature_limit.h"
#include "measures.h"
#include "nonnegativity.h"
#include "real_roots.h"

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

// The preimage of the piece [a, b], reparametrised to [0, 1] (degree-2 de Casteljau).
std::array<Complex<Interval>, 3> restricted_preimage(const PHQuintic<Interval>& c, double a, double b) {
  const auto& w = c.preimage();
  std::array<Bernstein<Interval>, 2> uv{Bernstein<Interval>({w[0].re, w[1].re, w[2].re}),
                                        Bernstein<Interval>({w[0].im, w[1].im, w[2].im})};
  std::array<Complex<Interval>, 3> out;
  for (int k = 0; k < 2; ++k) {
    const Bernstein<Interval> r = uv[k].restrict(Interval(a), Interval(b));
    for (int i = 0; i < 3; ++i) (k == 0 ? out[i].re : out[i].im) = r[i];
  }
  return out;
}

struct Decision {
  bool holds = false;
  std::optional<double> witness_t;
  std::optional<std::string> witness_exact;  // set when witness_t only approximates it
  long nodes = 0;
  bool exact = false;
};

// A parameter in [0, 1] where w = u + iv vanishes (a common real root of u and v), if any.
std::optional<double> cusp_parameter(const PHQuintic<double>& curve) {
  {
    CGAL::Protect_FPU_rounding<true> upward;
    if (curve.convert<Interval>().sigma().range().first.inf() > 0) return std::nullopt;  // sigma > 0
  }
  const auto& w = curve.preimage();
  const auto power = [](double a, double b, double c) {
    return Bernstein<Rational>({Rational(a), Rational(b), Rational(c)}).to_power();
  };
  const RationalPolynomial g = gcd(power(w[0].re, w[1].re, w[2].re), power(w[0].im, w[1].im, w[2].im));
  if (g.size() <= 1) return std::nullopt;  // no common root (or w identically zero: no curve)
  const auto roots = isolate_roots(g, Rational(0), Rational(1), Rational(1, 1L << 52));
  if (roots.empty()) return std::nullopt;
  return Rational((roots[0].first + roots[0].second) / 2).get_d();
}

// Decides max |kappa| <= K on [0, 1].
Decision decide(const PHQuintic<double>& curve, double K) {
  Decision d;
  CGAL::Protect_FPU_rounding<true> upward;
  const PHQuintic<Interval> ci = curve.convert<Interval>();
  const auto fi = bound_polynomials(ci, Interval(K));
  for (int side = 0; side < 2; ++side) {
    const auto exact_whole = [&] { return bound_polynomials(curve.convert<Rational>(), Rational(K))[side]; };
    // On a piece [a, b], w restricted (degree 2) gives sigma and the numerator with errors
    // relative to their size there: n_piece = 2 Im(conj(w_p) dw_p/du) / (b - a).
    const auto interval_on = [&](double a, double b) {
      const std::array<Complex<Interval>, 3> w = restricted_preimage(ci, a, b);
      const PHQuintic<Interval> piece(Complex<Interval>(), w[0], w[1], w[2]);
      const Bernstein<Interval> s = piece.sigma();
      const Bernstein<Interval> ks2 = Interval(K) * (s * s);
      const Bernstein<Interval> n = (Interval(1) / (Interval(b) - Interval(a))) * piece.curvature_numerator().elevate(5);
      return side == 0 ? ks2 - n : ks2 + n;
    };
    const NonnegativityResult r = prove_nonnegative(fi[side], exact_whole, 0, 1, interval_on);
    d.nodes += r.nodes;
    d.exact = d.exact || r.exact_fallback;
    if (!r.holds) {
      d.witness_t = r.witness_t;
      if (!r.witness_is_exact) d.witness_exact = r.witness_exact->get_str();
      return d;
    }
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
  double t_best = 0;
  const double estimate = max_abs_curvature_estimate(curve, &t_best);
  if (const auto cusp = cusp_parameter(curve)) {
    c.cusp = true;
    c.lower = std::isfinite(estimate) ? abs_curvature_lower(curve, t_best) : 0.0;
    c.upper = std::numeric_limits<double>::infinity();
    c.witness_t = *cusp;
    return c;
  }
  // Bracket max |kappa|: a floating estimate, proven from below at its argument and from above
  // by the decision at lower + half the tolerance; a failed decision proves a larger lower
  // bound and points at the peak the estimate missed.
  c.lower = abs_curvature_lower(curve, t_best);
  double upper = 0;
  for (;;) {
    upper = c.lower + 0.5 * tolerance * std::max(1.0, c.lower);
    const Decision d = decide(curve, upper);
    c.nodes += d.nodes;
    c.exact_fallback = c.exact_fallback || d.exact;
    if (d.holds) break;
    const double w = *d.witness_t, reach = 1.0 / 128;
    double t_local = w;
    max_abs_curvature_estimate(curve, &t_local, std::max(0.0, w - reach), std::min(1.0, w + reach), 64);
    c.lower = std::max({c.lower, upper, abs_curvature_lower(curve, t_local), abs_curvature_lower(curve, w)});
  }
  c.upper = upper;
  settle_curvature_limit(c, kappa_max, [&](double K) { return decide(curve, K); });
  return c;
}

}  // namespace phplan
