// Clearance certificate: branch and bound over parameter pieces (control hulls in interval
// arithmetic give lower bounds, interval point evaluations upper bounds), then, only when the
// enclosure straddles the required margin, an exact decision per piece and zone feature by
// the sign of a Bernstein polynomial. The one CGAL translation unit of the kernel: exact
// point-in-polygon predicates (interval filter first, exact rationals when it is uncertain).
#include "certificates.h"
#include "curve_piece.h"
#include "nonnegativity.h"

#include <CGAL/FPU.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Uncertain.h>
#include <CGAL/mpq_class.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <variant>
#include <vector>

namespace phplan {
namespace {

using CI = Complex<Interval>;
using IntervalKernel = CGAL::Simple_cartesian<Interval>;
using ExactKernel = CGAL::Simple_cartesian<Rational>;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Nodes spent separating the enclosure from the margin before the exact decision takes over.
constexpr long kDecisionBudget = 2000;

CI interval_point(const Complex<double>& z) { return {Interval(z.re), Interval(z.im)}; }

std::array<double, 4> box_of(const std::vector<Complex<double>>& pts) {
  std::array<double, 4> b{kInf, kInf, -kInf, -kInf};
  for (const auto& q : pts) {
    b[0] = std::min(b[0], q.re); b[1] = std::min(b[1], q.im);
    b[2] = std::max(b[2], q.re); b[3] = std::max(b[3], q.im);
  }
  return b;
}

struct Segment {
  Complex<double> a, b;
  std::array<double, 4> box;
};

template <class K>
std::vector<typename K::Point_2> kernel_polygon(const std::vector<Complex<double>>& vertices) {
  std::vector<typename K::Point_2> poly;
  for (const auto& v : vertices) poly.emplace_back(typename K::FT(v.re), typename K::FT(v.im));
  return poly;
}

struct ZoneGeometry {
  bool disc = false;
  Complex<double> centre;
  double radius = 0;
  std::vector<Complex<double>> vertices;
  std::vector<Segment> edges;
  std::array<double, 4> box;
  std::vector<IntervalKernel::Point_2> interval_polygon;  // the vertices for CGAL's interval filter
};

ZoneGeometry prepare(const Zone& zone) {
  ZoneGeometry g;
  if (const auto* d = std::get_if<DiscZone>(&zone)) {
    g.disc = true;
    g.centre = d->center;
    g.radius = d->radius;
    g.box = {d->center.re - d->radius, d->center.im - d->radius, d->center.re + d->radius,
             d->center.im + d->radius};
    // Rounded box: widen by an ulp-scale margin so that it certainly contains the disc.
    for (int i = 0; i < 2; ++i) g.box[i] = std::nextafter(std::nextafter(g.box[i], -kInf), -kInf);
    for (int i = 2; i < 4; ++i) g.box[i] = std::nextafter(std::nextafter(g.box[i], kInf), kInf);
    return g;
  }
  g.vertices = std::get<PolygonZone>(zone).vertices;
  const std::size_t n = g.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = g.vertices[i];
    const auto& b = g.vertices[(i + 1) % n];
    g.edges.push_back({a, b, box_of({a, b})});
  }
  g.box = box_of(g.vertices);
  g.interval_polygon = kernel_polygon<IntervalKernel>(g.vertices);
  return g;
}

// Is the point certainly inside the closed polygon? The interval filter decides unless the
// point is within rounding of the boundary; then the exact point decides.
bool point_inside(const ZoneGeometry& z, const CI& q, const std::function<Complex<Rational>()>& exact_point) {
  try {
    return CGAL::bounded_side_2(z.interval_polygon.begin(), z.interval_polygon.end(), IntervalKernel::Point_2(q.re, q.im),
                                IntervalKernel()) != CGAL::ON_UNBOUNDED_SIDE;
  } catch (const CGAL::Uncertain_conversion_exception&) {
    const auto poly = kernel_polygon<ExactKernel>(z.vertices);
    const Complex<Rational> e = exact_point();
    return CGAL::bounded_side_2(poly.begin(), poly.end(), ExactKernel::Point_2(e.re, e.im), ExactKernel()) !=
           CGAL::ON_UNBOUNDED_SIDE;
  }
}

// Upper bound of the distance from (any point of) the interval point q to segment s.
double segment_distance_upper(const CI& q, const Segment& s) {
  const CI a = interval_point(s.a), b = interval_point(s.b), e = b - a, qa = q - a;
  double best = std::min(CGAL::sqrt(norm2(qa)).sup(), CGAL::sqrt(norm2(q - b)).sup());
  const Interval len2 = norm2(e), lambda = dot(qa, e);
  if (lambda.inf() >= 0 && (len2 - lambda).inf() >= 0)  // the foot lies on the segment
    best = std::min(best, (CGAL::abs(cross(e, qa)) / CGAL::sqrt(len2)).sup());
  return best;
}

// Lower bound of dist(piece, convex feature) by a separating axis u: the piece's hull lies in
// {x : <x, u> >= lo} and the feature in {x : <x, u> <= feature_hi}.
double axis_bound(const CurvePiece& piece, const CI& u, const Interval& feature_hi) {
  const Interval len = CGAL::sqrt(norm2(u));
  if (!(len.inf() > 0)) return 0;
  const double lo = piece.support(u).first;
  return std::max(0.0, ((Interval(lo) - feature_hi) / len).inf());
}

double segment_lower(const CurvePiece& piece, const Segment& s) {
  // Two separating axes, each valid: the edge's normal (exact from the binary64 vertices, so it
  // stays accurate however close the piece is), and the direction from the segment point
  // nearest the piece's centre towards the centre (the one that matters near a vertex).
  const Complex<double> c = piece.centre(), e = s.b - s.a;
  const CI a = interval_point(s.a), b = interval_point(s.b);
  CI normal{Interval(-e.im), Interval(e.re)};
  if (cross(e, c - s.a) < 0) normal = -normal;
  const double along_normal = axis_bound(piece, normal, max_of(dot(a, normal), dot(b, normal)));
  const double len2 = norm2(e), lambda = len2 > 0 ? dot(c - s.a, e) / len2 : 0.0;
  if (lambda > 0 && lambda < 1) return along_normal;  // the normal is the nearest direction
  const CI u = interval_point(c - (lambda <= 0 ? s.a : s.b));
  return std::max(along_normal, axis_bound(piece, u, max_of(dot(a, u), dot(b, u))));
}

struct Evaluator {
  const PHQuintic<double>& curve;
  std::vector<ZoneGeometry> zones;
  std::optional<PHQuintic<Rational>> exact;

