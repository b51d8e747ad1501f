#include "deconfliction.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

namespace phplan {
namespace {

class Search {
 public:
  explicit Search(const DeconflictionProblem& p) : p_(p), n_(p.alternatives.size()), neighbours_(n_) {
    for (const auto& [i, j] : p.close_pairs) {
      neighbours_[i].push_back(j);
      neighbours_[j].push_back(i);
    }
    for (auto& list : neighbours_) std::sort(list.begin(), list.end());
    width_ = *std::max_element(p.alternatives.begin(), p.alternatives.end());
  }

  Deconfliction run() {
    chosen_.assign(n_, kUnassigned);
    depth_of_.assign(n_, 0);
    bool all_found = true, all_exhausted = true;
    for (const auto& component : components()) {
      if (!all_found) break;
      if (component.size() == 1) {
        chosen_[component.front()] = 0;
        continue;
      }
      blocked_ = false;
      std::set<int> culprits;
      if (!assign(component, 0, culprits)) {
        all_found = false;
        all_exhausted = !blocked_;
        failed_ = component.front();
      }
    }
    Deconfliction out;
    out.pair_tests = tests_;
    out.deconflicted.assign(conflicted_.begin(), conflicted_.end());
    if (all_found) {
      out.chosen = chosen_;
    } else {
      out.exhausted = all_exhausted;
      const auto hardest = std::max_element(blame_.begin(), blame_.end(),
                                            [](const auto& a, const auto& b) { return a.second < b.second; });
      if (hardest != blame_.end()) {
        out.hardest = hardest->first;
      } else {  // the budget ran out before any test failed: a close pair of the component
        const int j = neighbours_[failed_].front();
        out.hardest = {std::min(failed_, j), std::max(failed_, j)};
      }
    }
    return out;
  }

 private:
  static constexpr std::size_t kUnassigned = static_cast<std::size_t>(-1);

  // Connected components of the close-pair graph, each in increasing UAV order, ordered by
  // their least UAV: independent sub-problems.
  std::vector<std::vector<int>> components() const {
    std::vector<std::vector<int>> out;
    std::vector<bool> seen(n_, false);
    for (std::size_t start = 0; start < n_; ++start) {
      if (seen[start]) continue;
      std::vector<int> component{static_cast<int>(start)};
      seen[start] = true;
      for (std::size_t k = 0; k < component.size(); ++k)
        for (int j : neighbours_[component[k]])
          if (!seen[j]) {
            seen[j] = true;
            component.push_back(j);
          }
      std::sort(component.begin(), component.end());
      out.push_back(std::move(component));
    }
    return out;
  }

  // The next UAV to assign: the one with the most assigned neighbours (its choice is the most
  // constrained, so conflicts surface early), then the most neighbours, then the lowest index.
  int next_uav(const std::vector<int>& component) const {
    int best = -1;
    std::pair<int, int> best_key{-1, -1};
    for (int i : component) {
      if (chosen_[i] != kUnassigned) continue;
      int assigned = 0;
      for (int j : neighbours_[i]) assigned += chosen_[j] != kUnassigned;
      const std::pair<int, int> key{assigned, static_cast<int>(neighbours_[i].size())};
      if (key > best_key) {
        best_key = key;
        best = i;
      }
    }
    return best;
  }

  std::uint64_t key(int i, std::size_t a, int j, std::size_t b) const {
    return ((static_cast<std::uint64_t>(i) * width_ + a) * n_ + j) * width_ + b;
  }

  bool separated(int i, std::size_t a, int j, std::size_t b) {
    if (i > j) {
      std::swap(i, j);
      std::swap(a, b);
    }
    const std::uint64_t k = key(i, a, j, b);
    if (const auto it = memo_.find(k); it != memo_.end()) return it->second;
    ++tests_;
    const bool apart = p_.separated(i, a, j, b);
    if (!apart) conflicted_.insert({i, j});
    return memo_[k] = apart;
  }

  // The caller's estimate, remembered: the search revisits the same pairs of alternatives.
  double room(int i, std::size_t a, int j, std::size_t b) {
    if (i > j) {
      std::swap(i, j);
      std::swap(a, b);
    }
    const auto [it, fresh] = room_.try_emplace(key(i, a, j, b), 0.0);
    if (fresh) it->second = p_.room(i, a, j, b);
    return it->second;
  }

  // Depth-first over the component's UAVs with conflict-directed backjumping (Prosser 1993):
  // true when every one is assigned without conflict; else `culprits` receives the assigned
  // UAVs whose choices rule out every alternative below, and the search returns past every
  // UAV not among them (trying its other alternatives could not help).
  bool assign(const std::vector<int>& component, std::size_t depth, std::set<int>& culprits) {
    if (depth == component.size()) return true;
    const int i = next_uav(component);
    // Its assigned neighbours, the earliest assigned first: a conflict with an early UAV lets
    // the search jump back further.
    std::vector<int> assigned;
    for (int j : neighbours_[i])
      if (chosen_[j] != kUnassigned) assigned.push_back(j);
    std::stable_sort(assigned.begin(), assigned.end(), [&](int x, int y) { return depth_of_[x] < depth_of_[y]; });
    // Roomiest alternatives first (least room to any assigned neighbour, larger first), then
    // the caller's order.
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t a = 0; a < p_.alternatives[i]; ++a) {
      double least = 0;
      if (!assigned.empty()) {
        least = INFINITY;
        for (int j : assigned) least = std::min(least, room(i, a, j, chosen_[j]));
      }
      order.emplace_back(-least, a);
    }
    std::stable_sort(order.begin(), order.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::set<int> blamed;
    for (const auto& [least, a] : order) {
      if (tests_ >= p_.budget || ++steps_ > p_.step_budget) {
        blocked_ = true;
        return false;
      }
      bool fits = true;
      for (int j : assigned)
        if (!separated(i, a, j, chosen_[j])) {
          ++blame_[{std::min(i, j), std::max(i, j)}];
          blamed.insert(j);
          fits = false;
          break;
        }
      if (!fits) continue;
      chosen_[i] = a;
      depth_of_[i] = depth;
      std::set<int> below;
      if (assign(component, depth + 1, below)) return true;
      chosen_[i] = kUnassigned;
      if (blocked_) return false;
      if (!below.count(i)) {  // i's choice is not why the rest failed: jump back past it
        culprits = std::move(below);
        return false;
      }
      below.erase(i);
      blamed.insert(below.begin(), below.end());
    }
    culprits = std::move(blamed);
    return false;
  }

  const DeconflictionProblem& p_;
  std::size_t n_;
  std::vector<std::vector<int>> neighbours_;
  std::size_t width_ = 1;
  std::vector<std::size_t> chosen_;
  std::vector<std::size_t> depth_of_;  // per assigned UAV, where in the search it was assigned
  std::unordered_map<std::uint64_t, bool> memo_;
  std::unordered_map<std::uint64_t, double> room_;
  std::set<std::pair<int, int>> conflicted_;
  std::map<std::pair<int, int>, long> blame_;
  long tests_ = 0, steps_ = 0;
  bool blocked_ = false;  // the budget ran out in the current component
  int failed_ = -1;       // the least UAV of the component the search failed in
};

}  // namespace

Deconfliction deconflict(const DeconflictionProblem& problem) {
  if (problem.alternatives.empty()) return {std::vector<std::size_t>{}, false, 0, {}, {-1, -1}};
  return Search(problem).run();
}

}  // namespace phplan
