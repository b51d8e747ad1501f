#include "spatial_planner.h"

#include "arrival_schedule.h"
#include "climb_path.h"
#include "common_length.h"
#include "plan_stages.h"
#include "spatial_bound.h"
#include "spatial_chain.h"
#include "spatial_clearance.h"
#include "spatial_hermite.h"
#include "spatial_separation.h"
#include "zone_index.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace phplan {
namespace {

constexpr double kDegree = std::numbers::pi / 180;
// Alternatives kept per UAV for separation; raising the common length as common_length.cpp
// does: steps, their ratio, bisections after the first success.
constexpr int kAlternatives = 8;
// Of which climb-and-level paths (each a chain refined to the length: the costly kind).
constexpr int kClimbAlternatives = 3;
// A shortest path within this factor of the 3D bound needs no costlier kinds tried.
constexpr double kNearBound = 1.05;
constexpr int kLengthenings = 6;
constexpr double kLengthening = 1.03;
constexpr int kRefinements = 4;
// A single spatial quintic's least length: end speeds kSlowest to kFastest times the chord,
// kEndSpeeds of them log-spaced, at every free angle; the shortest feasible one bisected
// kBisections times towards the 3D bound.
constexpr int kEndSpeeds = 16;
constexpr double kSlowest = 0.25, kFastest = 4;
constexpr int kBisections = 10;
// The free angle difference of spatial_hermite_with_length (its shape depends on nothing else)
// is swept over this many values.
constexpr int kFreeAngles = 48;
// End speed ratios |d5| / |d0| tried in turn at a prescribed length (equal speeds first): the
// equal-speed interpolant bulges as the length grows; unequal speeds reach further.
constexpr double kSpeedRatios[] = {1, 2.0 / 3, 1.5, 0.5, 2, 1.0 / 3, 3};
// Pair tests the choice of separated alternatives may make (each pair of alternatives once).
constexpr long kSeparationTests = 20000;
// Decisions need only the sign: enclosures as coarse as the planar decisions' (zone_index.cpp)
// for clearance, none for separation (the subdivision stops once decided, as deconfliction's).
double clearance_decision_tolerance(double required) { return std::max(1e-3, 0.05 * required); }
constexpr double kSeparationDecisionTolerance = INFINITY;

Vec3<double> direction(double heading, double climb_deg) {
  const double g = climb_deg * kDegree;
  return {std::cos(g) * std::cos(heading), std::cos(g) * std::sin(heading), std::sin(g)};
}

bool flies_level(const UavSpec& u) { return u.start_z == u.goal_z && u.start_climb_deg == 0 && u.goal_climb_deg == 0; }
// Level ends at two altitudes: what ClimbAndLevel flies.
bool climbs_between_levels(const UavSpec& u) { return u.start_z != u.goal_z && u.start_climb_deg == 0 && u.goal_climb_deg == 0; }

double rounded_length(std::span<const SpatialPHQuintic<double>> path) { return round_to_nearest(spatial_chain_length(path)); }

// A box {xmin, ymin, zmin, xmax, ymax, zmax} containing the path (its control polygons', widened
// by a relative margin that covers their rounding).
std::array<double, 6> path_box(std::span<const SpatialPHQuintic<double>> path) {
  std::array<double, 6> b{INFINITY, INFINITY, INFINITY, -INFINITY, -INFINITY, -INFINITY};
  for (const auto& c : path)
    for (const auto& p : c.control_points()) {
      b[0] = std::min(b[0], p.x), b[1] = std::min(b[1], p.y), b[2] = std::min(b[2], p.z);
      b[3] = std::max(b[3], p.x), b[4] = std::max(b[4], p.y), b[5] = std::max(b[5], p.z);
    }
  double magnitude = 1;
  for (double v : b) magnitude = std::max(magnitude, std::abs(v));
  for (int k = 0; k < 3; ++k) b[k] -= 1e-9 * magnitude, b[k + 3] += 1e-9 * magnitude;
  return b;
}

double box_gap(const std::array<double, 6>& a, const std::array<double, 6>& b) {
  double g2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double g = std::max({0.0, a[k] - b[k + 3], b[k] - a[k + 3]});
    g2 += g * g;
  }
  return std::sqrt(g2);
}

