// Paper mode: the seed paper's pipeline, stage by stage (initial -> curvature -> safety ->
// equal length to the longest), each stage's paths and certificates recorded, and the paper's
// own offset test beside true clearance.
#include "fleet_separation.h"
#include "path_search.h"
#include "plan_stages.h"

#include <cmath>
#include <sstream>

namespace phplan {
namespace {

// The paper's initial tangents are the unit vectors of its eq. 11c, 11d: c0 = c5 = 1. A closed
// loop (start pose = goal pose) has no interpolant with c0 = c5, so its c5 is one step larger.
constexpr double kInitialSpeed = 1.0;
// "c0 and c5 are iteratively varied": the lattice ratio of each step, and the speeds searched,
// relative to the start-goal distance.
constexpr double kStep = 1.1;
constexpr double kSlowest = 0.02, kFastest = 5.0;

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

}  // namespace

PlanReport plan_paper(const Scenario& scenario, const std::vector<UavProblem>& problems, const PlanOptions& options) {
  PlanReport report;
  report.scenario = scenario.name;
  report.mode = "paper";
  const std::size_t n = problems.size();
  std::vector<Candidate> current(n);

  const auto record = [&](const char* name) {
    StageReport stage;
    stage.name = name;
    for (std::size_t i = 0; i < n; ++i) {
      stage.uavs.push_back(problems[i].certify(current[i], scenario.zone_ids, true));
      const UavReport& u = stage.uavs.back();
      progress(options, std::string("paper: ") + name + ": " + u.id + ": length " + number(current[i].length) +
                            ", max |kappa| <= " + number(u.curvature->upper) + " (limit " + number(u.curvature->limit) +
                            "), clearance >= " + number(u.clearance->lower) + " (required " +
                            number(u.clearance->required) + ")");
    }
    report.stages.push_back(std::move(stage));
  };
  // The final entries are the last stage's; a UAV that a stage could not serve is infeasible.
  const auto fail = [&](std::size_t i, const std::string& why) {
    report.uavs = report.stages.back().uavs;
    for (UavReport& u : report.uavs) u.status = "solved";
    UavReport& u = report.uavs[i];
    u.status = "infeasible";
    u.reason = u.id + ": " + why;
    report.status = "infeasible";
    finalize_status(report);
    return report;
  };
  const auto search_range = [&](std::size_t i) {
    return std::pair{std::min(kInitialSpeed, kSlowest * problems[i].scale()), kFastest * problems[i].scale()};
  };

  for (std::size_t i = 0; i < n; ++i) {
    auto c = problems[i].build(kInitialSpeed, kInitialSpeed);
    if (!c) c = problems[i].build(kInitialSpeed, kInitialSpeed * kStep);
    if (!c)
      throw InputError(problems[i].json_path(), "UAV \"" + problems[i].spec().id +
                                                    "\": no PH quintic can be built for these poses (magnitudes overflow binary64)");
    current[i] = *c;
  }
  record("initial");

  // Curvature, then safety (curvature and clearance together): the nearest lattice ring around
  // the previous stage's speeds that has a path meeting the stage's constraints, its shortest.
  const std::pair<const char*, bool> stages[] = {{"curvature", false}, {"safety", true}};
  for (const auto& [name, with_clearance] : stages) {
    for (std::size_t i = 0; i < n; ++i) {
      const UavProblem& p = problems[i];
      const auto accept = [&](const Candidate& c) { return with_clearance ? p.feasible(c) : p.curvature_holds(c); };
      if (accept(current[i])) continue;
      const auto [lo, hi] = search_range(i);
      const auto ring = nearest_ring(p, current[i], kStep, lo, hi, accept);
      if (ring.empty()) {
        record(name);
        return fail(i, std::string("no path meets the ") + (with_clearance ? "curvature and clearance" : "curvature") +
                           " constraints in the searched (c0, c5) range; this stage's path: " +
                           violation(report.stages.back().uavs[i]));
      }
      current[i] = ring.front();
    }
    record(name);
  }

  // Equal length: every path lengthened to the longest (the reference path).
  double reference = 0;
  for (const Candidate& c : current) reference = std::max(reference, c.length);
  for (std::size_t i = 0; i < n; ++i) {
    if (std::abs(current[i].length - reference) <= kCommonLengthTolerance * reference) continue;
    const UavProblem& p = problems[i];
    const auto [lo, hi] = search_range(i);
    const auto longer = nearest_ring(p, current[i], kStep, lo, hi,
                                     [&](const Candidate& c) { return c.length >= reference && p.feasible(c); });
    std::optional<Candidate> solved;
    for (const Candidate& b : longer)
      if (auto c = solve_length(p, current[i], b, reference); c && p.feasible(*c)) {
        solved = c;
        break;
      }
    if (!solved) {
      record("equal_length");
      return fail(i, "cannot be lengthened to the reference length " + number(reference) + " within its constraints");
    }
    current[i] = *solved;
  }
  record("equal_length");
  report.uavs = report.stages.back().uavs;
  for (UavReport& u : report.uavs) u.status = "solved";
  report.status = "solved";
  report.common_length = reference;
  // The paper does not consider separation; the scenario may still require it.
  if (scenario.separation > 0) {
    std::vector<PHQuintic<double>> paths;
    for (const Candidate& c : current) paths.push_back(c.curve);
    const FleetSeparation sep = check_separation(paths, scenario.separation);
    if (sep.tightest) {
      report.separation = *sep.tightest;
      report.separation_pair = {problems[sep.tightest_pair.first].spec().id, problems[sep.tightest_pair.second].spec().id};
    }
    if (!sep.failing.empty()) {
      const auto [a, b] = sep.failing.front();
      report.status = "infeasible";
      report.reason = problems[a].spec().id + "/" + problems[b].spec().id + ": separation " +
                      number(scenario.separation) + " not certified (the paper's pipeline does not consider it)";
    }
  }
  finalize_status(report);
  return report;
}

}  // namespace phplan
