// The deconfliction search against exhaustive enumeration: on random conflict tables it finds
// a combination exactly when one exists, every combination it returns is conflict-free, it
// tests each pair of alternatives at most once, it jumps back past UAVs a conflict does not
// involve, and it is deterministic.
#include "deconfliction.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <map>
#include <random>
#include <set>
#include <tuple>

namespace phplan {
namespace {

// A fleet of `n` UAVs with `k` alternatives each and a fixed table of which combinations
// conflict, drawn with probability `p_conflict` on random close pairs.
struct Table {
  std::size_t n, k;
  std::vector<std::pair<int, int>> close;
  std::set<std::tuple<int, std::size_t, int, std::size_t>> conflicts;

  DeconflictionProblem problem(std::map<std::tuple<int, std::size_t, int, std::size_t>, int>* calls = nullptr) const {
    DeconflictionProblem p;
    p.alternatives.assign(n, k);
    p.close_pairs = close;
    p.separated = [this, calls](int i, std::size_t a, int j, std::size_t b) {
      EXPECT_LT(i, j);
      if (calls) ++(*calls)[{i, a, j, b}];
      return !conflicts.count({i, a, j, b});
    };
    p.room = [](int, std::size_t, int, std::size_t) { return 0.0; };
    return p;
  }
  bool fits(const std::vector<std::size_t>& chosen) const {
    for (const auto& [i, j] : close)
      if (conflicts.count({i, chosen[i], j, chosen[j]})) return false;
    return true;
  }
  bool any_fits() const {
    std::vector<std::size_t> c(n, 0);
    for (;;) {
      if (fits(c)) return true;
      std::size_t d = 0;
      while (d < n && ++c[d] == k) c[d++] = 0;
      if (d == n) return false;
    }
  }
};

Table random_table(std::mt19937_64& rng, std::size_t n, std::size_t k, double p_pair, double p_conflict) {
  Table t{n, k, {}, {}};
  std::bernoulli_distribution pair(p_pair), conflict(p_conflict);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!pair(rng)) continue;
      t.close.emplace_back(i, j);
      for (std::size_t a = 0; a < k; ++a)
        for (std::size_t b = 0; b < k; ++b)
          if (conflict(rng)) t.conflicts.insert({static_cast<int>(i), a, static_cast<int>(j), b});
    }
  return t;
}

TEST(Deconfliction, AgreesWithExhaustiveEnumeration) {
  std::mt19937_64 rng(20261217);
  int found = 0, none = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const std::size_t n = 2 + trial % 6, k = 1 + trial % 4;
    const Table t = random_table(rng, n, k, 0.6, 0.25 + 0.5 * (trial % 3) / 2.0);
    std::map<std::tuple<int, std::size_t, int, std::size_t>, int> calls;
    const Deconfliction d = deconflict(t.problem(&calls));
    ASSERT_EQ(d.chosen.has_value(), t.any_fits()) << "trial " << trial;
    if (d.chosen) {
      ++found;
      EXPECT_TRUE(t.fits(*d.chosen)) << "trial " << trial;
    } else {
      ++none;
      EXPECT_TRUE(d.exhausted) << "trial " << trial;  // within the default budget: proven
      EXPECT_NE(d.hardest.first, -1);
    }
    for (const auto& [combination, count] : calls) EXPECT_EQ(count, 1) << "a pair of alternatives tested twice";
    EXPECT_EQ(d.pair_tests, static_cast<long>(calls.size()));
  }
  // Both outcomes occur, so the agreement is not vacuous.
  EXPECT_GT(found, 50);
  EXPECT_GT(none, 50);
}

TEST(Deconfliction, OddCycleNeedsThreeAlternatives) {
  // Neighbours on a 7-cycle must choose different alternatives: a graph colouring.
  for (std::size_t k : {2u, 3u}) {
    Table t{7, k, {}, {}};
    for (int i = 0; i < 7; ++i) {
      const int j = (i + 1) % 7;
      t.close.emplace_back(std::min(i, j), std::max(i, j));
      for (std::size_t a = 0; a < k; ++a) t.conflicts.insert({std::min(i, j), a, std::max(i, j), a});
    }
    const Deconfliction d = deconflict(t.problem());
    EXPECT_EQ(d.chosen.has_value(), k == 3);
    if (d.chosen) EXPECT_TRUE(t.fits(*d.chosen));
    else EXPECT_TRUE(d.exhausted);
  }
}

TEST(Deconfliction, FirstChoicesThatFitCostOneTestPerClosePair) {
  // A formation: each UAV close to its lane neighbours only, every combination apart.
  Table t{64, 8, {}, {}};
  for (int i = 0; i + 1 < 64; ++i) t.close.emplace_back(i, i + 1);
  const Deconfliction d = deconflict(t.problem());
  ASSERT_TRUE(d.chosen);
  EXPECT_EQ(d.pair_tests, 63);
  EXPECT_TRUE(d.deconflicted.empty());
  for (std::size_t c : *d.chosen) EXPECT_EQ(c, 0u);
}

