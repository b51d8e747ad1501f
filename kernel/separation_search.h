// The separation certificate both dimensions share (certify_separation, certify_spatial_separation):
// branch and bound over time intervals. A time interval maps to an arc-length interval on each
// path (s = v tau, rounded outward) and that to a t-interval (t(s) is monotone; the ends are
// verified by interval evaluation of s(t)), whose control hull's box bounds the positions.
// Lower bounds: the boxes' distance and a second-order bound from the relative motion; upper
// bounds: interval positions at one instant. Translated copies are decided exactly up front,
// and what intervals cannot decide goes to the exact fallback (separation_exact.h). Private to
// the kernel.
//
// Traits (PlanarSeparationTraits in separation_certificate.cpp, SpatialSeparationTraits in
// spatial_separation.cpp) give, for its Curve type (a PH quintic in binary64):
//   kDimensions, Vector (the interval position type: Complex<Interval> or Vec3<Interval>),
//   cross_norm(e, p) = |e x p|, curvature_bound(interval curve, t) >= |kappa| over t,
//   curvature_upper(curve) >= max |kappa|, same_preimage(a, b) and start_distance2(a, b)
//   (exact, for the translated copies).
#pragma once

#include "certificates.h"
#include "measures.h"
#include "separation_exact.h"

#include <CGAL/FPU.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <span>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace phplan::separation_search {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Nodes spent separating the enclosure from the margin before the exact fallback decides the
// pieces left (windows of the exact fallback cost about as much as a few thousand nodes).
constexpr long kDecisionBudget = 2000;
// Nodes spent on the enclosure: where the relative motion is nearly uniform over a long time
// and sharply curved (sigma nearly vanishing), the bounds converge slowly; past this budget
// the (valid, wider) enclosure is reported as it stands.
constexpr long kEnclosureBudget = 100000;
// The narrowest enclosure asked for, in ulps of the coordinates' magnitude.
constexpr double kUlpsOfMagnitude = 64;

// {min of each coordinate, then max of each}.
template <int D> using Box = std::array<double, 2 * D>;

template <int D> Box<D> empty_box() {
  Box<D> b;
  for (int c = 0; c < D; ++c) { b[c] = kInf; b[c + D] = -kInf; }
  return b;
}
template <int D> Box<D> hull_of(const Box<D>& u, const Box<D>& v) {
  Box<D> b;
  for (int c = 0; c < D; ++c) { b[c] = std::min(u[c], v[c]); b[c + D] = std::max(u[c + D], v[c + D]); }
  return b;
}
// Lower bound of the distance between two boxes (0 when they overlap).
template <int D> double box_distance(const Box<D>& u, const Box<D>& v) {
  Interval sum(0);
  for (int c = 0; c < D; ++c) {
    const double g = std::max({0.0, (Interval(v[c]) - Interval(u[c + D])).inf(), (Interval(u[c]) - Interval(v[c + D])).inf()});
    sum += Interval(g) * Interval(g);
  }
  return CGAL::sqrt(sum).inf();
}
// Upper bound of the distance between any point of u and any point of v.
template <int D> double box_max_distance(const Box<D>& u, const Box<D>& v) {
  Interval sum(0);
  for (int c = 0; c < D; ++c) {
    const double g = std::max(std::abs((Interval(u[c + D]) - Interval(v[c])).sup()), std::abs((Interval(v[c + D]) - Interval(u[c])).sup()));
    sum += Interval(g) * Interval(g);
  }
  return CGAL::sqrt(sum).sup();
}

// The arc-length inverse is built (and evaluated) in round-to-nearest mode.
inline ArcLengthInverse nearest_mode(const Bernstein<Rational>& arc_length) {
  CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
  return ArcLengthInverse(arc_length);
}

template <class Traits>
struct Segment {
  static constexpr int D = Traits::kDimensions;
  using Curve = typename Traits::Curve;
  using IntervalCurve = decltype(std::declval<Curve>().template convert<Interval>());
  using ExactCurve = decltype(std::declval<Curve>().template convert<Rational>());

  std::array<Bernstein<Interval>, D> position;  // exact control points, enclosed
  Bernstein<Interval> length;                   // s(t)
  IntervalCurve interval_curve;
  ArcLengthInverse inverse;
  mutable std::unordered_map<double, double> below_, above_;

