// Cluttered fleets built around a known solution, for tests and benchmarks (issue 13, §3).
//
// Every UAV's known path is a G2 chain of 2-4 PH quintics (chain_path.h's fit_chain through
// knots on a smooth curve y = a f(x / D) in the UAV's frame: a cosine bump over one zone, or a
// sine slalom between two), its chord D = 30..60 units; the fleet's longest natural chain (least
// amplitude) sets the common length L, and every other chain's amplitude is solved (a
// safeguarded secant) until its exact length is L to 1e-13 relative. Only then are the zones
// placed: blocking zones centred on the UAV's straight start-goal line, grown until they come
// within d_s + 0.05..0.2 of the nearest path (the gap the path threads), a cap zone outside each
// bump's crest and scattered distractor zones hugging the paths at d_s + 0.1..1. UAVs sit in
// their own cells of a grid (any heading), far enough apart for the separation to hold. Every
// case is certified before it is returned (curvature, clearance of every UAV against every zone,
// G2 joints, separation, equal lengths), so it is proven solvable and L is the reference length.
#pragma once

#include "ph_chain.h"
#include "report.h"
#include "scenario.h"
#include "scenario_json.h"
#include "uav_problem.h"
#include "zone_index.h"


#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace phplan::bench {

struct ClutteredOptions {
  int min_uavs = 1, max_uavs = 8;
  double min_turn_radius = 3, safety_margin = 1, separation = 1;
  double max_natural_ratio = 1.5;  // longest / shortest natural chain length within a fleet, at most
};

struct ClutteredCase {
  Scenario scenario;
  PlanReport solution;   // the known solution: every UAV's certified chain, all of length common_length
  double common_length = 0;
  std::vector<double> natural_lengths;  // per UAV, its least-amplitude chain (before stretching)
};

namespace cluttered_detail {

constexpr double kPi = std::numbers::pi;

// The UAV's route in its own frame (start at the origin, goal at (D, 0)), placed in the world by
// a rotation and a translation.
struct RouteShape {
  bool slalom = false;
  int segments = 2;
  double chord = 0;
  double angle = 0;
  Complex<double> origin;
  Complex<double> to_world(double x, double y) const {
    return {origin.re + x * std::cos(angle) - y * std::sin(angle), origin.im + x * std::sin(angle) + y * std::cos(angle)};
  }
  // Where along the chord (fractions) the knots sit; blocking zones sit under the crests.
  std::vector<double> knot_fractions() const {
    if (slalom) return segments == 3 ? std::vector{0.0, 0.25, 0.75, 1.0} : std::vector{0.0, 0.25, 0.5, 0.75, 1.0};
    if (segments == 2) return {0.0, 0.5, 1.0};
    if (segments == 3) return {0.0, 0.3, 0.7, 1.0};
    return {0.0, 0.25, 0.5, 0.75, 1.0};
  }
  std::vector<double> crest_fractions() const { return slalom ? std::vector{0.25, 0.75} : std::vector{0.5}; }
  // The curve y = a f(x / D) and its first two derivatives in x.
  std::array<double, 3> graph(double x, double a) const {
    const double k = 2 * kPi / chord, c = std::cos(k * x), s = std::sin(k * x);
    if (slalom) return {a * s, a * k * c, -a * k * k * s};
    return {a / 2 * (1 - c), a / 2 * k * s, a / 2 * k * k * c};
  }
  // Knots on the graph: its poses and curvatures y'' / (1 + y'^2)^(3/2), in the world frame.
  std::vector<Knot> knots(double a) const {
    std::vector<Knot> out;
    for (double f : knot_fractions()) {
      const double x = f * chord;
      const auto [y, dy, ddy] = graph(x, a);
      const Complex<double> p = to_world(x, y);
      out.push_back({{p.re, p.im, angle + std::atan(dy)}, ddy / std::pow(1 + dy * dy, 1.5)});
    }
    return out;
  }
};

inline std::optional<ChainCandidate> chain_of(const RouteShape& shape, double a, double kappa_limit,
                                              const ChainCandidate* warm = nullptr) {
  auto chain = fit_chain(shape.knots(a), kappa_limit, warm);
  if (!chain) return std::nullopt;
  for (const auto& s : chain->segments)
    if (max_abs_curvature_estimate(s) > kappa_limit) return std::nullopt;
  return chain;
}

// The amplitude in [low, high] (high lowered while its chain breaks the bound) whose chain is `target` long (1e-13 relative): regula falsi with
// the Illinois safeguard on the exact chain length, which grows with the amplitude.
inline std::optional<ChainCandidate> chain_of_length(const RouteShape& shape, double low, double high, double target,
                                                     double kappa_limit) {
  auto lo = chain_of(shape, low, kappa_limit), hi = chain_of(shape, high, kappa_limit);
  for (int k = 0; k < 8 && lo && !hi; ++k) {  // towards the largest amplitude within the bound
    high = (low + high) / 2;
    hi = chain_of(shape, high, kappa_limit);
  }
  if (!lo || !hi || lo->length > target || hi->length < target) return std::nullopt;
  double f_lo = lo->length - target, f_hi = hi->length - target;
  int side = 0;
  for (int i = 0; i < 200; ++i) {
    const double a = (low * f_hi - high * f_lo) / (f_hi - f_lo);
    auto mid = chain_of(shape, a, kappa_limit, &*lo);
    if (!mid) return std::nullopt;
    const double f = mid->length - target;
    if (std::abs(f) <= 1e-13 * target) return mid;
    if (f < 0) {
      low = a, f_lo = f, lo = mid;
      if (side == -1) f_hi /= 2;
      side = -1;
    } else {
      high = a, f_hi = f, hi = mid;
      if (side == 1) f_lo /= 2;
      side = 1;
    }
  }
  return std::nullopt;
}

// The sampled point of `chain` nearest to `point` (512 samples a segment): its segment and
// parameter, and its distance.
struct NearestPoint {
  std::size_t segment = 0;
  double t = 0, distance = INFINITY;
};
inline NearestPoint nearest_point(const ChainCandidate& chain, Complex<double> point) {
  NearestPoint best;
  for (std::size_t k = 0; k < chain.segments.size(); ++k) {
    const auto [x, y] = chain.segments[k].coordinates();
    for (int j = 0; j <= 512; ++j) {
      const double t = j / 512.0, d = std::hypot(x(t) - point.re, y(t) - point.im);
      if (d < best.distance) best = {k, t, d};
    }
  }
  return best;
}

// The least distance from any of `chains` to `point`, sampled: a sizing estimate (within 1e-3
// here); the case is certified at the end.
inline double least_distance(const std::vector<ChainCandidate>& chains, Complex<double> point) {
  double least = INFINITY;
  for (const auto& c : chains) least = std::min(least, nearest_point(c, point).distance);
  return least;
}

// A zone of circumradius `radius` about `center`: a disc, or a convex polygon of 3-6 vertices
// inside that disc (so its clearance is at least the disc's) that contains the centre.
inline Zone zone_shape(Complex<double> center, double radius, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  if (u(rng) < 0.5) return DiscZone{center, radius};
  const int n = 3 + static_cast<int>(4 * u(rng));
  const double turn = 2 * kPi * u(rng);
  PolygonZone p;
  for (int k = 0; k < n; ++k) {
    const double angle = turn + 2 * kPi * (k + 0.3 * (u(rng) - 0.5)) / n, r = radius * (0.75 + 0.25 * u(rng));
    p.vertices.push_back({center.re + r * std::cos(angle), center.im + r * std::sin(angle)});
  }
  return p;
}

inline double deg(double radians) { return radians * 180 / kPi; }

}  // namespace cluttered_detail