  Complex<Rational> exact_point(double t) {
    if (!exact) exact = curve.convert<Rational>();
    return exact->point(Rational(t));
  }

  // Upper bound of dist(r(t), zone) with q enclosing r(t).
  double distance_upper(const CI& q, double t, const ZoneGeometry& z, double cap) {
    if (z.disc) {
      const Interval d = CGAL::sqrt(norm2(q - interval_point(z.centre))) - Interval(z.radius);
      return std::max(0.0, d.sup());
    }
    const std::array<double, 4> qb{q.re.inf(), q.im.inf(), q.re.sup(), q.im.sup()};
    if (box_distance(qb, z.box) == 0 && point_inside(z, q, [&] { return exact_point(t); })) return 0;
    double best = kInf;
    for (const Segment& s : z.edges)
      if (box_distance(qb, s.box) < std::min(best, cap)) best = std::min(best, segment_distance_upper(q, s));
    return best;
  }

  // Lower bound of dist(piece, zone); features farther (by boxes) than cap count as cap.
  double piece_lower(const CurvePiece& piece, const ZoneGeometry& z, double cap) {
    const std::array<double, 4> pb = piece.box();
    const double zone_gap = box_distance(pb, z.box);
    if (zone_gap >= cap) return zone_gap;
    if (z.disc) {
      const CI u = interval_point(piece.centre() - z.centre);
      const Interval hi = dot(interval_point(z.centre), u) + Interval(z.radius) * CGAL::sqrt(norm2(u));
      return axis_bound(piece, u, hi);
    }
    double lb = kInf;
    for (const Segment& s : z.edges) {
      const double gap = box_distance(pb, s.box);
      lb = std::min(lb, gap >= cap ? gap : std::max(gap, segment_lower(piece, s)));
    }
    // The hull meets no edge: the piece lies wholly inside or wholly outside.
    if (lb > 0 && zone_gap == 0 && point_inside(z, piece.p[0], [&] { return exact_point(piece.a); })) return 0;
    return lb;
  }
};

// Exact decision for one piece and one zone: dist(r(t), zone) >= d on [a, b], by the sign of
// polynomials in the exact coordinates x(t), y(t) (this phase runs only at near-tangency).
enum class Outcome { holds, fails, undecided };
using ExactXY = std::array<Bernstein<Rational>, 2>;

Bernstein<Rational> squared_distance_minus(const ExactXY& xy, const Complex<double>& c, const Rational& r2) {
  const Bernstein<Rational> dx = xy[0] - Bernstein<Rational>::constant(Rational(c.re));
  const Bernstein<Rational> dy = xy[1] - Bernstein<Rational>::constant(Rational(c.im));
  return dx * dx + dy * dy - Bernstein<Rational>::constant(r2);
}

// (r - a) . e and (r - a) x e for the edge a -> b, e = b - a.
std::array<Bernstein<Rational>, 2> edge_frame(const ExactXY& xy, const Segment& s) {
  const Rational ex = Rational(s.b.re) - Rational(s.a.re), ey = Rational(s.b.im) - Rational(s.a.im);
  const Bernstein<Rational> dx = xy[0] - Bernstein<Rational>::constant(Rational(s.a.re));
  const Bernstein<Rational> dy = xy[1] - Bernstein<Rational>::constant(Rational(s.a.im));
  return {ex * dx + ey * dy, ex * dy - ey * dx};
}

struct ExactDecider {
  double d;
  ExactXY whole;  // exact coordinates on [0, 1]
  ClearanceCertificate& cert;

