#include "measures.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <quadmath.h>
#include <limits>
#include <stdexcept>
#include <vector>

namespace phplan {
namespace {

using Cl = std::complex<long double>;

// w(t) = a t^2 + b t + c in the power basis.
struct PowerPreimage {
  Cl a, b, c;
};
PowerPreimage power_preimage(const PHQuintic<double>& curve) {
  const auto& w = curve.preimage();
  const Cl w0(w[0].re, w[0].im), w1(w[1].re, w[1].im), w2(w[2].re, w[2].im);
  return {w0 - 2.0L * w1 + w2, 2.0L * (w1 - w0), w0};
}

// Roots of w (one or two; none if w is constant).
std::vector<Cl> preimage_roots(const PowerPreimage& p) {
  const long double scale = std::abs(p.a) + std::abs(p.b) + std::abs(p.c);
  if (std::abs(p.a) > 1e-14L * scale) {
    const Cl disc = std::sqrt(p.b * p.b - 4.0L * p.a * p.c);
    // The root formula that avoids cancellation, then Vieta for the other.
    const Cl q = -0.5L * (p.b + (std::real(std::conj(p.b) * disc) >= 0 ? disc : -disc));
    if (q == Cl(0)) return {Cl(0), Cl(0)};
    return {q / p.a, p.c / q};
  }
  if (std::abs(p.b) > 1e-14L * scale) return {-p.c / p.b};
  return {};
}

}  // namespace

double exact_arc_length(const PHQuintic<double>& curve) {
  return round_to_nearest(curve.convert<Rational>().arc_length());
}

ArcLengthInverse::ArcLengthInverse(const PHQuintic<double>& curve)
    : ArcLengthInverse(curve.convert<Rational>().arc_length_polynomial()) {}

ArcLengthInverse::ArcLengthInverse(const Bernstein<Rational>& arc_length) {
  const std::vector<Rational> a = arc_length.to_power();
  for (std::size_t i = 0; i < power_.size(); ++i) {
    const double hi = a[i].get_d();
    power_[i] = {hi, Rational(a[i] - Rational(hi)).get_d()};
  }
  for (std::size_t i = 0; i < speed_.size(); ++i) speed_[i] = Rational((i + 1) * a[i + 1]).get_d();
  length_ = round_to_nearest(arc_length[arc_length.degree()]);
}

// Compensated Horner (error-free products by fma, sums by TwoSum), then the subtraction of s.
ArcLengthInverse::DoubleDouble ArcLengthInverse::minus_s_at(double t, double s) const {
  const auto two_sum = [](double a, double b, double& err) {
    const double x = a + b, z = x - a;
    err = (a - (x - z)) + (b - z);
    return x;
  };
  DoubleDouble v = power_[5];
  for (int i = 4; i >= 0; --i) {
    const double p = v.hi * t, pe = std::fma(v.hi, t, -p) + v.lo * t;
    double e;
    const double hi = two_sum(p, power_[i].hi, e);
    v = {hi, e + pe + power_[i].lo};
  }
  double e;
  const double hi = two_sum(v.hi, -s, e);
  return {hi, e + v.lo};
}

double ArcLengthInverse::operator()(double s) const {
  if (!(s >= 0 && s <= length_ * (1 + 4e-16))) throw std::invalid_argument("arc length outside [0, L]");
  const auto f = [&](double t) {
    const DoubleDouble d = minus_s_at(t, s);
    return d.hi + d.lo;
  };
  if (s == 0) return 0;
  if (f(1) <= 0) return 1;
  double lo = 0, hi = 1, t = s / length_;
  for (int it = 0; it < 200; ++it) {
    const double v = f(t);
    if (v == 0) return t;
    if (v < 0) lo = t; else hi = t;
    double slope = speed_[4];
    for (int i = 3; i >= 0; --i) slope = slope * t + speed_[i];
    double next = t - v / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket
    if (next == t || std::nextafter(lo, 2.0) >= hi) return next;
    t = next;
  }
  return t;
}

double parameter_at_arc_length(const PHQuintic<double>& curve, double s) { return ArcLengthInverse(curve)(s); }

namespace {

template <class F> std::complex<F> complex_log(const std::complex<F>& z) { return std::log(z); }
template <> std::complex<__float128> complex_log(const std::complex<__float128>& z) {
  return {logq(hypotq(z.real(), z.imag())), atan2q(z.imag(), z.real())};
}

// E = integral_0^1 P(t) / sigma(t)^3 dt, P = (2 Im(conj(w) w'))^2 (degree 4), sigma =
// w conj(w) = |a|^2 prod (t - z)(t - conj z) over the roots z of w = a t^2 + b t + c: partial
// fractions over the distinct poles, each term integrated in closed form (Farouki,
// "Pythagorean-Hodograph Curves", ch. 17: the same decomposition over the roots of w). F is
// the working precision; `approx` are the roots of w to long double, refined here.
template <class F>
double energy_by_partial_fractions(const PHQuintic<double>& curve, const std::vector<Cl>& approx) {
  using C = std::complex<F>;
  const auto& w = curve.preimage();
  const C w0(F(w[0].re), F(w[0].im)), w1(F(w[1].re), F(w[1].im)), w2(F(w[2].re), F(w[2].im));
  const C a = w0 - F(2) * w1 + w2, b = F(2) * (w1 - w0), c = w0;
  // 2 Im(conj(w) w') = 2 (-Im(conj(a) b) t^2 + 2 Im(a conj(c)) t + Im(conj(c) b)).
  const auto im_conj = [](const C& x, const C& y) { return (std::conj(x) * y).imag(); };
  const std::vector<F> n{F(2) * im_conj(c, b), F(4) * im_conj(c, a), F(-2) * im_conj(a, b)};
  std::vector<C> numerator(5, C(0));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) numerator[i + j] += C(n[i] * n[j]);

