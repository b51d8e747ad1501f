// Internal to the planner: the two modes and what they share (not a stable API).
#pragma once

#include "common_length.h"
#include "plan.h"
#include "uav_problem.h"

#include <string>
#include <vector>

namespace phplan {

void progress(const PlanOptions& options, const std::string& line);

PlanReport plan_optimal(const Scenario& scenario, const std::vector<UavProblem>& problems, const PlanOptions& options);
PlanReport plan_paper(const Scenario& scenario, const std::vector<UavProblem>& problems, const PlanOptions& options);

// One UAV's lengths as optimal mode finds them (its feasible map, its shortest path: a single
// quintic or a chain): what solve_to lengthens from; nullopt when it has no feasible path. The
// spatial planner flies level UAVs on these (planner/spatial/).
std::optional<LengthAnchors> length_anchors(const UavProblem& problem, bool chains);

// A plan is solved only when every UAV's certificates hold: any UAV marked infeasible makes
// the plan infeasible, its reasons joined into the plan's.
void finalize_status(PlanReport& report);

}  // namespace phplan
