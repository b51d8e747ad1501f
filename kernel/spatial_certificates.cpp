// Curvature and flight-path-angle certificates of spatial PH quintics: each bound is a
// polynomial inequality in t (kappa_max^2 sigma^4 - rho >= 0; S sigma -+ z' >= 0) decided by
// prove_nonnegative, the same filtered-exact decision the planar certificates use.
#include "spatial_certificates.h"

#include "curvature_limit.h"
#include "nonnegativity.h"
#include "real_roots.h"

#include <CGAL/FPU.h>
#include <mpfr.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace phplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using SpatialI = SpatialPHQuintic<Interval>;

// The piece [a, b] of the curve reparametrised to [0, 1] (its start point is not needed).
SpatialI restricted(const SpatialI& c, double a, double b) {
  const auto comps = c.components();
  std::array<Bernstein<Interval>, 4> r;
  for (int k = 0; k < 4; ++k) r[k] = comps[k].restrict(Interval(a), Interval(b));
  const auto q = [&](int i) { return Quaternion<Interval>(r[0][i], r[1][i], r[2][i], r[3][i]); };
  return SpatialI({}, q(0), q(1), q(2));
}

// sigma > 0 on [0, 1] shown cheaply: by a component of one sign, else by interval Bernstein
// coefficients of sigma on up to 32 pieces (those of a positive sigma may be negative on the
// whole of [0, 1]). false: undecided.
bool sigma_positive(const SpatialPHQuintic<double>& curve) {
  // A cusp needs every component to vanish: one of one sign throughout (all three Bernstein
  // coefficients strictly of one sign) excludes it.
  const auto& A = curve.preimage();
  const auto definite = [&](auto part) {
    const double p0 = part(A[0]), p1 = part(A[1]), p2 = part(A[2]);
    return (p0 > 0 && p1 > 0 && p2 > 0) || (p0 < 0 && p1 < 0 && p2 < 0);
  };
  if (definite([](const Quaternion<double>& q) { return q.a; }) || definite([](const Quaternion<double>& q) { return q.x; }) ||
      definite([](const Quaternion<double>& q) { return q.y; }) || definite([](const Quaternion<double>& q) { return q.z; }))
    return true;
  CGAL::Protect_FPU_rounding<true> upward;
  std::vector<std::pair<Bernstein<Interval>, int>> stack{{curve.convert<Interval>().sigma(), 0}};
  while (!stack.empty()) {
    auto [s, depth] = std::move(stack.back());
    stack.pop_back();
    if (s.range().first.inf() > 0) continue;
    if (depth == 5 || !(s[0].inf() > 0 && s[s.degree()].inf() > 0)) return false;
    auto [left, right] = s.split(Interval(0.5));
    stack.push_back({std::move(left), depth + 1});
    stack.push_back({std::move(right), depth + 1});
  }
  return true;
}

// A parameter in [0, 1] where all four components of A vanish, if any.
std::optional<double> cusp_parameter(const SpatialPHQuintic<double>& curve) {
  if (sigma_positive(curve)) return std::nullopt;
  RationalPolynomial g;
  for (const auto& comp : curve.convert<Rational>().components()) g = gcd(g, comp.to_power());
  if (g.size() <= 1) return std::nullopt;
  const auto roots = isolate_roots(g, Rational(0), Rational(1), Rational(1, 1L << 52));
  if (roots.empty()) return std::nullopt;
  return Rational((roots[0].first + roots[0].second) / 2).get_d();
}

// The largest of f over n + 1 samples of [from, to], refined by golden section around the best.
double estimate_max(const std::function<double(double)>& f, double* argmax, double from = 0, double to = 1,
                    int n = 256) {
  double best = -kInf, t_best = from;
  const double h = (to - from) / n;
  for (int i = 0; i <= n; ++i) {
    const double t = i == n ? to : from + i * h, v = f(t);
    if (v > best) { best = v; t_best = t; }
  }
  double lo = std::max(from, t_best - h), hi = std::min(to, t_best + h);
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  for (int k = 0; k < 80 && hi - lo > 1e-15; ++k) {
    const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    if (f(x1) > f(x2)) hi = x2; else lo = x1;
  }
  const double mid = 0.5 * (lo + hi);
  if (f(mid) > best) { best = f(mid); t_best = mid; }
  *argmax = t_best;
  return best;
}

