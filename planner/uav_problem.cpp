#include "uav_problem.h"

#include "dubins.h"
#include "hermite.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace phplan {

UavProblem::UavProblem(const UavSpec& spec, const ZoneIndex& zones, std::string json_path)
    : spec_(spec), zones_(zones), json_path_(std::move(json_path)) {
  const double chord = std::hypot(spec.goal.x - spec.start.x, spec.goal.y - spec.start.y);
  scale_ = chord > 0 ? chord : 4 * spec.min_turn_radius;
}

namespace {

std::optional<Candidate> candidate(double c0, double c5, int branch, const PHQuintic<double>& curve) {
  Candidate c{c0, c5, branch, curve, round_to_nearest(curve.convert<Rational>().arc_length())};
  if (!std::isfinite(c.length)) return std::nullopt;
  return c;
}

}  // namespace

std::optional<Candidate> UavProblem::build(double c0, double c5) const {
  try {
    const HermiteBranches b = hermite_branches(pose_hermite(spec_.start, spec_.goal, c0, c5));
    return candidate(c0, c5, b.chosen, b.curves[b.chosen]);
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

std::optional<Candidate> UavProblem::build_on_branch(double c0, double c5, int branch) const {
  try {
    return candidate(c0, c5, branch, hermite_branch(pose_hermite(spec_.start, spec_.goal, c0, c5), branch));
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

bool UavProblem::curvature_holds(const Candidate& c) const { return decide_curvature(c.curve, kappa_max()).holds; }

bool UavProblem::clearance_holds(const Candidate& c) const {
  return phplan::clearance_holds(c.curve, zones_, spec_.safety_margin);
}

double UavProblem::clearance_estimate(const Candidate& c) const {
  const double cap = spec_.safety_margin + 1;
  std::vector<Zone> near;
  for (int k : zones_.near(curve_box(c.curve), cap)) near.push_back(zones_.zones()[k]);
  if (near.empty()) return cap;
  return std::min(cap, certify_clearance(c.curve, near, cap, 1e-3).lower);
}

UavReport UavProblem::certify(const Candidate& c, const std::vector<std::string>& zone_ids, bool with_paper_test) const {
  UavReport u;
  u.id = spec_.id;
  u.c0 = c.c0;
  u.c5 = c.c5;
  u.curve = c.curve;
  u.curvature = certify_curvature(c.curve, kappa_max());
  u.clearance = certify_clearance_indexed(c.curve, zones_, spec_.safety_margin);
  if (u.clearance->nearest_zone >= 0) u.nearest_zone_id = zone_ids[u.clearance->nearest_zone];
  u.end_error = end_point_error(c.curve, {spec_.goal.x, spec_.goal.y});
  u.dubins_length = dubins_shortest_path(spec_.start, spec_.goal, spec_.min_turn_radius).length();
  if (with_paper_test) {
    PaperOffsetReport p;
    p.offset = spec_.safety_margin;
    p.result = paper_offset_test(c.curve, zones_.zones(), spec_.safety_margin);
    if (p.result.zone >= 0) p.zone_id = zone_ids[p.result.zone];
    u.paper_offset_test = p;
  }
  return u;
}

bool certificates_hold(const UavReport& u) {
  return u.curvature && u.curvature->certified && u.clearance && u.clearance->certified;
}

std::string violation(const UavReport& u) {
  std::ostringstream out;
  out.precision(10);
  const char* sep = "";
  if (u.curvature && !u.curvature->certified) {
    out << "curvature: max |kappa| in [" << u.curvature->lower << ", " << u.curvature->upper << "] against the limit "
        << u.curvature->limit;
    if (u.curvature->witness_t) out << " (exceeded at t = " << *u.curvature->witness_t << ")";
    sep = "; ";
  }
  if (u.clearance && !u.clearance->certified) {
    out << sep << "clearance: min signed distance in [" << u.clearance->lower << ", " << u.clearance->upper
        << "] against the required " << u.clearance->required;
    if (u.nearest_zone_id) out << " (zone " << *u.nearest_zone_id << ")";
    if (u.clearance->witness_t) out << " (violated at t = " << *u.clearance->witness_t << ")";
  }
  return out.str();
}

}  // namespace phplan
