#include "chain_path.h"

#include "measures.h"
#include "ph_chain.h"
#include "secant.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace phplan {
namespace {

// Speeds tried as Newton's start, relative to the knots' distance, when the natural start
// (the distance itself) reaches no solution within the bound.
constexpr double kGuesses[] = {0.1, 0.3, 1, 3};
// Segments longer than this times the knots' distance (plus a full turn) are not considered.
constexpr double kMaxStretch = 3;
// The offsets (in units of the curvature bound) a knot's curvature is retried at when the
// segment ending at it has no cold fit, nearest first.
constexpr double kKnotCurvatureRetries[] = {0.25, -0.25, 0.5, -0.5, 1, -1, 2, -2};
// Samples of the max |kappa| estimate when choosing among a segment's solutions.
constexpr int kKappaSamples = 64;

std::optional<G2HermiteSegment> fit_segment(const Knot& a, const Knot& b, double kappa_limit, const G2HermiteSegment* warm) {
  // A refinement's small moves follow their solution; one that loses it is not taken.
  if (warm) return g2_hermite(a.pose, a.kappa, b.pose, b.kappa, warm->c0, warm->c5, warm->branch);
  const double natural = std::max(std::hypot(b.pose.x - a.pose.x, b.pose.y - a.pose.y), 1e-9);
  std::optional<G2HermiteSegment> best;
  double best_kappa = INFINITY, best_length = INFINITY;
  const auto consider = [&](double c0, double c5) {
    for (int k = 0; k < 4; ++k) {
      const auto seg = g2_hermite(a.pose, a.kappa, b.pose, b.kappa, c0, c5, k);
      if (!seg) continue;
      const double length = seg->curve.arc_length();
      // A loop far longer than the knots' distance and a full turn is no way between them.
      if (!(length <= kMaxStretch * natural + 2 * std::numbers::pi / kappa_limit)) continue;
      const double kappa = max_abs_curvature_estimate(seg->curve, nullptr, 0, 1, kKappaSamples);
      const bool within = kappa <= kappa_limit, best_within = best_kappa <= kappa_limit;
      if (within ? (!best_within || length < best_length) : (!best_within && kappa < best_kappa)) {
        best = seg;
        best_kappa = kappa;
        best_length = length;
      }
    }
  };
  consider(natural, natural);
  if (best_kappa <= kappa_limit) return best;
  for (double f0 : kGuesses)
    for (double f5 : kGuesses)
      if (f0 != 1 || f5 != 1) consider(f0 * natural, f5 * natural);
  return best;
}

}  // namespace

std::optional<std::vector<Knot>> skeleton_knots(const Pose& from, const Pose& to, double radius, DubinsWord word,
                                                const JointPattern& pattern) {
  const auto path = dubins_path(from, to, radius, word);
  if (!path) return std::nullopt;
  const char* pieces = to_string(word);
  const auto curvature = [&](int k) { return pieces[k] == 'S' ? 0.0 : (pieces[k] == 'L' ? 1 : -1) / radius; };
  // An arc too short for a joint of its own is flown as part of its neighbours' transition.
  const auto long_arc = [&](int k) { return pieces[k] != 'S' && path->segment_lengths[k] >= pattern.min_arc * radius; };

  std::vector<Knot> knots{{from, long_arc(0) ? curvature(0) : 0.0}};
  double start = 0;
  for (int k = 0; k < 3; ++k) {
    const double length = path->segment_lengths[k];
    std::vector<double> at;
    if (pieces[k] == 'S' && length > pattern.min_straight * radius) at.push_back(0.5);
    if (long_arc(k)) {
      const int m = static_cast<int>(std::ceil(length / radius / pattern.arc_piece));
      for (int i = 0; i < m; ++i) at.push_back((i + 0.5) / m);
    }
    for (double f : at) knots.push_back({dubins_pose_at(from, *path, start + f * length), curvature(k)});
    start += length;
  }
  knots.push_back({to, long_arc(2) ? curvature(2) : 0.0});
  return knots;
}

std::optional<std::vector<Knot>> route_knots(std::span<const Pose> poses, double radius, const JointPattern& pattern) {
  std::vector<Knot> knots;
  for (std::size_t k = 0; k + 1 < poses.size(); ++k) {
    const DubinsWord word = dubins_shortest_path(poses[k], poses[k + 1], radius).word;
    auto leg = skeleton_knots(poses[k], poses[k + 1], radius, word, pattern);
    if (!leg) return std::nullopt;
    if (!knots.empty()) {
      knots.back().kappa = 0.5 * (knots.back().kappa + leg->front().kappa);
      leg->erase(leg->begin());
    }
    knots.insert(knots.end(), leg->begin(), leg->end());
  }
  return knots;
}

