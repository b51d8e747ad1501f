#include "spatial_hermite.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace phplan {
namespace {

using Q = Quaternion<double>;
using V = Vec3<double>;

bool finite(const V& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
double length_of(const V& v) { return std::sqrt(norm2(v)); }

// A i B* + B i A* (a vector: twice the vector part of A i B*).
V symmetric_product(const Q& a, const Q& b) {
  const Q ii(0, 1, 0, 0);
  return (a * ii * conj(b) + b * ii * conj(a)).vector_part();
}

V alpha_of(const SpatialHermiteData& d, const Q& a0, const Q& a2) {
  return 120.0 * (d.p5 - d.p0) - 15.0 * (d.d0 + d.d5) + 5.0 * symmetric_product(a0, a2);
}

void check(const V& v, const char* name) {
  if (!finite(v)) throw std::invalid_argument(std::string(name) + ": expected finite coordinates");
}

}  // namespace

Q hodograph_root(const V& d, double phi) {
  check(d, "hodograph_root");
  const double m = length_of(d);
  if (!(m > 0)) throw std::invalid_argument("hodograph_root: zero vector has no preimage");
  const double l = d.x / m, mu = d.y / m, nu = d.z / m, c = std::cos(phi), s = std::sin(phi);
  if (l >= 0) {
    // sqrt(|d| (1 + l) / 2) [e^{i phi} + ((mu sin - nu cos) j + (mu cos + nu sin) k) / (1 + l)]
    const double f = std::sqrt(0.5 * (1 + l) * m), g = 1 / (1 + l);
    return Q(f * c, f * s, f * g * (mu * s - nu * c), f * g * (mu * c + nu * s));
  }
  // The rotation through -i: sqrt(|d| (1 - l) / 2) [(-nu + mu i) / (1 - l) + j] e^{i phi}.
  const double f = std::sqrt(0.5 * (1 - l) * m), g = 1 / (1 - l);
  return Q(f * g * (-nu * c - mu * s), f * g * (mu * c - nu * s), f * c, -f * s);
}

SpatialPHQuintic<double> spatial_hermite(const SpatialHermiteData& data, double phi0, double phi2) {
  check(data.p0, "p0");
  check(data.p5, "p5");
  for (const auto& [d, name] : {std::pair{data.d0, "d0"}, std::pair{data.d5, "d5"}}) {
    check(d, name);
    if (!(norm2(d) > 0)) throw std::invalid_argument(std::string(name) + ": end derivative must not vanish");
  }
  const Q a0 = hodograph_root(data.d0, phi0), a2 = hodograph_root(data.d5, phi2);
  const V alpha = alpha_of(data, a0, a2);
  // alpha = 0 leaves the middle root's direction free: any unit direction serves.
  const Q b = norm2(alpha) > 0 ? hodograph_root(alpha, 0) : Q(0, 0, 0, 0);
  const Q a1 = -0.75 * (a0 + a2) + 0.25 * b;
  return SpatialPHQuintic<double>(data.p0, a0, a1, a2);
}

double spatial_hermite_length(const SpatialHermiteData& data, double phi0, double phi2) {
  const Q a0 = hodograph_root(data.d0, phi0), a2 = hodograph_root(data.d5, phi2);
  const double re = (a0 * conj(a2)).a;
  return (length_of(data.d0) + length_of(data.d5)) / 8 - re / 12 + length_of(alpha_of(data, a0, a2)) / 120;
}

PrescribedLengthHermite spatial_hermite_with_length(const V& p0, const V& p5, const V& t0, const V& t5, double length,
                                                    double phi0, double phi2, double speed_ratio) {
  check(p0, "p0");
  check(p5, "p5");
  const V dp = p5 - p0;
  const double chord = length_of(dp);
  if (!(std::isfinite(length) && length > chord))
    throw std::invalid_argument("length: expected a finite arc length above the chord " + std::to_string(chord));
  const V u0 = t0 / length_of(t0), u5 = t5 / length_of(t5);
  const Q r0 = hodograph_root(u0, phi0), r5 = hodograph_root(u5, phi2);
  if (!(std::isfinite(speed_ratio) && speed_ratio > 0))
    throw std::invalid_argument("speed_ratio: expected a finite number > 0");
  // End speeds s and q s: |d0| + |d5| = s (1 + q), Re(A0 A2*) = s sqrt(q) mu, and the symmetric
  // product scales by s sqrt(q), so the length stays linear in s apart from |alpha|.
  const double q = speed_ratio, root_q = std::sqrt(q);
  const double mu = (r0 * conj(r5)).a, k = 15 * (1 + q) - 10 * root_q * mu;
  const V w = 15.0 * (u0 + q * u5) - (5 * root_q) * symmetric_product(r0, r5);
  // g(s) = |120 dp - s w|^2 - (120 L - s k)^2 = a s^2 + b s + c; g(0) < 0 <= g(120 L / k), and
  // a root there has 120 L - s k >= 0, i.e. is a root of the unsquared length equation.
  const double a = norm2(w) - k * k, b = 240 * (length * k - dot(dp, w)), c = 14400 * (chord * chord - length * length);
  const double s_max = 120 * length / k;
  double s = std::numeric_limits<double>::infinity();
  const double disc = b * b - 4 * a * c;
  if (a == 0) {
    s = -c / b;
  } else if (disc >= 0) {
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    for (double root : {q / a, c / q})
      if (root > 0 && root <= s_max * (1 + 1e-12)) s = std::min(s, root);
  }
  if (!(s > 0 && std::isfinite(s))) throw std::invalid_argument("length: no end speed found (degenerate tangents)");
  const SpatialHermiteData data{p0, p5, s * u0, (q * s) * u5};
  return {spatial_hermite(data, phi0, phi2), s};
}

SpatialPHQuintic<double> lifted_helix(const PHQuintic<double>& planar, double z0, double gamma) {
  if (!(std::abs(gamma) < 0.5 * M_PI)) throw std::invalid_argument("gamma: expected |gamma| < pi/2");
  const double f = std::sqrt(1 / std::cos(gamma));
  const Q q(f * std::cos(0.5 * gamma), 0, -f * std::sin(0.5 * gamma), 0);
  const auto lift = [&](const Complex<double>& w) { return Q(w.re, 0, 0, w.im) * q; };
  const auto& w = planar.preimage();
  return SpatialPHQuintic<double>({planar.start().re, planar.start().im, z0}, lift(w[0]), lift(w[1]), lift(w[2]));
}

double spatial_end_point_error(const SpatialPHQuintic<double>& curve, const V& target) {
  const Vec3<Rational> gap = curve.convert<Rational>().end() - Vec3<Rational>(Rational(target.x), Rational(target.y), Rational(target.z));
  return std::sqrt(round_to_nearest(norm2(gap)));
}

}  // namespace phplan