// The prisms whose boxes come within `margin` of a path's box: the only ones its clearance
// decision needs (the final certificate takes them all).
class PrismSet {
 public:
  PrismSet(const Scenario& scenario) : prisms_(scenario.prisms()), footprints_(scenario.zones) {}
  std::span<const Prism> all() const { return prisms_; }
  std::vector<Prism> near(std::span<const SpatialPHQuintic<double>> path, double margin) const {
    const auto b = path_box(path);
    std::vector<Prism> out;
    for (int k : footprints_.near({b[0], b[1], b[3], b[4]}, margin))
      if (prisms_[k].altitude.floor <= b[5] + margin && prisms_[k].altitude.ceiling >= b[2] - margin)
        out.push_back(prisms_[k]);
    return out;
  }

 private:
  std::vector<Prism> prisms_;
  ZoneIndex footprints_;
};

// How many candidates failed which certified decision (the first that failed, in this order).
struct Tally {
  long climb = 0, curvature = 0, clearance = 0, length = 0;
};

// Climb, curvature, clearance decided (cheapest first); the first failure counted.
bool decide(const SpatialPHQuintic<double>& c, const UavSpec& spec, const PrismSet& prisms, Tally& tally) {
  if (!decide_climb(c, spec.max_descent_deg, spec.max_climb_deg).holds) return ++tally.climb, false;
  if (!decide_spatial_curvature(c, 1 / spec.min_turn_radius).holds) return ++tally.curvature, false;
  const std::vector<Prism> near = prisms.near(std::span(&c, 1), spec.safety_margin);
  if (!certify_spatial_clearance(c, near, spec.safety_margin, clearance_decision_tolerance(spec.safety_margin)).certified)
    return ++tally.clearance, false;
  return true;
}

bool decide_path(const SpatialPath& path, const UavSpec& spec, const PrismSet& prisms) {
  Tally ignored;
  return std::all_of(path.begin(), path.end(), [&](const auto& c) { return decide(c, spec, prisms, ignored); });
}

// The planar zones in the way of a UAV level at altitude z (a prism within d_s of z).
std::vector<Zone> zones_in_the_way(const Scenario& scenario, const PrismSet& prisms, double z, double margin) {
  std::vector<Zone> out;
  for (std::size_t j = 0; j < scenario.zones.size(); ++j)
    if (in_the_way(prisms.all()[j].altitude, z, margin)) out.push_back(scenario.zones[j]);
  return out;
}

// The free angle differences in sweep order: 0, then alternately one step more each way.
std::vector<int> angle_order() {
  std::vector<int> out{0};
  for (int k = 1; k <= kFreeAngles / 2; ++k) {
    out.push_back(k);
    if (k < kFreeAngles / 2) out.push_back(-k);
  }
  return out;
}

double free_angle(int step) { return 2 * std::numbers::pi * step / kFreeAngles; }

std::vector<SpatialPHQuintic<double>> hermite_paths(const UavSpec& spec, const PrismSet& prisms, double length,
                                                    int count, Tally& tally) {
  const Vec3<double> p0(spec.start.x, spec.start.y, spec.start_z), p5(spec.goal.x, spec.goal.y, spec.goal_z);
  const Vec3<double> t0 = direction(spec.start.heading, spec.start_climb_deg);
  const Vec3<double> t5 = direction(spec.goal.heading, spec.goal_climb_deg);
  std::vector<SpatialPHQuintic<double>> out;
  if (!(length > std::sqrt(norm2(p5 - p0)))) return out;
  for (double ratio : kSpeedRatios) {
    std::vector<int> taken;
    for (int m : angle_order()) {
      // Spread: no two alternatives of one speed ratio at neighbouring angles.
      if (std::any_of(taken.begin(), taken.end(), [&](int o) { return std::abs(o - m) < 2; })) continue;
      SpatialPHQuintic<double> c;
      try {
        c = spatial_hermite_with_length(p0, p5, t0, t5, length, 0, free_angle(m), ratio).curve;
      } catch (const std::invalid_argument&) {
        continue;
      }
      if (!(std::abs(rounded_length(std::span(&c, 1)) - length) <= kCommonLengthTolerance * length)) {
        ++tally.length;
        continue;
      }
      if (!decide(c, spec, prisms, tally)) continue;
      out.push_back(c);
      taken.push_back(m);
      if (static_cast<int>(out.size()) >= count) return out;
    }
  }
  return out;
}