std::vector<Pose> turnable_poses(std::span<const Pose> poses, double radius) {
  constexpr int kViaHeadings = 32;
  std::vector<Pose> kept{poses.front()};
  for (std::size_t k = 1; k + 1 < poses.size(); ++k)
    if (std::hypot(poses[k].x - kept.back().x, poses[k].y - kept.back().y) >= 0.5 * radius) kept.push_back(poses[k]);
  kept.push_back(poses.back());
  // Candidate headings of pose k: its own first (the ends have only it), then a spread.
  const auto heading = [&](std::size_t k, int h) {
    return h == 0 ? kept[k].heading : 2 * std::numbers::pi * (h - 1) / kViaHeadings;
  };
  const auto candidates = [&](std::size_t k) { return k == 0 || k + 1 == kept.size() ? 1 : kViaHeadings + 1; };
  const auto leg = [&](std::size_t k, int h_from, int h_to) {
    const Pose a{kept[k].x, kept[k].y, heading(k, h_from)}, b{kept[k + 1].x, kept[k + 1].y, heading(k + 1, h_to)};
    return dubins_shortest_path(a, b, radius).length();
  };
  std::vector<std::vector<double>> cost(kept.size());
  std::vector<std::vector<int>> from(kept.size());
  cost[0] = {0.0};
  from[0] = {0};
  for (std::size_t k = 1; k < kept.size(); ++k) {
    cost[k].assign(candidates(k), INFINITY);
    from[k].assign(candidates(k), 0);
    for (int h = 0; h < candidates(k); ++h)
      for (int g = 0; g < candidates(k - 1); ++g)
        if (const double c = cost[k - 1][g] + leg(k - 1, g, h); c < cost[k][h]) cost[k][h] = c, from[k][h] = g;
  }
  for (std::size_t k = kept.size() - 1, h = 0; k > 0; --k) {
    h = from[k][h];
    kept[k - 1].heading = heading(k - 1, static_cast<int>(h));
  }
  return kept;
}

namespace {

// fit_chain on the knots as given.
std::optional<ChainCandidate> fit_chain_segments(std::vector<Knot> knots, double kappa_limit, const ChainCandidate* warm) {
  ChainCandidate out;
  const bool warm_fits = warm && warm->knots.size() == knots.size();
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    auto seg = fit_segment(knots[i], knots[i + 1], kappa_limit, warm_fits ? &warm->fits[i] : nullptr);
    // A knot's curvature is the skeleton's guess, not a requirement: two knots of curvature 0
    // admit only a straight quintic (w0, w1, w2 collinear), and near-straight data admit few
    // pairs. A cold fit that fails retries the far knot's curvature at the nearest other values
    // of kKnotCurvatureRetries (the refinement moves it on from there).
    for (std::size_t r = 0; !seg && !warm_fits && r < std::size(kKnotCurvatureRetries); ++r) {
      Knot retry = knots[i + 1];
      retry.kappa = std::clamp(retry.kappa + kKnotCurvatureRetries[r] * kappa_limit, -kappa_limit, kappa_limit);
      if (retry.kappa == knots[i + 1].kappa) continue;
      if ((seg = fit_segment(knots[i], retry, kappa_limit, nullptr))) knots[i + 1].kappa = retry.kappa;
    }
    if (!seg) return std::nullopt;
    out.fits.push_back(*seg);
    out.segments.push_back(seg->curve);
  }
  out.knots = std::move(knots);
  out.length = round_to_nearest(chain_length(out.segments));
  if (!std::isfinite(out.length)) return std::nullopt;
  return out;
}

double chain_bend(const ChainCandidate& c) {
  double bend = 0;
  for (const auto& s : c.segments) bend = std::max(bend, max_abs_curvature_estimate(s, nullptr, 0, 1, kKappaSamples));
  return bend;
}

