// Optimal mode: the least common length every UAV can fly, each UAV solved to it, separation
// certified across the fleet.
#include "fleet_separation.h"
#include "measures.h"
#include "path_search.h"
#include "plan_stages.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace phplan {
namespace {

// The (c0, c5) grid: kGrid log-spaced speeds per axis over [kLowest, kHighest] x the UAV's
// natural speed (the start-goal distance).
constexpr int kGrid = 24;
constexpr double kLowest = 0.05, kHighest = 5.0;
// Alternative paths of the common length kept per UAV for separation conflicts, and the
// lengthening steps tried when they do not resolve one.
constexpr int kAlternatives = 8;
// Solving a UAV to a length: anchors tried, rays followed from each (log steps doubling from
// kRayStep up to kRayReach), alternatives kept when this far apart in log (c0, c5); samples
// per path when choosing among alternatives.
constexpr int kAnchors = 12;
constexpr double kRayStep = 0.05, kRayReach = 4;
constexpr double kDistinct = 0.15;
constexpr int kSeparationSamples = 256;
constexpr int kLengthenings = 6;
constexpr double kLengthening = 1.03;
constexpr int kRefinements = 4;

struct FeasibleMap {
  std::vector<Candidate> feasible;       // certified feasible grid points
  std::vector<Candidate> all;            // every grid point with a curve
  std::optional<Candidate> shortest;     // refined minimum-length feasible path
};

FeasibleMap map_feasible(const UavProblem& problem) {
  FeasibleMap map;
  const double step = std::log(kHighest / kLowest) / (kGrid - 1);
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const auto c = problem.build(problem.scale() * kLowest * std::exp(step * i),
                                   problem.scale() * kLowest * std::exp(step * j));
      if (!c) continue;
      map.all.push_back(*c);
      if (problem.feasible(*c)) map.feasible.push_back(*c);
    }
  if (map.feasible.empty()) return map;
  const Candidate& best = *std::min_element(map.feasible.begin(), map.feasible.end(),
                                            [](const Candidate& a, const Candidate& b) { return a.length < b.length; });
  map.shortest = shorten(problem, best, step / 2, 1e-4, [&](const Candidate& c) { return problem.feasible(c); });
  return map;
}

// Up to `count` feasible paths of length `target` (to kCommonLengthTolerance), spread over the
// feasible set (alternatives for separation conflicts). From feasible anchors no longer than
// target (the shortest path first, then the grid's, longest first), rays in log (c0, c5) on
// the anchor's Hermite branch are followed until the length passes target, and the crossing
// is solved; each solution is re-decided.
std::vector<Candidate> solve_to(const UavProblem& problem, const FeasibleMap& map, double target, int count) {
  std::vector<Candidate> out;
  if (!map.shortest || map.shortest->length > target * (1 + kCommonLengthTolerance)) return out;
  const auto log_distance = [](const Candidate& a, const Candidate& b) {
    return std::hypot(std::log(a.c0 / b.c0), std::log(a.c5 / b.c5));
  };
  const auto distinct = [&](const Candidate& c) {
    for (const Candidate& o : out)
      if (log_distance(c, o) < kDistinct) return false;
    return true;
  };
  std::vector<Candidate> anchors{*map.shortest};
  for (const Candidate& c : map.feasible)
    if (c.length <= target) anchors.push_back(c);
  std::stable_sort(anchors.begin() + 1, anchors.end(), [](const Candidate& a, const Candidate& b) { return a.length > b.length; });
  // Both speeds up first (the paper's way of lengthening), then one, then against each other.
  static constexpr int kRays[8][2] = {{1, 1}, {1, 0}, {0, 1}, {1, -1}, {-1, 1}, {-1, 0}, {0, -1}, {-1, -1}};
  int anchors_tried = 0;
  for (const Candidate& a : anchors) {
    if (static_cast<int>(out.size()) >= count || anchors_tried++ >= kAnchors) break;
    if (std::abs(a.length - target) <= kCommonLengthTolerance * target) {
      if (distinct(a)) out.push_back(a);
      continue;
    }
    for (const auto& ray : kRays) {
      if (static_cast<int>(out.size()) >= count) break;
      std::optional<Candidate> far;
      for (double h = kRayStep; h <= kRayReach && !(far && far->length >= target); h *= 2)
        far = problem.build_on_branch(a.c0 * std::exp(h * ray[0]), a.c5 * std::exp(h * ray[1]), a.branch);
      if (!far || far->length < target) continue;
      const auto c = solve_length(problem, a, *far, target);
      if (c && distinct(*c) && problem.feasible(*c)) out.push_back(*c);
    }
  }
  return out;
}

