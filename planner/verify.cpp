#include "verify.h"

#include "certificates.h"
#include "hermite.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace phplan {
namespace {

double heading_error(const Complex<double>& direction, double heading) {
  const double d = std::atan2(direction.im, direction.re) - heading;
  return std::abs(std::remainder(d, 2 * std::numbers::pi));
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// Lengths against an arrival schedule (scenario.md, "arrival"): the speeds are the scenario's
// when it gives any (a report's must agree), else the report's (one speed for all: the command
// line's --speed), else 1; T is the report's arrival_time, else the first UAV's L / v - o.
// Returns the speeds (empty when one is not a finite number > 0).
std::vector<double> verify_schedule(const Scenario& scenario, const std::vector<const UavReport*>& given,
                                    const std::vector<double>& lengths, Verification& out) {
  const std::size_t n = scenario.uavs.size();
  std::vector<double> speeds;
  for (std::size_t i = 0; i < n; ++i) {
    const UavSpec& spec = scenario.uavs[i];
    const std::optional<double>& stated = given[i]->speed;
    double v = spec.speed;
    if (scenario.speeds_given() && stated && *stated != v)
      out.failures.push_back(spec.id + ": speed " + fmt(*stated) + " in the report, the scenario's is " + fmt(v));
    if (!scenario.speeds_given() && stated) v = *stated;
    if (!(std::isfinite(v) && v > 0)) {
      out.failures.push_back(spec.id + ": speed " + fmt(v) + " is not a finite number > 0");
      out.schedule_ok = false;
      return {};
    }
    speeds.push_back(v);
  }
  for (std::size_t i = 1; i < n; ++i)
    if (!scenario.speeds_given() && speeds[i] != speeds[0]) {
      out.failures.push_back(scenario.uavs[i].id + ": speed " + fmt(speeds[i]) + " in the report, " + scenario.uavs[0].id +
                             "'s " + fmt(speeds[0]) + ": a scenario without speeds flies one speed");
      out.schedule_ok = false;
    }
  const double T = out.arrival_time.value_or(lengths[0] / speeds[0] - scenario.uavs[0].arrival_offset);
  out.arrival_time = T;
  for (std::size_t i = 0; i < n; ++i) {
    const UavSpec& spec = scenario.uavs[i];
    VerifiedUav& u = out.uavs[i];
    const double arrival = T + spec.arrival_offset, target = speeds[i] * arrival;
    u.uav.speed = speeds[i];
    u.uav.arrival_time = arrival;
    u.schedule_deviation = std::abs(lengths[i] - target) / target;
    if (!(std::abs(lengths[i] - target) <= kScheduleTolerance * target)) {  // the planner's own test
      out.schedule_ok = false;
      out.failures.push_back(spec.id + ": length " + fmt(lengths[i]) + " is not speed x arrival time " + fmt(speeds[i]) +
                             " x " + fmt(arrival) + " = " + fmt(target) + " (relative deviation " +
                             fmt(*u.schedule_deviation) + ")");
    }
    if (const std::optional<double>& stated = given[i]->arrival_time;
        stated && !(std::abs(*stated - arrival) <= kScheduleTolerance * arrival)) {
      out.schedule_ok = false;
      out.failures.push_back(spec.id + ": arrival_time " + fmt(*stated) + " in the report, T + arrival_offset is " + fmt(arrival));
    }
  }
  return speeds;
}

}  // namespace

Verification verify_report(const Scenario& scenario, const PlanReport& report) {
  Verification out;
  double lmin = INFINITY, lmax = -INFINITY;
  std::vector<const UavReport*> given;
  std::vector<double> lengths;
  for (std::size_t i = 0; i < scenario.uavs.size(); ++i) {
    const UavSpec& spec = scenario.uavs[i];
    const UavReport* found = nullptr;
    for (const UavReport& u : report.uavs)
      if (u.id == spec.id) found = &u;
    if (!found) throw InputError("uavs", "the report has no path for UAV \"" + spec.id + "\"");
    given.push_back(found);

    VerifiedUav v;
    v.uav.id = spec.id;
    v.uav.c0 = found->c0;
    v.uav.c5 = found->c5;
    v.uav.segments = found->segments;
    const std::vector<PHQuintic<double>>& path = v.uav.segments;
    const Complex<double> start{spec.start.x, spec.start.y}, goal{spec.goal.x, spec.goal.y};
    const PHQuintic<double>& first = path.front();
    const PHQuintic<double>& last = path.back();
    v.start_error = std::hypot(first.start().re - start.re, first.start().im - start.im);  // both binary64
    v.uav.end_error = end_point_error(last, goal);
    v.start_heading_error = heading_error(first.preimage()[0] * first.preimage()[0], spec.start.heading);
    v.goal_heading_error = heading_error(last.preimage()[2] * last.preimage()[2], spec.goal.heading);
    const double scale = std::max({1.0, std::abs(goal.re), std::abs(goal.im), std::abs(start.re), std::abs(start.im)});
    v.pose_ok = v.start_error == 0 && *v.uav.end_error <= kPoseTolerance * scale &&
                v.start_heading_error <= kPoseTolerance && v.goal_heading_error <= kPoseTolerance;
    if (!v.pose_ok)
      out.failures.push_back(spec.id + ": pose not met (start error " + fmt(v.start_error) + ", goal error " +
                             fmt(*v.uav.end_error) + ", heading errors " + fmt(v.start_heading_error) + ", " +
                             fmt(v.goal_heading_error) + " rad)");

    const double kappa_max = 1.0 / spec.min_turn_radius;
    v.joints = check_joints(path, kappa_max);
    for (const JointCheck& j : v.joints) {
      if (j.ok()) continue;
      std::string what;
      const auto add = [&](bool ok, const std::string& text) {
        if (!ok) what += (what.empty() ? "" : ", ") + text;
      };
      add(j.position_ok, "position gap " + fmt(j.position_gap));
      add(j.tangent_ok, "tangent angle " + fmt(j.tangent_angle) + " rad");
      add(j.curvature_ok, "curvature gap " + fmt(j.curvature_gap) + " (at most " + fmt(kJointCurvatureTolerance * kappa_max) + ")");
      out.failures.push_back(spec.id + ": joint " + std::to_string(j.joint) + " (segments[" + std::to_string(j.joint) +
                             "] -> segments[" + std::to_string(j.joint + 1) + "]) is not G2: " + what);
    }

    const ChainCurvature curvature = certify_chain_curvature(path, kappa_max);
    const ChainClearance clearance = certify_chain_clearance(path, scenario.zones, spec.safety_margin);
    const auto zone_id = [&](const ClearanceCertificate& c) {
      return c.nearest_zone >= 0 ? std::optional(scenario.zone_ids[c.nearest_zone]) : std::nullopt;
    };
    v.uav.curvature = curvature.path;
    v.uav.clearance = clearance.path;
    v.uav.nearest_zone_id = zone_id(clearance.path);
    if (path.size() > 1)
      for (std::size_t k = 0; k < path.size(); ++k)
        v.uav.segment_certificates.push_back({curvature.segments[k], clearance.segments[k], zone_id(clearance.segments[k]), std::nullopt});
    const std::string where = v.uav.curvature->segment ? " in segments[" + std::to_string(*v.uav.curvature->segment) + "]" : "";
    if (!v.uav.curvature->certified)
      out.failures.push_back(spec.id + ": curvature bound 1/" + fmt(spec.min_turn_radius) + " not certified (max |kappa| in [" +
                             fmt(v.uav.curvature->lower) + ", " + fmt(v.uav.curvature->upper) + "]" + where + ")");
    if (!v.uav.clearance->certified)
      out.failures.push_back(spec.id + ": clearance " + fmt(spec.safety_margin) + " not certified (min clearance in [" +
                             fmt(v.uav.clearance->lower) + ", " + fmt(v.uav.clearance->upper) + "]" +
                             (v.uav.nearest_zone_id ? ", zone " + *v.uav.nearest_zone_id : std::string()) +
                             (v.uav.clearance->segment ? ", segments[" + std::to_string(*v.uav.clearance->segment) + "]" : "") + ")");
    const double length = round_to_nearest(chain_length(path));
    lmin = std::min(lmin, length);
    lmax = std::max(lmax, length);
    lengths.push_back(length);
    out.uavs.push_back(std::move(v));
  }
  out.length_spread = lmax - lmin;
  out.equal_lengths = out.length_spread <= kLengthTolerance * lmax;
  const bool scheduled = scenario.has_arrival_schedule() || report.arrival_time ||
                         std::any_of(given.begin(), given.end(), [](const UavReport* u) { return u->speed.has_value(); });
  std::vector<double> speeds(given.size(), 1.0);  // separation is at equal time: at these speeds
  if (scheduled) {
    out.arrival_time = report.arrival_time;
    speeds = verify_schedule(scenario, given, lengths, out);
  } else if (!out.equal_lengths) {
    out.failures.push_back("lengths differ by " + fmt(out.length_spread) + " (arrival not simultaneous)");
  }

  if (scenario.separation > 0 && !speeds.empty())
    for (std::size_t i = 0; i < out.uavs.size(); ++i)
      for (std::size_t j = i + 1; j < out.uavs.size(); ++j) {
        const SeparationCertificate s =
            certify_separation(std::span(out.uavs[i].uav.segments), std::span(out.uavs[j].uav.segments), scenario.separation,
                               1e-9, SeparationSpeeds{speeds[i], speeds[j]});
        out.pairs.push_back({out.uavs[i].uav.id, out.uavs[j].uav.id});
        out.separations.push_back(s);
        if (!s.certified)
          out.failures.push_back(out.uavs[i].uav.id + "/" + out.uavs[j].uav.id + ": separation " + fmt(scenario.separation) +
                                 " not certified (min distance in [" + fmt(s.lower) + ", " + fmt(s.upper) + "])");
      }
  return out;
}

nlohmann::ordered_json to_ordered_json(const Verification& v, const std::string& scenario_name) {
  nlohmann::ordered_json out;
  out["scenario"] = scenario_name;
  out["ok"] = v.ok();
  out["uavs"] = nlohmann::ordered_json::array();
  for (const VerifiedUav& u : v.uavs) {
    nlohmann::ordered_json entry = to_ordered_json(u.uav);
    if (u.schedule_deviation) entry["schedule_deviation"] = *u.schedule_deviation;
    if (!u.joints.empty()) {
      entry["joints"] = nlohmann::ordered_json::array();
      for (const JointCheck& j : u.joints)
        entry["joints"].push_back({{"joint", j.joint}, {"position_gap", j.position_gap}, {"tangent_angle", j.tangent_angle},
                                   {"curvature_gap", j.curvature_gap}, {"g2", j.ok()}});
    }
    out["uavs"].push_back(std::move(entry));
  }
  if (v.arrival_time) {
    out["arrival_time"] = *v.arrival_time;
    out["schedule_ok"] = v.schedule_ok;
  } else {
    out["equal_lengths"] = v.equal_lengths;
    out["length_spread"] = v.length_spread;
  }
  out["separation"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < v.separations.size(); ++i) {
    const auto& s = v.separations[i];
    nlohmann::ordered_json j{{"lower", s.lower}, {"upper", s.upper}, {"required", s.required},
                             {"pair", {v.pairs[i].first, v.pairs[i].second}}, {"certified", s.certified}};
    if (s.witness_time && v.arrival_time) j["witness_time"] = *s.witness_time;
    if (s.witness_s) j["witness_s"] = *s.witness_s;
    out["separation"].push_back(j);
  }
  out["failures"] = v.failures;
  return out;
}

}  // namespace phplan
