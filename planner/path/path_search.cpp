#include "path_search.h"

#include "plan.h"
#include "secant.h"

#include <algorithm>
#include <cmath>

namespace phplan {

std::optional<Candidate> solve_length(const UavProblem& problem, const Candidate& a, const Candidate& b,
                                      double target) {
  const double tol = kCommonLengthTolerance * target;
  const auto at = [&](double lambda) {
    return problem.build_on_branch(std::exp(std::log(a.c0) + lambda * (std::log(b.c0) - std::log(a.c0))),
                                   std::exp(std::log(a.c5) + lambda * (std::log(b.c5) - std::log(a.c5))), a.branch);
  };
  const std::optional<Candidate> hi = at(1);
  if (!hi) return std::nullopt;
  const double l_lo = 0, l_hi = 1, f_lo = a.length - target, f_hi = hi->length - target;
  if (std::abs(f_lo) <= tol) return a;
  if (std::abs(f_hi) <= tol) return hi;
  if (f_lo * f_hi > 0) return std::nullopt;
  return solve_by_secant(l_lo, f_lo, l_hi, f_hi, tol, at, [&](const Candidate& c) { return c.length - target; });
}

std::vector<Candidate> nearest_ring(const UavProblem& problem, const Candidate& from, double ratio, double lo,
                                    double hi, const std::function<bool(const Candidate&)>& accept) {
  const double step = std::log(ratio);
  const auto speed = [&](double c, int i) { return c * std::exp(step * i); };
  const auto inside = [&](double c) { return c >= lo && c <= hi; };
  for (int k = 1;; ++k) {
    std::vector<Candidate> passing;
    bool any_inside = false;
    for (int i = -k; i <= k; ++i)
      for (int j = -k; j <= k; ++j) {
        if (std::max(std::abs(i), std::abs(j)) != k) continue;
        const double c0 = speed(from.c0, i), c5 = speed(from.c5, j);
        if (!inside(c0) || !inside(c5)) continue;
        any_inside = true;
        if (const auto c = problem.build(c0, c5); c && accept(*c)) passing.push_back(*c);
      }
    if (!passing.empty()) {
      std::stable_sort(passing.begin(), passing.end(),
                       [](const Candidate& a, const Candidate& b) { return a.length < b.length; });
      return passing;
    }
    if (!any_inside) return {};
  }
}

namespace {
constexpr int kDirections[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
}  // namespace

std::optional<Candidate> climb_clearance(const UavProblem& problem, const Candidate& start, double step) {
  Candidate best = start;
  double height = problem.clearance_estimate(best);
  for (int moves = 0; step >= 1e-3 && moves < 200; ++moves) {
    std::optional<Candidate> next;
    double next_height = height;
    for (const auto& d : kDirections) {
      const auto c = problem.build(best.c0 * std::exp(step * d[0]), best.c5 * std::exp(step * d[1]));
      if (!c || !problem.curvature_holds(*c)) continue;
      const double h = problem.clearance_estimate(*c);
      if (h > next_height) { next = c; next_height = h; }
    }
    if (!next) { step /= 2; continue; }
    best = *next;
    height = next_height;
    if (height >= problem.spec().safety_margin && problem.clearance_holds(best)) return best;
  }
  return std::nullopt;
}

Candidate shorten(const UavProblem& problem, Candidate best, double step, double min_step,
                  const std::function<bool(const Candidate&)>& accept) {
  while (step >= min_step) {
    bool moved = false;
    for (const auto& d : kDirections) {
      const auto c = problem.build(best.c0 * std::exp(step * d[0]), best.c5 * std::exp(step * d[1]));
      if (c && c->length < best.length && accept(*c)) {
        best = *c;
        moved = true;
        break;
      }
    }
    if (!moved) step /= 2;
  }
  return best;
}

}  // namespace phplan
