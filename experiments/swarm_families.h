// Swarm scenarios where UAVs fly close together or their routes cross (issue "Swarms"): the
// families a Dubins fleet planner is benchmarked on — random starts and goals in a disc,
// formation manoeuvres (a formation turning half or fully about), formation transitions (one
// shape to another while moving on) — with rho 1, separation 2 and formation spacing 3, and
// crossing flows: two groups crossing at right angles, a grid flying to another grid with the
// targets assigned so that paths cross, UAVs converging on a point from a circle. No zones.
// Deterministic for a seed. Nothing here is known to be solvable: the benchmark reports what
// the planner solves, and every plan it reports solved is verified.
#pragma once

#include "scenario.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace phplan::bench {

struct SwarmCase {
  std::string family;
  nlohmann::json json;  // the scenario file (scenario.md), e.g. for `phplan sweep`
  Scenario scenario;    // json through the scenario reader
};

namespace swarm_detail {

constexpr double kRho = 1, kSeparation = 2, kSpacing = 3;
constexpr double kPi = std::numbers::pi;

inline nlohmann::json pose(const Pose& p) {
  return {{"x", p.x}, {"y", p.y}, {"heading_deg", std::remainder(p.heading * 180 / kPi, 360.0)}};
}

// The scenario file and what the reader makes of it (so every rule of scenario.md is checked).
inline SwarmCase fleet(const std::string& family, const std::string& name, const std::vector<Pose>& starts,
                       const std::vector<Pose>& goals) {
  nlohmann::json uavs = nlohmann::json::array();
  for (std::size_t i = 0; i < starts.size(); ++i)
    uavs.push_back({{"id", "U" + std::to_string(i)}, {"start", pose(starts[i])}, {"goal", pose(goals[i])}});
  nlohmann::json doc = {{"name", name},
                        {"defaults", {{"min_turn_radius", kRho}, {"safety_margin", 0.0}}},
                        {"uavs", uavs},
                        {"separation", kSeparation}};
  return {family, doc, parse_scenario(doc)};
}

// Formation offsets in the formation's own frame (x forward, y left), spacing kSpacing.
inline std::vector<Complex<double>> formation(const std::string& shape, int n) {
  std::vector<Complex<double>> out;
  for (int i = 0; i < n; ++i) {
    const double k = (i + 1) / 2, side = i % 2 ? 1 : -1;
    if (shape == "abreast") out.push_back({0, kSpacing * (i - (n - 1) / 2.0)});
    else if (shape == "column") out.push_back({-kSpacing * i, 0});
    else if (shape == "echelon") out.push_back({-kSpacing * i / std::sqrt(2.0), -kSpacing * i / std::sqrt(2.0)});
    else if (shape == "chevron") out.push_back({-kSpacing * k / std::sqrt(2.0), side * kSpacing * k / std::sqrt(2.0)});
    else {  // circle, its neighbours kSpacing apart (at least a radius of kSpacing)
      const double r = std::max(kSpacing, kSpacing / (2 * std::sin(kPi / n)));
      out.push_back({r * std::cos(2 * kPi * i / n), r * std::sin(2 * kPi * i / n)});
    }
  }
  return out;
}

inline std::vector<Pose> place(const std::vector<Complex<double>>& offsets, Pose at) {
  std::vector<Pose> out;
  const Complex<double> dir{std::cos(at.heading), std::sin(at.heading)};
  for (const auto& o : offsets) {
    const Complex<double> p = Complex<double>{at.x, at.y} + dir * o;
    out.push_back({p.re, p.im, at.heading});
  }
  return out;
}

// Points in a disc of radius r, at least `gap` apart, by rejection.
inline std::vector<Complex<double>> scattered(std::mt19937_64& rng, int n, double r, double gap) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Complex<double>> out;
  while (static_cast<int>(out.size()) < n) {
    const Complex<double> p{r * u(rng), r * u(rng)};
    if (p.re * p.re + p.im * p.im > r * r) continue;
    bool far = true;
    for (const auto& q : out) far = far && std::hypot(p.re - q.re, p.im - q.im) >= gap;
    if (far) out.push_back(p);
  }
  return out;
}

}  // namespace swarm_detail

