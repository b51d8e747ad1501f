#include "uav_problem.h"

#include "dubins.h"
#include "hermite.h"
#include "measures.h"
#include "ph_chain.h"
#include "plan.h"
#include "route_search.h"
#include "secant.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace phplan {

UavProblem::UavProblem(const UavSpec& spec, const ZoneIndex& zones, std::string json_path)
    : spec_(spec), zones_(zones), json_path_(std::move(json_path)) {
  const double chord = std::hypot(spec.goal.x - spec.start.x, spec.goal.y - spec.start.y);
  scale_ = chord > 0 ? chord : 4 * spec.min_turn_radius;
}

namespace {

// Samples of the max |kappa| estimate and of the clearance in a chain's refinement.
constexpr int kChainKappaSamples = 64, kChainClearanceSamples = 48, kChainClearanceMaxSamples = 4096;
constexpr double kChainClearanceSpacing = 0.1;
constexpr int kChainClearanceRun = 16;
// A via route keeps this many turn radii beyond the safety margin from the zones (the chain
// cuts the route's corners).
constexpr double kRouteRoom = 0.1;
// The refinement's margin below the bounds (relative; the clearance's in turn radii).
constexpr double kRefineMargin = 1e-3;
// Routes tried per UAV (distinct classes around the zones), how far beyond the chord's box
// zones are considered (in turn radii, beyond the chord), and how much longer than the best
// chain a route may be to be tried.
constexpr int kRoutes = 4;
constexpr double kRouteReach = 4, kRouteCut = 1.05;
// The skeletons' tightest turn radius, in turn radii.
constexpr double kSkeletonInflation = 1.05;
// A route's corners closer than this many turn radii to the next, turning at most kWrapTurn in
// all, wrap round one zone: one via pose (route_search.h, via_poses).
constexpr double kWrapSpacing = 2, kWrapTurn = std::numbers::pi / 3;
// Via poses move along their normals by at most kViaReach turn radii towards a clearance of
// d_s + kViaRoom turn radii (centre_via_poses).
constexpr double kViaReach = 0.5, kViaRoom = 0.2;
// Skeletons a quick chain search tries (direct ones only), and the chains its refinements fit
// at most.
constexpr std::size_t kQuickSkeletons = 2;
constexpr long kQuickRefineFits = 400;
// A chain this close to the Dubins bound ends the search over skeletons.
constexpr double kGoodChain = 1.1;
// Detours for a chain of a given length: the skeleton's radius in turn radii, and how much
// shorter than the target the skeleton is made (the chain then grows to the target).
constexpr double kDetourInflation = 1.05, kDetourShortfall = 0.02;
// The detour skeletons' radii, roomiest first: with length to spend, wide turns are fitted by
// quintics within the curvature bound at once, where the tight skeleton's arcs are overshot
// (a long straight stretched 1.1-1.25x failed on 1.05 rho alone); 1.05 rho where there is no room.
constexpr double kDetourRadii[] = {3, kDetourInflation};
// Where on the path a detour's via pose is pushed out from (fractions of its length).
constexpr double kDetourAt[] = {0.5, 1.0 / 3, 2.0 / 3};
// Wider turns: the skeleton's radius doubled at most this many times to pass the target.
constexpr int kWidenings = 8;
// The radius's steps when bracketing the chain's length on a wider skeleton.
constexpr double kWidening = 1.02;
constexpr int kWideningSteps = 20;

// Each via pose (not the ends) moved along its normal, within `reach`, to where the clearance
// estimate is largest, capped at `enough` (the smallest such move): a route hugs a zone at
// its search clearance, and in a gap as narrow as the margin allows a chain through that
// corner has no room to bend; the gap's middle gives it room. The walk goes out from the
// corner each way only while the clearance does not fall below the corner's (it stays in the
// corner's free region).
void centre_via_poses(std::vector<Pose>& poses, const ZoneIndex& zones, double reach, double enough) {
  constexpr int kSteps = 16;
  for (std::size_t k = 1; k + 1 < poses.size(); ++k) {
    Pose& pose = poses[k];
    const Complex<double> at{pose.x, pose.y}, normal{-std::sin(pose.heading), std::cos(pose.heading)};
    const std::vector<int> near =
        zones.near({pose.x - reach, pose.y - reach, pose.x + reach, pose.y + reach}, enough);
    const auto clearance = [&](double offset) {
      double least = enough;
      for (int z : near) least = std::min(least, signed_distance_estimate(at + offset * normal, zones.zones()[z]));
      return least;
    };
    const double here = clearance(0);
    double best = here, best_offset = 0;
    bool open[2] = {true, true};  // each side's walk, until the clearance falls below the corner's
    for (int i = 1; i <= kSteps && best < enough; ++i)
      for (int side = 0; side < 2; ++side) {
        if (!open[side]) continue;
        const double offset = (side == 0 ? 1 : -1) * reach * i / kSteps, c = clearance(offset);
        if (c < here) open[side] = false;
        else if (c > best) best = c, best_offset = offset;
      }
    pose.x += best_offset * normal.re;
    pose.y += best_offset * normal.im;
  }
}

// The start, the route's corners as via poses, the goal; merge_spacing, merge_turn: as
// via_poses (0: a pose at every corner).
std::vector<Pose> route_poses(const Route& route, const Pose& from, const Pose& to, double merge_spacing = 0,
                              double merge_turn = 0) {
  std::vector<Pose> poses{from};
  for (const Pose& via : via_poses(route, {from.x, from.y}, {to.x, to.y}, merge_spacing, merge_turn)) poses.push_back(via);
  poses.push_back(to);
  return poses;
}

double total_chain_excess(const ChainCandidate& chain, const SegmentExcess& excess) {
  double e = 0;
  for (const auto& s : chain.segments) e += excess(s);
  return e;
}

std::optional<Candidate> candidate(double c0, double c5, int branch, const PHQuintic<double>& curve) {
  Candidate c{c0, c5, branch, curve, round_to_nearest(curve.convert<Rational>().arc_length()), nullptr};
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

bool UavProblem::curvature_holds(const Candidate& c) const {
  for (const JointCheck& j : check_joints(c.segments(), kappa_max()))
    if (!j.ok()) return false;
  for (const auto& segment : c.segments())
    if (!decide_curvature(segment, kappa_max()).holds) return false;
  return true;
}

bool UavProblem::clearance_holds(const Candidate& c) const {
  for (const auto& segment : c.segments())
    if (!phplan::clearance_holds(segment, zones_, spec_.safety_margin)) return false;
  return true;
}

double UavProblem::clearance_estimate(const Candidate& c) const {
  double least = INFINITY;
  for (const auto& segment : c.segments()) least = std::min(least, clearance_estimate(segment));
  return least;
}

double UavProblem::clearance_estimate(const PHQuintic<double>& curve) const {
  const double cap = spec_.safety_margin + 1;
  std::vector<Zone> near;
  for (int k : zones_.near(curve_box(curve), cap)) near.push_back(zones_.zones()[k]);
  if (near.empty()) return cap;
  return std::min(cap, certify_clearance(curve, near, cap, 1e-3).lower);
}

double UavProblem::segment_excess(const PHQuintic<double>& segment, double margin) const {
  const double rho = spec_.min_turn_radius;
  const double bending = std::max(0.0, max_abs_curvature_estimate(segment, nullptr, 0, 1, kChainKappaSamples) * rho - (1 - margin));
  const double wanted = spec_.safety_margin + margin * rho;
  if (zones_.near(curve_box(segment), wanted).empty()) return bending;
  // Sampled: a search objective, cheap enough for every move of the refinement. At least
  // kChainClearanceSamples, and at most kChainClearanceSpacing rho apart in arc length on average
  // (a long leg sampled sparsely misses small zones); each run of kChainClearanceRun samples is
  // measured only to the zones near its points' box (grown by its largest gap between samples).
  const int samples = static_cast<int>(std::clamp(std::ceil(segment.arc_length() / (kChainClearanceSpacing * rho)),
                                                  double(kChainClearanceSamples), double(kChainClearanceMaxSamples)));
  std::vector<Complex<double>> points(samples + 1);
  for (int i = 0; i <= samples; ++i) points[i] = segment.point(static_cast<double>(i) / samples);
  double least = INFINITY;
  for (int first = 0; first < samples; first += kChainClearanceRun) {
    const int last = std::min(samples, first + kChainClearanceRun);
    std::array<double, 4> box{INFINITY, INFINITY, -INFINITY, -INFINITY};
    double gap = 0;
    for (int i = first; i <= last; ++i) {
      box = {std::min(box[0], points[i].re), std::min(box[1], points[i].im), std::max(box[2], points[i].re), std::max(box[3], points[i].im)};
      if (i > first) gap = std::max(gap, std::hypot(points[i].re - points[i - 1].re, points[i].im - points[i - 1].im));
    }
    for (int k : zones_.near(box, wanted + gap))
      for (int i = first; i <= last; ++i) least = std::min(least, signed_distance_estimate(points[i], zones_.zones()[k]));
  }
  return bending + std::max(0.0, wanted - least) / rho;
}

std::optional<Candidate> UavProblem::certified_chain(ChainCandidate chain) const {
  Candidate c;
  c.length = chain.length;
  c.chain = std::make_shared<const ChainCandidate>(std::move(chain));
  if (!feasible(c)) return std::nullopt;
  return c;
}

RouteSearch UavProblem::routes_around_zones() const {
  const double rho = spec_.min_turn_radius;
  const Pose& from = spec_.start;
  const Pose& to = spec_.goal;
  const std::array<double, 4> ends{std::min(from.x, to.x), std::min(from.y, to.y), std::max(from.x, to.x), std::max(from.y, to.y)};
  const std::vector<int> near_ids = zones_.near(ends, scale_ + kRouteReach * rho);
  std::vector<Zone> near;
  for (int k : near_ids) near.push_back(zones_.zones()[k]);
  const Complex<double> start{from.x, from.y}, goal{to.x, to.y};
  // The first and last legs cost the turn they need from the end headings (at the skeletons'
  // radius), so a route does not start against the heading.
  const RouteTurns turns{from.heading, to.heading, kSkeletonInflation * rho};
  // With room for the chain to cut corners, and as tight as the chain's own margin (a gap the
  // room closes, threaded at the margin): the classes of both, shortest first.
  RouteSearch found;
  for (double room : {kRouteRoom, kRefineMargin}) {
    const double clearance = spec_.safety_margin + room * rho;
    RouteSearch pass = search_routes(start, goal, near, clearance, kRoutes, turns);
    if (found.routes.empty() && pass.routes.empty()) found.closing_zones = std::move(pass.closing_zones);
    for (Route& r : pass.routes) {
      if (std::any_of(found.routes.begin(), found.routes.end(), [&](const Route& f) { return f.signature == r.signature; })) continue;
      found.routes.push_back(pull_taut(r, start, goal, near, spec_.safety_margin + std::max(0.5 * room, kRefineMargin) * rho, turns));
    }
  }
  std::stable_sort(found.routes.begin(), found.routes.end(), [](const Route& a, const Route& b) { return a.length < b.length; });
  if (found.routes.size() > static_cast<std::size_t>(kRoutes)) found.routes.resize(kRoutes);
  if (!found.routes.empty()) found.closing_zones.clear();
  for (int& z : found.closing_zones) z = near_ids[z];
  return found;
}

std::optional<Candidate> UavProblem::shortest_chain(ChainSearch search) const {
  const double rho = spec_.min_turn_radius;
  const JointPattern arcs_only{.min_straight = INFINITY}, with_straights{};
  const Pose& from = spec_.start;
  const Pose& to = spec_.goal;
  // Via poses on the shortest routes around the zones, when they block the straight line (no
  // route is direct): start, the corners' poses, goal. Each route gives its wraps round zones
  // merged into one pose each first (few knots, few segments), then a pose at every corner
  // (closer to the route where the merged legs cut into a zone's margin).
  struct RoutePoses {
    std::vector<Pose> poses;
    std::size_t route;  // index into the routes found
  };
  std::vector<RoutePoses> routes;
  std::vector<double> route_lengths;
  if (search == ChainSearch::full) {
    const RouteSearch found = routes_around_zones();
    const bool blocked = std::none_of(found.routes.begin(), found.routes.end(), [](const Route& r) { return r.corners.empty(); });
    if (!found.routes.empty() && blocked)
      for (const Route& r : found.routes) {
        const std::size_t index = route_lengths.size();
        route_lengths.push_back(r.length);
        routes.push_back({route_poses(r, from, to, kWrapSpacing * rho, kWrapTurn), index});
        centre_via_poses(routes.back().poses, zones_, kViaReach * rho, spec_.safety_margin + kViaRoom * rho);
        if (std::vector<Pose> every = route_poses(r, from, to); every.size() != routes.back().poses.size()) {
          centre_via_poses(every, zones_, kViaReach * rho, spec_.safety_margin + kViaRoom * rho);
          routes.push_back({std::move(every), index});
        }
      }
    // Then each with its via headings turnable (their Dubins legs no loops), where that changes it.
    for (std::size_t k = 0, given = routes.size(); k < given; ++k) {
      std::vector<Pose> turnable = turnable_poses(routes[k].poses, kSkeletonInflation * rho);
      const bool same = turnable.size() == routes[k].poses.size() &&
                        std::equal(turnable.begin(), turnable.end(), routes[k].poses.begin(),
                                   [](const Pose& a, const Pose& b) { return a.x == b.x && a.y == b.y && a.heading == b.heading; });
      if (!same) routes.push_back({std::move(turnable), routes[k].route});
    }
  }
  // Skeletons in the order they tend to give short chains (the routes around zones first, then
  // the shortest Dubins word of a slightly larger radius, ...): the first certified chain within
  // kGoodChain of the Dubins bound is kept, else the shortest certified one. A route's variants
  // end at its first certified chain.
  struct Skeleton {
    JointPattern pattern;
    double inflation;
    std::size_t word_rank;  // among the words that exist, by skeleton length (Dubins skeletons)
    std::size_t route;      // index into routes, or kDirect
  };
  constexpr std::size_t kDirect = static_cast<std::size_t>(-1);
  std::vector<Skeleton> skeletons;
  for (std::size_t r = 0; r < routes.size(); ++r)
    for (const auto& [pattern, inflation] : {std::pair{arcs_only, 1.05}, {with_straights, 1.05}, {arcs_only, 1.2}, {with_straights, 1.2}})
      skeletons.push_back({pattern, inflation, 0, r});
  for (const Skeleton& k : {Skeleton{arcs_only, 1.05, 0, kDirect}, {with_straights, 1.05, 0, kDirect}, {arcs_only, 1.2, 0, kDirect},
                            {with_straights, 1.2, 0, kDirect}, {arcs_only, 1.05, 1, kDirect}, {with_straights, 1.05, 1, kDirect},
                            {arcs_only, 1.5, 0, kDirect}, {arcs_only, 1.2, 1, kDirect}, {arcs_only, 1.05, 2, kDirect}})
    skeletons.push_back(k);
  const double good = kGoodChain * dubins_shortest_path(from, to, rho).length();
  std::optional<Candidate> best;
  std::vector<bool> route_done(route_lengths.size(), false);
  if (search == ChainSearch::quick) skeletons.resize(kQuickSkeletons);
  for (const Skeleton& k : skeletons) {
    if (best && best->length <= good) break;
    std::optional<std::vector<Knot>> knots;
    if (k.route != kDirect) {
      // A route far longer than the best chain cannot give a shorter one (chains cut its corners
      // by little).
      const std::size_t route = routes[k.route].route;
      if (route_done[route] || (best && route_lengths[route] > kRouteCut * best->length)) continue;
      knots = route_knots(routes[k.route].poses, k.inflation * rho, k.pattern);
    } else {
      std::vector<std::pair<double, DubinsWord>> words;
      for (DubinsWord w : kDubinsWords)
        if (const auto path = dubins_path(from, to, k.inflation * rho, w)) words.emplace_back(path->length(), w);
      std::stable_sort(words.begin(), words.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      if (k.word_rank < words.size()) knots = skeleton_knots(from, to, k.inflation * rho, words[k.word_rank].second, k.pattern);
    }
    if (!knots) continue;
    auto chain = fit_chain(*knots, kappa_max());
    if (!chain) continue;
    // The estimates' margin below the bounds, widened once when the certificates disagree.
    for (double margin : {kRefineMargin, 10 * kRefineMargin}) {
      const SegmentExcess excess = [&](const PHQuintic<double>& s) { return segment_excess(s, margin); };
      const RefineLimits limits{.fits = search == ChainSearch::quick ? kQuickRefineFits : RefineLimits{}.fits};
      chain = refine_chain(*chain, kappa_max(), rho, excess, std::nullopt, limits);
      if (auto c = certified_chain(*chain)) {
        // A route's variants end at a chain that follows it closely (one far longer than the
        // route has cut no corner and missed a turn the next variant may make).
        if (k.route != kDirect && c->length <= kRouteCut * route_lengths[routes[k.route].route]) route_done[routes[k.route].route] = true;
        if (!best || c->length < best->length) best = std::move(c);
        break;
      }
      if (total_chain_excess(*chain, excess) > 0) break;  // a wider margin cannot help
    }
  }
  return best;
}

std::optional<Candidate> UavProblem::chain_of_length(const Candidate& c, double target) const {
  std::vector<Candidate> found = chains_of_length(c, target, 1);
  if (found.empty()) return std::nullopt;
  return std::move(found.front());
}

std::optional<Candidate> UavProblem::chain_solved_to(const ChainCandidate& chain, double target) const {
  const double rho = spec_.min_turn_radius;
  const auto excess = [&](const PHQuintic<double>& s) { return segment_excess(s, kRefineMargin); };
  // A chain certified with its estimated excess a little above 0 (within the estimates' margin)
  // is refined to zero excess on the way to the target first.
  std::optional<ChainCandidate> refined;
  if (total_chain_excess(chain, excess) > 0) refined = refine_chain(chain, kappa_max(), rho, excess, target);
  const auto exact = solve_chain_length(refined ? *refined : chain, target, kCommonLengthTolerance, kappa_max(), rho, excess);
  return exact ? certified_chain(*exact) : std::nullopt;
}

std::vector<Candidate> UavProblem::chains_of_length(const Candidate& c, double target, std::size_t count) const {
  std::vector<Candidate> found;
  // Each primitive's solutions are kept until `count` are found.
  const auto keep = [&](std::optional<Candidate> done) {
    if (done) found.push_back(std::move(*done));
    return found.size() >= count;
  };
  const double rho = spec_.min_turn_radius;
  const auto excess = [&](const PHQuintic<double>& s) { return segment_excess(s, kRefineMargin); };
  // Chains built here: their refinement is done (one still above zero excess has failed).
  const auto solved = [&](const ChainCandidate& chain) -> std::optional<Candidate> {
    const auto exact = solve_chain_length(chain, target, kCommonLengthTolerance, kappa_max(), rho, excess);
    return exact ? certified_chain(*exact) : std::nullopt;
  };
  if (c.chain) {
    // The certified chain is its own length's.
    if (std::abs(c.length - target) <= kCommonLengthTolerance * target && keep(c)) return found;
    if (keep(chain_solved_to(*c.chain, target))) return found;
  }
  // A detour: a via pose on the path (at half, then a third and two thirds of its length, then
  // the middle of the chord), heading along it, pushed out along the normal (either side), its
  // offset bisected until the skeleton (Dubins legs of kDetourRadii) is nearly the target long;
  // then the chain on it is brought to the target.
  const Pose& from = spec_.start;
  const Pose& to = spec_.goal;
  const double radius = kDetourInflation * rho;
  struct Base {
    Complex<double> at, normal;
    double heading;
  };
  std::vector<Base> bases;
  const std::span<const PHQuintic<double>> path = c.segments();
  const ChainArcLength along(path);
  for (double f : kDetourAt) {
    const auto k = along.locate(f * along.length());
    const Complex<double> tangent = path[k.segment].unit_tangent(k.t);
    bases.push_back({path[k.segment].point(k.t), {-tangent.im, tangent.re}, std::atan2(tangent.im, tangent.re)});
  }
  const double dx = to.x - from.x, dy = to.y - from.y, chord = std::max(std::hypot(dx, dy), 1e-300);
  const Base middle{{0.5 * (from.x + to.x), 0.5 * (from.y + to.y)}, {-dy / chord, dx / chord}, std::atan2(dy, dx)};
  // On a straight path the chord's middle is the path's: the same detours twice.
  if (std::hypot(middle.at.re - bases.front().at.re, middle.at.im - bases.front().at.im) > 1e-9 * chord ||
      std::abs(std::remainder(middle.heading - bases.front().heading, 2 * std::numbers::pi)) > 1e-9)
    bases.push_back(middle);
  const double wanted = (1 - kDetourShortfall) * target;
  for (const double inflation : kDetourRadii) {
    const double radius = inflation * rho;
    for (const Base& base : bases)
      for (double side : {1.0, -1.0}) {
        const auto route_at = [&](double offset) {
          const Complex<double> via = base.at + (side * offset) * base.normal;
          return std::vector<Pose>{from, {via.re, via.im, base.heading}, to};
        };
        const auto skeleton_length = [&](double offset) {
          const auto route = route_at(offset);
          return dubins_shortest_path(route[0], route[1], radius).length() + dubins_shortest_path(route[1], route[2], radius).length();
        };
        double lo = 0, hi = target;  // a detour of the target's size is longer than the target
        if (skeleton_length(hi) < wanted) continue;
        for (int k = 0; k < 50 && hi - lo > 1e-6 * rho; ++k) {
          const double mid = 0.5 * (lo + hi);
          (skeleton_length(mid) < wanted ? lo : hi) = mid;
        }
        // Where the skeleton jumps past the target (a Dubins leg switching to a loop), the chain
        // cannot shrink to it.
        if (skeleton_length(hi) > target) continue;
        const auto knots = route_knots(route_at(hi), radius);
        if (!knots) continue;
        const auto chain = fit_chain(*knots, kappa_max());
        if (!chain) continue;
        if (keep(solved(refine_chain(*chain, kappa_max(), rho, excess, target)))) return found;
      }
  }
  // Wider turns: a Dubins word's skeleton length grows continuously with its radius (where the
  // word exists); the radius bisected until it is nearly the target long, shortest words first.
  std::vector<std::pair<double, DubinsWord>> words;
  for (DubinsWord w : kDubinsWords)
    if (const auto p = dubins_path(from, to, radius, w)) words.emplace_back(p->length(), w);
  std::stable_sort(words.begin(), words.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [shortest, word] : words) {
    if (shortest >= wanted) break;
    const auto length_at = [&](double r) {
      const auto p = dubins_path(from, to, r, word);
      return p ? std::optional(p->length()) : std::nullopt;
    };
    double lo = radius, hi = radius;
    std::optional<double> at_hi;
    for (int k = 0; k < kWidenings && !(at_hi && *at_hi >= wanted); ++k) {
      lo = hi;
      hi *= 2;
      at_hi = length_at(hi);
      if (!at_hi) break;
    }
    if (!at_hi || *at_hi < wanted) continue;
    bool exists = true;
    for (int k = 0; k < 50 && hi - lo > 1e-6 * rho && exists; ++k) {
      const double mid = 0.5 * (lo + hi);
      const auto l = length_at(mid);
      exists = l.has_value();
      if (exists) (*l < wanted ? lo : hi) = mid;
    }
    if (!exists || *length_at(hi) > target) continue;
    const auto chain_at = [&](double r) -> std::optional<ChainCandidate> {
      const auto knots = skeleton_knots(from, to, r, word);
      return knots ? fit_chain(*knots, kappa_max()) : std::nullopt;
    };
    const auto chain = chain_at(hi);
    if (!chain) continue;
    // The chain on the skeleton, unrefined, follows it: its length is solved over the radius
    // alone (a bracket by steps of kWidening), else the refinement brings it to the target.
    if (chain->length < target) {
      std::optional<ChainCandidate> longer;
      double r_hi = hi;
      for (int k = 0; k < kWideningSteps && !(longer && longer->length >= target); ++k) longer = chain_at(r_hi *= kWidening);
      if (longer && longer->length >= target) {
        const auto exact = solve_by_secant(hi, chain->length - target, r_hi, longer->length - target, kCommonLengthTolerance * target,
                                           chain_at, [&](const ChainCandidate& c) { return c.length - target; });
        if (exact && total_chain_excess(*exact, excess) == 0)
          if (auto done = certified_chain(*exact)) {
            if (keep(std::move(done))) return found;
            continue;
          }
      }
    }
    if (keep(solved(refine_chain(*chain, kappa_max(), rho, excess, target)))) return found;
  }
  // The other route classes around the zones (longer ways round), each refined towards the
  // target and solved to it: on its via poses, then on them turnable (as shortest_chain).
  for (const Route& r : routes_around_zones().routes) {
    if (r.corners.empty() || r.length > target) continue;
    std::vector<Pose> poses = route_poses(r, from, to, kWrapSpacing * rho, kWrapTurn);
    centre_via_poses(poses, zones_, kViaReach * rho, spec_.safety_margin + kViaRoom * rho);
    for (const std::vector<Pose>& via : {poses, turnable_poses(poses, radius)}) {
      const auto knots = route_knots(via, radius);
      const auto chain = knots ? fit_chain(*knots, kappa_max()) : std::nullopt;
      if (chain && keep(solved(refine_chain(*chain, kappa_max(), rho, excess, target)))) return found;
    }
  }
  return found;
}

UavReport UavProblem::certify(const Candidate& c, const std::vector<std::string>& zone_ids, bool with_paper_test) const {
  UavReport u;
  u.id = spec_.id;
  const std::span<const PHQuintic<double>> path = c.segments();
  u.segments.assign(path.begin(), path.end());
  if (!c.chain) {
    u.c0 = c.c0;
    u.c5 = c.c5;
  }
  const ChainCurvature curvature = certify_chain_curvature(path, kappa_max());
  std::vector<ClearanceCertificate> clearance;
  for (const auto& segment : path) clearance.push_back(certify_clearance_indexed(segment, zones_, spec_.safety_margin));
  const auto zone_id = [&](const ClearanceCertificate& z) {
    return z.nearest_zone >= 0 ? std::optional(zone_ids[z.nearest_zone]) : std::nullopt;
  };
  u.curvature = curvature.path;
  u.clearance = combine_clearance(clearance);
  u.nearest_zone_id = zone_id(*u.clearance);
  if (path.size() > 1)
    for (std::size_t k = 0; k < path.size(); ++k) u.segment_certificates.push_back({curvature.segments[k], clearance[k], zone_id(clearance[k])});
  u.end_error = end_point_error(path.back(), {spec_.goal.x, spec_.goal.y});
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
