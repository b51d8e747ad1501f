// Optimal mode: the least common length every UAV can fly, each UAV solved to it, separation
// certified across the fleet.
#include "common_length.h"
#include "dubins.h"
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
// Near misses climbed into feasibility, and feasible starts refined towards the shortest.
constexpr std::size_t kRepairs = 6, kStarts = 3;
// A single quintic stays the choice unless a chain is shorter by more than this (relative); no
// chain is sought when the single quintic is within it of the Dubins bound (no path is shorter).
constexpr double kChainGain = 0.02;
// A single quintic this far above the Dubins bound gets the full chain search beside it.
constexpr double kFarAboveDubins = 1.25;

struct FeasibleMap {
  std::vector<Candidate> feasible;       // certified feasible grid points
  std::vector<Candidate> all;            // every grid point with a curve
  std::optional<Candidate> shortest;     // refined minimum-length feasible path
  std::optional<Candidate> chain;        // a multi-segment path, when it beats `shortest`
  // The path the UAV is planned with: the chain when there is one, else the single quintic.
  const std::optional<Candidate>& flown() const { return chain ? chain : shortest; }
};

// A chain beside the feasible single quintic, when it is more than kChainGain shorter: a quick
// search, or the full one when the single quintic is far above the Dubins bound (a detour or a
// loop that zones force).
std::optional<Candidate> better_chain(const UavProblem& problem, const Candidate& single) {
  const UavSpec& spec = problem.spec();
  const double dubins = dubins_shortest_path(spec.start, spec.goal, spec.min_turn_radius).length();
  if (single.length <= (1 + kChainGain) * dubins) return std::nullopt;
  auto chain = problem.shortest_chain(single.length > kFarAboveDubins * dubins ? UavProblem::ChainSearch::full
                                                                               : UavProblem::ChainSearch::quick);
  if (chain && single.length <= (1 + kChainGain) * chain->length) return std::nullopt;
  return chain;
}

// Picks up to `count` of `from` (in their order) at least `apart` from each other in log speed.
std::vector<Candidate> spread(const std::vector<Candidate>& from, std::size_t count, double apart) {
  std::vector<Candidate> out;
  for (const Candidate& c : from) {
    bool far = true;
    for (const Candidate& o : out) far = far && std::hypot(std::log(c.c0 / o.c0), std::log(c.c5 / o.c5)) >= apart;
    if (far) out.push_back(c);
    if (out.size() >= count) break;
  }
  return out;
}

FeasibleMap map_feasible(const UavProblem& problem) {
  FeasibleMap map;
  const double step = std::log(kHighest / kLowest) / (kGrid - 1);
  std::vector<Candidate> near_misses;  // within the curvature bound, too close to a zone
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const auto c = problem.build(problem.scale() * kLowest * std::exp(step * i),
                                   problem.scale() * kLowest * std::exp(step * j));
      if (!c) continue;
      map.all.push_back(*c);
      if (!problem.curvature_holds(*c)) continue;
      (problem.clearance_holds(*c) ? map.feasible : near_misses).push_back(*c);
    }
  const auto by_length = [](const Candidate& a, const Candidate& b) { return a.length < b.length; };
  // Zones hugging the shortest paths leave feasible slivers thinner than the grid: from the
  // shortest near misses, climb the clearance (within the curvature bound) into them.
  std::stable_sort(near_misses.begin(), near_misses.end(), by_length);
  for (const Candidate& miss : spread(near_misses, kRepairs, 2 * step))
    if (auto c = climb_clearance(problem, miss, step / 2)) map.feasible.push_back(*c);
  if (map.feasible.empty()) return map;
  // The shortest feasible path, refined from the shortest few feasible starts apart.
  std::vector<Candidate> starts = map.feasible;
  std::stable_sort(starts.begin(), starts.end(), by_length);
  for (const Candidate& start : spread(starts, kStarts, 2 * step)) {
    const Candidate c = shorten(problem, start, step / 2, 1e-4, [&](const Candidate& x) { return problem.feasible(x); });
    if (!map.shortest || c.length < map.shortest->length) map.shortest = c;
  }
  return map;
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

// Why a UAV has neither a single quintic nor a chain: a blockage (the zones closing the way),
// or the routes and skeletons tried that failed certification.
std::string no_chain_reason(const UavProblem& problem, const std::vector<std::string>& zone_ids) {
  const RouteSearch routes = problem.routes_around_zones();
  if (routes.routes.empty()) {
    std::string ids;
    for (int z : routes.closing_zones) ids += (ids.empty() ? "" : ", ") + zone_ids[z];
    return "no route keeps its safety margin from the zones: " + (ids.empty() ? std::string("(none named)") : ids) +
           " close the way (route search, docs/planner.md \"Routes\")";
  }
  return "no certified-feasible path in the searched (c0, c5) range nor a certified chain on its " +
         std::to_string(routes.routes.size()) + " routes around the zones and its Dubins skeletons";
}

}  // namespace

std::optional<LengthAnchors> length_anchors(const UavProblem& problem, bool chains) {
  FeasibleMap map = map_feasible(problem);
  if (chains) map.chain = map.shortest ? better_chain(problem, *map.shortest) : problem.shortest_chain();
  if (!map.flown()) return std::nullopt;
  return LengthAnchors{*map.flown(), map.feasible};
}