TEST(Deconfliction, ReportsThePairsItSteeredAround) {
  // UAVs 0 and 1 conflict on their first choices only; UAV 2 is far from both.
  Table t{3, 2, {{0, 1}}, {{0, 0, 1, 0}}};
  const Deconfliction d = deconflict(t.problem());
  ASSERT_TRUE(d.chosen);
  EXPECT_TRUE(t.fits(*d.chosen));
  ASSERT_EQ(d.deconflicted.size(), 1u);
  EXPECT_EQ(d.deconflicted.front(), std::make_pair(0, 1));
}

TEST(Deconfliction, RoomOrdersTheAlternativesTried) {
  // Every combination is apart; the roomiest alternative of UAV 1 next to UAV 0's is chosen.
  Table t{2, 4, {{0, 1}}, {}};
  DeconflictionProblem p = t.problem();
  p.room = [](int, std::size_t a, int, std::size_t b) { return a == 0 && b == 2 ? 5.0 : 1.0; };
  const Deconfliction d = deconflict(p);
  ASSERT_TRUE(d.chosen);
  EXPECT_EQ((*d.chosen)[0], 0u);
  EXPECT_EQ((*d.chosen)[1], 2u);
}

TEST(Deconfliction, BudgetExhaustionIsNotAProof) {
  Table t{7, 2, {}, {}};
  for (int i = 0; i < 7; ++i)  // an odd cycle with two alternatives: infeasible, needs search
    t.close.emplace_back(std::min(i, (i + 1) % 7), std::max(i, (i + 1) % 7));
  for (const auto& [i, j] : t.close)
    for (std::size_t a = 0; a < 2; ++a) t.conflicts.insert({i, a, j, a});
  DeconflictionProblem p = t.problem();
  p.budget = 3;
  const Deconfliction d = deconflict(p);
  EXPECT_FALSE(d.chosen);
  EXPECT_FALSE(d.exhausted);
  EXPECT_LE(d.pair_tests, 3);
  // Even with no test allowed, the blamed pair is a close pair.
  p.budget = 0;
  const Deconfliction none = deconflict(p);
  EXPECT_FALSE(none.chosen);
  EXPECT_NE(std::find(t.close.begin(), t.close.end(), none.hardest), t.close.end());
}

// A line of 16 UAVs, 8 alternatives each, every neighbouring combination apart, and UAVs 0
// and 15 (also close) in conflict whatever they choose.
Table line_with_blocked_ends() {
  Table t{16, 8, {}, {}};
  for (int i = 0; i + 1 < 16; ++i) t.close.emplace_back(i, i + 1);
  t.close.emplace_back(0, 15);
  for (std::size_t a = 0; a < 8; ++a)
    for (std::size_t b = 0; b < 8; ++b) t.conflicts.insert({0, a, 15, b});
  return t;
}

TEST(Deconfliction, BackjumpsOverUavsThatAreNotToBlame) {
  // Chronological backtracking would retry the 8^14 choices of the UAVs between 0 and 15; the
  // conflict names only them, so the search proves "no combination" in a few steps per
  // alternative.
  Table t = line_with_blocked_ends();
  DeconflictionProblem p = t.problem();
  p.step_budget = 2000;
  const Deconfliction d = deconflict(p);
  EXPECT_FALSE(d.chosen);
  EXPECT_TRUE(d.exhausted);
  EXPECT_EQ(d.hardest, std::make_pair(0, 15));
  // Removing one conflict leaves exactly one way for the pair, which is found.
  t.conflicts.erase({0, 3, 15, 5});
  const Deconfliction one = deconflict(t.problem());
  ASSERT_TRUE(one.chosen);
  EXPECT_TRUE(t.fits(*one.chosen));
  EXPECT_EQ((*one.chosen)[0], 3u);
  EXPECT_EQ((*one.chosen)[15], 5u);
}

TEST(Deconfliction, StepBudgetExhaustionIsNotAProof) {
  // The same line and conflict with too few steps allowed: the search is undecided.
  const Table t = line_with_blocked_ends();
  DeconflictionProblem p = t.problem();
  p.step_budget = 5;
  const Deconfliction d = deconflict(p);
  EXPECT_FALSE(d.chosen);
  EXPECT_FALSE(d.exhausted);
}

TEST(Deconfliction, Deterministic) {
  std::mt19937_64 rng(99);
  const Table t = random_table(rng, 8, 3, 0.5, 0.4);
  const Deconfliction a = deconflict(t.problem()), b = deconflict(t.problem());
  EXPECT_EQ(a.chosen, b.chosen);
  EXPECT_EQ(a.pair_tests, b.pair_tests);
  EXPECT_EQ(a.deconflicted, b.deconflicted);
}

}  // namespace
}  // namespace phplan