// The Dubins fleet planner's families: `random` (starts and goals in a disc of radius
// 5 + 2 N, at least 2 separations apart, random headings), `manoeuvre` (a formation making a
// half turn left or right, or a full turn about, at distance 10), `transition` (one formation
// to another, moving on 20). `index` picks the case within the family.
inline SwarmCase dubins_fleet_case(const std::string& family, int n, int index, unsigned seed) {
  using namespace swarm_detail;
  std::mt19937_64 rng(seed * 7919u + static_cast<unsigned>(index) * 104729u + static_cast<unsigned>(n));
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  static const std::vector<std::string> shapes = {"abreast", "column", "echelon", "chevron", "circle"};
  const std::string name = family + "-n" + std::to_string(n) + "-" + std::to_string(index);
  std::vector<Pose> starts, goals;
  if (family == "random") {
    const double r = 5 + 2.0 * n;
    for (const auto& p : scattered(rng, n, r, 2 * kSeparation)) starts.push_back({p.re, p.im, angle(rng)});
    for (const auto& p : scattered(rng, n, r, 2 * kSeparation)) goals.push_back({p.re + 2 * r, p.im, angle(rng)});
  } else if (family == "manoeuvre") {
    const std::string& shape = shapes[index % shapes.size()];
    const int turn = (index / static_cast<int>(shapes.size())) % 3;  // half left, half right, full about
    const auto offsets = formation(shape, n);
    starts = place(offsets, {0, 0, 0});
    const double d = 10 + kSpacing * n / 2.0;
    const Pose at = turn == 0 ? Pose{d, d, kPi / 2} : turn == 1 ? Pose{d, -d, -kPi / 2} : Pose{0, 2 * d, kPi};
    goals = place(offsets, at);
  } else {  // transition: the 20 ordered pairs of distinct shapes in turn
    const int pair = index % 20, from = pair / 4, to = (from + 1 + pair % 4) % 5;
    starts = place(formation(shapes[from], n), {0, 0, 0});
    goals = place(formation(shapes[to], n), {20 + kSpacing * n, 0, 0});
  }
  return fleet(family, name, starts, goals);
}

// Crossing flows: `cross` (two groups of n/2 in line abreast crossing at right angles),
// `grid` (a k x k grid to a k x k grid, each UAV to the target mirrored through the middle so
// that routes cross), `converge` (n UAVs on a circle flying through its centre to the far
// side). The scale grows with `index` so that cases differ.
inline SwarmCase crossing_case(const std::string& family, int n, int index) {
  using namespace swarm_detail;
  const std::string name = family + "-n" + std::to_string(n) + "-" + std::to_string(index);
  std::vector<Pose> starts, goals;
  const double stretch = 1 + 0.1 * index;
  if (family == "cross") {
    const int half = n / 2;
    const double d = stretch * (10 + kSpacing * half);
    const auto line = formation("abreast", half);
    for (const auto& p : place(line, {-d, 0, 0})) starts.push_back(p);
    for (const auto& p : place(line, {d, 0, 0})) goals.push_back(p);
    for (const auto& p : place(line, {0, -d, kPi / 2})) starts.push_back(p);
    for (const auto& p : place(line, {0, d, kPi / 2})) goals.push_back(p);
  } else if (family == "grid") {
    const int k = std::max(2, static_cast<int>(std::lround(std::sqrt(n))));
    const double gap = stretch * 2 * kSpacing, d = stretch * (10 + gap * k);
    for (int r = 0; r < k; ++r)
      for (int c = 0; c < k; ++c) {
        starts.push_back({gap * c, gap * r, 0});
        goals.push_back({d + gap * (k - 1 - c), gap * (k - 1 - r), 0});
      }
  } else {  // converge
    const double r = stretch * std::max(12.0, kSpacing * n / kPi);
    for (int i = 0; i < n; ++i) {
      const double a = 2 * kPi * i / n;
      starts.push_back({r * std::cos(a), r * std::sin(a), a + kPi});
      goals.push_back({-r * std::cos(a), -r * std::sin(a), a + kPi});
    }
  }
  return fleet(family, name, starts, goals);
}

}  // namespace phplan::bench
