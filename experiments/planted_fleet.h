// Random planted-feasible fleet scenarios for the planner benchmarks. A path is built first (a
// curvature-certified least-energy Hermite quintic between random poses); every UAV flies a
// copy of it in its own lane, mirrored in every other lane (mirror images have the same
// length); zones are scattered only where every copy keeps a certified clearance of
// d_s + kSlack. So a solution of every constraint but separation, with the planted length as
// the common length, is known to exist.
#pragma once

#include "certificates.h"
#include "hermite.h"
#include "scenario.h"

#include <cmath>
#include <random>
#include <string>

namespace phplan::bench {

struct PlantedFleet {
  Scenario scenario;
  double planted_length = 0;
};

inline PlantedFleet planted_fleet(int uavs, int zones, unsigned seed) {
  constexpr double kLane = 30, kRho = 3, kMargin = 1, kSlack = 0.2;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Pose from, to;
  PHQuintic<double> path;
  do {  // a template pose pair whose natural path meets the curvature bound
    from = {0, 0, (u(rng) - 0.5) * 2};
    to = {35 + 15 * u(rng), 12 * (u(rng) - 0.5), (u(rng) - 0.5) * 2};
    const double chord = std::hypot(to.x - from.x, to.y - from.y);
    path = hermite_least_energy(pose_hermite(from, to, chord, chord));
  } while (!decide_curvature(path, 1 / kRho).holds);

  PlantedFleet out;
  out.planted_length = path.convert<Rational>().arc_length().get_d();
  Scenario& s = out.scenario;
  s.name = "planted";
  s.separation = 1;
  std::vector<PHQuintic<double>> copies;
  for (int i = 0; i < uavs; ++i) {
    const double y = kLane * i, flip = i % 2 ? -1 : 1;
    UavSpec spec;
    spec.id = "U";
    spec.id += std::to_string(i);
    spec.start = {from.x, y + flip * from.y, flip * from.heading};
    spec.goal = {to.x, y + flip * to.y, flip * to.heading};
    spec.min_turn_radius = kRho;
    spec.safety_margin = kMargin;
    const double chord = std::hypot(spec.goal.x - spec.start.x, spec.goal.y - spec.start.y);
    copies.push_back(hermite_least_energy(pose_hermite(spec.start, spec.goal, chord, chord)));
    s.uavs.push_back(spec);
  }
  const double height = kLane * uavs;
  for (int tries = 0; static_cast<int>(s.zones.size()) < zones && tries < 100 * zones; ++tries) {
    const Complex<double> c{-10 + 70 * u(rng), -kLane / 2 + height * u(rng)};
    const double r = 0.5 + 1.5 * u(rng);
    Zone z = (s.zones.size() % 2) ? Zone(DiscZone{c, r})
                                  : Zone(PolygonZone{{c, c + Complex<double>(2 * r, 0.3 * r), c + Complex<double>(0.4 * r, 1.8 * r)}});
    bool clear = true;
    for (const auto& p : copies) clear = clear && certify_clearance(p, std::span<const Zone>(&z, 1), kMargin + kSlack, 1e-3).certified;
    if (!clear) continue;
    s.zones.push_back(z);
    s.zone_ids.push_back("Z");
    s.zone_ids.back() += std::to_string(s.zones.size());
  }
  return out;
}

}  // namespace phplan::bench