// One fleet from `seed` (deterministic). Throws std::runtime_error when no certified fleet came
// out of the seed's draws (does not happen for the default options).
inline ClutteredCase cluttered_fleet(unsigned seed, const ClutteredOptions& options = {}) {
  using namespace cluttered_detail;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const double rho = options.min_turn_radius, ds = options.safety_margin, kappa_limit = 0.9 / rho;
  for (int attempt = 0; attempt < 50; ++attempt) {
    const int n = options.min_uavs + static_cast<int>((options.max_uavs - options.min_uavs + 1) * u(rng));
    const double longest_chord = 40 + 20 * u(rng);
    const double ratio = 1 + (options.max_natural_ratio - 1) * u(rng);
    const int columns = static_cast<int>(std::ceil(std::sqrt(n)));
    const double cell = 2 * (0.8 * longest_chord + 10);
    std::vector<RouteShape> shapes;
    std::vector<double> least_amplitude;
    for (int i = 0; i < n; ++i) {
      RouteShape s;
      s.slalom = u(rng) < 0.4;
      s.segments = s.slalom ? 3 + static_cast<int>(2 * u(rng)) : 2 + static_cast<int>(3 * u(rng));
      // The first UAV has the longest chord; the others down to 1 / ratio of it.
      s.chord = i == 0 ? longest_chord : longest_chord / (1 + (ratio - 1) * u(rng));
      s.angle = 2 * kPi * u(rng);
      const Complex<double> centre{cell * (i % columns), cell * (i / columns)};
      s.origin = {centre.re - s.chord / 2 * std::cos(s.angle), centre.im - s.chord / 2 * std::sin(s.angle)};
      shapes.push_back(s);
      // Room under each crest for a blocking zone of radius 1.5-4 at the gap d_s + 0.2.
      least_amplitude.push_back(ds + 0.2 + 1.5 + 2.5 * u(rng) + (s.slalom ? 0.5 : 0));
    }
    // Natural chains; the longest sets the common length.
    std::vector<ChainCandidate> chains;
    std::vector<double> natural;
    for (int i = 0; i < n; ++i) {
      auto c = chain_of(shapes[i], least_amplitude[i], kappa_limit);
      if (!c) break;
      natural.push_back(c->length);
      chains.push_back(std::move(*c));
    }
    if (static_cast<int>(chains.size()) < n) continue;
    const double common = *std::max_element(natural.begin(), natural.end());
    bool stretched = true;
    for (int i = 0; i < n && stretched; ++i) {
      if (natural[i] == common) continue;
      auto c = chain_of_length(shapes[i], least_amplitude[i], 0.6 * shapes[i].chord, common, kappa_limit);
      if (!c) stretched = false;
      else chains[i] = std::move(*c);
    }
    if (!stretched) continue;

    // Zones, placed around the final chains.
    ClutteredCase out;
    Scenario& sc = out.scenario;
    sc.name = "cluttered-" + std::to_string(seed);
    sc.separation = options.separation;
    const auto add_zone = [&](const Zone& z, const std::string& id) {
      sc.zones.push_back(z);
      sc.zone_ids.push_back(id);
    };
    bool blocked = true;
    for (int i = 0; i < n && blocked; ++i) {
      int k = 0;
      for (double f : shapes[i].crest_fractions()) {
        const Complex<double> centre = shapes[i].to_world(f * shapes[i].chord, 0);
        const double radius = least_distance(chains, centre) - ds - (0.05 + 0.15 * u(rng));
        if (radius < 1) {
          blocked = false;
          break;
        }
        add_zone(zone_shape(centre, radius, rng), "B" + std::to_string(i) + "_" + std::to_string(k++));
      }
    }
    if (!blocked) continue;
    // A cap beside each blocking zone's gap (on the path's side away from the zone), then distractors at
    // random points of the paths on either side, each at d_s + 0.1..1 from the point it hugs
    // (kept only when every path clears it by d_s + 0.1).
    struct Spot {
      int uav;
      std::size_t segment;
      double t;
      std::optional<Complex<double>> blocking_centre;  // for a cap
    };
    std::vector<Spot> spots;
    for (int i = 0; i < n; ++i) {
      for (double f : shapes[i].crest_fractions()) {
        const Complex<double> centre = shapes[i].to_world(f * shapes[i].chord, 0);
        const NearestPoint gap = nearest_point(chains[i], centre);
        spots.push_back({i, gap.segment, gap.t, centre});
      }
      const int extra = 2 + static_cast<int>(5 * u(rng));
      for (int k = 0; k < extra; ++k)
        spots.push_back({i, static_cast<std::size_t>(chains[i].segments.size() * u(rng)) % chains[i].segments.size(), u(rng), {}});
    }
    int distractors = 0;
    for (const Spot& spot : spots) {
      const auto& segment = chains[spot.uav].segments[spot.segment];
      const Complex<double> p = segment.point(spot.t), normal = segment.unit_normal(spot.t);
      double side = u(rng) < 0.5 ? 1 : -1;
      if (spot.blocking_centre) {
        const Complex<double> away = p - *spot.blocking_centre;
        side = normal.re * away.re + normal.im * away.im > 0 ? 1 : -1;
      }
      const double radius = 0.5 + 1.5 * u(rng), gap = ds + 0.1 + 0.9 * u(rng);
      const Complex<double> centre = p + (side * (gap + radius)) * normal;
      const Zone z = zone_shape(centre, radius, rng);
      if (least_distance(chains, centre) - radius < ds + 0.1) continue;
      add_zone(z, "D" + std::to_string(distractors++));
    }

    // The scenario's poses are the chains' exact end poses, rounded.
    for (int i = 0; i < n; ++i) {
      const auto& segs = chains[i].segments;
      UavSpec spec;
      spec.id = "U" + std::to_string(i);
      const auto d0 = segs.front().hodograph_at(0.0), d5 = segs.back().hodograph_at(1.0);
      const auto end = segs.back().convert<Rational>().end();
      spec.start = {segs.front().start().re, segs.front().start().im, std::atan2(d0.im, d0.re)};
      spec.goal = {round_to_nearest(end.re), round_to_nearest(end.im), std::atan2(d5.im, d5.re)};
      spec.start_heading_deg = deg(spec.start.heading);
      spec.goal_heading_deg = deg(spec.goal.heading);
      spec.min_turn_radius = rho;
      spec.safety_margin = ds;
      sc.uavs.push_back(spec);
    }

    // Certify the known solution.
    const ZoneIndex index(sc.zones);
    PlanReport& report = out.solution;
    report.scenario = sc.name;
    report.status = "solved";
    report.common_length = common;
    bool certified = true;
    for (int i = 0; i < n && certified; ++i) {
      const UavProblem problem(sc.uavs[i], index, "uavs[" + std::to_string(i) + "]");
      Candidate c;
      c.chain = std::make_shared<const ChainCandidate>(chains[i]);
      c.length = chains[i].length;
      UavReport r = problem.certify(c, sc.zone_ids, false);

      bool joints = true;
      for (const auto& j : check_joints(r.segments, problem.kappa_max())) joints = joints && j.ok();
      certified = joints && certificates_hold(r) && std::abs(c.length - common) <= 1e-12 * common;
      r.status = "solved";
      report.uavs.push_back(std::move(r));
    }
    if (!certified) continue;
    out.common_length = common;
    out.natural_lengths = natural;
    return out;
  }
  throw std::runtime_error("cluttered_fleet: no certified fleet from seed " + std::to_string(seed));
}

}  // namespace phplan::bench
