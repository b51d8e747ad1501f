// The branch and bound the clearance certificates share (planar and spatial): over parameter
// pieces, control hulls give lower bounds of the signed distance and interval point
// evaluations upper bounds, first until the enclosure meets the tolerance, then, where it
// straddles the margin, until every piece clears it or a point below it turns up. What is left
// goes to the caller's exact decision. Private to the kernel; needs upward rounding.
#pragma once

#include "certificates.h"
#include "zone_distance.h"

#include <algorithm>
#include <queue>
#include <utility>
#include <vector>

namespace phplan {

// The best upper bound so far: sd(r(t)) <= value at t, attained by zone `zone`.
struct ClearanceUpper {
  double value;
  double t = 0;
  int zone = -1;
};

// Piece: a, b (binary64 parameters) and split() into the halves at the midpoint.
// lower_of(piece, cap) bounds the minimum over the piece from below (cap as in
// PlanarZoneDistance::lower); evaluate(piece) updates `best` from the piece's start point.
// Sets cert.lower, upper, nodes and, when they decide, certified / witness_t / nearest_zone.
// Returns the pieces the exact decision must settle (empty when cert is decided).
template <class Piece, class LowerOf, class Evaluate>
std::vector<std::pair<double, double>> clearance_branch_and_bound(const Piece& root, double required, double tolerance,
                                                                  ClearanceUpper& best, ClearanceCertificate& cert,
                                                                  const LowerOf& lower_of, const Evaluate& evaluate) {
  struct Node {
    double lower;
    Piece piece;
    bool operator<(const Node& o) const { return lower > o.lower; }  // min-heap
  };
  const auto split = [](const Node& n) {
    const double mid = 0.5 * (n.piece.a + n.piece.b);
    return mid > n.piece.a && mid < n.piece.b;
  };
  std::priority_queue<Node> open;
  std::vector<Node> settled;  // pieces that need no further refinement for the enclosure
  open.push({lower_of(root, best.value), root});
  while (!open.empty()) {
    Node n = open.top();
    if (n.lower >= best.value - tolerance) break;
    open.pop();
    ++cert.nodes;
    if (!split(n)) { settled.push_back(n); continue; }
    auto [left, right] = n.piece.split();
    evaluate(right);
    for (Piece* c : {&left, &right}) {
      const double lb = std::max(n.lower, lower_of(*c, best.value));
      if (lb >= best.value - tolerance) settled.push_back({lb, *c});
      else open.push({lb, *c});
    }
  }
  double lb = best.value;
  if (!open.empty()) lb = std::min(lb, open.top().lower);
  for (const Node& n : settled) lb = std::min(lb, n.lower);
  cert.lower = lb;
  cert.upper = best.value;
  cert.nearest_zone = best.zone;
  const auto fail = [&] {
    cert.upper = best.value;
    cert.nearest_zone = best.zone;
    cert.witness_t = best.t;
    return std::vector<std::pair<double, double>>{};
  };
  if (lb >= required) { cert.certified = true; return {}; }
  if (best.value < required) return fail();

  // The enclosure straddles the margin. Refine only the pieces whose lower bound is below it,
  // until they all clear it, a point below it turns up, or the budget is spent.
  constexpr long kDecisionBudget = 2000;
  std::vector<std::pair<double, double>> pending;
  std::vector<Node> work = std::move(settled);
  while (!open.empty()) { work.push_back(open.top()); open.pop(); }
  for (long budget = kDecisionBudget; !work.empty();) {
    Node n = std::move(work.back());
    work.pop_back();
    if (n.lower >= required) continue;
    if (budget-- <= 0 || !split(n)) { pending.emplace_back(n.piece.a, n.piece.b); continue; }
    ++cert.nodes;
    auto [left, right] = n.piece.split();
    evaluate(right);
    if (best.value < required) return fail();
    for (Piece* c : {&left, &right}) work.push_back({std::max(n.lower, lower_of(*c, required)), *c});
  }
  if (pending.empty()) {
    cert.certified = true;
    cert.lower = std::max(cert.lower, required);
  }
  return pending;
}

// The exact phase on what the branch and bound left: the pending pieces as dyadic runs, each
// decided zone by zone by decide(zone index, a, b); the first proven violation is the witness.
template <class Decide>
void decide_pending(std::vector<std::pair<double, double>> pending, std::size_t zones, ClearanceCertificate& cert,
                    const Decide& decide) {
  bool undecided = false;
  for (const auto& [a, b] : dyadic_runs(std::move(pending))) {
    for (std::size_t k = 0; k < zones; ++k) {
      const ClearanceDecision d = decide(k, a, b);
      if (d.outcome == ClearanceOutcome::fails) {
        cert.witness_t = d.violation->t;  // proves min clearance < required
        if (d.violation->exact) cert.witness_exact = d.violation->exact->get_str();
        cert.upper = std::min(cert.upper, cert.required);
        cert.nearest_zone = static_cast<int>(k);
        return;
      }
      undecided = undecided || d.outcome == ClearanceOutcome::undecided;
    }
  }
  if (!undecided) {
    cert.certified = true;
    cert.lower = std::max(cert.lower, cert.required);
  }
}

}  // namespace phplan