// One UAV's paths of a given 3D length. A level UAV flies the planar planner's paths at its
// altitude (lifted exactly), among the footprints in its way; every UAV can fly a single
// spatial quintic through its poses (spatial_hermite_with_length); one that changes altitude
// between level ends can also climb in a vertical plane and fly level (ClimbAndLevel), which
// stretches to lengths the single quintic cannot.
class SpatialUav {
 public:
  SpatialUav(const UavSpec& spec, const Scenario& scenario, const PrismSet& prisms, std::size_t index, bool chains)
      : spec_(spec), prisms_(prisms), bound_(spatial_length_bound(spec)) {
    if (flies_level(spec)) {
      level_zones_ = zones_in_the_way(scenario, prisms, spec.start_z, spec.safety_margin);
      level_index_ = std::make_unique<ZoneIndex>(level_zones_);
      level_problem_ = std::make_unique<UavProblem>(spec, *level_index_, "uavs[" + std::to_string(index) + "]");
      anchors_ = length_anchors(*level_problem_, chains);
      if (anchors_) least_ = anchors_->shortest.length;
    }
    if (!least_) least_ = hermite_least_ = least_hermite_length();
    if (climbs_between_levels(spec)) {
      climb_ = std::make_unique<ClimbAndLevel>(
          spec, [&scenario, &prisms, margin = spec.safety_margin](double z) { return zones_in_the_way(scenario, prisms, z, margin); },
          [&spec = spec_, &prisms](const SpatialPath& p) { return decide_path(p, spec, prisms); });
      // Leads are worth their cost only where no path comes near the bound.
      climb_least_ = climb_->least_length(std::min(least_.value_or(INFINITY), kNearBound * bound_.length));
      if (climb_least_ && (!least_ || *climb_least_ < *least_)) least_ = climb_least_;
    }
  }

  const UavSpec& spec() const { return spec_; }
  const SpatialLengthBound& bound() const { return bound_; }
  const std::optional<double>& least_length() const { return least_; }
  // What each kind of path reaches at least (progress): the single quintic, the climb and level chain.
  std::string least_lengths() const {
    const auto show = [](const std::optional<double>& l) { return l ? std::to_string(*l) : std::string("none"); };
    return "single quintic " + show(hermite_least_) + ", climb and level " + (climb_ ? show(climb_least_) : "-");
  }
  const Tally& tally() const { return tally_; }
  const std::optional<SpatialPHQuintic<double>>& least_violating() const { return least_violating_; }
  std::pair<double, double> hermite_lengths_tried() const { return hermite_tried_; }

  std::vector<SpatialPath> paths_of_length(double length, int count, bool chains) const {
    std::vector<SpatialPath> out;
    if (anchors_)
      for (const Candidate& c : solve_to(*level_problem_, *anchors_, length, count, chains)) {
        SpatialPath lifted;
        for (const auto& s : c.segments()) lifted.push_back(SpatialPHQuintic<double>::from_planar(s, spec_.start_z));
        out.push_back(std::move(lifted));
      }
    if (out.empty())
      for (auto& c : hermite_paths(spec_, prisms_, length, count, tally_)) out.push_back({std::move(c)});
    if (climb_ && static_cast<int>(out.size()) < count)
      for (auto& p : climb_->paths_of_length(length, std::min(kClimbAlternatives, count - static_cast<int>(out.size())), out.empty()))
        out.push_back(std::move(p));
    return out;
  }

