// Spatial separation certificate: the planar separation's design (separation_certificate.cpp)
// in 3D. Branch and bound over time intervals; a time interval maps to an arc-length interval
// on each path (s = v tau, rounded outward) and that to a t-interval (t(s) is monotone; the
// ends are verified by interval evaluation of s(t)), whose control hull's box bounds the
// positions. Lower bounds: the boxes' distance and a second-order bound on the relative motion;
// upper bounds: interval positions at one instant. Translated copies are decided exactly.
#include "spatial_separation.h"

#include "measures.h"
#include "spatial_certificates.h"

#include <CGAL/FPU.h>

#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace phplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Nodes spent separating the enclosure from the margin before giving up as undecided.
constexpr long kDecisionBudget = 20000;
// Nodes spent on the enclosure (past it the valid, wider enclosure is reported as it stands).
constexpr long kEnclosureBudget = 100000;
// The narrowest enclosure asked for, in ulps of the coordinates' magnitude.
constexpr double kUlpsOfMagnitude = 64;

using Box = std::array<double, 6>;  // {xmin, ymin, zmin, xmax, ymax, zmax}
using V3 = Vec3<Interval>;

Box empty_box() { return {kInf, kInf, kInf, -kInf, -kInf, -kInf}; }
Box hull_of(const Box& u, const Box& v) {
  Box b;
  for (int i = 0; i < 3; ++i) { b[i] = std::min(u[i], v[i]); b[i + 3] = std::max(u[i + 3], v[i + 3]); }
  return b;
}
// Lower bound of the distance between two boxes (0 when they overlap).
double box_distance(const Box& u, const Box& v) {
  Interval sum(0);
  for (int i = 0; i < 3; ++i) {
    const double g = std::max({0.0, (Interval(v[i]) - Interval(u[i + 3])).inf(), (Interval(u[i]) - Interval(v[i + 3])).inf()});
    sum += Interval(g) * Interval(g);
  }
  return CGAL::sqrt(sum).inf();
}
// Upper bound of the distance between any point of u and any point of v.
double box_max_distance(const Box& u, const Box& v) {
  Interval sum(0);
  for (int i = 0; i < 3; ++i) {
    const double g = std::max(std::abs((Interval(u[i + 3]) - Interval(v[i])).sup()), std::abs((Interval(v[i + 3]) - Interval(u[i])).sup()));
    sum += Interval(g) * Interval(g);
  }
  return CGAL::sqrt(sum).sup();
}

// The arc-length inverse is built (and evaluated) in round-to-nearest mode.
ArcLengthInverse nearest_mode(const Bernstein<Rational>& arc_length) {
  CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
  return ArcLengthInverse(arc_length);
}

struct Segment {
  std::array<Bernstein<Interval>, 3> xyz;  // exact control points, enclosed
  Bernstein<Interval> length;              // s(t)
  SpatialPHQuintic<Interval> interval_curve;
  ArcLengthInverse inverse;
  mutable std::unordered_map<double, double> below_, above_;

  Segment(const SpatialPHQuintic<double>& c, const SpatialPHQuintic<Rational>& exact)
      : interval_curve(c.convert<Interval>()), inverse(nearest_mode(exact.arc_length_polynomial())) {
    const auto q = exact.coordinates();
    xyz = {q[0].convert<Interval>(), q[1].convert<Interval>(), q[2].convert<Interval>()};
    length = exact.arc_length_polynomial().convert<Interval>();
  }

  // A parameter t with s(t) <= s certainly (below = true) or s(t) >= s certainly. Memoised.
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
    double step = 4e-16;
    for (int k = 0; k < 64; ++k, step *= 2) {
      const Interval v = length(Interval(t));
      if (below ? v.sup() <= s : v.inf() >= s) return t;
      if (below ? t == 0.0 : t == 1.0) return t;
      t = below ? std::max(0.0, std::nextafter(t, -1.0) - step) : std::min(1.0, std::nextafter(t, 2.0) + step);
    }
    return below ? 0.0 : 1.0;
  }

  Box box(double t0, double t1) const {
    Box b = empty_box();
    for (int c = 0; c < 3; ++c) {
      const Bernstein<Interval> f = t0 == t1 ? Bernstein<Interval>::constant(xyz[c](Interval(t0)))
                                             : xyz[c].restrict(Interval(t0), Interval(t1));
      for (int i = 0; i <= f.degree(); ++i) { b[c] = std::min(b[c], f[i].inf()); b[c + 3] = std::max(b[c + 3], f[i].sup()); }
    }
    return b;
  }
  Interval parameters_over(double s0, double s1) const { return {parameter_bound(s0, true), parameter_bound(s1, false)}; }
  std::pair<V3, V3> state_over(double s0, double s1) const {
    const Interval t = parameters_over(s0, s1);
    return {interval_curve.point(t), interval_curve.unit_tangent(t)};
  }
  Box box_over(double s0, double s1) const { return box(parameter_bound(s0, true), parameter_bound(s1, false)); }
  double curvature_bound_over(double s0, double s1) const {
    const Interval k2 = interval_curve.curvature_squared(parameters_over(s0, s1));
    return k2.sup() < 0 ? 0.0 : CGAL::sqrt(Interval(std::max(0.0, k2.sup()))).sup();
  }
};

