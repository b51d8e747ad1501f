// Searches over the end speeds (c0, c5) of one UAV's path family, shared by the planner's modes.
// Speeds are searched in log space: the family's shape depends on ratios of c0, c5 to the
// start-goal distance.
#pragma once

#include "uav_problem.h"

#include <functional>
#include <optional>
#include <vector>

namespace phplan {

// On a's Hermite branch along the log-linear segment from a's speeds to b's (lengths on
// either side of `target`): a path whose exact length is within kCommonLengthTolerance
// (relative) of target, by a safeguarded secant (Illinois) iteration; nullopt when the length
// jumps across target (the branch meets a branch cut of its square root there).
std::optional<Candidate> solve_length(const UavProblem& problem, const Candidate& a, const Candidate& b,
                                      double target);

// The (c0, c5) lattice c = c_from * ratio^(i, j) searched ring by ring (ring k: max(|i|, |j|)
// = k) around `from`, within [lo, hi] for both speeds; returns the candidates of the first ring
// that has any passing `accept`, shortest first (an empty vector when no ring has one).
std::vector<Candidate> nearest_ring(const UavProblem& problem, const Candidate& from, double ratio, double lo,
                                    double hi, const std::function<bool(const Candidate&)>& accept);

// A compass search in log space for a shorter candidate passing `accept`, from a passing start;
// steps from `step` (a log ratio) down to `min_step`.
Candidate shorten(const UavProblem& problem, Candidate best, double step, double min_step,
                  const std::function<bool(const Candidate&)>& accept);

// A compass ascent in log space of the clearance estimate (UavProblem::clearance_estimate),
// keeping the curvature bound, from `start` until a certified-feasible candidate is reached;
// steps from `step` down to 1e-3. nullopt when the climb stalls below the margin.
std::optional<Candidate> climb_clearance(const UavProblem& problem, const Candidate& start, double step);

}  // namespace phplan
