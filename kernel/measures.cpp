#include "measures.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>
#include <vector>

namespace phplan {
namespace {

using Cl = std::complex<long double>;
using Poly = std::vector<Cl>;  // power basis, lowest degree first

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

Poly multiply(const Poly& p, const Poly& q) {
  Poly r(p.size() + q.size() - 1, Cl(0));
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < q.size(); ++j) r[i + j] += p[i] * q[j];
  return r;
}

// Coefficients of p(z + h) in powers of h.
Poly taylor_shift(Poly p, Cl z) {
  const std::size_t n = p.size();
  for (std::size_t k = 0; k + 1 < n; ++k)
    for (std::size_t i = n - 1; i > k; --i) p[i - 1] += z * p[i];
  return p;
}

}  // namespace

double parameter_at_arc_length(const PHQuintic<double>& curve, double s) {
  const Bernstein<double> length = curve.arc_length_polynomial();
  const Bernstein<double> speed = curve.sigma();
  const double total = length[length.degree()];
  if (!(s >= 0 && s <= total * (1 + 1e-15)))
    throw std::invalid_argument("arc length outside [0, L]");
  if (s <= 0) return 0;
  if (s >= total) return 1;
  double lo = 0, hi = 1, t = s / total;
  for (int it = 0; it < 200; ++it) {
    const double f = length(t) - s;
    if (f < 0) lo = t; else hi = t;
    const double step = f / speed(t);
    double next = t - step;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket
    if (std::abs(next - t) <= 1e-17 + 2e-16 * std::abs(t) || hi - lo <= 4e-16 * hi) return next;
    t = next;
  }
  return t;
}

double bending_energy(const PHQuintic<double>& curve) {
  // E = integral_0^1 P(t) / sigma(t)^3 dt with P = (2 Im(conj(w) w'))^2 (degree 4) and
  // sigma = w conj(w) = |a|^2 prod (t - z)(t - conj z) over the roots z of w. Partial fractions
  // over the distinct poles, each integrated in closed form (Farouki, "Pythagorean-Hodograph
  // Curves", ch. 17: the same decomposition, written over the roots of w).
  const PowerPreimage pw = power_preimage(curve);
  Poly numerator;
  {
    const std::vector<double> n = curve.curvature_numerator().to_power();
    Poly q;
    for (double c : n) q.emplace_back(c, 0.0L);
    numerator = multiply(q, q);
  }
  const std::vector<Cl> wr = preimage_roots(pw);
  long double lead = std::norm(wr.size() == 2 ? pw.a : pw.b);  // |leading coeff of w|^2
  if (wr.empty()) return 0;  // w constant: a straight line
  // Poles of sigma^3, merged when they coincide to working precision.
  struct Pole { Cl z; int multiplicity; };
  std::vector<Pole> poles;
  const long double scale = 1 + std::abs(wr[0]) + (wr.size() > 1 ? std::abs(wr[1]) : 0.0L);
  for (const Cl& r : wr)
    for (const Cl& z : {r, std::conj(r)}) {
      auto it = std::find_if(poles.begin(), poles.end(),
                             [&](const Pole& p) { return std::abs(p.z - z) <= 1e-9L * scale; });
      if (it != poles.end()) it->multiplicity += 3;
      else poles.push_back({z, 3});
    }
  for (const Pole& p : poles)
    if (std::abs(p.z.imag()) <= 1e-15L * scale && p.z.real() >= 0 && p.z.real() <= 1)
      return std::numeric_limits<double>::infinity();  // w vanishes on [0, 1]: a cusp

  Cl total(0);
  for (std::size_t k = 0; k < poles.size(); ++k) {
    const Cl zk = poles[k].z;
    const int m = poles[k].multiplicity;
    // Denominator without the k-th factor, as a series in h = t - zk (m terms suffice).
    Poly den(m, Cl(0));
    den[0] = Cl(lead * lead * lead);
    for (std::size_t j = 0; j < poles.size(); ++j) {
      if (j == k) continue;
      const Cl c = zk - poles[j].z;
      for (int e = 0; e < poles[j].multiplicity; ++e)
        for (int i = m - 1; i >= 0; --i) den[i] = den[i] * c + (i > 0 ? den[i - 1] : Cl(0));
    }
    Poly num = taylor_shift(numerator, zk);
    num.resize(std::max<std::size_t>(num.size(), m), Cl(0));
    den.resize(std::max<std::size_t>(den.size(), m), Cl(0));
    // Series g = num / den to order m - 1: then P / sigma^3 = sum_i g_i h^(i - m) + regular.
    Poly g(m, Cl(0));
    for (int i = 0; i < m; ++i) {
      Cl acc = num[i];
      for (int j = 1; j <= i; ++j) acc -= den[j] * g[i - j];
      g[i] = acc / den[0];
    }
    // The antiderivative of h^(i-m) is h^e / e with e = i - m + 1 <= 0, or log h for e = 0.
    const Cl h1 = Cl(1) - zk, h0 = -zk, r1 = Cl(1) / h1, r0 = Cl(1) / h0;
    total += g[m - 1] * (std::log(h1) - std::log(h0));
    Cl p1 = Cl(1), p0 = Cl(1);  // h1^e, h0^e for e = -1, -2, ...
    for (int i = m - 2; i >= 0; --i) {
      p1 *= r1;
      p0 *= r0;
      total += g[i] * (p1 - p0) / static_cast<long double>(i - m + 1);
    }
  }
  return static_cast<double>(total.real());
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
