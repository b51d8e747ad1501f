// Test fixtures shared by the planner tests: chains whose exact curve is known.
#pragma once

#include "hermite.h"
#include "ph_quintic.h"
#include "scenario.h"

#include <cmath>
#include <utility>
#include <vector>

namespace phplan::fixtures {

// The curve split at t = 1/4, 1/2, 3/4 into a chain of four: piece k is r(k/4 + u/4), whose
// preimage is w(k/4 + u/4) / 2 (r' scales by 1/4), its quadratic Bernstein coefficients
// w(a), the blossom w[a, b], w(b): binary64 when w's have a few spare bits. The pieces are then
// the same exact curve, so the joints are G2 exactly but for the rounding of the start points.
inline std::vector<PHQuintic<double>> quarters(const PHQuintic<double>& c) {
  const PHQuintic<Rational> q = c.convert<Rational>();
  const auto& w = q.preimage();
  const auto blossom = [&](const Rational& a, const Rational& b) {
    return Rational((1 - a) * (1 - b)) * w[0] + Rational((1 - a) * b + a * (1 - b)) * w[1] + Rational(a * b) * w[2];
  };
  const auto half = [](const Complex<Rational>& z) { return Complex<double>{Rational(z.re / 2).get_d(), Rational(z.im / 2).get_d()}; };
  std::vector<PHQuintic<double>> out;
  for (int k = 0; k < 4; ++k) {
    const Rational a(k, 4), b(k + 1, 4);
    const auto p = q.point(a);
    out.emplace_back(Complex<double>{round_to_nearest(p.re), round_to_nearest(p.im)}, half(blossom(a, a)), half(blossom(a, b)),
                     half(blossom(b, b)));
  }
  out.front() = PHQuintic<double>(c.start(), out.front().preimage()[0], out.front().preimage()[1], out.front().preimage()[2]);
  return out;
}

// A gentle S-bend with its preimage rounded to multiples of 2^-30 (so that its quarters are
// binary64), and a one-UAV scenario (rho, no zones) whose poses it meets.
inline std::pair<Scenario, PHQuintic<double>> short_gentle_path(double rho) {
  Scenario s = parse_scenario(nlohmann::json::parse(R"({
    "name": "gentle", "defaults": {"min_turn_radius": )" + std::to_string(rho) + R"(, "safety_margin": 0.5},
    "uavs": [{"id": "A", "start": {"x": 0, "y": 0, "heading_deg": 0}, "goal": {"x": 20, "y": 5, "heading_deg": 0}}],
    "zones": []})"));
  const auto h = hermite_least_energy(pose_hermite(s.uavs[0].start, s.uavs[0].goal, 20, 20));
  const auto coarse = [](const Complex<double>& z) {
    return Complex<double>{std::ldexp(std::round(std::ldexp(z.re, 30)), -30), std::ldexp(std::round(std::ldexp(z.im, 30)), -30)};
  };
  const PHQuintic<double> c(h.start(), coarse(h.preimage()[0]), coarse(h.preimage()[1]), coarse(h.preimage()[2]));
  const auto end = c.convert<Rational>().end();
  const auto d0 = c.preimage()[0] * c.preimage()[0], d5 = c.preimage()[2] * c.preimage()[2];
  s.uavs[0].start.heading = std::atan2(d0.im, d0.re);
  s.uavs[0].goal = {round_to_nearest(end.re), round_to_nearest(end.im), std::atan2(d5.im, d5.re)};
  return {s, c};
}

}  // namespace phplan::fixtures
