#include "climb_path.h"

#include "dubins.h"
#include "measures.h"
#include "plan.h"
#include "route_search.h"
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
// Route poses as the planar chains take them (uav_problem.cpp): a wrap round one zone, corners
// closer than kWrapSpacing turn radii turning at most kWrapTurn in all, is one pose.
constexpr double kWrapSpacing = 2, kWrapTurn = std::numbers::pi / 3;
// A lead into a climb off the end heading: its chord in turn radii along the chord, and the
// climb's headings off the chord (radians): along it, then either side (a longer way round).
constexpr double kLeadReach = 3;
constexpr double kLeadTurns[] = {0, 0.35, -0.35};
constexpr std::size_t kLeadVariants = std::size(kLeadTurns) * 2;  // each turn forwards and backwards
constexpr std::size_t kLeadAnchors = 1;

double rounded_length(std::span<const SpatialPHQuintic<double>> path) { return round_to_nearest(spatial_chain_length(path)); }

// The Dubins words that exist between two poses at radius r, shortest skeleton first.
std::vector<DubinsWord> words_by_length(const Pose& from, const Pose& to, double r) {
  std::vector<std::pair<double, DubinsWord>> found;
  for (DubinsWord word : kDubinsWords)
    if (const auto path = dubins_path(from, to, r, word)) found.emplace_back(path->length(), word);
  std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<DubinsWord> out;
  for (const auto& f : found) out.push_back(f.second);
  return out;
}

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
  // A level lead at the start's altitude into the climb, straight at its end (empty: the climb
  // starts at the start).
  SpatialPath lead;
  SpatialPath climb;
  double climb_length = 0;  // of the lead and the climb
  std::vector<Zone> zones;
  std::unique_ptr<ZoneIndex> index;
  std::unique_ptr<UavProblem> level;  // from the climb's end to the goal, at the goal's altitude
  std::vector<ChainCandidate> anchors;  // feasible level chains, shortest first

  double kappa_max() const { return 1 / spec.min_turn_radius; }

  // uav_problem.cpp's refinement objective with its clearance estimate, on the leg `leg`.
  double excess(const UavProblem& leg, const PHQuintic<double>& segment) const {
    const double rho = spec.min_turn_radius;
    const double bending = std::max(0.0, max_abs_curvature_estimate(segment) * rho - (1 - kRefineMargin));
    const double wanted = spec.safety_margin + kRefineMargin * rho;
    return bending + std::max(0.0, wanted - leg.clearance_estimate(segment)) / rho;
  }
  double excess(const PHQuintic<double>& segment) const { return excess(*level, segment); }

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
  // The detour's knots: start, the via pose pushed out by h to `side`, goal; its chain refined
  // towards `target`.
  std::optional<std::vector<Knot>> detour_knots(double side, double h) const {
    const Pose poses[] = {level->spec().start, via(side, h), level->spec().goal};
    return route_knots(poses, kSkeletonInflation * spec.min_turn_radius);
  }
  std::optional<ChainCandidate> detour_chain(double side, double h, double target) const {
    auto knots = detour_knots(side, h);
    if (!knots) return std::nullopt;
    return refined(*level, std::move(*knots), target);
  }

  // The chain of leg `leg` through `knots` with the start curvature pinned at 0 (G2 with a
  // climb's level, straight end), refined towards `target` or, without one, to the shortest at
  // zero excess.
  std::optional<ChainCandidate> refined(const UavProblem& leg, std::vector<Knot> knots, std::optional<double> target) const {
    knots.front().kappa = 0;
    auto chain = fit_chain(std::move(knots), kappa_max());
    if (!chain) return std::nullopt;
    const SegmentExcess e = [this, &leg](const PHQuintic<double>& seg) { return excess(leg, seg); };
    return refine_chain(*chain, kappa_max(), spec.min_turn_radius, e, target, {.fits = kRefineFits, .pin_start_curvature = true});
  }
  bool within_bounds(const UavProblem& leg, const ChainCandidate& chain) const {
    double total = 0;
    for (const auto& seg : chain.segments) total += excess(leg, seg);
    return total == 0;
  }

  // A level chain through `knots` as an anchor: refined to the shortest at zero excess, and the
  // whole path (lead, climb and chain) accepted with its joints; else nullopt.
  std::optional<ChainCandidate> anchor(std::vector<Knot> knots, const ClimbAndLevel::Accepts& accepts) const {
    auto chain = refined(*level, std::move(knots), std::nullopt);
    if (!chain || !within_bounds(*level, *chain)) return std::nullopt;
    const SpatialPath path = assemble(*chain);
    if (!joints_hold(path, kappa_max()) || !accepts(path)) return std::nullopt;
    return chain;
  }

  SpatialPath assemble(const ChainCandidate& level_chain) const {
    SpatialPath path = lead;
    path.insert(path.end(), climb.begin(), climb.end());
    for (const auto& s : level_chain.segments) path.push_back(SpatialPHQuintic<double>::from_planar(s, spec.goal_z));
    if (backwards) path = reversed(path);
    // A reversed path starts at the real start only to rounding: pinned there exactly.
    path.front() = SpatialPHQuintic<double>(exact_start, path.front().preimage()[0], path.front().preimage()[1],
                                            path.front().preimage()[2]);
    return path;
  }
};