  std::vector<C> roots;
  for (const Cl& z0 : approx) {
    C z(F(z0.real()), F(z0.imag()));
    for (int it = 0; it < 3; ++it) {  // Newton on w: quadratic convergence from long double
      const C value = (a * z + b) * z + c, slope = F(2) * a * z + b;
      if (slope == C(0)) break;
      z -= value / slope;
    }
    roots.push_back(z);
  }
  const F lead = std::norm(roots.size() == 2 ? a : b);  // |leading coefficient of w|^2
  struct Pole { C z; int multiplicity; };
  std::vector<Pole> poles;
  F scale = 1;
  for (const C& r : roots) scale += F(std::sqrt(static_cast<long double>(std::norm(r))));
  for (const C& r : roots)
    for (const C& z : {r, std::conj(r)}) {
      auto it = std::find_if(poles.begin(), poles.end(),
                             [&](const Pole& p) { return std::norm(p.z - z) <= F(1e-24) * scale * scale; });
      if (it != poles.end()) it->multiplicity += 3;
      else poles.push_back({z, 3});
    }

  C total(0);
  for (std::size_t k = 0; k < poles.size(); ++k) {
    const C zk = poles[k].z;
    const int m = poles[k].multiplicity;
    // Denominator without the k-th factor, as a series in h = t - zk (m terms suffice).
    std::vector<C> den(m, C(0));
    den[0] = C(lead * lead * lead);
    for (std::size_t j = 0; j < poles.size(); ++j) {
      if (j == k) continue;
      const C d = zk - poles[j].z;
      for (int e = 0; e < poles[j].multiplicity; ++e)
        for (int i = m - 1; i >= 0; --i) den[i] = den[i] * d + (i > 0 ? den[i - 1] : C(0));
    }
    // Taylor coefficients of the numerator at zk.
    std::vector<C> num = numerator;
    for (std::size_t r = 0; r + 1 < num.size(); ++r)
      for (std::size_t i = num.size() - 1; i > r; --i) num[i - 1] += zk * num[i];
    num.resize(std::max<std::size_t>(num.size(), m), C(0));
    // Series g = num / den to order m - 1: P / sigma^3 = sum_i g_i h^(i - m) + regular part.
    std::vector<C> g(m, C(0));
    for (int i = 0; i < m; ++i) {
      C acc = num[i];
      for (int j = 1; j <= i; ++j) acc -= den[j] * g[i - j];
      g[i] = acc / den[0];
    }
    // The antiderivative of h^(i-m) is h^e / e with e = i - m + 1 <= 0, or log h for e = 0;
    // t - zk keeps a non-zero imaginary part on [0, 1], so the principal log is continuous.
    const C h1 = C(1) - zk, h0 = -zk, r1 = C(1) / h1, r0 = C(1) / h0;
    total += g[m - 1] * (complex_log(h1) - complex_log(h0));
    C p1(1), p0(1);
    for (int i = m - 2; i >= 0; --i) {
      p1 *= r1;
      p0 *= r0;
      total += g[i] * (p1 - p0) / F(i - m + 1);
    }
  }
  return static_cast<double>(total.real());
}

}  // namespace

