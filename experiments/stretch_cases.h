// Stretching on its own (docs/planner.md, "Lengths"): a lone UAV (chord 3-20 rho, uniform
// headings; with no zones, or with discs scattered beside the chord that leave room) that must
// fly a given multiple (1.05-3) of its shortest length. The planner is asked through a pacer: a
// second UAV far away, whose shortest length (about factor x the lone UAV's) sets the common
// length. Fixed seed; bench_stretch and the planner's test.
#pragma once

#include "plan.h"
#include "scenario.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace phplan::experiments {

struct StretchCase {
  Scenario scenario;  // uavs[0] the lone UAV, uavs[1] the pacer (set by with_pacer)
  double factor = 1;  // the length asked, over the lone UAV's shortest
};

inline UavSpec stretch_uav(const std::string& id, const Pose& from, const Pose& to, double rho, double margin) {
  UavSpec u;
  u.id = id;
  u.start = from;
  u.goal = to;
  u.min_turn_radius = rho;
  u.safety_margin = margin;
  return u;
}

// Case `index` of the sequence of `seed`: odd cases have zones.
inline StretchCase stretch_case(unsigned seed, int index) {
  std::mt19937_64 rng(seed * 1000003ull + static_cast<unsigned>(index));
  std::uniform_real_distribution<double> u(0, 1);
  constexpr double kRho = 3, kMargin = 0.5;
  const double chord = kRho * (3 + 17 * u(rng)), direction = 2 * std::numbers::pi * u(rng);
  const Pose from{0, 0, 2 * std::numbers::pi * u(rng)};
  const Pose to{chord * std::cos(direction), chord * std::sin(direction), 2 * std::numbers::pi * u(rng)};
  StretchCase c;
  c.factor = 1.05 + 1.95 * u(rng);
  c.scenario.name = "stretch-" + std::to_string(index);
  c.scenario.uavs.push_back(stretch_uav("A", from, to, kRho, kMargin));
  if (index % 2 == 1) {
    // Discs beside the chord, 2-6 rho from it (their edge at least 2 rho + margin away from it
    // and from both ends): room to turn and to lengthen on either side.
    const Complex<double> a{from.x, from.y}, e{std::cos(direction), std::sin(direction)}, n{-e.im, e.re};
    for (int k = 0; k < 3; ++k) {
      const double radius = kRho * (0.3 + 0.5 * u(rng));
      const double along = chord * u(rng), off = (u(rng) < 0.5 ? -1 : 1) * (2 * kRho + kMargin + radius + 4 * kRho * u(rng));
      c.scenario.zones.push_back(DiscZone{a + along * e + off * n, radius});
      c.scenario.zone_ids.push_back("Z" + std::to_string(k));
    }
  }
  return c;
}

// The case with its pacer: far from the lone UAV's zones and paths, a gentle arc of about
// `length` (a straight pacer would sit on the family's degenerate straight line); its planned
// length alone is the length asked of the lone UAV.
inline Scenario with_pacer(const StretchCase& c, double length) {
  Scenario s = c.scenario;
  const double far = 1e4;
  s.uavs.push_back(stretch_uav("pacer", {0, far, 0.1}, {0.995 * length, far, -0.1}, s.uavs[0].min_turn_radius, 0));
  return s;
}

inline Scenario pacer_alone(const StretchCase& c, double length) {
  Scenario s = with_pacer(c, length);
  s.uavs.erase(s.uavs.begin());
  s.zones.clear();
  s.zone_ids.clear();
  return s;
}

}  // namespace phplan::experiments