  Segment(const Curve& c, const ExactCurve& exact)
      : interval_curve(c.template convert<Interval>()), inverse(nearest_mode(exact.arc_length_polynomial())) {
    const auto q = exact.coordinates();
    for (int k = 0; k < D; ++k) position[k] = q[k].template convert<Interval>();
    length = exact.arc_length_polynomial().template convert<Interval>();
  }

  // A parameter t with s(t) <= s certainly (below = true) or s(t) >= s certainly. Memoised:
  // neighbouring pieces share their end times, and each bound costs a Newton solve.
  double parameter_bound(double s, bool below) const {
    auto& memo = below ? below_ : above_;
    if (const auto it = memo.find(s); it != memo.end()) return it->second;
    return memo[s] = compute_parameter_bound(s, below);
  }
  double compute_parameter_bound(double s, bool below) const {
    double t;
    {
      CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
      t = s <= 0 ? 0.0 : s >= inverse.length() ? 1.0 : inverse(s);
    }
    // Steps doubling from about an ulp: where sigma nearly vanishes the interval value of s(t)
    // is wider than sigma times many ulps of t, and t must move by that much (within 2x).
    double step = 4e-16;
    for (int k = 0; k < 64; ++k, step *= 2) {
      const Interval v = length(Interval(t));
      if (below ? v.sup() <= s : v.inf() >= s) return t;
      if (below ? t == 0.0 : t == 1.0) return t;
      t = below ? std::max(0.0, std::nextafter(t, -1.0) - step) : std::min(1.0, std::nextafter(t, 2.0) + step);
    }
    return below ? 0.0 : 1.0;
  }

  // Box enclosing r([t0, t1]).
  Box<D> box(double t0, double t1) const {
    Box<D> b = empty_box<D>();
    for (int c = 0; c < D; ++c) {
      const Bernstein<Interval> f = t0 == t1 ? Bernstein<Interval>::constant(position[c](Interval(t0)))
                                             : position[c].restrict(Interval(t0), Interval(t1));
      for (int i = 0; i <= f.degree(); ++i) { b[c] = std::min(b[c], f[i].inf()); b[c + D] = std::max(b[c + D], f[i].sup()); }
    }
    return b;
  }
  Interval parameters_over(double s0, double s1) const { return {parameter_bound(s0, true), parameter_bound(s1, false)}; }
  // Enclosures of the position and the unit tangent for local arc lengths [s0, s1].
  auto state_over(double s0, double s1) const {
    const Interval t = parameters_over(s0, s1);
    return std::pair{interval_curve.point(t), interval_curve.unit_tangent(t)};
  }
  // Box enclosing the positions over local arc lengths [s0, s1].
  Box<D> box_over(double s0, double s1) const { return box(parameter_bound(s0, true), parameter_bound(s1, false)); }
  // An upper bound of |kappa| over local arc lengths [s0, s1] (interval evaluation on the
  // t-range; it is local, unlike the curve's maximum).
  double curvature_bound_over(double s0, double s1) const {
    return Traits::curvature_bound(interval_curve, parameters_over(s0, s1));
  }
};

// A path flown segment after segment: segment k covers the times [S_k, S_k+1], S_k enclosing
// the exact sum of the lengths before it.
template <class Traits>
struct Chain {
  static constexpr int D = Traits::kDimensions;
  std::vector<Segment<Traits>> segments;
  std::vector<Interval> offsets;

  explicit Chain(std::span<const typename Traits::Curve> curves) {
    Rational sum(0);
    offsets.push_back(Interval(0));
    segments.reserve(curves.size());
    for (const auto& c : curves) {
      const auto exact = c.template convert<Rational>();
      segments.emplace_back(c, exact);
      sum += exact.arc_length();
      offsets.push_back(to_interval(sum));
    }
  }
  Interval length() const { return offsets.back(); }
  // The segments whose times may meet [s0, s1]: [first, last].
  std::pair<std::size_t, std::size_t> segments_over(double s0, double s1) const {
    std::size_t first = 0, last = segments.size() - 1;
    while (first < last && offsets[first + 1].sup() < s0) ++first;
    while (last > first && offsets[last].inf() > s1) --last;
    return {first, last};
  }
  // Segment k's local arc lengths for the times [s0, s1], widened by the offset's enclosure.
  std::pair<double, double> local(std::size_t k, double s0, double s1) const {
    return {(Interval(s0) - offsets[k]).inf(), (Interval(s1) - offsets[k]).sup()};
  }
  Box<D> box_over(double s0, double s1) const {
    Box<D> b = empty_box<D>();
    const auto [first, last] = segments_over(s0, s1);
    for (std::size_t k = first; k <= last; ++k) {
      const auto [l0, l1] = local(k, s0, s1);
      b = hull_of<D>(b, segments[k].box_over(l0, l1));
    }
    return b;
  }
  Box<D> box() const { return box_over(0, length().sup()); }
  // The one segment the times [s0, s1] lie on, if they certainly lie on one.
  std::optional<std::size_t> segment_of(double s0, double s1) const {
    const auto [first, last] = segments_over(s0, s1);
    return first == last ? std::optional(first) : std::nullopt;
  }
};