// The variant flown forwards (climb near the start) or backwards (near the goal); with
// `lead_turn`, a level lead of kLeadReach turn radii along the chord first, into a climb
// heading `lead_turn` off the chord (else the climb starts at the start, along its heading).
// At most `anchors` level chains are kept. nullptr when no climb or no lead is accepted.
std::unique_ptr<ClimbAndLevel::Variant> ClimbAndLevel::build(bool backwards, std::optional<double> lead_turn,
                                                            std::size_t anchors) const {
  auto v = std::make_unique<Variant>();
  v->backwards = backwards;
  v->spec = spec_;
  v->exact_start = {spec_.start.x, spec_.start.y, spec_.start_z};
  if (backwards) {
    v->spec.start = {spec_.goal.x, spec_.goal.y, spec_.goal.heading + std::numbers::pi};
    v->spec.goal = {spec_.start.x, spec_.start.y, spec_.start.heading + std::numbers::pi};
    v->spec.start_z = spec_.goal_z, v->spec.goal_z = spec_.start_z;
    std::swap(v->spec.max_climb_deg, v->spec.max_descent_deg);
  }
  const UavSpec& s = v->spec;
  const double rho = s.min_turn_radius;
  Pose climb_start = s.start;
  if (lead_turn) {
    // The lead is planned backwards from the climb's start, its start curvature pinned at 0:
    // the first Dubins skeleton, shortest first, refined to zero excess; then flown forwards.
    const double chord_heading = std::atan2(s.goal.y - s.start.y, s.goal.x - s.start.x);
    climb_start = {s.start.x + kLeadReach * rho * std::cos(chord_heading), s.start.y + kLeadReach * rho * std::sin(chord_heading),
                   chord_heading + *lead_turn};
    UavSpec back = s;
    back.start = {climb_start.x, climb_start.y, climb_start.heading + std::numbers::pi};
    back.goal = {s.start.x, s.start.y, s.start.heading + std::numbers::pi};
    back.goal_z = s.start_z;
    const std::vector<Zone> zones = zones_at_(s.start_z);
    const ZoneIndex index(zones);
    std::unique_ptr<UavProblem> leg;
    try {
      leg = std::make_unique<UavProblem>(back, index, "lead leg");
    } catch (const std::exception&) {
      return nullptr;  // the climb would start in a zone's way
    }
    std::optional<ChainCandidate> lead_chain;
    for (DubinsWord word : words_by_length(back.start, back.goal, kSkeletonInflation * rho)) {
      if (auto knots = skeleton_knots(back.start, back.goal, kSkeletonInflation * rho, word))
        if (auto chain = v->refined(*leg, std::move(*knots), std::nullopt); chain && v->within_bounds(*leg, *chain))
          lead_chain = std::move(chain);
      if (lead_chain) break;
    }
    if (!lead_chain) return nullptr;
    SpatialPath lifted;
    for (const auto& seg : lead_chain->segments) lifted.push_back(SpatialPHQuintic<double>::from_planar(seg, s.start_z));
    v->lead = reversed(lifted);
  }
  const double rise = s.goal_z - s.start_z;
  const double limit = (rise > 0 ? s.max_climb_deg : s.max_descent_deg) * kDegree;
  for (double f : kClimbSlopes) {
    auto climb = vertical_climb({climb_start.x, climb_start.y, s.start_z}, climb_start.heading, rise, std::tan(f * limit),
                                v->kappa_max());
    if (!climb || !joints_hold(*climb, v->kappa_max()) || !accepts_(backwards ? reversed(*climb) : *climb)) continue;
    v->climb = std::move(*climb);
    break;
  }
  if (v->climb.empty()) return nullptr;
  SpatialPath fixed = v->lead;
  fixed.insert(fixed.end(), v->climb.begin(), v->climb.end());
  v->climb_length = rounded_length(fixed);
  const Vec3<double> top = v->climb.back().end();
  UavSpec level = s;
  level.start = {top.x, top.y, climb_start.heading};
  v->zones = zones_at_(s.goal_z);
  v->index = std::make_unique<ZoneIndex>(v->zones);
  try {
    v->level = std::make_unique<UavProblem>(level, *v->index, "level leg");
  } catch (const std::exception&) {
    return nullptr;  // the climb ends in a zone's way at that altitude
  }
  // The Dubins skeletons, shortest first, until `anchors` chains are accepted.
  for (DubinsWord word : words_by_length(level.start, level.goal, kSkeletonInflation * rho)) {
    if (v->anchors.size() >= anchors) break;
    if (auto knots = skeleton_knots(level.start, level.goal, kSkeletonInflation * rho, word))
      if (auto chain = v->anchor(std::move(*knots), accepts_)) v->anchors.push_back(std::move(*chain));
  }
  // No skeleton of the six words clears the zones in the way: the planar planner's routes
  // around them (one class each, their wraps round a zone merged), then detours either side.
  // Not for a lead variant: a fallback already, it stays cheap.
  if (lead_turn) return v;
  if (v->anchors.empty())
    for (const Route& r : v->level->routes_around_zones().routes) {
      std::vector<Pose> poses{level.start};
      for (const Pose& p : via_poses(r, {level.start.x, level.start.y}, {level.goal.x, level.goal.y}, kWrapSpacing * rho, kWrapTurn))
        poses.push_back(p);
      poses.push_back(level.goal);
      if (auto knots = route_knots(poses, kSkeletonInflation * rho))
        if (auto chain = v->anchor(std::move(*knots), accepts_)) v->anchors.push_back(std::move(*chain));
    }
  for (double side : {1.0, -1.0})
    for (double reach : kDetourReaches) {
      if (!v->anchors.empty()) break;
      if (auto knots = v->detour_knots(side, reach * v->chord()))
        if (auto chain = v->anchor(std::move(*knots), accepts_)) v->anchors.push_back(std::move(*chain));
    }
  std::stable_sort(v->anchors.begin(), v->anchors.end(),
                   [](const ChainCandidate& a, const ChainCandidate& b) { return a.length < b.length; });
  if (v->anchors.size() > anchors) v->anchors.resize(anchors);
  return v;  // with no anchor, it still stretches by detours
}

