#include "climb_path.h"

#include "dubins.h"
#include "measures.h"
#include "plan.h"
#include "spatial_chain.h"
#include "zone_index.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace phplan {
namespace {

constexpr double kDegree = std::numbers::pi / 180;
// The climb's peak curvature as a fraction of kappa_max, and its slopes as fractions of the
// flight-path angle limit, steepest (shortest) first.
constexpr double kClimbBending = 0.7;
constexpr double kClimbSlopes[] = {0.8, 0.6, 0.4};
// The level chain's skeletons (as uav_problem.cpp's: Dubins words of a slightly larger radius),
// the refinement's margin below the bounds and its budget per skeleton, and the shortest
// chains kept per variant to stretch from.
constexpr double kSkeletonInflation = 1.05;
constexpr double kRefineMargin = 1e-3;
constexpr long kRefineFits = 400;
constexpr std::size_t kAnchors = 3;
constexpr int kViaBisections = 30;
// The via pose's skeleton is aimed at these fractions of the target in turn: the refined chain
// comes out a little longer than its skeleton, and stretching it shorter is what can fail.
constexpr double kViaAims[] = {1, 0.995, 0.99, 0.98};
// A leg whose Dubins skeletons all cross a zone in its way starts from detours pushed out by
// these fractions of its chord instead.
constexpr double kDetourReaches[] = {0.25, 0.5};

double rounded_length(std::span<const SpatialPHQuintic<double>> path) { return round_to_nearest(spatial_chain_length(path)); }

bool joints_hold(const SpatialPath& path, double kappa_max) {
  const auto joints = check_spatial_joints(path, kappa_max);
  return std::all_of(joints.begin(), joints.end(), [](const JointCheck& j) { return j.ok(); });
}

}  // namespace

SpatialPHQuintic<double> in_vertical_plane(const PHQuintic<double>& c, const Vec3<double>& origin, double heading) {
  const double ch = std::cos(heading / 2), sh = std::sin(heading / 2);
  const auto place = [&](const Complex<double>& w) {
    return Quaternion<double>(ch * w.re, sh * w.im, -ch * w.im, sh * w.re);
  };
  const auto& w = c.preimage();
  const Vec3<double> start(origin.x + c.start().re * std::cos(heading), origin.y + c.start().re * std::sin(heading),
                           origin.z + c.start().im);
  return SpatialPHQuintic<double>(start, place(w[0]), place(w[1]), place(w[2]));
}

std::optional<SpatialPath> vertical_climb(const Vec3<double>& from, double heading, double rise, double max_slope,
                                          double kappa_max) {
  if (!(rise != 0 && max_slope > 0 && kappa_max > 0)) return std::nullopt;
  // A small rise takes a gentler slope, so that the straight middle is as long as the transitions.
  const double slope = std::min(max_slope, std::sqrt(kClimbBending * std::abs(rise) * kappa_max / std::numbers::pi));
  // Reference profile: z' = m g(x), g rising as (1 - cos(pi x / a)) / 2 over a, 1, then falling
  // symmetrically; peak z'' = |m| pi / (2 a) = kClimbBending kappa_max. Rise m (D - a).
  const double m = std::copysign(slope, rise);
  const double a = slope * std::numbers::pi / (2 * kClimbBending * kappa_max);
  const double run = rise / m + a;
  const double z_quarter = m * a * (0.25 - 0.5 / std::numbers::pi);
  const double kappa = m * std::numbers::pi / (2 * a) / std::pow(1 + m * m / 4, 1.5);
  const double theta = std::atan(m / 2);
  std::vector<Knot> knots{{Pose{0, 0, 0}, 0},
                          {Pose{a / 2, z_quarter, theta}, kappa},
                          {Pose{run - a / 2, rise - z_quarter, theta}, -kappa},
                          {Pose{run, rise, 0}, 0}};
  const auto chain = fit_chain(std::move(knots), kappa_max);
  if (!chain || chain->knots.back().kappa != 0) return std::nullopt;  // the end must stay level and straight
  SpatialPath out;
  for (const auto& s : chain->segments) out.push_back(in_vertical_plane(s, from, heading));
  return out;
}

SpatialPath reversed(std::span<const SpatialPHQuintic<double>> path) {
  const Quaternion<double> j(0, 0, 1, 0);
  SpatialPath out;
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    const auto& a = it->preimage();
    out.emplace_back(it->end(), a[2] * j, a[1] * j, a[0] * j);
  }
  return out;
}

// One way to fly it: climb from `spec`'s start along its heading, then level to its goal; the
// backward variant plans so for the reversed UAV and flies the result backwards.
struct ClimbAndLevel::Variant {
  bool backwards = false;
  UavSpec spec;  // as planned (reversed when backwards)
  Vec3<double> exact_start;  // the real UAV's start (a reversed path ends there only to rounding)
  SpatialPath climb;
  double climb_length = 0;
  std::vector<Zone> zones;
  std::unique_ptr<ZoneIndex> index;
  std::unique_ptr<UavProblem> level;  // from the climb's end to the goal, at the goal's altitude
  std::vector<ChainCandidate> anchors;  // feasible level chains, shortest first

