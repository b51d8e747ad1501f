// Spatial fleets (docs/planner.md, "Spatial planning"): a generated family of 1-4 UAVs with chords
// within 8 % of each other that change altitude by up to half their climb budget, among discs and boxes with low ceilings or high
// floors; each fleet planned as generated and with every zone made infinite (no floor, no
// ceiling), so that flying over or under must pay off. Prints per case the status and
// L / (3D length bound) of each UAV, then the solved counts and the median L / bound of both
// variants and the CPU time per fleet. The generator is fixed-seed and portable (mt19937_64,
// its raw output scaled by hand).
// Every solved report is re-verified (verify_report); one that fails counts as unsound.
// Usage: bench_spatial_fleets [CASES [CASE [FAMILY]]] (default 24; CASE: that case alone, its
// planner progress on stderr, -1: all; FAMILY 1: the target family, target_fleet)
#include "plan.h"
#include "spatial_chain.h"
#include "verify.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <numbers>
#include <random>

namespace {

using namespace phplan;

class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : rng_(seed) {}
  double operator()(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(rng_() >> 11) * 0x1p-53; }

 private:
  std::mt19937_64 rng_;
};

// How far a lane's UAV strays: its direction (radians), its end headings about it, and its
// altitude change as a fraction of the straight-line climb budget (15 degrees).
struct Spread {
  double direction, heading, climb;
};

// UAV i of a fleet: from (0, y) about +x, its chord within 8 % of `base` (simultaneous arrival),
// rho 30, d_s 5, start altitude 60-100.
UavSpec lane_uav(Uniform& u, int i, double y, double base, const Spread& spread) {
  const double degree = std::numbers::pi / 180;
  UavSpec a;
  a.id = "U" + std::to_string(i);
  a.min_turn_radius = 30;
  a.safety_margin = 5;
  const double chord = base * u(0.92, 1.08), direction = u(-spread.direction, spread.direction);
  a.start = {0, y, u(-spread.heading, spread.heading) + direction};
  a.goal = {chord * std::cos(direction), y + chord * std::sin(direction), u(-spread.heading, spread.heading) + direction};
  a.start_heading_deg = a.start.heading / degree;
  a.goal_heading_deg = a.goal.heading / degree;
  a.start_z = 80 + u(-20, 20);
  a.goal_z = a.start_z + u(-spread.climb, spread.climb) * chord * std::tan(15 * degree);
  return a;
}

// Zone j: a disc of radius r (even j) or the square of half side r (odd j) about (cx, cy).
void add_footprint(Scenario& s, int j, double cx, double cy, double r) {
  if (j % 2 == 0) s.zones.push_back(DiscZone{{cx, cy}, r});
  else s.zones.push_back(PolygonZone{{{cx - r, cy - r}, {cx + r, cy - r}, {cx + r, cy + r}, {cx - r, cy + r}}});
  s.zone_ids.push_back("Z" + std::to_string(j));
}

Scenario spatial_fleet(std::uint64_t seed, int index) {
  Uniform u(seed * 1000003 + index);
  Scenario s;
  s.name = "spatial-" + std::to_string(index);
  s.spatial = true;
  const int uavs = 1 + index % 4;
  const double base = u(300, 600);  // simultaneous arrival: chords within 8 % of each other
  for (int i = 0; i < uavs; ++i) s.uavs.push_back(lane_uav(u, i, 80.0 * i, base, {0.4, 0.5, 0.5}));
  s.separation = uavs > 1 ? 10 : 0;
  // Zones across the fleet's way, low (ceiling below the lower end) or high (floor above the higher).
  const int zones = 1 + index % 3;
  for (int j = 0; j < zones; ++j) {
    const double cx = u(150, 300), cy = u(-40, 80.0 * uavs), r = u(20, 50);
    add_footprint(s, j, cx, cy, r);
    s.zone_altitudes.push_back(u(0, 1) < 0.6 ? AltitudeRange{-INFINITY, u(10, 35)} : AltitudeRange{u(250, 300), INFINITY});
  }
  return s;
}