// Where f peaks near a failed decision's witness w (which may lie on a peak's flank).
double peak_near(const std::function<double(double)>& f, double w) {
  const double reach = 1.0 / 128;
  double t = w;
  estimate_max(f, &t, std::max(0.0, w - reach), std::min(1.0, w + reach), 64);
  return t;
}

struct Decision {
  bool holds = false;
  std::optional<double> witness_t;
  std::optional<std::string> witness_exact;
  long nodes = 0;
  bool exact = false;
};

Decision from(const NonnegativityResult& r) {
  Decision d{r.holds, r.witness_t, std::nullopt, r.nodes, r.exact_fallback};
  if (!r.holds && !r.witness_is_exact) d.witness_exact = r.witness_exact->get_str();
  return d;
}

// ---- curvature -------------------------------------------------------------------------------

template <class T>
Bernstein<T> curvature_bound_polynomial(const SpatialPHQuintic<T>& c, const T& k2, const T& rho_scale) {
  const Bernstein<T> s = c.sigma(), s2 = s * s;
  return k2 * (s2 * s2) - rho_scale * c.rho().elevate(12);
}

// The same in intervals without the generic products' allocations: in the scaled Bernstein
// basis (coefficient k times C(n, k)) a product is a plain convolution and elevation by r a
// convolution with C(r, j).
template <std::size_t M, std::size_t N>
std::array<Interval, M + N - 1> convolve(const std::array<Interval, M>& p, const std::array<Interval, N>& q) {
  std::array<Interval, M + N - 1> r;
  r.fill(Interval(0));
  for (std::size_t i = 0; i < M; ++i)
    for (std::size_t j = 0; j < N; ++j) r[i + j] += p[i] * q[j];
  return r;
}
template <std::size_t N>
std::array<Interval, N> scaled(const Bernstein<Interval>& b) {
  std::array<Interval, N> out;
  for (std::size_t k = 0; k < N; ++k) out[k] = Interval(double(binomial(N - 1, k))) * b[k];
  return out;
}
Bernstein<Interval> curvature_bound_polynomial(const SpatialI& c, const Interval& k2, const Interval& rho_scale) {
  const auto s = scaled<5>(c.sigma());
  const auto s2 = convolve(s, s);
  const auto s4 = convolve(s2, s2);
  const auto [by, bz] = c.curvature_components();
  const auto y = scaled<3>(by), z = scaled<3>(bz);
  const auto yy = convolve(y, y), zz = convolve(z, z);
  std::array<Interval, 5> rho;
  for (int k = 0; k < 5; ++k) rho[k] = Interval(4) * rho_scale * (yy[k] + zz[k]);
  std::array<Interval, 13> elevation;
  for (int j = 0; j <= 12; ++j) elevation[j] = Interval(double(binomial(12, j)));
  const auto rho16 = convolve(rho, elevation);
  std::vector<Interval> f(17);
  for (int k = 0; k <= 16; ++k) f[k] = (k2 * s4[k] - rho16[k]) / Interval(double(binomial(16, k)));
  return Bernstein<Interval>(std::move(f));
}

// `peak`, when given, is where kappa is believed largest: a violation shown there by a point
// enclosure needs no subdivision (a sharp peak may otherwise be narrower than its depth cap).
Decision decide_curvature_bound(const SpatialPHQuintic<double>& curve, double K, std::optional<double> peak = {}) {
  CGAL::Protect_FPU_rounding<true> upward;
  const SpatialI ci = curve.convert<Interval>();
  const Interval k2 = Interval(K) * Interval(K);
  if (peak && ci.curvature_squared(Interval(*peak)).inf() > k2.sup()) return {false, peak, std::nullopt, 1, false};
  const auto exact_whole = [&] {
    const Rational k(K);
    return curvature_bound_polynomial(curve.convert<Rational>(), Rational(k * k), Rational(1));
  };
  // On a piece, dA/du = (b - a) dA/dt, so its rho is (b - a)^2 times the curve's there: the
  // restricted preimage gives sigma and rho with errors relative to their size on the piece.
  const auto interval_on = [&](double a, double b) {
    const Interval h = Interval(b) - Interval(a);
    return curvature_bound_polynomial(restricted(ci, a, b), k2, Interval(1) / (h * h));
  };
  return from(prove_nonnegative(curvature_bound_polynomial(ci, k2, Interval(1)), exact_whole, 0, 1, interval_on));
}