// Positions at equal arc-length steps: only to choose among alternatives (the choice is then
// certified).
std::vector<Complex<double>> sampled_positions(const PHQuintic<double>& curve) {
  const ArcLengthInverse inverse(curve);
  std::vector<Complex<double>> out;
  for (int k = 0; k <= kSeparationSamples; ++k)
    out.push_back(curve.point(inverse(std::min(inverse.length(), inverse.length() * k / kSeparationSamples))));
  return out;
}

double sampled_distance(const std::vector<Complex<double>>& a, const std::vector<Complex<double>>& b) {
  double d = INFINITY;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) d = std::min(d, std::hypot(a[k].re - b[k].re, a[k].im - b[k].im));
  return d;
}

// For each UAV, the alternative that keeps farthest (sampled) from its neighbours' choices,
// a few sweeps over the fleet; neighbours are the UAVs whose alternatives' boxes come within
// `required`.
struct SeparatedChoice {
  std::vector<std::size_t> chosen;
  // A pair whose chosen paths come closer than `required` at a sampled instant: certain to
  // fail (up to the rounding of the samples), so not worth certifying.
  std::optional<std::pair<int, int>> sampled_conflict;
};

SeparatedChoice choose_separated(const std::vector<std::vector<Candidate>>& alternatives, double required) {
  const std::size_t n = alternatives.size();
  std::vector<std::array<double, 4>> boxes(n);
  std::vector<std::vector<std::vector<Complex<double>>>> samples(n);
  for (std::size_t i = 0; i < n; ++i) {
    boxes[i] = {INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (const Candidate& c : alternatives[i]) {
      const auto b = curve_box(c.curve);
      boxes[i] = {std::min(boxes[i][0], b[0]), std::min(boxes[i][1], b[1]), std::max(boxes[i][2], b[2]),
                  std::max(boxes[i][3], b[3])};
    }
  }
  std::vector<std::vector<std::size_t>> neighbours(n);
  for (const auto& [i, j] : close_pairs(boxes, required)) {
    neighbours[i].push_back(j);
    neighbours[j].push_back(i);
  }
  std::vector<std::size_t> chosen(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (!neighbours[i].empty())
      for (const Candidate& c : alternatives[i]) samples[i].push_back(sampled_positions(c.curve));
  for (int sweep = 0; sweep < 3; ++sweep)
    for (std::size_t i = 0; i < n; ++i) {
      if (neighbours[i].empty()) continue;
      double best = -1;
      for (std::size_t a = 0; a < alternatives[i].size(); ++a) {
        double worst = INFINITY;
        for (std::size_t j : neighbours[i]) worst = std::min(worst, sampled_distance(samples[i][a], samples[j][chosen[j]]));
        // Enough room is enough: prefer the earlier (shorter-search) alternative among those.
        const double score = std::min(worst, 2 * required);
        if (score > best) { best = score; chosen[i] = a; }
      }
    }
  SeparatedChoice out{chosen, std::nullopt};
  for (std::size_t i = 0; i < n && !out.sampled_conflict; ++i)
    for (std::size_t j : neighbours[i])
      if (sampled_distance(samples[i][chosen[i]], samples[j][chosen[j]]) < required * (1 - 1e-9)) {
        out.sampled_conflict = std::make_pair(static_cast<int>(std::min(i, j)), static_cast<int>(std::max(i, j)));
        break;
      }
  return out;
}

// The grid point that violates least: among curvature-feasible points the one of greatest
// clearance, else the one of least estimated max |kappa| (its certificates then say by how much).
Candidate least_violating(const UavProblem& problem, const FeasibleMap& map) {
  if (map.all.empty())
    throw InputError(problem.json_path(), "UAV \"" + problem.spec().id +
                                              "\": no PH quintic can be built for these poses (magnitudes overflow binary64)");
  const Candidate* best = nullptr;
  double best_clearance = -1e300;
  for (const Candidate& c : map.all)
    if (problem.curvature_holds(c)) {
      const double lower = certify_clearance_indexed(c.curve, problem.zones(), problem.spec().safety_margin).lower;
      if (lower > best_clearance) { best_clearance = lower; best = &c; }
    }
  if (best) return *best;
  double least = 1e300;
  for (const Candidate& c : map.all) {
    const double k = max_abs_curvature_estimate(c.curve);
    if (k < least) { least = k; best = &c; }
  }
  return *best;
}

}  // namespace

PlanReport plan_optimal(const Scenario& scenario, const std::vector<UavProblem>& problems, const PlanOptions& options) {
  PlanReport report;
  report.scenario = scenario.name;
  report.mode = "optimal";
  const std::size_t n = problems.size();

  std::vector<FeasibleMap> maps;
  for (const UavProblem& p : problems) {
    maps.push_back(map_feasible(p));
    const FeasibleMap& m = maps.back();
    std::ostringstream line;
    line << "optimal: " << p.spec().id << ": " << m.feasible.size() << " of " << m.all.size()
         << " (c0, c5) grid points certified feasible";
    if (m.shortest) line << ", shortest feasible length " << m.shortest->length;
    progress(options, line.str());
  }
  const auto search_of = [&](std::size_t i) {
    SearchReport s;
    s.grid_points = static_cast<int>(maps[i].all.size());
    s.feasible_points = static_cast<int>(maps[i].feasible.size());
    if (maps[i].shortest) {
      double hi = maps[i].shortest->length;
      for (const Candidate& c : maps[i].feasible) hi = std::max(hi, c.length);
      s.feasible_lengths = std::make_pair(maps[i].shortest->length, hi);
    }
    return s;
  };

  // A UAV with no feasible path: the plan is infeasible; each UAV still gets its best path.
  std::vector<std::string> infeasible;
  for (std::size_t i = 0; i < n; ++i)
    if (!maps[i].shortest) infeasible.push_back(problems[i].spec().id);
  if (!infeasible.empty()) {
    for (std::size_t i = 0; i < n; ++i) {
      const bool ok = maps[i].shortest.has_value();
      UavReport u = problems[i].certify(ok ? *maps[i].shortest : least_violating(problems[i], maps[i]), scenario.zone_ids, false);
      u.search = search_of(i);
      u.status = ok ? "solved" : "infeasible";
      if (!ok) u.reason = u.id + ": no certified-feasible path in the searched (c0, c5) range; least violating: " + violation(u);
      report.uavs.push_back(std::move(u));
    }
    report.status = "infeasible";
    std::string reason;
    for (const UavReport& u : report.uavs)
      if (u.reason) reason += (reason.empty() ? "" : "; ") + *u.reason;
    report.reason = reason;
    return report;
  }

  // The least common length: the longest of the UAVs' shortest feasible lengths.
  std::size_t limiting = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (maps[i].shortest->length > maps[limiting].shortest->length) limiting = i;
  const double least = maps[limiting].shortest->length;
  progress(options, "optimal: least common length " + std::to_string(least) + " (set by " + problems[limiting].spec().id + ")");

  // One common length tried: every UAV solved to it, then separation chosen and certified.
  struct Attempt {
    double length = 0;
    std::vector<std::vector<Candidate>> alternatives;
    std::vector<std::size_t> chosen;
    FleetSeparation separation;
    std::vector<std::string> short_of;  // UAVs with no feasible path of this length
    bool ok() const { return short_of.empty() && separation.failing.empty(); }
  };
  const auto attempt = [&](double length) {
    Attempt a;
    a.length = length;
    a.alternatives.resize(n);
    a.chosen.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      a.alternatives[i] = solve_to(problems[i], maps[i], length, scenario.separation > 0 ? kAlternatives : 1);
      if (a.alternatives[i].empty()) a.short_of.push_back(problems[i].spec().id);
    }
    if (!a.short_of.empty()) {
      std::string ids;
      for (const auto& id : a.short_of) ids += (ids.empty() ? "" : ", ") + id;
      progress(options, "optimal: length " + std::to_string(length) + ": no feasible path of this length for " + ids);
    }
    if (!a.short_of.empty() || !(scenario.separation > 0)) return a;
    const SeparatedChoice choice = choose_separated(a.alternatives, scenario.separation);
    a.chosen = choice.chosen;
    if (choice.sampled_conflict) {
      a.separation.failing = {*choice.sampled_conflict};
    } else {
      std::vector<PHQuintic<double>> paths;
      for (std::size_t i = 0; i < n; ++i) paths.push_back(a.alternatives[i][a.chosen[i]].curve);
      a.separation = check_separation(paths, scenario.separation);
    }
    if (!a.separation.failing.empty()) {
      const auto [p, q] = a.separation.failing.front();
      progress(options, "optimal: length " + std::to_string(length) + ": separation " + problems[p].spec().id + "/" +
                            problems[q].spec().id + " not certified");
    }
    return a;
  };

  // The least length first; failing that, lengthen step by step, then bisect between the last
  // failure and the first success (feasibility need not be monotone in the length, so this
  // finds a short working length, not always the least).
  Attempt best = attempt(least);
  if (!best.ok()) {
    double failed = least;
    for (int round = 1; round <= kLengthenings; ++round) {
      Attempt next = attempt(least * std::pow(kLengthening, round));
      const bool ok = next.ok();
      if (ok || round == kLengthenings) best = std::move(next);
      if (ok) break;
      failed = next.length;
    }
    for (int k = 0; best.ok() && k < kRefinements; ++k) {
      Attempt mid = attempt(0.5 * (failed + best.length));
      if (mid.ok()) best = std::move(mid);
      else failed = mid.length;
    }
  }

  for (std::size_t i = 0; i < n; ++i) {
    const bool served = !best.alternatives[i].empty();
    UavReport u = problems[i].certify(served ? best.alternatives[i][best.chosen[i]] : *maps[i].shortest,
                                      scenario.zone_ids, false);
    u.search = search_of(i);
    u.status = served ? "solved" : "infeasible";
    if (!served)
      u.reason = u.id + ": no certified-feasible path of the common length " + std::to_string(best.length) +
                 " found (equal-length constraint; its feasible grid lengths span [" +
                 std::to_string(u.search->feasible_lengths->first) + ", " +
                 std::to_string(u.search->feasible_lengths->second) + "])";
    report.uavs.push_back(std::move(u));
  }
  if (best.separation.tightest) {
    report.separation = *best.separation.tightest;
    report.separation_pair = {problems[best.separation.tightest_pair.first].spec().id,
                              problems[best.separation.tightest_pair.second].spec().id};
  }
  if (best.short_of.empty() && !best.separation.failing.empty()) {
    const auto [p, q] = best.separation.failing.front();
    report.status = "infeasible";
    report.reason = problems[p].spec().id + "/" + problems[q].spec().id + ": separation " +
                    std::to_string(scenario.separation) + " not certified at any tried common length (up to " +
                    std::to_string(best.length) + ")";
  } else {
    report.status = "solved";
    report.common_length = best.length;
  }
  finalize_status(report);
  return report;
}

}  // namespace phplan
