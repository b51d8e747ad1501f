#include "hermite.h"

#include "measures.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

namespace phplan {
namespace {

using Cd = std::complex<double>;

Cd to_std(const Complex<double>& z) { return {z.re, z.im}; }
Complex<double> from_std(const Cd& z) { return {z.real(), z.imag()}; }

void require_finite(const Complex<double>& z, const char* name) {
  if (!std::isfinite(z.re) || !std::isfinite(z.im))
    throw std::invalid_argument(std::string(name) + ": expected finite numbers");
}

}  // namespace

HermiteData pose_hermite(const Pose& from, const Pose& to, double c0, double c5) {
  if (!std::isfinite(c0) || c0 <= 0) throw std::invalid_argument("c0: expected a finite number > 0");
  if (!std::isfinite(c5) || c5 <= 0) throw std::invalid_argument("c5: expected a finite number > 0");
  if (!std::isfinite(from.heading)) throw std::invalid_argument("from heading: expected a finite number");
  if (!std::isfinite(to.heading)) throw std::invalid_argument("to heading: expected a finite number");
  return {{from.x, from.y}, {to.x, to.y},
          {c0 * std::cos(from.heading), c0 * std::sin(from.heading)},
          {c5 * std::cos(to.heading), c5 * std::sin(to.heading)}};
}

PHQuintic<double> hermite_branch(const HermiteData& data, int k) {
  if (k < 0 || k > 3) throw std::invalid_argument("hermite: branch index must be 0..3");
  require_finite(data.p0, "p0");
  require_finite(data.p5, "p5");
  require_finite(data.d0, "d0");
  require_finite(data.d5, "d5");
  if (norm2(data.d0) == 0) throw std::invalid_argument("d0: the end derivative must be non-zero");
  if (norm2(data.d5) == 0) throw std::invalid_argument("d5: the end derivative must be non-zero");
  if (data.p0 == data.p5 && data.d0 == data.d5)
    throw std::invalid_argument("p5: equals p0 with equal end derivatives (no PH quintic interpolant)");

  const Cd p0 = to_std(data.p0), p5 = to_std(data.p5), d0 = to_std(data.d0), d5 = to_std(data.d5);
  const Cd w0 = std::sqrt(d0);
  const double s2 = (k & 2) ? -1.0 : 1.0, sr = (k & 1) ? -1.0 : 1.0;
  const Cd w2 = s2 * std::sqrt(d5);
  const Cd root = std::sqrt(120.0 * (p5 - p0) - 15.0 * (d0 + d5) + 10.0 * w0 * w2);
  const Cd w1 = -0.75 * (w0 + w2) + sr * 0.25 * root;
  if (!std::isfinite(w1.real()) || !std::isfinite(w1.imag()))
    throw std::invalid_argument("hermite: input magnitudes overflow binary64");
  return PHQuintic<double>(data.p0, from_std(w0), from_std(w1), from_std(w2));
}

HermiteBranches hermite_branches(const HermiteData& data) {
  HermiteBranches out;
  for (int k = 0; k < 4; ++k) {
    out.curves[k] = hermite_branch(data, k);
    out.bending_energy[k] = bending_energy(out.curves[k]);
  }
  // Least energy; energies within kEnergyTieTolerance (relative) tie and the lowest index wins.
  for (int k = 1; k < 4; ++k) {
    const double best = out.bending_energy[out.chosen], e = out.bending_energy[k];
    if (e < best && !(best - e <= kEnergyTieTolerance * std::abs(best))) out.chosen = k;
  }
  return out;
}

PHQuintic<double> hermite_least_energy(const HermiteData& data) {
  const HermiteBranches b = hermite_branches(data);
  return b.curves[b.chosen];
}

std::optional<G2HermiteSegment> g2_hermite(const Pose& from, double kappa0, const Pose& to, double kappa5, double c0,
                                           double c5, int branch) {
  const double distance = std::max(std::hypot(to.x - from.x, to.y - from.y), 1e-300);
  // Residuals made dimensionless by the distance; nullopt where the data have no interpolant.
  const auto residual = [&](double u, double v) -> std::optional<std::array<double, 2>> {
    try {
      const PHQuintic<double> c = hermite_branch(pose_hermite(from, to, std::exp(u), std::exp(v)), branch);
      const std::array<double, 2> r{(c.curvature(0.0) - kappa0) * distance, (c.curvature(1.0) - kappa5) * distance};
      if (!std::isfinite(r[0]) || !std::isfinite(r[1])) return std::nullopt;
      return r;
    } catch (const std::invalid_argument&) {
      return std::nullopt;
    }
  };
  const auto size = [](const std::array<double, 2>& r) { return std::hypot(r[0], r[1]); };
  constexpr double kConverged = 1e-13, kStep = 1e-7;
  // Speeds this many times the distance: Newton is running off to the straight-line limit
  // (curvature -> 0 as the speeds grow), not to a solution.
  const double kDiverged = std::log(1e4 * distance);
  double u = std::log(c0), v = std::log(c5);
  auto r = residual(u, v);
  for (int it = 0; r && it < 60; ++it) {
    if (std::max(std::abs((*r)[0]), std::abs((*r)[1])) <= kConverged) {
      const double e0 = std::exp(u), e5 = std::exp(v);
      return G2HermiteSegment{hermite_branch(pose_hermite(from, to, e0, e5), branch), e0, e5, branch};
    }
    const auto ru0 = residual(u - kStep, v), ru1 = residual(u + kStep, v);
    const auto rv0 = residual(u, v - kStep), rv1 = residual(u, v + kStep);
    if (!ru0 || !ru1 || !rv0 || !rv1) return std::nullopt;
    const double a = ((*ru1)[0] - (*ru0)[0]) / (2 * kStep), b = ((*rv1)[0] - (*rv0)[0]) / (2 * kStep);
    const double c = ((*ru1)[1] - (*ru0)[1]) / (2 * kStep), d = ((*rv1)[1] - (*rv0)[1]) / (2 * kStep);
    const double det = a * d - b * c;
    if (!(std::abs(det) > 0) || !std::isfinite(det)) return std::nullopt;
    const double du = -(d * (*r)[0] - b * (*r)[1]) / det, dv = -(-c * (*r)[0] + a * (*r)[1]) / det;
    // Backtracking: halve the step until the residual decreases (steps capped at a factor e).
    double scale = std::min(1.0, 1.0 / std::max(std::abs(du), std::abs(dv)));
    std::optional<std::array<double, 2>> next;
    for (int k = 0; k < 30; ++k, scale /= 2) {
      next = residual(u + scale * du, v + scale * dv);
      if (next && size(*next) < size(*r)) break;
      next.reset();
    }
    if (!next) return std::nullopt;
    u += scale * du;
    v += scale * dv;
    if (u > kDiverged || v > kDiverged) return std::nullopt;
    r = next;
  }
  return std::nullopt;
}

double end_point_error(const PHQuintic<double>& curve, const Complex<double>& target) {
  const Complex<Rational> e = curve.convert<Rational>().end() - convert<Rational>(target);
  return std::sqrt(Rational(norm2(e)).get_d());
}

}  // namespace phplan
