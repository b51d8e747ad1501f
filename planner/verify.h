// `phplan verify`: re-derive every claim of a plan report from the exact curves it names
// (start + preimage only, per segment for a multi-segment path; the report's own numbers are
// never trusted) against a scenario: poses, G2 joints, curvature, clearance, equal lengths (or
// an arrival schedule's lengths), separation along whole paths at equal time. A spatial
// scenario's report has spatial paths (report.md, "Spatial paths"), judged in 3D: poses with
// altitude and flight-path angle, G2 joints in 3D, 3D curvature, the climb bounds, clearance to
// prisms, 3D lengths and 3D separation.
#pragma once

#include "ph_chain.h"
#include "report.h"
#include "scenario.h"

#include <optional>
#include <string>
#include <vector>

namespace phplan {

struct VerifiedUav {
  UavReport uav;              // the rebuilt path with freshly computed certificates (per segment too)
  std::vector<JointCheck> joints;  // one per joint of a multi-segment path
  double start_error = 0;     // |r(0) - start|, exact
  double start_heading_error = 0, goal_heading_error = 0;  // radians (spatial: of the horizontal projection)
  double start_climb_error = 0, goal_climb_error = 0;  // spatial: flight-path angle errors, radians
  bool pose_ok = false;       // start, goal, headings (and climbs) met within kPoseTolerance
  double length = 0;          // the exact length (planar or 3D), rounded once
  // Under an arrival schedule: |L - v (T + o)| / (v (T + o)), L the exact length rounded.
  std::optional<double> schedule_deviation;
};

struct Verification {
  std::vector<VerifiedUav> uavs;
  bool equal_lengths = true;  // all lengths within kLengthTolerance (relative) of each other
  double length_spread = 0;   // max L - min L
  // An arrival schedule (the scenario's speeds or offsets, or the report's arrival_time or
  // speeds): the fleet's T (the report's, else the first UAV's L / v - o), and whether every
  // length is v (T + o) to kScheduleTolerance. Then equal_lengths is not a claim.
  std::optional<double> arrival_time;
  bool schedule_ok = true;
  std::vector<std::pair<std::string, std::string>> pairs;
  std::vector<SeparationCertificate> separations;
  std::vector<std::string> failures;  // one line per claim that does not hold
  bool ok() const { return failures.empty(); }
};

// Binary64 curves meet their end data only up to rounding; these are the accepted residuals.
inline constexpr double kPoseTolerance = 1e-9;    // relative to max(1, |coordinates|); radians
inline constexpr double kLengthTolerance = 1e-9;  // relative to the longest path
inline constexpr double kScheduleTolerance = 1e-12;  // length against speed x arrival time, relative

// Throws InputError when a scenario UAV has no path in the report, or a planar path where the
// scenario is spatial (or the reverse).
Verification verify_report(const Scenario& scenario, const PlanReport& report);

// What `phplan verify --json` prints (docs/formats.md): {scenario, ok, uavs, equal_lengths,
// length_spread, separation, failures}; under an arrival schedule arrival_time and schedule_ok
// in place of equal_lengths and length_spread, and per UAV speed, arrival_time and
// schedule_deviation.
nlohmann::ordered_json to_ordered_json(const Verification& verification, const std::string& scenario_name);

}  // namespace phplan
