// Stretching on its own (stretch_cases.h): lone UAVs solved to 1.05-3x their shortest length.
// For each case the lone UAV is planned alone (its shortest length L0), then with a pacer of
// length about factor x L0 (planned alone first: its length is the one asked); a case is solved when the plan is solved at the pacer's length (the lone
// UAV's exact length within 1e-12 of it, certified: the report is verified from start + preimage).
// Reports the solved rate by factor band, with and without zones, and the time per case.
// Usage: bench_stretch [CASES] (default 200) [ONLY] (one case, with the planner's progress).
#include "ph_chain.h"
#include "stretch_cases.h"
#include "verify.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  using namespace phplan;
  const int cases = argc > 1 ? std::atoi(argv[1]) : 200;
  const int only = argc > 2 ? std::atoi(argv[2]) : -1;
  PlanOptions options;
  if (only >= 0) options.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  constexpr unsigned kSeed = 20261217;
  int solved = 0, asked = 0;
  int band_solved[3] = {0, 0, 0}, band_asked[3] = {0, 0, 0};
  int zoned_solved = 0, zoned_asked = 0;
  double worst_deviation = 0, seconds = 0;
  for (int i = 0; i < cases; ++i) {
    if (only >= 0 && i != only) continue;
    const experiments::StretchCase c = experiments::stretch_case(kSeed, i);
    const PlanReport alone = plan_scenario(c.scenario, {});
    if (alone.status != "solved") {
      std::printf("case %d: the lone UAV is not solved alone: %s\n", i, alone.reason.value_or("").c_str());
      continue;
    }
    const PlanReport pacer = plan_scenario(experiments::pacer_alone(c, c.factor * *alone.common_length), {});
    if (pacer.status != "solved") continue;
    const double target = *pacer.common_length;
    const Scenario s = experiments::with_pacer(c, c.factor * *alone.common_length);
    const auto start = std::chrono::steady_clock::now();
    const PlanReport r = plan_scenario(s, options);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++asked;
    const int band = c.factor < 1.5 ? 0 : (c.factor < 2.2 ? 1 : 2);
    ++band_asked[band];
    if (i % 2 == 1) ++zoned_asked;
    bool ok = r.status == "solved" && r.common_length && std::abs(*r.common_length / target - 1) < 1e-9 &&
              verify_report(s, r).ok();
    if (ok) {
      const double exact = round_to_nearest(chain_length(r.uavs[0].segments));
      const double deviation = std::abs(exact / *r.common_length - 1);
      worst_deviation = std::max(worst_deviation, deviation);
      ok = deviation <= kCommonLengthTolerance;
    }
    if (ok) {
      ++solved;
      ++band_solved[band];
      if (i % 2 == 1) ++zoned_solved;
    } else {
      std::printf("case %d (factor %.3f, %s): not solved at %.6f: %s\n", i, c.factor, i % 2 ? "zones" : "open", target,
                  r.reason.value_or(r.status).c_str());
    }
  }
  std::printf("\nstretching: %d lone UAVs (chord 3-20 rho, any headings; odd cases with 3 discs beside the chord)\n", asked);
  std::printf("solved to the asked length: %d of %d (%.1f %%); with zones %d of %d\n", solved, asked,
              asked ? 100.0 * solved / asked : 0.0, zoned_solved, zoned_asked);
  const char* bands[3] = {"1.05-1.5", "1.5-2.2", "2.2-3"};
  for (int b = 0; b < 3; ++b) std::printf("  factor %-9s %4d of %4d\n", bands[b], band_solved[b], band_asked[b]);
  std::printf("worst |L - L*| / L*: %.3g; mean time per case %.3f s\n", worst_deviation, asked ? seconds / asked : 0.0);
  const bool met = asked > 0 && solved >= 0.99 * asked;
  std::printf("target (>= 99 %% solved, every length to 1e-12): %s\n", met ? "met" : "NOT met");
  return met ? 0 : 1;
}