 private:
  // The least length of a single spatial quintic: the interpolants of equal end speeds
  // f x chord (f log-spaced) at every free angle, decided in order of length (their lengths
  // span a few percent of the chord for near-straight data, so a grid in length would miss
  // them); the first feasible one's length is then bisected down at its free angle.
  std::optional<double> least_hermite_length() const {
    const Vec3<double> p0(spec_.start.x, spec_.start.y, spec_.start_z), p5(spec_.goal.x, spec_.goal.y, spec_.goal_z);
    const Vec3<double> t0 = direction(spec_.start.heading, spec_.start_climb_deg);
    const Vec3<double> t5 = direction(spec_.goal.heading, spec_.goal_climb_deg);
    const double chord = std::sqrt(norm2(p5 - p0));
    if (!(chord > 0)) return std::nullopt;  // a closed loop in 3D: not built by single quintics
    struct Sized {
      double length;
      int angle;
      SpatialPHQuintic<double> curve;
    };
    std::vector<Sized> grid;
    for (int f = 0; f < kEndSpeeds; ++f) {
      const double speed = chord * kSlowest * std::pow(kFastest / kSlowest, f / (kEndSpeeds - 1.0));
      for (int m : angle_order()) {
        try {
          const auto c = spatial_hermite(SpatialHermiteData{p0, p5, speed * t0, speed * t5}, 0, free_angle(m));
          grid.push_back({rounded_length(std::span(&c, 1)), m, c});
        } catch (const std::invalid_argument&) {
        }
      }
    }
    std::stable_sort(grid.begin(), grid.end(), [](const Sized& a, const Sized& b) { return a.length < b.length; });
    if (grid.empty()) return std::nullopt;
    hermite_tried_ = {grid.front().length, grid.back().length};
    least_violating_ = grid.front().curve;
    for (const Sized& g : grid) {
      if (!decide(g.curve, spec_, prisms_, tally_)) continue;
      double failed = std::max(bound_.length, chord) * (1 + 1e-9), ok = g.length;
      for (int k = 0; k < kBisections && failed < ok; ++k) {
        const double mid = (failed + ok) / 2;
        (feasible_at(mid, g.angle) ? ok : failed) = mid;
      }
      return ok;
    }
    return std::nullopt;
  }

  bool feasible_at(double length, int angle) const {
    const Vec3<double> p0(spec_.start.x, spec_.start.y, spec_.start_z), p5(spec_.goal.x, spec_.goal.y, spec_.goal_z);
    try {
      const auto c = spatial_hermite_with_length(p0, p5, direction(spec_.start.heading, spec_.start_climb_deg),
                                                 direction(spec_.goal.heading, spec_.goal_climb_deg), length, 0,
                                                 free_angle(angle)).curve;
      Tally ignored;
      return std::abs(rounded_length(std::span(&c, 1)) - length) <= kCommonLengthTolerance * length &&
             decide(c, spec_, prisms_, ignored);
    } catch (const std::invalid_argument&) {
      return false;
    }
  }

  UavSpec spec_;
  const PrismSet& prisms_;
  SpatialLengthBound bound_;
  std::vector<Zone> level_zones_;
  std::unique_ptr<ZoneIndex> level_index_;
  std::unique_ptr<UavProblem> level_problem_;
  std::optional<LengthAnchors> anchors_;
  std::unique_ptr<ClimbAndLevel> climb_;
  std::optional<double> least_, hermite_least_, climb_least_;
  mutable Tally tally_;
  mutable std::optional<SpatialPHQuintic<double>> least_violating_;
  mutable std::pair<double, double> hermite_tried_{0, 0};
};

// Separation of two paths at equal arc length, decided: boxes apart, else the certificate.
bool separated(const SpatialPath& a, const SpatialPath& b, double required) {
  if (box_gap(path_box(a), path_box(b)) >= required) return true;
  return certify_spatial_separation(a, b, required, kSeparationDecisionTolerance).certified;
}

struct Choice {
  std::vector<std::size_t> chosen;  // empty: no separated combination found
  std::size_t deconflicted = 0;     // pairs whose first alternatives conflict
};

// One alternative per UAV, every pair certified apart: a depth-first search in UAV order, each
// pair of alternatives tested at most once, within kSeparationTests tests.
Choice choose_separated(const std::vector<std::vector<SpatialPath>>& alternatives, double required) {
  const std::size_t n = alternatives.size();
  std::map<std::tuple<std::size_t, std::size_t, std::size_t, std::size_t>, bool> tested;
  long tests = 0;
  const auto apart = [&](std::size_t i, std::size_t a, std::size_t j, std::size_t b) {
    const auto key = std::make_tuple(i, a, j, b);
    if (const auto it = tested.find(key); it != tested.end()) return it->second;
    ++tests;
    return tested[key] = separated(alternatives[i][a], alternatives[j][b], required);
  };
  Choice choice;
  std::vector<std::size_t> chosen(n);
  const auto assign = [&](auto& self, std::size_t i) -> bool {
    if (i == n) return true;
    for (std::size_t a = 0; a < alternatives[i].size() && tests < kSeparationTests; ++a) {
      bool ok = true;
      for (std::size_t j = 0; j < i && ok; ++j) ok = apart(j, chosen[j], i, a);
      if (!ok) continue;
      chosen[i] = a;
      if (self(self, i + 1)) return true;
    }
    return false;
  };
  if (assign(assign, 0)) choice.chosen = chosen;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (!apart(i, 0, j, 0)) ++choice.deconflicted;
  return choice;
}