double bending_energy(const PHQuintic<double>& curve) {
  const std::vector<Cl> roots = preimage_roots(power_preimage(curve));
  if (roots.empty()) return 0;  // w constant: a straight line
  const long double scale = 1 + std::abs(roots[0]) + (roots.size() > 1 ? std::abs(roots[1]) : 0.0L);
  for (const Cl& z : roots)
    if (std::abs(z.imag()) <= 1e-15L * scale && z.real() >= 0 && z.real() <= 1)
      return std::numeric_limits<double>::infinity();  // w vanishes on [0, 1]: a cusp
  // Poles close to each other (a root of w near the real axis, or near-coincident roots) make
  // the partial-fraction terms large and cancelling, the error growing about as closest^-2:
  // below 1e-3 (relative) the long double result could lose 1e-13, so use binary128 there.
  std::vector<Cl> poles;
  for (const Cl& z : roots) { poles.push_back(z); poles.push_back(std::conj(z)); }
  long double closest = INFINITY;
  for (std::size_t i = 0; i < poles.size(); ++i)
    for (std::size_t j = i + 1; j < poles.size(); ++j) closest = std::min(closest, std::abs(poles[i] - poles[j]));
  if (closest < 1e-3L * scale) return energy_by_partial_fractions<__float128>(curve, roots);
  return energy_by_partial_fractions<long double>(curve, roots);
}

double rotation_index(const PHQuintic<double>& curve) {
  // w = a prod (t - z): the change of arg w over [0, 1] is the sum of the changes of
  // arg(t - z), each in (-pi, pi), so each is the principal arg of (1 - z) / (-z).
  long double change = 0;
  for (const Cl& z : preimage_roots(power_preimage(curve))) {
    if (z == Cl(0) || z == Cl(1)) throw std::domain_error("rotation_index: w vanishes at an end (a cusp)");
    change += std::arg((Cl(1) - z) / (-z));
  }
  return static_cast<double>(change / std::acos(-1.0L));
}

double max_abs_curvature_estimate(const PHQuintic<double>& curve, double* argmax, double from, double to, int n) {
  const auto at = [&](int i) { return i == n ? to : from + (to - from) * i / n; };
  std::vector<double> k(n + 1);
  for (int i = 0; i <= n; ++i) k[i] = std::abs(curve.curvature(at(i)));
  const auto top = std::max_element(k.begin(), k.end());
  double best = *top, best_t = at(static_cast<int>(top - k.begin()));
  // Golden-section refinement around each local maximum of the samples.
  for (int i = 0; i <= n; ++i) {
    if ((i > 0 && k[i] < k[i - 1]) || (i < n && k[i] < k[i + 1])) continue;
    double a = at(std::max(0, i - 1)), b = at(std::min(n, i + 1));
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    for (int it = 0; it < 60; ++it) {
      const double c = b - g * (b - a), d = a + g * (b - a);
      if (std::abs(curve.curvature(c)) > std::abs(curve.curvature(d))) b = d; else a = c;
    }
    const double t = 0.5 * (a + b), v = std::abs(curve.curvature(t));
    if (v > best) { best = v; best_t = t; }
  }
  if (argmax) *argmax = best_t;
  return best;
}

}  // namespace phplan
