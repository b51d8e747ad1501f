// One UAV's planning problem: its poses, bounds and the zones near it. Paths are the seed
// paper's family, the least-bending-energy PH quintic through the two poses with end speeds
// c0, c5; the planner's modes search (c0, c5) and call the certified decisions here.
#pragma once

#include "report.h"
#include "scenario.h"
#include "zone_index.h"

#include <optional>

namespace phplan {

struct Candidate {
  double c0 = 0, c5 = 0;
  int branch = 0;  // the Hermite branch (hermite.h) the curve is
  PHQuintic<double> curve;
  double length = 0;  // the exact rational length, rounded to nearest
};

class UavProblem {
 public:
  // json_path names the UAV in messages, e.g. "uavs[1]".
  UavProblem(const UavSpec& spec, const ZoneIndex& zones, std::string json_path);

  const UavSpec& spec() const { return spec_; }
  const std::string& json_path() const { return json_path_; }
  const ZoneIndex& zones() const { return zones_; }
  double kappa_max() const { return 1.0 / spec_.min_turn_radius; }
  // The natural end speed: the start-goal distance (a straight path has c0 = c5 = distance),
  // or a few turn radii for a closed loop.
  double scale() const { return scale_; }

  // The least-energy PH quintic for (c0, c5); nullopt where the Hermite data have none
  // (a closed loop with c0 = c5) or the magnitudes overflow.
  std::optional<Candidate> build(double c0, double c5) const;
  // Hermite branch `branch` for (c0, c5): a branch varies continuously with the speeds, where
  // the least-energy choice may jump from one branch to another.
  std::optional<Candidate> build_on_branch(double c0, double c5, int branch) const;

  // Certified decisions, each proven for every t in [0, 1].
  bool curvature_holds(const Candidate& c) const;
  bool clearance_holds(const Candidate& c) const;
  bool feasible(const Candidate& c) const { return curvature_holds(c) && clearance_holds(c); }
  // A lower bound of the signed clearance, capped at the safety margin plus one (only zones that
  // can come nearer count) and accurate to 1e-3: a search objective, not a certificate.
  double clearance_estimate(const Candidate& c) const;

  // The report entry: certificates with their 1e-9 enclosures, end error, the Dubins length;
  // the paper's offset test too when asked. status/reason are the caller's.
  UavReport certify(const Candidate& c, const std::vector<std::string>& zone_ids, bool with_paper_test) const;

 private:
  UavSpec spec_;
  const ZoneIndex& zones_;
  std::string json_path_;
  double scale_;
};

// "solved" when both certificates hold, else "infeasible" with the reason naming the UAV, the
// failed constraint and the violation (for entries the planner could not make feasible).
bool certificates_hold(const UavReport& u);
std::string violation(const UavReport& u);

}  // namespace phplan