  double kappa_max() const { return 1 / spec.min_turn_radius; }

  // uav_problem.cpp's refinement objective with its clearance estimate.
  double excess(const PHQuintic<double>& segment) const {
    const double rho = spec.min_turn_radius;
    const double bending = std::max(0.0, max_abs_curvature_estimate(segment) * rho - (1 - kRefineMargin));
    const double wanted = spec.safety_margin + kRefineMargin * rho;
    return bending + std::max(0.0, wanted - level->clearance_estimate(segment)) / rho;
  }

  // The level leg's via pose pushed out by h to `side` (+1: left) from the middle of its chord.
  Pose via(double side, double h) const {
    const Pose from = level->spec().start, to = level->spec().goal;
    const double dx = to.x - from.x, dy = to.y - from.y, chord = std::hypot(dx, dy);
    return Pose{from.x + dx / 2 - side * h * dy / chord, from.y + dy / 2 + side * h * dx / chord, std::atan2(dy, dx)};
  }
  double chord() const {
    const Pose from = level->spec().start, to = level->spec().goal;
    return std::hypot(to.x - from.x, to.y - from.y);
  }
  double skeleton_length(double side, double h) const {
    const double radius = kSkeletonInflation * spec.min_turn_radius;
    const Pose v = via(side, h);
    return dubins_shortest_path(level->spec().start, v, radius).length() + dubins_shortest_path(v, level->spec().goal, radius).length();
  }
  // The offset whose skeleton has length `aim` (bisected), nullopt for a closed leg or none found.
  std::optional<double> detour_offset(double side, double aim) const {
    if (!(chord() > 0)) return std::nullopt;
    double lo = 0, hi = chord() / 4;
    for (int k = 0; k < 20 && skeleton_length(side, hi) < aim; ++k) hi *= 2;
    if (skeleton_length(side, hi) < aim) return std::nullopt;
    for (int k = 0; k < kViaBisections; ++k) ((skeleton_length(side, (lo + hi) / 2) < aim) ? lo : hi) = (lo + hi) / 2;
    return hi;
  }
  // The detour's chain (start curvature pinned at 0), refined towards `target` or, without one,
  // to the shortest at zero excess.
  std::optional<ChainCandidate> detour_chain(double side, double h, std::optional<double> target) const {
    const Pose poses[] = {level->spec().start, via(side, h), level->spec().goal};
    auto knots = route_knots(poses, kSkeletonInflation * spec.min_turn_radius);
    if (!knots) return std::nullopt;
    knots->front().kappa = 0;
    auto chain = fit_chain(std::move(*knots), kappa_max());
    if (!chain) return std::nullopt;
    const SegmentExcess e = [this](const PHQuintic<double>& seg) { return excess(seg); };
    return refine_chain(*chain, kappa_max(), spec.min_turn_radius, e, target, {.fits = kRefineFits, .pin_start_curvature = true});
  }

  SpatialPath assemble(const ChainCandidate& level_chain) const {
    SpatialPath path = climb;
    for (const auto& s : level_chain.segments) path.push_back(SpatialPHQuintic<double>::from_planar(s, spec.goal_z));
    if (!backwards) return path;
    path = reversed(path);
    path.front() = SpatialPHQuintic<double>(exact_start, path.front().preimage()[0], path.front().preimage()[1],
                                            path.front().preimage()[2]);
    return path;
  }
};