// Lower bound of the distance from the origin to the segment p -> q (interval end points).
template <class Traits>
double origin_segment_lower(const typename Traits::Vector& p, const typename Traits::Vector& q) {
  const typename Traits::Vector e = q - p;
  const Interval len2 = norm2(e);
  const auto norm_lower = [](const typename Traits::Vector& x) { return CGAL::sqrt(norm2(x)).inf(); };
  if (!(len2.inf() > 0)) return std::min(norm_lower(p), norm_lower(q));
  const Interval lambda = -dot(p, e) / len2;
  if (lambda.sup() < 0) return norm_lower(p);
  if (lambda.inf() > 1) return norm_lower(q);
  return (Traits::cross_norm(e, p) / CGAL::sqrt(len2)).inf();  // distance to the line
}

struct Node {
  double lower, s0, s1;
  bool operator<(const Node& o) const { return lower > o.lower; }
};

// Translated copies flown at one speed (segment by segment the same preimage): their s(t)
// agree, so at every instant both are at the same parameter of their segment k, and
// r_a - r_b is the constant p0_a^k - p0_b^k there (in 3D a vertical offset counts). The
// minimum is then exact.
template <class Traits>
std::optional<SeparationCertificate> translated_separation(std::span<const typename Traits::Curve> a,
                                                           std::span<const typename Traits::Curve> b, double required,
                                                           SeparationSpeeds speeds) {
  if (speeds.a != speeds.b || a.size() != b.size()) return std::nullopt;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (!Traits::same_preimage(a[k], b[k])) return std::nullopt;
  std::optional<Rational> least;
  std::size_t closest = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const Rational d2 = Traits::start_distance2(a[k], b[k]);
    if (!least || d2 < *least) { least = d2; closest = k; }
  }
  SeparationCertificate cert;
  cert.required = required;
  const Interval distance = CGAL::sqrt(to_interval(*least));
  cert.lower = distance.inf();
  cert.upper = distance.sup();
  cert.certified = required <= 0 || Rational(required) * Rational(required) <= *least;
  if (!cert.certified) {
    // An instant on segment `closest`: its start (time 0 on the first), else the middle of its
    // time range (joints enclosed from the exact sums of the lengths).
    double s = 0;
    if (closest > 0) {
      Rational before(0);
      for (std::size_t k = 0; k < closest; ++k) before += a[k].template convert<Rational>().arc_length();
      const Rational mid = before + a[closest].template convert<Rational>().arc_length() / 2;
      s = mid.get_d();
    }
    CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
    cert.witness_time = s / speeds.a;
    cert.witness_s = speeds.a * *cert.witness_time;
  }
  return cert;
}