double curvature_lower(const SpatialPHQuintic<double>& curve, double t) {
  CGAL::Protect_FPU_rounding<true> upward;
  const Interval k2 = curve.convert<Interval>().curvature_squared(Interval(t));
  return k2.inf() > 0 ? CGAL::sqrt(k2).inf() : 0.0;
}

// ---- flight-path angle -----------------------------------------------------------------------

// Correctly rounded bounds lo <= sin(deg degrees) <= hi at `bits` of precision (equal when the
// sine is exact, e.g. at 0, 30 and 90 degrees), with their interval enclosures. A fleet's
// certificates ask for the same few limits over and over: the last few are kept per thread.
struct SineBounds {
  Rational lo, hi;
  Interval lo_interval, hi_interval;
};
const SineBounds& sin_degrees(double deg, mpfr_prec_t bits) {
  struct Entry {
    double deg;
    mpfr_prec_t bits;
    SineBounds bounds;
  };
  thread_local std::vector<Entry> recent;
  for (const Entry& e : recent)
    if (e.deg == deg && e.bits == bits) return e.bounds;
  mpfr_t x, r;
  mpfr_init2(x, 53);
  mpfr_init2(r, bits);
  mpfr_set_d(x, deg, MPFR_RNDN);
  SineBounds b;
  mpfr_sinu(r, x, 360, MPFR_RNDD);
  mpfr_get_q(b.lo.get_mpq_t(), r);
  mpfr_sinu(r, x, 360, MPFR_RNDU);
  mpfr_get_q(b.hi.get_mpq_t(), r);
  mpfr_clears(x, r, static_cast<mpfr_ptr>(nullptr));
  {
    CGAL::Protect_FPU_rounding<true> upward;
    b.lo_interval = to_interval(b.lo);
    b.hi_interval = to_interval(b.hi);
  }
  if (recent.size() == 8) recent.erase(recent.begin());
  recent.push_back({deg, bits, std::move(b)});
  return recent.back().bounds;
}