// The target family: 2-16 UAVs in lanes 60 apart, altitude changes up to 0.6 of the
// straight-line climb budget, 10-200 small prisms (discs and squares) at mixed altitude ranges:
// low ceilings, high floors, a band across the altitudes flown, or unbounded; none within 10 of
// a UAV's start or goal beyond its margin.
Scenario target_fleet(std::uint64_t seed, int index) {
  Uniform u(seed * 1000033 + index);
  Scenario s;
  s.name = "spatial-target-" + std::to_string(index);
  s.spatial = true;
  const int uavs = 2 + index % 15;
  const double base = u(300, 600);
  std::vector<Complex<double>> ends;
  for (int i = 0; i < uavs; ++i) {
    s.uavs.push_back(lane_uav(u, i, 60.0 * i, base, {0.3, 0.4, 0.6}));
    ends.push_back({s.uavs.back().start.x, s.uavs.back().start.y});
    ends.push_back({s.uavs.back().goal.x, s.uavs.back().goal.y});
  }
  s.separation = 10;
  const int prisms = 10 + (index % 50) * 190 / 49;
  for (int j = 0; j < prisms;) {
    const double cx = u(60, 0.92 * base - 60), cy = u(-150, 60.0 * uavs + 150), r = u(5, 15);
    const double kind = u(0, 1);
    const AltitudeRange range = kind < 0.4    ? AltitudeRange{-INFINITY, u(10, 40)}
                                : kind < 0.7  ? AltitudeRange{u(250, 320), INFINITY}
                                : kind < 0.85 ? AltitudeRange{u(60, 110), u(130, 200)}
                                              : AltitudeRange{};
    if (std::any_of(ends.begin(), ends.end(), [&](const Complex<double>& e) {
          return std::hypot(e.re - cx, e.im - cy) < r * std::sqrt(2.0) + 5 + 10;
        }))
      continue;
    add_footprint(s, j, cx, cy, r);
    s.zone_altitudes.push_back(range);
    ++j;
  }
  return s;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

}  // namespace

int main(int argc, char** argv) {
  const int cases = argc > 1 ? std::atoi(argv[1]) : 24;
  constexpr std::uint64_t kSeed = 20261217;
  int solved[2] = {0, 0};
  std::vector<double> ratios[2];
  double seconds = 0;
  const int only = argc > 2 ? std::atoi(argv[2]) : -1;
  const bool target = argc > 3 && std::atoi(argv[3]) == 1;
  int unsound = 0;
  std::vector<double> both[2];  // the ratios of fleets solved in both variants
  PlanOptions options;
  if (only >= 0) options.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  for (int i = 0; i < cases; ++i) {
    if (only >= 0 && i != only) continue;
    Scenario s = target ? target_fleet(kSeed, i) : spatial_fleet(kSeed, i);
    std::vector<double> fleet_ratios[2];
    for (int variant = 0; variant < 2; ++variant) {
      if (variant == 1) s.zone_altitudes.assign(s.zones.size(), AltitudeRange{});
      const std::clock_t start = std::clock();
      const PlanReport r = plan_scenario(s, options);
      if (variant == 0) seconds += static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
      std::printf("case %2d (%zu UAVs, %zu zones) %s %-10s", i, s.uavs.size(), s.zones.size(),
                  variant == 0 ? "as given" : "infinite", r.status.c_str());
      if (r.status == "solved") {
        ++solved[variant];
        if (!verify_report(s, r).ok()) {
          ++unsound;
          std::printf(" UNSOUND");
        }
        for (const UavReport& u : r.uavs) {
          const double ratio = to_double(spatial_chain_length(u.spatial_segments)) / *u.length_bound;
          ratios[variant].push_back(ratio);
          fleet_ratios[variant].push_back(ratio);
          std::printf(" %s %.4f", u.id.c_str(), ratio);
        }
      } else {
        std::printf(" %.120s", r.reason.value_or("").c_str());
      }
      std::printf("\n");
      std::fflush(stdout);  // a case at a time: measured in pieces under a timeout, each line counts
    }
    if (!fleet_ratios[0].empty() && !fleet_ratios[1].empty())
      for (int v = 0; v < 2; ++v) both[v].insert(both[v].end(), fleet_ratios[v].begin(), fleet_ratios[v].end());
  }
  std::printf("as given: %d of %d fleets solved, median L / bound %.4f (%zu UAVs)\n", solved[0], cases, median(ratios[0]),
              ratios[0].size());
  std::printf("zones infinite: %d of %d fleets solved, median L / bound %.4f (%zu UAVs)\n", solved[1], cases,
              median(ratios[1]), ratios[1].size());
  std::printf("fleets solved both ways: median L / bound %.4f as given, %.4f zones infinite (%zu UAVs)\n",
              median(both[0]), median(both[1]), both[0].size());
  std::printf("unsound (solved, but the report fails verify_report): %d\n", unsound);
  std::printf("CPU seconds per fleet (as given): %.3f\n", seconds / (only >= 0 ? 1 : cases));
}