  ExactXY on(double a, double b) const {
    return {whole[0].restrict(Rational(a), Rational(b)), whole[1].restrict(Rational(a), Rational(b))};
  }

  // The last failure's exact witness, when its binary64 rounding does not show it.
  std::optional<std::string> witness_exact;

  // Filtered proof that make(x, y) >= 0 on [a, b]: enclosures of the exact polynomial on
  // each piece (exact restriction, then rounding outward), exact decision where they fail.
  template <class Make>
  NonnegativityResult prove(double a, double b, const Make& make) {
    const auto interval_on = [&](double s, double t) { return make(on(s, t)).template convert<Interval>(); };
    NonnegativityResult r = prove_nonnegative(interval_on(a, b), [&] { return make(whole); }, a, b, interval_on);
    cert.nodes += r.nodes;
    cert.exact_fallback = true;
    witness_exact.reset();
    if (!r.holds && !r.witness_is_exact) witness_exact = r.witness_exact->get_str();
    return r;
  }

  Outcome disc(double a, double b, const ZoneGeometry& z, std::optional<double>& witness) {
    const Rational rr = Rational(z.radius) + Rational(d);
    const auto r = prove(a, b, [&](const ExactXY& xy) { return squared_distance_minus(xy, z.centre, rr * rr); });
    if (!r.holds) witness = r.witness_t;
    return r.holds ? Outcome::holds : Outcome::fails;
  }

  // dist(r, segment) >= d on [a, b]. Where the projection onto the edge's line certainly falls
  // before a, after b, or inside, the distance is |r - a|, |r - b| or |H| / |e|, each a
  // polynomial condition. Where it straddles an end, both conditions together are sufficient;
  // failing them, the piece is halved (and left undecided past a depth cap).
  Outcome segment(double a, double b, const Segment& s, std::optional<double>& witness, int depth = 0) {
    const ExactXY xy = on(a, b);
    const auto frame = edge_frame(xy, s);
    const Rational len2 = (Rational(s.b.re) - Rational(s.a.re)) * (Rational(s.b.re) - Rational(s.a.re)) +
                          (Rational(s.b.im) - Rational(s.a.im)) * (Rational(s.b.im) - Rational(s.a.im));
    const auto [lmin, lmax] = frame[0].range();
    const Rational d2 = Rational(d) * Rational(d);
    const auto vertex = [&](const Complex<double>& v) {
      return prove(a, b, [&](const ExactXY& p) { return squared_distance_minus(p, v, d2); });
    };
    const auto interior = [&] {
      return prove(a, b, [&](const ExactXY& p) {
        const auto f = edge_frame(p, s);
        return f[1] * f[1] - Bernstein<Rational>::constant(d2 * len2);
      });
    };
    const bool before = lmax < 0, after = lmin > len2, inside = lmin > 0 && lmax < len2;
    if (before || after || inside) {
      const NonnegativityResult r = before ? vertex(s.a) : after ? vertex(s.b) : interior();
      if (!r.holds) witness = r.witness_t;
      return r.holds ? Outcome::holds : Outcome::fails;
    }
    const NonnegativityResult line = interior();
    if (line.holds) {
      const bool near_a = lmin <= 0, near_b = lmax >= len2;
      const bool ok = (!near_a || vertex(s.a).holds) && (!near_b || vertex(s.b).holds);
      if (ok) return Outcome::holds;
    }
    const double mid = 0.5 * (a + b);
    if (depth >= 16 || !(mid > a && mid < b)) return Outcome::undecided;
    const Outcome left = segment(a, mid, s, witness, depth + 1);
    if (left == Outcome::fails) return left;
    const Outcome right = segment(mid, b, s, witness, depth + 1);
    if (right == Outcome::fails) return right;
    return left == Outcome::holds && right == Outcome::holds ? Outcome::holds : Outcome::undecided;
  }
};

struct Node {
  double lower;
  CurvePiece piece;
  bool operator<(const Node& o) const { return lower > o.lower; }  // min-heap
};

}  // namespace