// asin(s) in degrees, rounded down (dir < 0) or up (dir > 0) to binary64.
double asin_degrees(double s, int dir) {
  mpfr_t x, r;
  mpfr_inits2(53, x, r, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_d(x, std::clamp(s, -1.0, 1.0), MPFR_RNDN);
  mpfr_asinu(r, x, 360, dir < 0 ? MPFR_RNDD : MPFR_RNDU);
  const double v = mpfr_get_d(r, MPFR_RNDN);  // r has 53 bits: exact
  mpfr_clears(x, r, static_cast<mpfr_ptr>(nullptr));
  return v;
}

// S sigma - sign z' >= 0 on [0, 1], i.e. sign sin gamma <= S (sign +1: climb, -1: descent):
// one quadratic form in A (z' = 2 (x z - a y), polarised).
template <class T>
Bernstein<T> climb_bound_polynomial(const SpatialPHQuintic<T>& c, const T& S, int sign) {
  const T sg = from_int<T>(sign);
  return c.quadratic_form([&](const Quaternion<T>& p, const Quaternion<T>& q) {
    return T(S * (p.a * q.a + p.x * q.x + p.y * q.y + p.z * q.z) - sg * (p.x * q.z + p.z * q.x - p.a * q.y - p.y * q.a));
  });
}

Decision decide_sin_bound(const SpatialPHQuintic<double>& curve, const Rational& S, const Interval& si, int sign) {
  CGAL::Protect_FPU_rounding<true> upward;
  const SpatialI ci = curve.convert<Interval>();
  // The callbacks capture one pointer each, so std::function keeps them without allocating.
  const struct { const SpatialPHQuintic<double>& curve; const SpatialI& ci; const Rational& S; const Interval& si; int sign; }
      in{curve, ci, S, si, sign};
  const auto exact_whole = [p = &in] { return climb_bound_polynomial(p->curve.convert<Rational>(), p->S, p->sign); };
  const auto interval_on = [p = &in](double a, double b) {
    return climb_bound_polynomial(restricted(p->ci, a, b), p->si, p->sign);
  };
  return from(prove_nonnegative(climb_bound_polynomial(ci, si, sign), exact_whole, 0, 1, interval_on));
}
Decision decide_sin_bound(const SpatialPHQuintic<double>& curve, double S, int sign) {
  return decide_sin_bound(curve, Rational(S), Interval(S), sign);
}

// sign gamma <= limit_deg for all t: proven with a lower bound of sin(limit), disproven with an
// upper one; precision grows while the extreme lies between the two.
struct LimitDecision {
  std::optional<bool> holds;  // nullopt: undecided at 2048 bits
  Decision detail;
};
LimitDecision decide_limit(const SpatialPHQuintic<double>& curve, double limit_deg, int sign) {
  LimitDecision out;
  for (mpfr_prec_t bits : {64, 256, 2048}) {
    const SineBounds& sine = sin_degrees(limit_deg, bits);
    Decision d = decide_sin_bound(curve, sine.lo, sine.lo_interval, sign);
    out.detail.nodes += d.nodes;
    out.detail.exact = out.detail.exact || d.exact;
    if (d.holds) { out.holds = true; return out; }
    if (sine.hi != sine.lo) {
      d = decide_sin_bound(curve, sine.hi, sine.hi_interval, sign);
      out.detail.nodes += d.nodes;
      out.detail.exact = out.detail.exact || d.exact;
    }
    if (!d.holds) {
      out.holds = false;
      out.detail.witness_t = d.witness_t;
      out.detail.witness_exact = d.witness_exact;
      return out;
    }
  }
  return out;
}

double sin_climb_lower(const SpatialPHQuintic<double>& curve, double t, int sign) {
  CGAL::Protect_FPU_rounding<true> upward;
  const Interval s = curve.convert<Interval>().sin_climb(Interval(t));
  return sign > 0 ? s.inf() : (-s).inf();
}

// Encloses max_t sign sin gamma(t) in [lower, upper], upper - lower small enough that the angles
// differ by at most tolerance degrees (or by a few ulps of 1 near +-90 degrees).
struct SinBracket {
  double lower = 0, upper = 0;
  long nodes = 0;
  bool exact = false;
};
SinBracket bracket_sin(const SpatialPHQuintic<double>& curve, int sign, double tolerance) {
  SinBracket b;
  const auto f = [&](double t) { return sign * curve.sin_climb(t); };
  double t_best = 0;
  estimate_max(f, &t_best);
  b.lower = sin_climb_lower(curve, t_best, sign);
  for (;;) {
    const double slack = std::sqrt(std::max(0.0, 1 - b.lower * b.lower));
    const double step = std::max(0.5 * tolerance * std::numbers::pi / 180 * slack, 4 * DBL_EPSILON);
    b.upper = std::min(1.0, b.lower + step);
    const Decision d = decide_sin_bound(curve, b.upper, sign);
    b.nodes += d.nodes;
    b.exact = b.exact || d.exact;
    if (d.holds || b.upper >= 1.0) return b;
    const double w = *d.witness_t;
    b.lower = std::max({b.lower, b.upper, sin_climb_lower(curve, w, sign), sin_climb_lower(curve, peak_near(f, w), sign)});
  }
}

}  // namespace

CurvatureDecision decide_spatial_curvature(const SpatialPHQuintic<double>& curve, double kappa_max) {
  const Decision d = decide_curvature_bound(curve, kappa_max);
  return {d.holds, d.witness_t, d.nodes};
}

