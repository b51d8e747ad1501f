// Chains of PH quintics against the single quintic, on obstacle-free random pose pairs (rho = 3,
// chord 10-60, uniform headings, fixed seed): the distribution of L / L_Dubins for the best
// single quintic over (c0, c5) (optimal mode with chains off), for the chain alone
// (UavProblem::shortest_chain) and for the planner's choice (optimal mode), the solved
// fractions, and the chain's planning time per UAV by segment count. Every solved path is
// certified (curvature, G2 joints); L_Dubins is a lower bound on every path under rho.
// Usage: bench_chains [PAIRS] (default 200).
#include "dubins.h"
#include "plan.h"
#include "uav_problem.h"
#include "zone_index.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <vector>

namespace {

using namespace phplan;

struct Distribution {
  std::vector<double> ratios;
  int unsolved = 0;
  double quantile(double p) const {
    std::vector<double> r = ratios;
    std::sort(r.begin(), r.end());
    return r.empty() ? NAN : r[std::min(r.size() - 1, static_cast<std::size_t>(p * static_cast<double>(r.size())))];
  }
  void print(const char* name, int pairs) const {
    std::printf("%-26s %6.1f %%   %8.4f %8.4f %8.4f %8.4f\n", name, 100.0 * static_cast<double>(ratios.size()) / pairs,
                quantile(0.1), quantile(0.5), quantile(0.9),
                ratios.empty() ? NAN : *std::max_element(ratios.begin(), ratios.end()));
  }
};

Scenario one_uav(const Pose& from, const Pose& to, double rho) {
  Scenario s;
  s.name = "pair";
  UavSpec u;
  u.id = "A";
  u.start = from;
  u.goal = to;
  u.min_turn_radius = rho;
  u.safety_margin = 0;
  s.uavs.push_back(u);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const int pairs = argc > 1 ? std::atoi(argv[1]) : 200;
  constexpr double kRho = 3;
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> u(0, 1);
  Distribution single, chain, planner;
  std::map<std::size_t, std::vector<double>> seconds_by_segments;
  for (int i = 0; i < pairs; ++i) {
    const double chord = 10 + 50 * u(rng), direction = 2 * std::numbers::pi * u(rng);
    const Pose from{0, 0, 2 * std::numbers::pi * u(rng)};
    const Pose to{chord * std::cos(direction), chord * std::sin(direction), 2 * std::numbers::pi * u(rng)};
    const double dubins = dubins_shortest_path(from, to, kRho).length();
    const Scenario s = one_uav(from, to, kRho);

    PlanOptions singles_only;
    singles_only.chains = false;
    const PlanReport baseline = plan_scenario(s, singles_only);
    if (baseline.status == "solved") single.ratios.push_back(*baseline.common_length / dubins);
    else ++single.unsolved;

    const ZoneIndex zones(s.zones);
    const UavProblem problem(s.uavs[0], zones, "uavs[0]");
    const auto start = std::chrono::steady_clock::now();
    const auto c = problem.shortest_chain();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (c) {
      chain.ratios.push_back(c->length / dubins);
      seconds_by_segments[c->chain->segments.size()].push_back(seconds);
    } else {
      ++chain.unsolved;
    }

    const PlanReport chosen = plan_scenario(s, {});
    if (chosen.status == "solved") planner.ratios.push_back(*chosen.common_length / dubins);
    else ++planner.unsolved;
  }
  std::printf("%d obstacle-free pose pairs, rho = %g, chord 10-60, uniform headings\n\n", pairs, kRho);
  std::printf("%-26s %8s   %8s %8s %8s %8s   (L / L_Dubins)\n", "paths", "solved", "p10", "median", "p90", "max");
  single.print("best single quintic", pairs);
  chain.print("chain (shortest_chain)", pairs);
  planner.print("planner (optimal mode)", pairs);
  std::printf("\nchain planning time per UAV by segment count\n%10s %8s %12s %12s\n", "segments", "pairs", "median [ms]", "max [ms]");
  for (auto& [segments, times] : seconds_by_segments) {
    std::sort(times.begin(), times.end());
    std::printf("%10zu %8zu %12.1f %12.1f\n", segments, times.size(), 1e3 * times[times.size() / 2], 1e3 * times.back());
  }
  const bool met = chain.unsolved == 0 && planner.unsolved == 0 && planner.quantile(0.5) <= 1.05 && planner.quantile(0.9) <= 1.10;
  std::printf("\ntargets (planner: 100 %% solved, median <= 1.05, p90 <= 1.10): %s\n", met ? "met" : "NOT met");
  return met ? 0 : 1;
}