// The certificate of certificates.h for paths of Traits::Curve; `name` prefixes the errors.
template <class Traits>
SeparationCertificate certify(std::span<const typename Traits::Curve> a, std::span<const typename Traits::Curve> b,
                              double required, double tolerance, SeparationSpeeds speeds, const std::string& name) {
  constexpr int D = Traits::kDimensions;
  using Vector = typename Traits::Vector;
  if (a.empty() || b.empty()) throw std::invalid_argument(name + ": a path needs at least one segment");
  for (double v : {speeds.a, speeds.b})
    if (!(std::isfinite(v) && v > 0)) throw std::invalid_argument(name + ": speeds must be finite and > 0");
  CGAL::Protect_FPU_rounding<true> upward;
  if (auto exact = translated_separation<Traits>(a, b, required, speeds)) return *exact;
  SeparationCertificate cert;
  cert.required = required;
  const Chain<Traits> pa(a), pb(b);
  // Positions are binary64 values of magnitude up to the paths' extent: an enclosure cannot be
  // narrower than a few of their ulps (at 1e12 one ulp is 1.2e-4).
  double magnitude = 0;
  for (const Box<D>& bx : {pa.box(), pb.box()})
    for (double v : bx) magnitude = std::max(magnitude, std::abs(v));
  tolerance = std::max(tolerance, kUlpsOfMagnitude * std::numeric_limits<double>::epsilon() * magnitude);
  // The common flight time: until the first arrival (rounded up; t is clamped to [0, 1], so a
  // rounding excess adds only the end point, which is a real position).
  const Interval va(speeds.a), vb(speeds.b);
  const double horizon = std::min((pa.length() / va).sup(), (pb.length() / vb).sup());
  // Each path's arc lengths over the times [tau0, tau1] (outward; exact at unit speed).
  const auto along = [](const Interval& v, double tau0, double tau1) {
    return std::pair{(v * Interval(tau0)).inf(), (v * Interval(tau1)).sup()};
  };
  const auto boxes_over = [&](double tau0, double tau1) {
    const auto [a0, a1] = along(va, tau0, tau1);
    const auto [b0, b1] = along(vb, tau0, tau1);
    return std::pair{pa.box_over(a0, a1), pb.box_over(b0, b1)};
  };

  double ub = kInf, ub_time = 0;
  const auto evaluate = [&](double tau) {
    const auto [box_a, box_b] = boxes_over(tau, tau);
    const double d = box_max_distance<D>(box_a, box_b);
    if (d < ub) { ub = d; ub_time = tau; }
  };
  // Within one segment of each path D(tau) = r_a(v_a tau) - r_b(v_b tau) has
  // D' = v_a T_a - v_b T_b and |D''| <= v_a^2 |kappa_a| + v_b^2 |kappa_b| <= bound, so
  // D(tau_m + u) lies within bound u^2 / 2 of the segment D(tau_m) + u D'(tau_m), |u| <= h / 2:
  // a second-order lower bound, with the boxes' first-order one as a fallback (and the only one
  // across a joint).
  std::array<double, 2> kappa_bounds{0, 0};
  {
    CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
    for (int k = 0; k < 2; ++k)
      for (const auto& c : k == 0 ? a : b) kappa_bounds[k] = std::max(kappa_bounds[k], Traits::curvature_upper(c));
  }
  const auto acceleration_bound = [&](double kappa_a, double kappa_b) {
    return (va * va * Interval(kappa_a) + vb * vb * Interval(kappa_b)).sup();
  };
  const double global_acceleration = acceleration_bound(kappa_bounds[0], kappa_bounds[1]);
  const auto lower_of = [&](double tau0, double tau1) {
    const auto [box_a, box_b] = boxes_over(tau0, tau1);
    const double boxes = box_distance<D>(box_a, box_b);
    const auto [sa0, sa1] = along(va, tau0, tau1);
    const auto [sb0, sb1] = along(vb, tau0, tau1);
    const auto ka = pa.segment_of(sa0, sa1), kb = pb.segment_of(sb0, sb1);
    if (!ka || !kb) return std::max(0.0, boxes);
    const Segment<Traits>& sa = pa.segments[*ka];
    const Segment<Traits>& sb = pb.segments[*kb];
    const auto [a0, a1] = pa.local(*ka, sa0, sa1);
    const auto [b0, b1] = pb.local(*kb, sb0, sb1);
    const double tau_m = 0.5 * (tau0 + tau1);
    const auto [sam0, sam1] = along(va, tau_m, tau_m);
    const auto [sbm0, sbm1] = along(vb, tau_m, tau_m);
    const auto [am0, am1] = pa.local(*ka, sam0, sam1);
    const auto [bm0, bm1] = pb.local(*kb, sbm0, sbm1);
    const Interval half = (Interval(tau1) - Interval(tau0)) / 2;
    const auto [xa, ta] = sa.state_over(am0, am1);
    const auto [xb, tb] = sb.state_over(bm0, bm1);
    const Vector d = xa - xb, dd = va * ta - vb * tb;
    const double local = acceleration_bound(sa.curvature_bound_over(a0, a1), sb.curvature_bound_over(b0, b1));
    const Interval slack = half * half / 2 * Interval(std::isfinite(local) ? std::min(local, global_acceleration) : global_acceleration);
    const double taylor = (Interval(origin_segment_lower<Traits>(d - half * dd, d + half * dd)) - slack).inf();
    return std::max({0.0, boxes, taylor});
  };

  evaluate(0);
  evaluate(horizon);
  std::priority_queue<Node> open;
  std::vector<Node> settled;  // pieces that need no refinement for the enclosure
  open.push({lower_of(0, horizon), 0, horizon});
  while (!open.empty() && cert.nodes < kEnclosureBudget) {
    const Node n = open.top();
    if (n.lower >= ub - tolerance) break;
    open.pop();
    ++cert.nodes;
    const double mid = 0.5 * (n.s0 + n.s1);
    if (!(mid > n.s0 && mid < n.s1)) { settled.push_back(n); continue; }
    evaluate(mid);
    for (const auto& [s0, s1] : {std::pair{n.s0, mid}, std::pair{mid, n.s1}}) {
      const Node child{std::max(n.lower, lower_of(s0, s1)), s0, s1};
      if (child.lower >= ub - tolerance) settled.push_back(child);
      else open.push(child);
    }
  }
  while (!open.empty()) { settled.push_back(open.top()); open.pop(); }
  cert.lower = ub;
  for (const Node& n : settled) cert.lower = std::min(cert.lower, n.lower);
  cert.upper = ub;
  if (required <= 0 || cert.lower >= required) {
    cert.certified = true;
    return cert;
  }
  // The enclosure straddles the margin: refine the pieces below it until each clears it or a
  // closer instant turns up; pieces intervals cannot decide (the minimum within rounding of the
  // margin, or on it) are decided exactly.
  double cleared = ub;  // the least lower bound of the pieces that cleared the margin
  std::vector<Node> undecided;
  // Below this width a piece's second-order slack is under the rounding of its bounds: halving
  // it cannot separate a minimum that close to the margin (a touch: never), the exact fallback
  // can. (Straight relative motion has no slack: pieces go exact after 2^20 halvings.)
  const double rounding = kUlpsOfMagnitude * std::numeric_limits<double>::epsilon() * std::max(magnitude, required);
  const double exact_width = std::min(std::sqrt(rounding / global_acceleration) / 8, std::ldexp(horizon, -20));
  for (long budget = kDecisionBudget; !settled.empty() && ub >= required;) {
    const Node n = settled.back();
    settled.pop_back();
    if (n.lower >= required) {
      cleared = std::min(cleared, n.lower);
      continue;
    }
    const double mid = 0.5 * (n.s0 + n.s1);
    if (budget-- <= 0 || n.s1 - n.s0 <= exact_width || !(mid > n.s0 && mid < n.s1)) {
      undecided.push_back(n);
      continue;
    }
    ++cert.nodes;
    evaluate(mid);
    for (const auto& [s0, s1] : {std::pair{n.s0, mid}, std::pair{mid, n.s1}})
      settled.push_back({std::max(n.lower, lower_of(s0, s1)), s0, s1});
  }
  bool decided = true;
  std::optional<Rational> exact_violation;
  if (ub >= required && !undecided.empty()) {
    cert.exact_fallback = true;
    ExactSeparation exact(exact_segments(a), exact_segments(b), required, speeds.a, speeds.b);
    std::sort(undecided.begin(), undecided.end(), [](const Node& x, const Node& y) { return x.s0 < y.s0; });
    // Pieces near each other form one window (each window costs an exact interpolation per
    // segment pair it meets; a wider one only a little more subdivision).
    const double near = std::ldexp(horizon, -10);
    for (std::size_t i = 0; i < undecided.size() && !exact_violation;) {
      std::size_t j = i;
      while (j + 1 < undecided.size() && undecided[j + 1].s0 <= undecided[j].s1 + near) ++j;
      const ExactSeparationVerdict v = exact.violation(undecided[i].s0, undecided[j].s1);
      exact_violation = v.violation;
      decided = decided && v.decided;
      i = j + 1;
    }
  }
  if (exact_violation) {
    // Proven below the margin at a rational instant; the nearest binary64 time is the witness
    // (it shows the violation unless that is narrower than rounding).
    double tau;
    {
      CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
      tau = std::clamp(round_to_nearest(*exact_violation), 0.0, horizon);
    }
    evaluate(tau);
    cert.upper = std::min(ub, required);  // the minimum is < required
    cert.witness_time = ub < required ? ub_time : tau;
    CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
    cert.witness_s = speeds.a * *cert.witness_time;
    return cert;
  }
  cert.upper = ub;
  if (ub < required) {
    cert.witness_time = ub_time;
    CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
    cert.witness_s = speeds.a * ub_time;
  } else if (decided) {
    cert.certified = true;
    cert.lower = std::max(cert.lower, undecided.empty() ? cleared : std::min(cleared, required));
  }
  return cert;
}

}  // namespace phplan::separation_search
