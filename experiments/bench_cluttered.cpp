// The planner on cluttered fleets (cluttered_fleet.h, seeds SEED..SEED+N-1): the fraction solved,
// the common length over the known solution's (median, p90, max) and the planning CPU time per
// fleet and per UAV; every solved plan is re-verified (planner/verify), and a plan that does not
// verify is counted unsound. Targets (issue 13): >= 98 % solved, median ratio <= 1.05, none unsound.
//
//   bench_cluttered [N] [SEED]     (defaults 100, 1)
#include "cluttered_fleet.h"
#include "cpu_time.h"
#include "plan.h"
#include "verify.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

using namespace phplan;

namespace {

double quantile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

}  // namespace

int main(int argc, char** argv) {
  const int count = argc > 1 ? std::atoi(argv[1]) : 100;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atoi(argv[2])) : 1;
  int solved = 0, unsound = 0, uavs = 0;
  std::vector<double> ratios, seconds_per_uav;
  std::map<std::string, int> failures;  // the first words of the infeasible reasons
  for (int k = 0; k < count; ++k) {
    const bench::ClutteredCase c = bench::cluttered_fleet(seed + static_cast<unsigned>(k));
    const double start = bench::cpu_seconds();
    const PlanReport plan = plan_scenario(c.scenario, {});
    const double seconds = bench::cpu_seconds() - start;
    const std::size_t n = c.scenario.uavs.size();
    uavs += static_cast<int>(n);
    seconds_per_uav.push_back(seconds / static_cast<double>(n));
    std::string outcome;
    if (plan.status == "solved") {
      const Verification v = verify_report(c.scenario, plan);
      if (!v.ok()) {
        ++unsound;
        outcome = "UNSOUND: " + v.failures.front();
      } else {
        ++solved;
        ratios.push_back(*plan.common_length / c.common_length);
        char text[64];
        std::snprintf(text, sizeof text, "solved, L / L_known = %.4f", ratios.back());
        outcome = text;
      }
    } else {
      const std::string reason = plan.reason.value_or("?");
      outcome = "infeasible: " + reason.substr(0, 160);
      ++failures[reason.substr(0, reason.find_first_of(":(")).substr(0, 60)];
    }
    std::printf("%s: %zu UAVs, %zu zones, %.2f s: %s\n", c.scenario.name.c_str(), n, c.scenario.zones.size(), seconds, outcome.c_str());
    std::fflush(stdout);
  }
  std::printf("\n| cluttered fleets | solved | L / L_known median | p90 | max | unsound | CPU time per UAV median | p90 |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  std::printf("| %d fleets, %d UAVs (seeds %u-%u) | %.1f %% | %.4f | %.4f | %.4f | %d | %.2f s | %.2f s |\n", count, uavs, seed,
              seed + static_cast<unsigned>(count) - 1, 100.0 * solved / count, quantile(ratios, 0.5), quantile(ratios, 0.9),
              ratios.empty() ? NAN : *std::max_element(ratios.begin(), ratios.end()), unsound, quantile(seconds_per_uav, 0.5),
              quantile(seconds_per_uav, 0.9));
  for (const auto& [reason, n] : failures) std::printf("infeasible %3d x %s\n", n, reason.c_str());
  const bool met = solved >= 0.98 * count && quantile(ratios, 0.5) <= 1.05 && unsound == 0;
  std::printf("targets (>= 98 %% solved, median <= 1.05, none unsound): %s\n", met ? "met" : "NOT met");
  return unsound == 0 ? 0 : 1;
}
