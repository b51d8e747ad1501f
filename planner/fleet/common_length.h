// The common length of a fleet, shared by the planner's modes: every UAV solved to one length
// (equal length = simultaneous arrival at equal speed), separation chosen among each UAV's
// alternatives of that length and certified, and the length raised until it all holds. Under
// an arrival schedule the same search runs in the fleet's arrival time T, each UAV solved to its
// own length v_i (T + o_i) (arrival_schedule.h).
#pragma once

#include "arrival_schedule.h"
#include "fleet_separation.h"
#include "plan.h"
#include "uav_problem.h"

#include <optional>
#include <vector>

namespace phplan {

// Where a UAV's paths of a given length are sought from: a feasible path no longer than it
// (the shortest known: a single quintic, or a chain that is solved to the length), and other
// feasible single quintics (e.g. a grid's).
struct LengthAnchors {
  Candidate shortest;
  std::vector<Candidate> feasible;
};

// Up to `count` feasible paths of length `target` (to kCommonLengthTolerance), spread apart; a
// chain of that length where no single quintic has it, when `chains`.
std::vector<Candidate> solve_to(const UavProblem& problem, const LengthAnchors& anchors, double target, int count,
                                bool chains);

struct CommonLength {
  double arrival_time = 0;                           // T (with unit speeds and no offsets: the length)
  std::vector<double> lengths;                       // per UAV, the length flown: v_i (T + o_i)
  std::vector<std::vector<Candidate>> alternatives;  // per UAV, paths of its length
  std::vector<std::size_t> chosen;                   // per UAV, the alternative flown
  FleetSeparation separation;                        // of the chosen paths (when required)
  std::vector<std::size_t> short_of;                 // UAVs with no feasible path of this length
  std::size_t deconflicted_pairs = 0;                // pairs some search of the attempt found in conflict
  bool ok() const { return short_of.empty() && separation.failing.empty(); }
  const Candidate& path(std::size_t i) const { return alternatives[i][chosen[i]]; }
};

// From `least` (the least arrival time every UAV can meet) up: `least` itself, then the last
// arrival 3 % later up to six times, then bisection between the last failure and the first
// success. Feasibility is not monotone in T, so this finds a short working T, not always the
// least. When none works, the last attempt is returned (ok() false says why).
CommonLength find_common_length(const std::vector<UavProblem>& problems, const std::vector<LengthAnchors>& anchors,
                                const ArrivalSchedule& schedule, double least, double separation,
                                const PlanOptions& options, const char* mode);

}  // namespace phplan