struct Attempt {
  double length = 0;
  std::vector<std::vector<SpatialPath>> alternatives;
  std::vector<std::size_t> short_of;  // UAVs with no path of this length
  Choice choice;
  bool ok(double separation) const { return short_of.empty() && (!(separation > 0) || !choice.chosen.empty()); }
  const SpatialPath& path(std::size_t i) const {
    return alternatives[i][choice.chosen.empty() ? 0 : choice.chosen[i]];
  }
};

// Every UAV's paths of one length. With `failures` (the lengths each UAV has been short of so
// far) the UAVs go hardest first and the attempt stops at the first one short of a path: the
// others' paths would be wasted work. Without, every UAV is tried (the reported attempt).
Attempt attempt(const std::vector<std::unique_ptr<SpatialUav>>& uavs, double length, double separation,
                const PlanOptions& options, std::vector<int>* failures = nullptr) {
  Attempt a;
  a.length = length;
  a.alternatives.resize(uavs.size());
  std::vector<std::size_t> order(uavs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  if (failures)
    std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return (*failures)[i] > (*failures)[j]; });
  std::string ids;
  for (std::size_t i : order) {
    a.alternatives[i] = uavs[i]->paths_of_length(length, separation > 0 ? kAlternatives : 1, options.chains);
    if (a.alternatives[i].empty()) {
      a.short_of.push_back(i);
      ids += (ids.empty() ? "" : ", ") + uavs[i]->spec().id;
      if (failures) {
        ++(*failures)[i];
        break;
      }
    }
  }
  if (!a.short_of.empty()) {
    progress(options, "spatial: common length " + std::to_string(length) + ": no feasible path of this length for " + ids);
    return a;
  }
  if (separation > 0) {
    a.choice = choose_separated(a.alternatives, separation);
    if (a.choice.chosen.empty())
      progress(options, "spatial: common length " + std::to_string(length) + ": no combination certified apart");
  }
  return a;
}

// From the least common length up: it, then 3 % longer up to six times, then bisection between
// the last failure and the first success (the planar search, common_length.h). A failure is
// tried again with every UAV, for the report.
Attempt find_common_length(const std::vector<std::unique_ptr<SpatialUav>>& uavs, double least, double separation,
                           const PlanOptions& options) {
  std::vector<int> failures(uavs.size(), 0);
  Attempt last = attempt(uavs, least, separation, options, &failures);
  if (last.ok(separation)) return last;
  double failed = least;
  for (int k = 1; k <= kLengthenings; ++k) {
    Attempt a = attempt(uavs, least * std::pow(kLengthening, k), separation, options, &failures);
    if (!a.ok(separation)) {
      failed = a.length;
      last = std::move(a);
      continue;
    }
    for (int r = 0; r < kRefinements; ++r) {
      Attempt mid = attempt(uavs, (failed + a.length) / 2, separation, options, &failures);
      if (mid.ok(separation)) a = std::move(mid);
      else failed = mid.length;
    }
    return a;
  }
  return last.short_of.empty() ? last : attempt(uavs, last.length, separation, options);
}

std::string degrees(double v) {
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}

// The failed constraints of a spatial entry: curvature and clearance as in the plane, the climb.
std::string spatial_violation(const UavReport& u) {
  std::string out;
  if ((u.curvature && !u.curvature->certified) || (u.clearance && !u.clearance->certified)) out = violation(u);
  if (u.climb && !u.climb->certified)
    out += (out.empty() ? "" : "; ") + std::string("climb: flight-path angle in [") + degrees(u.climb->lower) + ", " +
           degrees(u.climb->upper) + "] deg against the limits [" + degrees(-u.climb->max_descent_deg) + ", " +
           degrees(u.climb->max_climb_deg) + "]";
  return out;
}