// A path flown segment after segment: segment k covers the times [S_k, S_k+1], S_k enclosing
// the exact sum of the lengths before it.
struct Chain {
  std::vector<Segment> segments;
  std::vector<Interval> offsets;

  explicit Chain(std::span<const SpatialPHQuintic<double>> curves) {
    Rational sum(0);
    offsets.push_back(Interval(0));
    segments.reserve(curves.size());
    for (const auto& c : curves) {
      const auto exact = c.convert<Rational>();
      segments.emplace_back(c, exact);
      sum += exact.arc_length();
      offsets.push_back(to_interval(sum));
    }
  }
  Interval length() const { return offsets.back(); }
  std::pair<std::size_t, std::size_t> segments_over(double s0, double s1) const {
    std::size_t first = 0, last = segments.size() - 1;
    while (first < last && offsets[first + 1].sup() < s0) ++first;
    while (last > first && offsets[last].inf() > s1) --last;
    return {first, last};
  }
  std::pair<double, double> local(std::size_t k, double s0, double s1) const {
    return {(Interval(s0) - offsets[k]).inf(), (Interval(s1) - offsets[k]).sup()};
  }
  Box box_over(double s0, double s1) const {
    Box b = empty_box();
    const auto [first, last] = segments_over(s0, s1);
    for (std::size_t k = first; k <= last; ++k) {
      const auto [l0, l1] = local(k, s0, s1);
      b = hull_of(b, segments[k].box_over(l0, l1));
    }
    return b;
  }
  Box box() const { return box_over(0, length().sup()); }
  std::optional<std::size_t> segment_of(double s0, double s1) const {
    const auto [first, last] = segments_over(s0, s1);
    return first == last ? std::optional(first) : std::nullopt;
  }
};

// Lower bound of the distance from the origin to the segment p -> q (interval end points).
double origin_segment_lower(const V3& p, const V3& q) {
  const V3 e = q - p;
  const Interval len2 = norm2(e);
  const auto norm_lower = [](const V3& x) { return CGAL::sqrt(norm2(x)).inf(); };
  if (!(len2.inf() > 0)) return std::min(norm_lower(p), norm_lower(q));
  const Interval lambda = -dot(p, e) / len2;
  if (lambda.sup() < 0) return norm_lower(p);
  if (lambda.inf() > 1) return norm_lower(q);
  return (CGAL::sqrt(norm2(cross(e, p))) / CGAL::sqrt(len2)).inf();  // distance to the line
}

struct Node {
  double lower, s0, s1;
  bool operator<(const Node& o) const { return lower > o.lower; }
};

// Translated copies flown at one speed (segment by segment the same preimage): at every
// instant both are at the same parameter of their segment k, and r_a - r_b is the constant
// p0_a^k - p0_b^k there (a vertical offset counts). The minimum is then exact.
std::optional<SeparationCertificate> translated_separation(std::span<const SpatialPHQuintic<double>> a,
                                                           std::span<const SpatialPHQuintic<double>> b, double required,
                                                           SeparationSpeeds speeds) {
  if (speeds.a != speeds.b || a.size() != b.size()) return std::nullopt;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (!(a[k].preimage() == b[k].preimage())) return std::nullopt;
  std::optional<Rational> least;
  std::size_t closest = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const Vec3<Rational> d = a[k].convert<Rational>().start() - b[k].convert<Rational>().start();
    const Rational d2 = norm2(d);
    if (!least || d2 < *least) { least = d2; closest = k; }
  }
  SeparationCertificate cert;
  cert.required = required;
  const Interval distance = CGAL::sqrt(to_interval(*least));
  cert.lower = distance.inf();
  cert.upper = distance.sup();
  cert.certified = required <= 0 || Rational(required) * Rational(required) <= *least;
  if (!cert.certified) {
    double s = 0;
    if (closest > 0) {
      Rational before(0);
      for (std::size_t k = 0; k < closest; ++k) before += a[k].convert<Rational>().arc_length();
      s = Rational(before + a[closest].convert<Rational>().arc_length() / 2).get_d();
    }
    CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
    cert.witness_time = s / speeds.a;
    cert.witness_s = speeds.a * *cert.witness_time;
  }
  return cert;
}

}  // namespace