ClearanceCertificate certify_clearance(const PHQuintic<double>& curve, std::span<const Zone> zones,
                                       double required, double tolerance) {
  ClearanceCertificate cert;
  cert.required = required;
  if (zones.empty()) {
    cert.certified = true;
    cert.lower = cert.upper = kInf;
    return cert;
  }
  CGAL::Protect_FPU_rounding<true> upward;
  Evaluator ev{curve, {}, std::nullopt};
  for (const Zone& z : zones) ev.zones.push_back(prepare(z));

  double ub = kInf;
  double ub_t = 0;
  const auto evaluate = [&](const CI& q, double t) {
    for (std::size_t k = 0; k < ev.zones.size(); ++k) {
      const double d = ev.distance_upper(q, t, ev.zones[k], ub);
      if (d < ub) { ub = d; ub_t = t; cert.nearest_zone = static_cast<int>(k); }
    }
  };
  const auto lower_of = [&](const CurvePiece& p) {
    double lb = kInf;
    for (const ZoneGeometry& z : ev.zones) lb = std::min(lb, ev.piece_lower(p, z, ub));
    return lb;
  };

  const CurvePiece root = whole_curve_piece(curve);
  evaluate(root.p[0], 0);
  evaluate(root.p[5], 1);
  std::priority_queue<Node> open;
  std::vector<Node> settled;  // pieces that need no further refinement
  open.push({lower_of(root), root});
  while (!open.empty() && ub > 0) {
    Node n = open.top();
    if (n.lower >= ub - tolerance) break;
    open.pop();
    ++cert.nodes;
    const double mid = 0.5 * (n.piece.a + n.piece.b);
    if (!(mid > n.piece.a && mid < n.piece.b)) { settled.push_back(n); continue; }
    auto [left, right] = n.piece.split();
    evaluate(right.p[0], mid);
    for (CurvePiece* c : {&left, &right}) {
      const double lb = std::max(n.lower, lower_of(*c));
      if (lb >= ub - tolerance) settled.push_back({lb, *c});
      else open.push({lb, *c});
    }
  }
  double lb = ub;
  if (!open.empty()) lb = std::min(lb, open.top().lower);
  for (const Node& n : settled) lb = std::min(lb, n.lower);
  if (ub == 0) lb = 0;
  cert.lower = lb;
  cert.upper = ub;

  if (required <= 0 || lb >= required) { cert.certified = true; return cert; }
  if (ub < required) { cert.witness_t = ub_t; return cert; }

  // The enclosure straddles the margin. Refine only the pieces whose lower bound is below it,
  // until they all clear it, a point below it turns up, or the budget is spent; what is left
  // is decided exactly, piece by piece and feature by feature.
  std::vector<Node> pending, work = std::move(settled);
  while (!open.empty()) { work.push_back(open.top()); open.pop(); }
  for (long budget = kDecisionBudget; !work.empty();) {
    Node n = std::move(work.back());
    work.pop_back();
    if (n.lower >= required) continue;
    const double mid = 0.5 * (n.piece.a + n.piece.b);
    if (budget-- <= 0 || !(mid > n.piece.a && mid < n.piece.b)) { pending.push_back(n); continue; }
    ++cert.nodes;
    auto [left, right] = n.piece.split();
    evaluate(right.p[0], mid);
    if (ub < required) {
      cert.upper = ub;
      cert.witness_t = ub_t;
      return cert;
    }
    for (CurvePiece* c : {&left, &right}) work.push_back({std::max(n.lower, lower_of(*c)), *c});
  }
  if (pending.empty()) {
    cert.certified = true;
    cert.lower = std::max(cert.lower, required);
    return cert;
  }
  const auto xy = curve.convert<Rational>().coordinates();
  ExactDecider exact{required, {xy[0], xy[1]}, cert, std::nullopt};
  bool undecided = false;
  for (const Node& n : pending) {
    if (n.lower >= required) continue;
    for (const ZoneGeometry& z : ev.zones) {
      if (ev.piece_lower(n.piece, z, required) >= required) continue;
      std::optional<double> witness;
      std::vector<Outcome> outcomes;
      if (z.disc) outcomes.push_back(exact.disc(n.piece.a, n.piece.b, z, witness));
      else
        for (const Segment& s : z.edges)
          if (std::max(box_distance(n.piece.box(), s.box), segment_lower(n.piece, s)) < required)
            outcomes.push_back(exact.segment(n.piece.a, n.piece.b, s, witness));
      for (Outcome o : outcomes) {
        if (o == Outcome::fails) {
          cert.witness_t = witness;  // proves min clearance < required
          cert.witness_exact = exact.witness_exact;
          cert.upper = std::min(cert.upper, required);
          return cert;
        }
        undecided = undecided || o == Outcome::undecided;
      }
    }
  }
  if (!undecided) {
    cert.certified = true;
    cert.lower = std::max(cert.lower, required);
  }
  return cert;
}

}  // namespace phplan