bool spatial_certificates_hold(const UavReport& u) {
  return u.curvature && u.curvature->certified && u.climb && u.climb->certified && u.clearance && u.clearance->certified;
}

// The report entry of a spatial path: certificates with 1e-9 enclosures (clearance against
// every prism), end error, the 3D length bound. status/reason are the caller's.
UavReport certify_path(const UavSpec& spec, SpatialPath path, const PrismSet& prisms,
                       const std::vector<std::string>& zone_ids) {
  UavReport u;
  u.id = spec.id;
  const ChainCurvature curvature = certify_spatial_chain_curvature(path, 1 / spec.min_turn_radius);
  const SpatialChainClimb climb = certify_spatial_chain_climb(path, spec.max_descent_deg, spec.max_climb_deg);
  const ClearanceCertificate clearance = certify_spatial_chain_clearance(path, prisms.all(), spec.safety_margin);
  u.curvature = curvature.path;
  u.climb = climb.path;
  u.clearance = clearance;
  if (clearance.nearest_zone >= 0) u.nearest_zone_id = zone_ids[clearance.nearest_zone];
  if (path.size() > 1)
    for (std::size_t k = 0; k < path.size(); ++k) {
      SegmentReport s;
      s.curvature = curvature.segments[k];
      s.climb = climb.segments[k];
      s.clearance = certify_spatial_clearance(path[k], prisms.all(), spec.safety_margin);
      if (s.clearance->nearest_zone >= 0) s.nearest_zone_id = zone_ids[s.clearance->nearest_zone];
      u.segment_certificates.push_back(std::move(s));
    }
  u.end_error = spatial_end_point_error(path.back(), Vec3<double>(spec.goal.x, spec.goal.y, spec.goal_z));
  u.length_bound = spatial_length_bound(spec).length;
  u.spatial_segments = std::move(path);
  return u;
}

// Solved only when every UAV's certificates hold and separation (when required) is certified;
// the exact deviation of each length from the common length.
void finalize_spatial(PlanReport& report) {
  std::string reasons;
  for (UavReport& u : report.uavs) {
    if (u.status == "solved" && !spatial_certificates_hold(u)) {
      u.status = "infeasible";
      u.reason = u.id + ": " + spatial_violation(u);
    }
    if (u.status == "infeasible") reasons += (reasons.empty() ? "" : "; ") + u.reason.value_or(u.id);
  }
  if (!reasons.empty()) report.reason = report.reason ? *report.reason + "; " + reasons : reasons;
  if (!reasons.empty() || (report.separation && !report.separation->certified)) {
    report.status = "infeasible";
    if (!report.reason) report.reason = "separation not certified";
  }
  if (report.status != "solved") {
    report.common_length.reset();
    report.arrival_time.reset();
    return;
  }
  if (!report.common_length) return;
  const Rational common(*report.common_length);
  for (UavReport& u : report.uavs)
    u.common_length_deviation = round_to_nearest(Rational((spatial_chain_length(u.spatial_segments) - common) / common));
}

// The fleet's separation certificate: the pairs decided nearest boxes first until no remaining
// pair's boxes are closer than the least upper bound found (they cannot attain the minimum);
// the pair of least upper bound is the one reported.
void certify_fleet_separation(PlanReport& report, const std::vector<SpatialPath>& paths, double required) {
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < paths.size(); ++i)
    for (std::size_t j = i + 1; j < paths.size(); ++j) pairs.emplace_back(box_gap(path_box(paths[i]), path_box(paths[j])), i, j);
  std::stable_sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); });
  std::optional<SeparationCertificate> tightest;
  bool all = true;
  double lower = INFINITY;
  for (const auto& [gap, i, j] : pairs) {
    if (tightest && gap >= tightest->upper) break;
    const SeparationCertificate c = certify_spatial_separation(paths[i], paths[j], required);
    all = all && c.certified;
    lower = std::min(lower, c.lower);
    if (!tightest || c.upper < tightest->upper) {
      tightest = c;
      report.separation_pair = {report.uavs[i].id, report.uavs[j].id};
    }
  }
  if (!tightest) return;  // a single UAV
  tightest->certified = all;
  tightest->lower = lower;
  report.separation = *tightest;
}

