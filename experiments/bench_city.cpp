// The city (issue 13, §3): 32 UAVs crossing a 400 x 400 square west to east, one lane each, among
// M zones (discs and convex polygons of extent 1-5 units, centres uniform in the square: a
// Poisson scatter of M points; the M = 200 zones are the first 200 of the M = 2000 ones). Each
// UAV is planned alone (planner/plan.h, optimal mode) at every M: its status and CPU time, the
// median time per UAV at each M and the log-log slope of that median in M (target <= 0.5);
// with --fleet the whole fleet (separation 1) is planned at the largest M too. Every solved plan
// is re-verified (planner/verify). With --write DIR each M's scenario is written to
// DIR/city-M.json too, to replay a UAV with `phplan plan`.
//
//   bench_city [--uavs N] [--fleet] [--write DIR] [M...]     (defaults: 32 UAVs, M = 200 2000)
#include "cpu_time.h"
#include "plan.h"
#include "report.h"
#include "scenario_json.h"
#include "verify.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <random>
#include <string>
#include <vector>

using namespace phplan;

namespace {

constexpr double kSide = 400, kRho = 3, kMargin = 1, kSeparation = 1;

// `count` zones, the same first ones for every count (one fixed-seed stream).
std::vector<Zone> city_zones(int count) {
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Zone> zones;
  for (int k = 0; k < count; ++k) {
    const Complex<double> c{kSide * u(rng), kSide * u(rng)};
    const double radius = 0.5 + 2 * u(rng);  // extent (diameter) 1-5
    if (u(rng) < 0.5) {
      zones.push_back(DiscZone{c, radius});
      continue;
    }
    const int n = 3 + static_cast<int>(4 * u(rng));
    const double turn = 2 * std::numbers::pi * u(rng);
    PolygonZone p;
    for (int i = 0; i < n; ++i) {
      const double a = turn + 2 * std::numbers::pi * i / n;
      p.vertices.push_back({c.re + radius * std::cos(a), c.im + radius * std::sin(a)});
    }
    zones.push_back(p);
  }
  return zones;
}

double distance_to(const Zone& z, double x, double y) {  // an upper bound of the gap is enough here
  if (const auto* d = std::get_if<DiscZone>(&z)) return std::hypot(x - d->center.re, y - d->center.im) - d->radius;
  double r = 0;
  const auto& v = std::get<PolygonZone>(z).vertices;
  Complex<double> c{0, 0};
  for (const auto& p : v) c = c + p;
  c = c / static_cast<double>(v.size());
  for (const auto& p : v) r = std::max(r, std::hypot(p.re - c.re, p.im - c.im));
  return std::hypot(x - c.re, y - c.im) - r;
}

// The UAVs' lanes: start on the west edge, goal on the east edge, heading east; the lane's y is
// moved (deterministically) until start and goal clear every zone by d_s + 1.
Scenario city(int uavs, const std::vector<Zone>& all_zones, int zones) {
  Scenario s;
  s.name = "city-" + std::to_string(zones);
  s.separation = kSeparation;
  s.zones.assign(all_zones.begin(), all_zones.begin() + zones);
  for (int k = 0; k < zones; ++k) s.zone_ids.push_back("Z" + std::to_string(k));
  for (int i = 0; i < uavs; ++i) {
    double y = kSide * (i + 0.5) / uavs;
    const auto clear = [&](double x, double yy) {
      for (const auto& z : all_zones)
        if (distance_to(z, x, yy) < kMargin + 1) return false;
      return true;
    };
    while (!clear(-5, y) || !clear(kSide + 5, y)) y += 0.25;
    UavSpec u;
    u.id = "U" + std::to_string(i);
    u.start = {-5, y, 0};
    u.goal = {kSide + 5, y, 0};
    u.min_turn_radius = kRho;
    u.safety_margin = kMargin;
    s.uavs.push_back(u);
  }
  return s;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int uavs = 32;
  bool fleet = false;
  std::string write_dir;
  std::vector<int> counts;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--uavs") && i + 1 < argc) uavs = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--fleet")) fleet = true;
    else if (!std::strcmp(argv[i], "--write") && i + 1 < argc) write_dir = argv[++i];
    else counts.push_back(std::atoi(argv[i]));
  }
  if (counts.empty()) counts = {200, 2000};
  const std::vector<Zone> all_zones = city_zones(*std::max_element(counts.begin(), counts.end()));
  std::vector<double> medians;
  std::vector<int> solved_counts;
  for (int m : counts) {
    const Scenario s = city(uavs, all_zones, m);
    if (!write_dir.empty()) write_json_file_atomically(write_dir + "/" + s.name + ".json", bench::scenario_json(s));
    std::vector<double> seconds;
    int solved = 0, unsound = 0;
    for (const UavSpec& u : s.uavs) {
      Scenario alone = s;
      alone.uavs = {u};
      alone.separation = 0;
      const double start = bench::cpu_seconds();
      const PlanReport plan = plan_scenario(alone, {});
      seconds.push_back(bench::cpu_seconds() - start);
      bool ok = plan.status == "solved";
      if (ok && !verify_report(alone, plan).ok()) ok = false, ++unsound;
      solved += ok;
      const std::string outcome = ok ? "solved" : "infeasible: " + plan.reason.value_or("did not verify").substr(0, 140);
      std::printf("M = %4d %-4s %6.2f s %s\n", m, u.id.c_str(), seconds.back(), outcome.c_str());
      std::fflush(stdout);
    }
    medians.push_back(median(seconds));
    solved_counts.push_back(solved);
    std::printf("M = %d: %d / %d UAVs solved alone, median %.2f s per UAV, %d unsound\n\n", m, solved, uavs, medians.back(), unsound);
  }
  std::printf("| city, %d UAVs alone, 400 x 400 | zones M | solved | CPU time per UAV (median) |\n|---|---|---|---|\n", uavs);
  for (std::size_t k = 0; k < counts.size(); ++k)
    std::printf("| | %d | %d / %d | %.2f s |\n", counts[k], solved_counts[k], uavs, medians[k]);
  if (counts.size() > 1) {
    const double slope = std::log(medians.back() / medians.front()) / std::log(static_cast<double>(counts.back()) / counts.front());
    std::printf("log-log slope of the median time per UAV in M: %.3f (target <= 0.5: %s)\n", slope, slope <= 0.5 ? "met" : "NOT met");
  }
  if (fleet) {
    const Scenario s = city(uavs, all_zones, counts.back());
    const double start = bench::cpu_seconds();
    const PlanReport plan = plan_scenario(s, {});
    const double seconds = bench::cpu_seconds() - start;
    const bool ok = plan.status == "solved" && verify_report(s, plan).ok();
    const std::string outcome = ok ? "solved and verified" : "not solved: " + plan.reason.value_or("did not verify");
    std::printf("fleet of %d UAVs, M = %d: %s in %.1f s\n", uavs, counts.back(), outcome.c_str(), seconds);
  }
  return 0;
}
