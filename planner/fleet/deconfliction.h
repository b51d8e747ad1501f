// A conflict-free combination of the fleet's paths: each UAV has alternatives of its target
// length, and one is chosen per UAV so that every pair that can come close is certified apart.
// A constraint problem over pairwise certified conflicts, solved by a complete backtracking
// search with conflict-directed backjumping (docs/planner.md, "Deconfliction"): the pair tests
// are costly certificates, so they are made lazily, only between a UAV being assigned and its
// assigned neighbours, and remembered.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

namespace phplan {

struct DeconflictionProblem {
  // Alternatives per UAV (at least one each); index 0 is the caller's first choice.
  std::vector<std::size_t> alternatives;
  // Pairs (i < j) whose paths can come within the separation for some choice (a broad phase);
  // every other pair is apart whatever is chosen.
  std::vector<std::pair<int, int>> close_pairs;
  // Certified: alternative a of UAV i and alternative b of UAV j keep the separation (i < j).
  std::function<bool(int i, std::size_t a, int j, std::size_t b)> separated;
  // An estimate of how far apart they keep (e.g. sampled), larger is roomier: orders the
  // alternatives tried, never decides.
  std::function<double(int i, std::size_t a, int j, std::size_t b)> room;
  // Pair tests allowed before the search gives up (undecided, reported as not found).
  long budget = 20000;
  // Alternatives tried (remembered tests included) allowed before the search gives up: bounds
  // the search's own work where the tests are all remembered.
  long step_budget = 200000;
};

struct Deconfliction {
  std::optional<std::vector<std::size_t>> chosen;  // per UAV; empty when none was found
  bool exhausted = false;   // the search proved no combination exists (else: budget ran out)
  long pair_tests = 0;      // certified pair tests made
  // Close pairs for which some combination tried was in conflict: the pairs that needed
  // deconfliction (their first choices alone would not have done).
  std::vector<std::pair<int, int>> deconflicted;
  // When none was found: the pair that blocked the search most often (a close pair).
  std::pair<int, int> hardest{-1, -1};
};

// Complete within the budget: when `chosen` is empty and `exhausted`, no combination of the
// given alternatives is conflict-free. Deterministic: the same problem gives the same answer.
Deconfliction deconflict(const DeconflictionProblem& problem);

}  // namespace phplan