// The knots with each curvature 0 (a straight's middle, an arc too short for a joint) replaced by
// the mean of the curvatures the plain G1 quintics of its two legs (least energy, the speeds of
// the knots' distance) have there: on long near-straight legs the G2 solutions lie near those,
// while two curvatures 0 admit only a straight quintic (or a cusp).
std::vector<Knot> g1_curvature_knots(std::vector<Knot> knots) {
  std::vector<double> sum(knots.size(), 0.0);
  std::vector<int> count(knots.size(), 0);
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    const Pose& a = knots[i].pose;
    const Pose& b = knots[i + 1].pose;
    const double natural = std::hypot(b.x - a.x, b.y - a.y);
    const PHQuintic<double> g1 = hermite_least_energy(pose_hermite(a, b, natural, natural));
    sum[i] += g1.curvature(0.0), ++count[i];
    sum[i + 1] += g1.curvature(1.0), ++count[i + 1];
  }
  for (std::size_t i = 0; i < knots.size(); ++i)
    if (knots[i].kappa == 0 && std::isfinite(sum[i])) knots[i].kappa = sum[i] / count[i];
  return knots;
}

}  // namespace

std::optional<ChainCandidate> fit_chain(std::vector<Knot> knots, double kappa_limit, const ChainCandidate* warm) {
  if (warm && warm->knots.size() == knots.size()) return fit_chain_segments(std::move(knots), kappa_limit, warm);
  // A cold fit that bends beyond the bound is tried again from the G1 curvatures; the one that
  // bends less is kept.
  std::optional<ChainCandidate> out = fit_chain_segments(knots, kappa_limit, nullptr);
  if (out && chain_bend(*out) <= kappa_limit) return out;
  std::optional<ChainCandidate> other = fit_chain_segments(g1_curvature_knots(std::move(knots)), kappa_limit, nullptr);
  if (other && (!out || chain_bend(*other) < chain_bend(*out))) return other;
  return out;
}

namespace {

// The refinement's variables: every knot's curvature (but the start's when pinned); the joints'
// position and heading too (the end poses are the UAV's). Variable v moves knot v / 4.
struct KnotVariables {
  std::size_t knots;
  double radius;
  bool pin_start_curvature = false;
  std::size_t count() const { return 4 * knots; }
  bool movable(std::size_t v) const {
    if (v == 0) return !pin_start_curvature;
    return v % 4 == 0 || (v / 4 > 0 && v / 4 + 1 < knots);
  }
  Knot moved(Knot knot, std::size_t v, double h) const {
    switch (v % 4) {
      case 0: knot.kappa += h / radius; break;
      case 1: knot.pose.x += h * radius; break;
      case 2: knot.pose.y += h * radius; break;
      default: knot.pose.heading += h; break;
    }
    return knot;
  }
};

// A chain with each segment's exact length and excess: a move of one knot refits and measures
// again only the two segments that meet there (the others are the same curves).
struct MeasuredChain {
  ChainCandidate chain;
  std::vector<Rational> lengths;
  std::vector<double> excess;
  double total_excess = 0;

  MeasuredChain(ChainCandidate c, const SegmentExcess& measure) : chain(std::move(c)) {
    for (const auto& s : chain.segments) {
      lengths.push_back(s.convert<Rational>().arc_length());
      excess.push_back(measure(s));
    }
    total_excess = sum_excess();
  }
  double sum_excess() const {
    double e = 0;
    for (double x : excess) e += x;
    return e;
  }
  // Variable v moved by h; nullopt when a segment at its knot loses its solution (Newton from the
  // old speeds, as fit_chain's warm start).
  std::optional<MeasuredChain> moved(const KnotVariables& vars, std::size_t v, double h, double kappa_limit,
                                     const SegmentExcess& measure) const {
    const std::size_t k = v / 4;
    MeasuredChain out = *this;
    out.chain.knots[k] = vars.moved(chain.knots[k], v, h);
    for (std::size_t i = k == 0 ? 0 : k - 1; i <= k && i + 1 < chain.knots.size(); ++i) {
      const auto seg = fit_segment(out.chain.knots[i], out.chain.knots[i + 1], kappa_limit, &chain.fits[i]);
      if (!seg) return std::nullopt;
      out.chain.fits[i] = *seg;
      out.chain.segments[i] = seg->curve;
      out.lengths[i] = seg->curve.convert<Rational>().arc_length();
      out.excess[i] = measure(seg->curve);
    }
    Rational length(0);
    for (const Rational& l : out.lengths) length += l;
    out.chain.length = round_to_nearest(length);
    if (!std::isfinite(out.chain.length)) return std::nullopt;
    out.total_excess = out.sum_excess();
    return out;
  }
};

// refine_chain on a measured chain.
MeasuredChain refine_measured(MeasuredChain current, double kappa_limit, double radius, const SegmentExcess& excess,
                              std::optional<double> target_length, const RefineLimits& limits) {
  const KnotVariables vars{current.chain.knots.size(), radius, limits.pin_start_curvature};
  const auto objective = [&](const ChainCandidate& c) { return target_length ? std::abs(c.length - *target_length) : c.length; };
  long fits = 0;
  for (double h = limits.step; h >= limits.min_step && fits < limits.fits;) {
    bool improved = false;
    for (std::size_t v = 0; v < vars.count(); ++v) {
      if (!vars.movable(v)) continue;
      bool moved = false;  // this variable, this sweep
      for (double sign : {1.0, -1.0}) {
        // A move that improves is repeated at twice the step while it still does (the
        // excess often falls a long way along one variable: small steps alone crawl there).
        for (double step = h; fits < limits.fits; step *= 2) {
          ++fits;
          auto next = current.moved(vars, v, sign * step, kappa_limit, excess);
          if (!next) break;
          const double e = next->total_excess, e_now = current.total_excess;
          if (!(e < e_now || (e == 0 && e_now == 0 && objective(next->chain) < objective(current.chain)))) break;
          current = std::move(*next);
          improved = moved = true;
        }
        if (moved) break;
      }
    }
    if (!improved) h /= 2;
  }
  return current;
}

}  // namespace

