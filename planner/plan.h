// `phplan plan`: a scenario in, a certified simultaneous-arrival plan out (docs/planner.md).
//
// Two modes (per UAV, the least-bending-energy PH quintic through its poses with end speeds
// c0, c5; optimal mode also chains of PH quintics where one quintic cannot serve or is longer):
// - paper: the seed paper's pipeline, stage by stage (initial -> curvature -> safety -> equal
//   length to the longest), each stage's paths and certificates recorded in the report;
// - optimal: per UAV the certified-feasible part of the (c0, c5) plane and the lengths it
//   reaches, the least common length L* every UAV can fly, each UAV solved to L*, pairwise
//   separation certified (conflicts resolved by other feasible paths of length L*, or a
//   longer L*).
// Every path in a solved plan carries certificates that all hold; a UAV that cannot be served
// is reported `infeasible` with the constraint and the best violation found.
#pragma once

#include "report.h"
#include "scenario.h"

#include <functional>
#include <string>

namespace phplan {

enum class PlanMode { paper, optimal };
const char* to_string(PlanMode mode);  // "paper", "optimal": the report's `mode`
// The mode named "paper" or "optimal"; anything else is an InputError naming `option`.
PlanMode parse_plan_mode(const std::string& name, const std::string& option);

struct PlanOptions {
  PlanMode mode = PlanMode::optimal;
  std::function<void(const std::string&)> progress;  // one line per stage and UAV; empty: quiet
  // Optimal mode: UAVs may fly chains of PH quintics (docs/planner.md, "Chains"); false keeps
  // every UAV on a single quintic (the benchmarks' baseline).
  bool chains = true;
};

PlanReport plan_scenario(const Scenario& scenario, const PlanOptions& options);

// Relative tolerance to which every UAV's exact length is solved to the common length.
inline constexpr double kCommonLengthTolerance = 1e-12;

}  // namespace phplan