ClimbAndLevel::ClimbAndLevel(const UavSpec& spec, const ZonesAt& zones_at, Accepts accepts) : accepts_(std::move(accepts)) {
  for (bool backwards : {false, true}) {
    auto v = std::make_unique<Variant>();
    v->backwards = backwards;
    v->spec = spec;
    v->exact_start = {spec.start.x, spec.start.y, spec.start_z};
    if (backwards) {
      v->spec.start = {spec.goal.x, spec.goal.y, spec.goal.heading + std::numbers::pi};
      v->spec.goal = {spec.start.x, spec.start.y, spec.start.heading + std::numbers::pi};
      v->spec.start_z = spec.goal_z, v->spec.goal_z = spec.start_z;
      std::swap(v->spec.max_climb_deg, v->spec.max_descent_deg);
    }
    const UavSpec& s = v->spec;
    const double rise = s.goal_z - s.start_z;
    const double limit = (rise > 0 ? s.max_climb_deg : s.max_descent_deg) * kDegree;
    for (double f : kClimbSlopes) {
      auto climb = vertical_climb({s.start.x, s.start.y, s.start_z}, s.start.heading, rise, std::tan(f * limit), v->kappa_max());
      if (!climb || !joints_hold(*climb, v->kappa_max()) || !accepts_(backwards ? reversed(*climb) : *climb)) continue;
      v->climb = std::move(*climb);
      break;
    }
    if (v->climb.empty()) continue;
    v->climb_length = rounded_length(v->climb);
    const Vec3<double> top = v->climb.back().end();
    UavSpec level = s;
    level.start = {top.x, top.y, s.start.heading};
    v->zones = zones_at(s.goal_z);
    v->index = std::make_unique<ZoneIndex>(v->zones);
    try {
      v->level = std::make_unique<UavProblem>(level, *v->index, "level leg");
    } catch (const std::exception&) {
      continue;  // the climb ends in a zone's way at that altitude
    }
    const SegmentExcess excess = [&v = *v](const PHQuintic<double>& seg) { return v.excess(seg); };
    const double rho = s.min_turn_radius;
    for (DubinsWord word : kDubinsWords) {
      auto knots = skeleton_knots(level.start, level.goal, kSkeletonInflation * rho, word);
      if (!knots) continue;
      knots->front().kappa = 0;  // G2 with the climb's level, straight end
      auto chain = fit_chain(std::move(*knots), v->kappa_max());
      if (!chain) continue;
      *chain = refine_chain(*chain, v->kappa_max(), rho, excess, std::nullopt,
                            {.fits = kRefineFits, .pin_start_curvature = true});
      double total = 0;
      for (const auto& seg : chain->segments) total += excess(seg);
      if (total > 0) continue;
      const SpatialPath path = v->assemble(*chain);
      if (!joints_hold(path, v->kappa_max()) || !accepts_(path)) continue;
      v->anchors.push_back(std::move(*chain));
    }
    // No skeleton of the six words clears the zones in the way: detours around them, either side.
    for (double side : {1.0, -1.0})
      for (double reach : kDetourReaches) {
        if (!v->anchors.empty()) break;
        auto chain = v->detour_chain(side, reach * v->chord(), std::nullopt);
        if (!chain) continue;
        double total = 0;
        for (const auto& seg : chain->segments) total += excess(seg);
        if (total > 0) continue;
        const SpatialPath path = v->assemble(*chain);
        if (joints_hold(path, v->kappa_max()) && accepts_(path)) v->anchors.push_back(std::move(*chain));
      }
    std::stable_sort(v->anchors.begin(), v->anchors.end(),
                     [](const ChainCandidate& a, const ChainCandidate& b) { return a.length < b.length; });
    if (v->anchors.size() > kAnchors) v->anchors.resize(kAnchors);
    variants_.push_back(std::move(v));  // with no anchor, it still stretches by detours
  }
}

ClimbAndLevel::~ClimbAndLevel() = default;

std::optional<double> ClimbAndLevel::least_length() const {
  std::optional<double> least;
  for (const auto& v : variants_) {
    if (v->anchors.empty()) continue;
    const SpatialPath path = v->assemble(v->anchors.front());
    const double l = rounded_length(path);
    if (!least || l < *least) least = l;
  }
  return least;
}

std::vector<SpatialPath> ClimbAndLevel::paths_of_length(double length, int count) const {
  std::vector<SpatialPath> out;
  for (const auto& v : variants_) {
    const SegmentExcess excess = [&v = *v](const PHQuintic<double>& seg) { return v.excess(seg); };
    const double target = length - v->climb_length, rho = v->spec.min_turn_radius;
    const auto take = [&](const ChainCandidate& from) {
      const auto chain = solve_chain_length(from, target, kCommonLengthTolerance / 4, v->kappa_max(), rho, excess, true);
      if (!chain) return;
      SpatialPath path = v->assemble(*chain);
      if (std::abs(rounded_length(path) - length) <= kCommonLengthTolerance * length && joints_hold(path, v->kappa_max()) &&
          accepts_(path))
        out.push_back(std::move(path));
    };
    for (const ChainCandidate& anchor : v->anchors) {
      if (static_cast<int>(out.size()) >= count) return out;
      if (target >= anchor.length * (1 - kCommonLengthTolerance)) take(anchor);
    }
    // Further: a detour through a via pose pushed out sideways from the middle of the level leg
    // (uav_problem.cpp's primitive), its offset bisected until the skeleton has the length.
    for (double side : {1.0, -1.0})
      for (double aim : kViaAims) {
        if (static_cast<int>(out.size()) >= count) return out;
        const std::size_t before = out.size();
        const auto h = v->detour_offset(side, aim * target);
        if (!h) continue;
        if (auto chain = v->detour_chain(side, *h, target)) take(*chain);
        if (out.size() > before) break;  // one path per side
      }
  }
  return out;
}

}  // namespace phplan