PlanReport plan_optimal(const Scenario& scenario, const std::vector<UavProblem>& problems, const PlanOptions& options) {
  PlanReport report;
  report.scenario = scenario.name;
  report.mode = to_string(PlanMode::optimal);
  const std::size_t n = problems.size();

  std::vector<FeasibleMap> maps;
  for (const UavProblem& p : problems) {
    maps.push_back(map_feasible(p));
    FeasibleMap& m = maps.back();
    // Without a feasible single quintic, the full chain search.
    if (options.chains && !m.shortest) m.chain = problems[maps.size() - 1].shortest_chain();
    std::ostringstream line;
    line << "optimal: " << p.spec().id << ": " << m.feasible.size() << " of " << m.all.size()
         << " (c0, c5) grid points certified feasible";
    if (m.shortest) line << ", shortest feasible length " << m.shortest->length;
    if (m.chain) line << "; a chain of " << m.chain->chain->segments.size() << " PH quintics, length " << m.chain->length;
    progress(options, line.str());
  }
  // A chain shorter than a feasible single quintic lowers the common length only for the UAV
  // that sets it: the longest UAV gets a quick chain search, and again whoever is longest after.
  std::vector<bool> looked(n, false);
  for (;;) {
    std::optional<std::size_t> longest;
    for (std::size_t i = 0; i < n; ++i)
      if (maps[i].flown() && (!longest || maps[i].flown()->length > maps[*longest].flown()->length)) longest = i;
    if (!options.chains || !longest || looked[*longest] || maps[*longest].chain) break;
    looked[*longest] = true;
    maps[*longest].chain = better_chain(problems[*longest], *maps[*longest].shortest);
    if (const auto& c = maps[*longest].chain)
      progress(options, "optimal: " + problems[*longest].spec().id + ": a chain of " + std::to_string(c->chain->segments.size()) +
                            " PH quintics, length " + std::to_string(c->length) + ", is shorter");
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
    if (!maps[i].flown()) infeasible.push_back(problems[i].spec().id);
  if (!infeasible.empty()) {
    for (std::size_t i = 0; i < n; ++i) {
      const bool ok = maps[i].flown().has_value();
      UavReport u = problems[i].certify(ok ? *maps[i].flown() : least_violating(problems[i], maps[i]), scenario.zone_ids, false);
      u.search = search_of(i);
      u.status = ok ? "solved" : "infeasible";
      if (!ok) u.reason = u.id + ": " + (options.chains ? no_chain_reason(problems[i], scenario.zone_ids) : std::string(
                            "no certified-feasible path in the searched (c0, c5) range")) + "; least violating: " + violation(u);
      report.uavs.push_back(std::move(u));
    }
    report.status = "infeasible";
    std::string reason;
    for (const UavReport& u : report.uavs)
      if (u.reason) reason += (reason.empty() ? "" : "; ") + *u.reason;
    report.reason = reason;
    return report;
  }

  // The least arrival time (with unit speeds and no offsets, the least common length): the
  // latest of the UAVs' least ones (their shortest feasible paths), never before departure.
  const ArrivalSchedule schedule = ArrivalSchedule::of(scenario);
  std::size_t limiting = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (schedule.least_arrival(i, maps[i].flown()->length) > schedule.least_arrival(limiting, maps[limiting].flown()->length))
      limiting = i;
  const double least = std::max(0.0, schedule.least_arrival(limiting, maps[limiting].flown()->length));
  progress(options, std::string("optimal: least ") + (schedule.unit_equivalent() ? "common length " : "arrival time ") +
                        std::to_string(least) + " (set by " + problems[limiting].spec().id + ")");

  std::vector<LengthAnchors> anchors;
  for (const FeasibleMap& m : maps) anchors.push_back({*m.flown(), m.feasible});
  const CommonLength best = find_common_length(problems, anchors, schedule, least, scenario.separation, options, "optimal");

  for (std::size_t i = 0; i < n; ++i) {
    const bool served = !best.alternatives[i].empty();
    UavReport u = problems[i].certify(served ? best.path(i) : *maps[i].flown(), scenario.zone_ids, false);
    u.search = search_of(i);
    u.status = served ? "solved" : "infeasible";
    if (!served) {
      const auto& lengths = u.search->feasible_lengths;
      u.reason = u.id + ": no certified-feasible path of " +
                 (schedule.unit_equivalent() ? "the common length " : "its scheduled length ") + std::to_string(best.lengths[i]) +
                 " found (" + (schedule.unit_equivalent() ? "equal-length" : "arrival-schedule") + " constraint; " +
                 (maps[i].chain ? "its chain is " + std::to_string(maps[i].chain->length) + " long, " : std::string()) +
                 (lengths ? "its feasible grid lengths span [" + std::to_string(lengths->first) + ", " +
                                std::to_string(lengths->second) + "]"
                          : std::string("no single quintic is feasible")) +
                 ")";
    }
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
                    std::to_string(scenario.separation) + " not certified at any tried " +
                    (schedule.unit_equivalent() ? "common length" : "arrival time") + " (up to " +
                    std::to_string(best.arrival_time) + ")";
    // The pair's closest approach on the paths reported, enclosed (the fleet check only decided it).
    const SeparationCertificate closest =
        certify_separation(best.path(p).segments(), best.path(q).segments(), scenario.separation, 1e-9,
                           SeparationSpeeds{schedule.speeds[p], schedule.speeds[q]});
    *report.reason += "; closest approach in [" + std::to_string(closest.lower) + ", " + std::to_string(closest.upper) + "]" +
                      (closest.witness_time ? ", below the separation at time " + std::to_string(*closest.witness_time) : std::string());
  } else {
    report.status = "solved";
    report.arrival_time = best.arrival_time;
    if (schedule.equal_lengths()) report.common_length = best.lengths.front();
  }
  if (scenario.separation > 0 && best.short_of.empty()) report.deconflicted_pairs = static_cast<int>(best.deconflicted_pairs);
  finalize_status(report);
  return report;
}

}  // namespace phplan