// The single altitude every UAV flies level at, if there is one.
std::optional<double> common_level_altitude(const Scenario& scenario) {
  const double z = scenario.uavs.front().start_z;
  for (const UavSpec& u : scenario.uavs)
    if (!flies_level(u) || u.start_z != z) return std::nullopt;
  return z;
}

// Every UAV level at altitude z: the planar plan among the zones in the fleet's way there,
// lifted. At one altitude 3D distances between UAVs are the planar ones, so the planar
// separation certificate is the 3D one; curvature, climb and clearance (to every prism) are
// certified in 3D.
PlanReport plan_level(const Scenario& scenario, double z, const PrismSet& prisms, const PlanOptions& options) {
  Scenario planar = scenario;
  planar.spatial = false;
  planar.zone_altitudes.clear();
  planar.zones.clear();
  planar.zone_ids.clear();
  double margin = 0;
  for (const UavSpec& u : scenario.uavs) margin = std::max(margin, u.safety_margin);
  for (std::size_t j = 0; j < scenario.zones.size(); ++j)
    if (in_the_way(prisms.all()[j].altitude, z, margin)) {
      planar.zones.push_back(scenario.zones[j]);
      planar.zone_ids.push_back(scenario.zone_ids[j]);
    }
  progress(options, "spatial: every UAV level at z = " + std::to_string(z) + ": the planar plan among " +
                        std::to_string(planar.zones.size()) + " of " + std::to_string(scenario.zones.size()) +
                        " zones, lifted");
  PlanReport report = plan_scenario(planar, options);
  report.stages.clear();
  for (std::size_t i = 0; i < report.uavs.size(); ++i) {
    UavReport& planar_uav = report.uavs[i];
    SpatialPath lifted;
    for (const auto& s : planar_uav.segments) lifted.push_back(SpatialPHQuintic<double>::from_planar(s, z));
    UavReport u = certify_path(scenario.uavs[i], std::move(lifted), prisms, scenario.zone_ids);
    u.status = planar_uav.status;
    u.reason = planar_uav.reason;
    u.c0 = planar_uav.c0;
    u.c5 = planar_uav.c5;
    u.search = planar_uav.search;
    u.speed = planar_uav.speed;
    u.arrival_time = planar_uav.arrival_time;
    planar_uav = std::move(u);
  }
  finalize_spatial(report);
  return report;
}

std::string infeasible_reason(const SpatialUav& uav) {
  const Tally& t = uav.tally();
  const auto [from, to] = uav.hermite_lengths_tried();
  std::ostringstream out;
  out << uav.spec().id << ": no certified spatial path found: "
      << (flies_level(uav.spec()) ? "no planar path at its altitude among the zones in its way, and " : "")
      << "the single spatial PH quintics of 3D length " << from << " to " << to << " (" << kEndSpeeds
      << " end speeds, " << kFreeAngles << " free angles) break the climb bound [-" << uav.spec().max_descent_deg << ", "
      << uav.spec().max_climb_deg << "] deg " << t.climb << " times, the curvature bound 1/" << uav.spec().min_turn_radius
      << " " << t.curvature << " times, the clearance " << uav.spec().safety_margin << " to the zones " << t.clearance
      << " times";
  return out.str();
}

}  // namespace

bool in_the_way(const AltitudeRange& range, double z, double margin) {
  return z > range.floor - margin && z < range.ceiling + margin;
}