ClimbAndLevel::ClimbAndLevel(const UavSpec& spec, ZonesAt zones_at, Accepts accepts)
    : spec_(spec), zones_at_(std::move(zones_at)), accepts_(std::move(accepts)) {
  for (bool backwards : {false, true})
    if (auto v = build(backwards, std::nullopt, kAnchors)) variants_.push_back(std::move(v));
}

const ClimbAndLevel::Variant* ClimbAndLevel::lead_variant(std::size_t k) const {
  while (lead_variants_.size() <= k && lead_variants_.size() < kLeadVariants) {
    const std::size_t next = lead_variants_.size();
    lead_variants_.push_back(build(next % 2 == 1, kLeadTurns[next / 2], kLeadAnchors));
  }
  return k < lead_variants_.size() ? lead_variants_[k].get() : nullptr;
}

ClimbAndLevel::~ClimbAndLevel() = default;

std::optional<double> ClimbAndLevel::least_length(double good_enough) const {
  std::optional<double> least;
  const auto take = [&](const Variant* v) {
    if (!v || v->anchors.empty()) return;
    const double l = rounded_length(v->assemble(v->anchors.front()));
    if (!least || l < *least) least = l;
  };
  for (const auto& v : variants_) take(v.get());
  // The lead variants (each costs a few refinements) until one is good enough.
  for (std::size_t k = 0; k < kLeadVariants && !(least && *least <= good_enough); ++k) take(lead_variant(k));
  return least;
}

std::vector<SpatialPath> ClimbAndLevel::paths_of_length(double length, int count, bool with_leads) const {
  std::vector<SpatialPath> out;
  const auto serve = [&](const Variant& v) {
    const SegmentExcess excess = [&v](const PHQuintic<double>& seg) { return v.excess(seg); };
    const double target = length - v.climb_length, rho = v.spec.min_turn_radius;
    const auto take = [&](const ChainCandidate& from) {
      const auto chain = solve_chain_length(from, target, kCommonLengthTolerance / 4, v.kappa_max(), rho, excess, true);
      if (!chain) return;
      SpatialPath path = v.assemble(*chain);
      if (std::abs(rounded_length(path) - length) <= kCommonLengthTolerance * length && joints_hold(path, v.kappa_max()) &&
          accepts_(path))
        out.push_back(std::move(path));
    };
    for (const ChainCandidate& anchor : v.anchors) {
      if (static_cast<int>(out.size()) >= count) return;
      if (target >= anchor.length * (1 - kCommonLengthTolerance)) take(anchor);
    }
    // Further: a detour through a via pose pushed out sideways from the middle of the level leg
    // (uav_problem.cpp's primitive), its offset bisected until the skeleton has the length.
    for (double side : {1.0, -1.0})
      for (double aim : kViaAims) {
        if (static_cast<int>(out.size()) >= count) return;
        const std::size_t before = out.size();
        const auto h = v.detour_offset(side, aim * target);
        if (!h) continue;
        if (auto chain = v.detour_chain(side, *h, target)) take(*chain);
        if (out.size() > before) break;  // one path per side
      }
  };
  for (const auto& v : variants_) serve(*v);
  if (with_leads && out.empty())
    for (std::size_t k = 0; k < kLeadVariants && static_cast<int>(out.size()) < count; ++k)
      if (const Variant* v = lead_variant(k)) serve(*v);
  return out;
}

}  // namespace phplan