CurvatureCertificate certify_spatial_curvature(const SpatialPHQuintic<double>& curve, double kappa_max,
                                               double tolerance) {
  CurvatureCertificate c;
  c.limit = kappa_max;
  const auto kappa = [&](double t) { return curvature(curve, t); };
  double t_best = 0;
  const double estimate = estimate_max(kappa, &t_best);
  if (const auto cusp = cusp_parameter(curve)) {
    c.cusp = true;
    c.lower = std::isfinite(estimate) ? curvature_lower(curve, t_best) : 0.0;
    c.upper = kInf;
    c.witness_t = *cusp;
    return c;
  }
  // As in the plane: a proven lower bound at the estimate's argument, an upper bound by the
  // decision at lower + half the tolerance; a failed decision raises the lower bound.
  c.lower = curvature_lower(curve, t_best);
  for (;;) {
    c.upper = c.lower + 0.5 * tolerance * std::max(1.0, c.lower);
    const Decision d = decide_curvature_bound(curve, c.upper);
    c.nodes += d.nodes;
    c.exact_fallback = c.exact_fallback || d.exact;
    if (d.holds) break;
    const double w = *d.witness_t, near = peak_near(kappa, w);
    for (double t : {w, near}) {
      const double k = curvature_lower(curve, t);
      if (k > c.lower) { c.lower = k; t_best = t; }
    }
    c.lower = std::max(c.lower, c.upper);
  }
  settle_curvature_limit(c, kappa_max, [&](double K) { return decide_curvature_bound(curve, K, t_best); });
  return c;
}

ClimbDecision decide_climb(const SpatialPHQuintic<double>& curve, double max_descent_deg, double max_climb_deg) {
  for (double limit : {max_descent_deg, max_climb_deg})
    if (!(limit > 0 && limit < 90)) throw std::invalid_argument("climb limits: expected degrees in (0, 90)");
  ClimbDecision out;
  for (int sign : {+1, -1}) {
    const LimitDecision d = decide_limit(curve, sign > 0 ? max_climb_deg : max_descent_deg, sign);
    out.nodes += d.detail.nodes;
    if (d.holds != true) {
      out.witness_t = d.detail.witness_t;
      return out;
    }
  }
  // Both inequalities hold; gamma is defined everywhere unless A vanishes somewhere.
  out.holds = !cusp_parameter(curve);
  return out;
}

ClimbCertificate certify_climb(const SpatialPHQuintic<double>& curve, double max_descent_deg, double max_climb_deg,
                               double tolerance) {
  for (double limit : {max_descent_deg, max_climb_deg})
    if (!(limit > 0 && limit < 90)) throw std::invalid_argument("climb limits: expected degrees in (0, 90)");
  ClimbCertificate c;
  c.max_descent_deg = max_descent_deg;
  c.max_climb_deg = max_climb_deg;
  if (const auto cusp = cusp_parameter(curve)) {
    c.cusp = true;
    // gamma is undefined at the cusp: the vacuous enclosure.
    c.lower = c.highest = -90;
    c.upper = c.lowest = 90;
    c.witness_t = *cusp;
    return c;
  }
  const SinBracket up = bracket_sin(curve, +1, tolerance), down = bracket_sin(curve, -1, tolerance);
  c.nodes = up.nodes + down.nodes;
  c.exact_fallback = up.exact || down.exact;
  c.highest = asin_degrees(up.lower, -1);
  c.upper = asin_degrees(up.upper, +1);
  c.lowest = -asin_degrees(down.lower, -1);
  c.lower = -asin_degrees(down.upper, +1);
  // The enclosures decide the limits unless a limit lies inside one; then decide it as stated.
  c.certified = true;
  for (int sign : {+1, -1}) {
    const double limit = sign > 0 ? max_climb_deg : max_descent_deg;
    const double outer = sign > 0 ? c.upper : -c.lower;
    if (limit >= outer) continue;
    const LimitDecision d = decide_limit(curve, limit, sign);
    c.nodes += d.detail.nodes;
    c.exact_fallback = c.exact_fallback || d.detail.exact;
    if (d.holds == true) {
      (sign > 0 ? c.upper : c.lower) = sign * limit;
      continue;
    }
    c.certified = false;
    if (d.holds == false) {
      if (sign > 0) c.highest = std::max(c.highest, limit); else c.lowest = std::min(c.lowest, -limit);
      c.witness_t = d.detail.witness_t;
      c.witness_exact = d.detail.witness_exact;
    }
    break;
  }
  return c;
}

}  // namespace phplan