PlanReport plan_spatial(const Scenario& scenario, const PlanOptions& options) {
  if (options.mode != PlanMode::optimal)
    throw InputError("--mode", "a spatial scenario is planned in optimal mode only (paper mode is the seed paper's planar pipeline)");
  const PrismSet prisms(scenario);
  if (const auto z = common_level_altitude(scenario)) return plan_level(scenario, *z, prisms, options);

  PlanReport report;
  report.scenario = scenario.name;
  report.mode = to_string(PlanMode::optimal);
  const ArrivalSchedule schedule = ArrivalSchedule::of(scenario);
  std::vector<std::unique_ptr<SpatialUav>> uavs;
  for (std::size_t i = 0; i < scenario.uavs.size(); ++i) {
    uavs.push_back(std::make_unique<SpatialUav>(scenario.uavs[i], scenario, prisms, i, options.chains));
    const SpatialUav& u = *uavs.back();
    progress(options, "spatial: " + u.spec().id + ": 3D length bound " + std::to_string(u.bound().length) +
                          (u.least_length() ? ", shortest certified path " + std::to_string(*u.least_length())
                                            : std::string(", no certified path")) +
                          " (" + u.least_lengths() + ")");
  }
  const auto fail_all = [&](const std::vector<std::size_t>& short_of, const std::string& reason) {
    report.status = "infeasible";
    report.reason = reason;
    for (std::size_t i = 0; i < uavs.size(); ++i) {
      // A UAV with a path shows its shortest; one without, its least violating candidate.
      const bool failed = std::find(short_of.begin(), short_of.end(), i) != short_of.end();
      SpatialPath shown;
      if (!failed) {
        auto own = uavs[i]->paths_of_length(*uavs[i]->least_length(), 1, options.chains);
        if (!own.empty()) shown = std::move(own.front());
      } else if (const auto& c = uavs[i]->least_violating()) {
        shown = {*c};
      }
      if (shown.empty()) continue;  // no curve could be built at all: the reason says so
      UavReport u = certify_path(uavs[i]->spec(), std::move(shown), prisms, scenario.zone_ids);
      u.status = failed ? "infeasible" : "solved";
      if (failed) u.reason = infeasible_reason(*uavs[i]) + "; least violating: " + spatial_violation(u);
      report.uavs.push_back(std::move(u));
    }
    return report;
  };
  if (!schedule.unit_equivalent())
    return fail_all({}, "arrival schedules (speeds, offsets) are planned in 3D only for fleets level at one altitude");

  std::vector<std::size_t> without;
  std::string reasons;
  double least = 0;
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    if (uavs[i]->least_length()) least = std::max(least, *uavs[i]->least_length());
    else {
      without.push_back(i);
      reasons += (reasons.empty() ? "" : "; ") + infeasible_reason(*uavs[i]);
    }
  }
  if (!without.empty()) return fail_all(without, reasons);
  progress(options, "spatial: least common length " + std::to_string(least));

  const Attempt best = find_common_length(uavs, least, scenario.separation, options);
  std::vector<SpatialPath> flown;
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    const bool served = !best.alternatives[i].empty();
    const SpatialPath path = served ? best.path(i) : SpatialPath{};
    if (!served) {
      // What it flies at its own least length: the shortest it can do, certified, but not the common length.
      auto own = uavs[i]->paths_of_length(*uavs[i]->least_length(), 1, options.chains);
      UavReport u = own.empty() ? UavReport{} : certify_path(uavs[i]->spec(), own.front(), prisms, scenario.zone_ids);
      u.id = uavs[i]->spec().id;
      u.status = "infeasible";
      u.reason = u.id + ": no certified spatial path of the common length " + std::to_string(best.length) +
                 " found (equal-length constraint; its own shortest is " + std::to_string(*uavs[i]->least_length()) + ")";
      report.uavs.push_back(std::move(u));
      continue;
    }
    flown.push_back(path);
    UavReport u = certify_path(uavs[i]->spec(), path, prisms, scenario.zone_ids);
    u.status = "solved";
    report.uavs.push_back(std::move(u));
  }
  if (best.short_of.empty()) {
    if (scenario.separation > 0) {
      certify_fleet_separation(report, flown, scenario.separation);
      report.deconflicted_pairs = static_cast<int>(best.choice.deconflicted);
    }
    if (best.ok(scenario.separation)) {
      report.status = "solved";
      report.common_length = best.length;
    } else {
      report.status = "infeasible";
      report.reason = "separation " + std::to_string(scenario.separation) +
                      " not certified at any tried common length (up to " + std::to_string(best.length) + ")";
      if (report.separation_pair)
        *report.reason = report.separation_pair->first + "/" + report.separation_pair->second + ": " + *report.reason;
    }
  } else {
    report.status = "infeasible";
  }
  finalize_spatial(report);
  return report;
}

}  // namespace phplan
