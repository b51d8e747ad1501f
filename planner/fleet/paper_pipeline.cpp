// Paper mode: the seed paper's pipeline, stage by stage (initial -> curvature -> safety ->
// equal length to the longest), each stage's paths and certificates recorded, and the paper's
// own offset test beside true clearance.
#include "common_length.h"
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

// The paper flies equal lengths at one speed: a schedule with offsets or several speeds is
// refused (optimal mode plans it), naming the first key that makes it one.
void require_equal_lengths(const Scenario& scenario) {
  if (ArrivalSchedule::of(scenario).unit_equivalent()) return;
  std::string key;
  for (std::size_t i = 0; i < scenario.uavs.size() && key.empty(); ++i)
    if (scenario.uavs[i].arrival_offset != 0) key = "uavs[" + std::to_string(i) + "].arrival_offset";
  for (std::size_t i = 1; i < scenario.uavs.size() && key.empty(); ++i)
    if (scenario.uavs[i].speed != scenario.uavs[0].speed) key = "uavs[" + std::to_string(i) + "].speed";
  throw InputError(key, "paper mode plans the seed paper's equal lengths (one speed, no arrival offsets); "
                        "plan arrival schedules with --mode optimal");
}

}  // namespace

PlanReport plan_paper(const Scenario& scenario, const std::vector<UavProblem>& problems, const PlanOptions& options) {
  require_equal_lengths(scenario);
  PlanReport report;
  report.scenario = scenario.name;
  report.mode = to_string(PlanMode::paper);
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

  // Equal length: every path lengthened to the longest (the reference path), from its safety
  // stage speeds. The paper has no separation step: where the scenario requires separation and
  // the paths of the reference length cannot be certified apart, the common length is raised.
  double reference = 0;
  for (const Candidate& c : current) reference = std::max(reference, c.length);
  std::vector<LengthAnchors> anchors;
  for (const Candidate& c : current) anchors.push_back({c, {}});
  const CommonLength common =
      find_common_length(problems, anchors, ArrivalSchedule::of(scenario), reference, scenario.separation, options, "paper");
  if (!common.short_of.empty()) {
    record("equal_length");
    return fail(common.short_of.front(), "cannot be lengthened to the common length " + number(common.arrival_time) +
                                             " within its constraints");
  }
  for (std::size_t i = 0; i < n; ++i) current[i] = common.path(i);
  record("equal_length");
  report.uavs = report.stages.back().uavs;
  for (UavReport& u : report.uavs) u.status = "solved";
  report.status = "solved";
  report.common_length = common.arrival_time;  // planned at unit speed
  report.arrival_time = common.arrival_time;
  if (common.separation.tightest) {
    report.separation = *common.separation.tightest;
    report.separation_pair = {problems[common.separation.tightest_pair.first].spec().id,
                              problems[common.separation.tightest_pair.second].spec().id};
  }
  if (!common.separation.failing.empty()) {
    const auto [a, b] = common.separation.failing.front();
    report.status = "infeasible";
    report.reason = problems[a].spec().id + "/" + problems[b].spec().id + ": separation " + number(scenario.separation) +
                    " not certified at any tried common length (up to " + number(common.arrival_time) + ")";
  }
  finalize_status(report);
  return report;
}

}  // namespace phplan