ChainCandidate refine_chain(ChainCandidate chain, double kappa_limit, double radius, const SegmentExcess& excess,
                            std::optional<double> target_length, const RefineLimits& limits) {
  return refine_measured(MeasuredChain(std::move(chain), excess), kappa_limit, radius, excess, target_length, limits).chain;
}

std::optional<ChainCandidate> solve_chain_length(const ChainCandidate& chain, double target, double tolerance,
                                                 double kappa_limit, double radius, const SegmentExcess& excess,
                                                 bool pin_start_curvature) {
  MeasuredChain given(chain, excess);
  if (given.total_excess > 0) return std::nullopt;
  const MeasuredChain near = refine_measured(std::move(given), kappa_limit, radius, excess, target,
                                             {.min_step = 1e-4, .fits = 6000, .pin_start_curvature = pin_start_curvature});
  if (std::abs(near.chain.length - target) <= tolerance * target) return near.chain;
  // The last stretch along one knot variable, by a safeguarded secant (Illinois) on its offset:
  // the variables the length depends on most first, until one reaches the target at zero excess.
  const KnotVariables vars{near.chain.knots.size(), radius, pin_start_curvature};
  constexpr double kProbe = 1e-4;
  std::vector<std::pair<double, std::size_t>> slopes;  // (slope, variable)
  for (std::size_t v = 0; v < vars.count(); ++v) {
    if (!vars.movable(v)) continue;
    if (const auto probe = near.moved(vars, v, kProbe, kappa_limit, excess)) {
      const double slope = (probe->chain.length - near.chain.length) / kProbe;
      if (slope != 0 && std::isfinite(slope)) slopes.emplace_back(slope, v);
    }
  }
  std::stable_sort(slopes.begin(), slopes.end(), [](const auto& a, const auto& b) { return std::abs(a.first) > std::abs(b.first); });
  const double f_lo = near.chain.length - target;
  for (const auto& [slope, variable] : slopes) {
    const auto at = [&, variable = variable](double h) { return near.moved(vars, variable, h, kappa_limit, excess); };
    // A bracket: the step the slope predicts, widened until the length passes the target.
    double h_hi = -f_lo / slope, f_hi = 0;
    std::optional<MeasuredChain> hi;
    for (int k = 0; k < 8; ++k, h_hi *= 2) {
      hi = at(h_hi);
      if (!hi) break;
      f_hi = hi->chain.length - target;
      if ((f_hi < 0) != (f_lo < 0)) break;
    }
    if (!hi || (f_hi < 0) == (f_lo < 0)) continue;
    const auto solved = solve_by_secant(0.0, f_lo, h_hi, f_hi, tolerance * target, at,
                                        [&](const MeasuredChain& c) { return c.chain.length - target; });
    if (solved && solved->total_excess == 0) return solved->chain;
  }
  return std::nullopt;
}

}  // namespace phplan