SeparationCertificate certify_spatial_separation(std::span<const SpatialPHQuintic<double>> a,
                                                 std::span<const SpatialPHQuintic<double>> b, double required,
                                                 double tolerance, SeparationSpeeds speeds) {
  if (a.empty() || b.empty()) throw std::invalid_argument("certify_spatial_separation: a path needs at least one segment");
  for (double v : {speeds.a, speeds.b})
    if (!(std::isfinite(v) && v > 0)) throw std::invalid_argument("certify_spatial_separation: speeds must be finite and > 0");
  CGAL::Protect_FPU_rounding<true> upward;
  if (auto exact = translated_separation(a, b, required, speeds)) return *exact;
  SeparationCertificate cert;
  cert.required = required;
  const Chain pa(a), pb(b);
  double magnitude = 0;
  for (const Box& bx : {pa.box(), pb.box()})
    for (double v : bx) magnitude = std::max(magnitude, std::abs(v));
  tolerance = std::max(tolerance, kUlpsOfMagnitude * std::numeric_limits<double>::epsilon() * magnitude);
  const Interval va(speeds.a), vb(speeds.b);
  const double horizon = std::min((pa.length() / va).sup(), (pb.length() / vb).sup());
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
    const double d = box_max_distance(box_a, box_b);
    if (d < ub) { ub = d; ub_time = tau; }
  };
  // Within one segment of each path D(tau) = r_a(v_a tau) - r_b(v_b tau) has
  // D' = v_a T_a - v_b T_b and |D''| <= v_a^2 kappa_a + v_b^2 kappa_b, so D(tau_m + u) lies
  // within that bound times u^2 / 2 of the segment D(tau_m) + u D'(tau_m), |u| <= h / 2.
  std::array<double, 2> kappa_bounds{0, 0};
  {
    CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
    for (int k = 0; k < 2; ++k)
      for (const auto& c : k == 0 ? a : b)
        kappa_bounds[k] = std::max(kappa_bounds[k], certify_spatial_curvature(c, 0, 1e-3).upper);
  }
  const auto acceleration_bound = [&](double kappa_a, double kappa_b) {
    return (va * va * Interval(kappa_a) + vb * vb * Interval(kappa_b)).sup();
  };
  const double global_acceleration = acceleration_bound(kappa_bounds[0], kappa_bounds[1]);
  const auto lower_of = [&](double tau0, double tau1) {
    const auto [box_a, box_b] = boxes_over(tau0, tau1);
    const double boxes = box_distance(box_a, box_b);
    const auto [sa0, sa1] = along(va, tau0, tau1);
    const auto [sb0, sb1] = along(vb, tau0, tau1);
    const auto ka = pa.segment_of(sa0, sa1), kb = pb.segment_of(sb0, sb1);
    if (!ka || !kb) return std::max(0.0, boxes);
    const Segment& sa = pa.segments[*ka];
    const Segment& sb = pb.segments[*kb];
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
    const V3 d = xa - xb, dd = va * ta - vb * tb;
    const double local = acceleration_bound(sa.curvature_bound_over(a0, a1), sb.curvature_bound_over(b0, b1));
    const Interval slack =
        half * half / 2 * Interval(std::isfinite(local) ? std::min(local, global_acceleration) : global_acceleration);
    const double taylor = (Interval(origin_segment_lower(d - half * dd, d + half * dd)) - slack).inf();
    return std::max({0.0, boxes, taylor});
  };

  evaluate(0);
  evaluate(horizon);
  std::priority_queue<Node> open;
  std::vector<Node> settled;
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
  // closer instant turns up. Separation met with exact equality stays undecided (no witness).
  double cleared = ub;
  for (long budget = kDecisionBudget; !settled.empty() && ub >= required;) {
    const Node n = settled.back();
    settled.pop_back();
    if (n.lower >= required) {
      cleared = std::min(cleared, n.lower);
      continue;
    }
    const double mid = 0.5 * (n.s0 + n.s1);
    if (budget-- <= 0 || !(mid > n.s0 && mid < n.s1)) return cert;
    ++cert.nodes;
    evaluate(mid);
    for (const auto& [s0, s1] : {std::pair{n.s0, mid}, std::pair{mid, n.s1}})
      settled.push_back({std::max(n.lower, lower_of(s0, s1)), s0, s1});
  }
  cert.upper = ub;
  if (ub < required) {
    cert.witness_time = ub_time;
    CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
    cert.witness_s = speeds.a * ub_time;
  } else {
    cert.certified = true;
    cert.lower = std::max(cert.lower, cleared);
  }
  return cert;
}

}  // namespace phplan
