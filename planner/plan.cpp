#include "plan.h"

#include "arrival_schedule.h"
#include "ph_chain.h"
#include "plan_stages.h"
#include "spatial_planner.h"

namespace phplan {

const char* to_string(PlanMode mode) { return mode == PlanMode::paper ? "paper" : "optimal"; }

PlanMode parse_plan_mode(const std::string& name, const std::string& option) {
  if (name == "paper") return PlanMode::paper;
  if (name == "optimal") return PlanMode::optimal;
  throw InputError(option, "expected \"paper\" or \"optimal\", got " + jsonio::string_literal(name));
}

void progress(const PlanOptions& options, const std::string& line) {
  if (options.progress) options.progress(line);
}

void finalize_status(PlanReport& report) {
  for (UavReport& u : report.uavs)
    if (u.status == "solved" && !certificates_hold(u)) {
      u.status = "infeasible";
      u.reason = u.id + ": " + violation(u);
    }
  std::string reasons;
  for (const UavReport& u : report.uavs)
    if (u.status == "infeasible") reasons += (reasons.empty() ? "" : "; ") + u.reason.value_or(u.id);
  if (reasons.empty() && report.separation && !report.separation->certified) {
    report.status = "infeasible";
    if (!report.reason) report.reason = "separation not certified";
  }
  if (!reasons.empty()) {
    report.status = "infeasible";
    report.reason = report.reason ? *report.reason + "; " + reasons : reasons;
  }
  if (report.status != "solved") {
    report.common_length.reset();
    report.arrival_time.reset();
    return;
  }
  if (!report.common_length) return;  // an arrival schedule of unequal lengths
  const Rational common(*report.common_length);
  for (UavReport& u : report.uavs)
    u.common_length_deviation = round_to_nearest(Rational((chain_length(u.segments) - common) / common));
}

namespace {

// The arrival schedule's fields (report.md), only for a scenario that has one. A schedule of one
// speed and no offsets was planned at unit speed (ArrivalSchedule::of): its T is the common
// length over that speed.
void attach_arrival_schedule(PlanReport& report, const Scenario& scenario) {
  if (!scenario.has_arrival_schedule()) {
    report.arrival_time.reset();
    return;
  }
  if (report.arrival_time && report.common_length && ArrivalSchedule::of(scenario).unit_equivalent())
    report.arrival_time = *report.common_length / scenario.uavs.front().speed;
  for (std::size_t i = 0; i < report.uavs.size(); ++i) {
    report.uavs[i].speed = scenario.uavs[i].speed;
    if (report.arrival_time) report.uavs[i].arrival_time = *report.arrival_time + scenario.uavs[i].arrival_offset;
  }
}

}  // namespace

PlanReport plan_scenario(const Scenario& scenario, const PlanOptions& options) {
  if (scenario.spatial) return plan_spatial(scenario, options);
  const ZoneIndex zones(scenario.zones);
  std::vector<UavProblem> problems;
  for (std::size_t i = 0; i < scenario.uavs.size(); ++i)
    problems.emplace_back(scenario.uavs[i], zones, "uavs[" + std::to_string(i) + "]");
  PlanReport report = options.mode == PlanMode::paper ? plan_paper(scenario, problems, options)
                                                      : plan_optimal(scenario, problems, options);
  attach_arrival_schedule(report, scenario);
  return report;
}

}  // namespace phplan
