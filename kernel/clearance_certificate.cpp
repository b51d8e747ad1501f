// Clearance certificate: branch and bound over parameter pieces for the signed distance to the
// zones (the distance outside, minus the depth inside): control hulls in interval arithmetic
// give lower bounds, interval point evaluations upper bounds. Only when the enclosure straddles
// the required margin is it decided exactly, per piece and zone, by the signs of Bernstein
// polynomials. The one CGAL translation unit of the kernel: exact point-in-polygon predicates
// (interval filter first, exact rationals when it is uncertain).
#include "certificates.h"
#include "clearance_search.h"
#include "curve_piece.h"
#include "nonnegativity.h"
#include "real_roots.h"
#include "zone_distance.h"

#include <CGAL/FPU.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Uncertain.h>
#include <CGAL/mpq_class.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <variant>
#include <vector>

namespace phplan {
namespace {

using CI = Complex<Interval>;
using IntervalKernel = CGAL::Simple_cartesian<Interval>;
using ExactKernel = CGAL::Simple_cartesian<Rational>;
constexpr double kInf = std::numeric_limits<double>::infinity();
// The narrowest enclosure asked for, in ulps of the coordinates' magnitude.
constexpr double kUlpsOfMagnitude = 64;
// Halvings of a piece the exact decision may need before it reports `undecided`.
constexpr int kExactDepth = 16;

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

}  // namespace

struct PlanarZoneDistance::Geometry {
  bool disc = false;
  Complex<double> centre;
  double radius = 0;
  std::vector<Complex<double>> vertices;
  std::vector<Segment> edges;  // edge k runs from vertex k to vertex k + 1
  std::array<double, 4> box;
  std::vector<IntervalKernel::Point_2> interval_polygon;  // the vertices for CGAL's interval filter
};

namespace {

using ZoneGeometry = PlanarZoneDistance::Geometry;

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

// Square roots rounded up and down under the upward rounding in force (CGAL's interval sqrt
// switches the rounding mode twice, which dominated the search): sqrt(x) rounds up, and so
// does -x / sqrt(x), whose negation is then at most x / sqrt(x) <= sqrt(x).
double upper_sqrt(double x) { return std::sqrt(x); }
double lower_sqrt(double x) { return !(x > 0) ? 0.0 : x == kInf ? kInf : -(-x / std::sqrt(x)); }
Interval sqrt_of(const Interval& x) { return {lower_sqrt(x.inf()), upper_sqrt(x.sup())}; }

// Lower bounds of the squared distance and of the distance between two axis-aligned boxes
// (box_distance, without its interval square root).
double box_distance2(const std::array<double, 4>& u, const std::array<double, 4>& v) {
  const auto gap = [](double lo1, double hi1, double lo2, double hi2) {
    return Interval(std::max({0.0, (Interval(lo2) - Interval(hi1)).inf(), (Interval(lo1) - Interval(hi2)).inf()}));
  };
  const Interval dx = gap(u[0], u[2], v[0], v[2]), dy = gap(u[1], u[3], v[1], v[3]);
  return (dx * dx + dy * dy).inf();
}
double box_gap(const std::array<double, 4>& u, const std::array<double, 4>& v) { return lower_sqrt(box_distance2(u, v)); }

// Upper bound of the squared distance from (any point of) the interval point q to segment s.
double segment_distance2_upper(const CI& q, const Segment& s) {
  const CI a = interval_point(s.a), b = interval_point(s.b), e = b - a, qa = q - a;
  double best = std::min(norm2(qa).sup(), norm2(q - b).sup());
  const Interval len2 = norm2(e), lambda = dot(qa, e);
  if (lambda.inf() >= 0 && (len2 - lambda).inf() >= 0)  // the foot lies on the segment
    best = std::min(best, (CGAL::square(cross(e, qa)) / len2).sup());
  return best;
}

// Lower bound of the distance from (every point of) the interval point q to segment s.
double segment_distance_lower(const CI& q, const Segment& s) {
  const CI a = interval_point(s.a), b = interval_point(s.b), e = b - a, qa = q - a;
  const Interval len2 = norm2(e), lambda = dot(qa, e);
  if (lambda.sup() < 0) return sqrt_of(norm2(qa)).inf();
  if ((lambda - len2).inf() > 0) return sqrt_of(norm2(q - b)).inf();
  return (CGAL::abs(cross(e, qa)) / sqrt_of(len2)).inf();  // the distance to the edge's line
}

// Lower bound of dist(piece, convex feature) by a separating axis u: the piece's hull lies in
// {x : <x, u> >= lo} and the feature in {x : <x, u> <= feature_hi}.
double axis_bound(const CurvePiece& piece, const CI& u, const Interval& feature_hi) {
  const Interval len = sqrt_of(norm2(u));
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

// Lower bound of dist(piece, edge s) (0 when the hull may meet it).
double edge_gap(const CurvePiece& piece, const Segment& s) {
  return std::max(box_gap(piece.box(), s.box), segment_lower(piece, s));
}

// Upper bound of the depth of any point of the piece in the polygon: the distance to the
// boundary is at most the distance to any one edge, which is convex, so over the control hull
// it is largest at a control point.
double depth_upper(const CurvePiece& piece, const ZoneGeometry& z) {
  double best2 = kInf;
  for (const Segment& s : z.edges) {
    double worst2 = 0;
    for (const CI& q : piece.p) {
      worst2 = std::max(worst2, segment_distance2_upper(q, s));
      if (worst2 >= best2) break;
    }
    best2 = std::min(best2, worst2);
  }
  return upper_sqrt(best2);
}

// Upper bound of the signed distance from (every point of) q to the zone; exact_q gives the
// point q encloses when rounding cannot place it. Outside a polygon, edges farther (by boxes)
// than cap are skipped.
double distance_upper(const ZoneGeometry& z, const CI& q, const ExactPoint& exact_q, double cap) {
  if (z.disc) return (sqrt_of(norm2(q - interval_point(z.centre))) - Interval(z.radius)).sup();
  const std::array<double, 4> qb{q.re.inf(), q.im.inf(), q.re.sup(), q.im.sup()};
  if (box_distance2(qb, z.box) == 0 && point_inside(z, q, exact_q)) {
    // In the closed polygon: minus a lower bound of the distance to the boundary.
    double depth = kInf;
    for (const Segment& s : z.edges) {
      const double gap = box_gap(qb, s.box);
      if (gap < depth) depth = std::min(depth, std::max(gap, segment_distance_lower(q, s)));
    }
    return 0.0 - depth;
  }
  double best = kInf;
  for (const Segment& s : z.edges) {
    const double limit = std::min(best, cap);  // its square rounds up: the test stays valid
    if (limit > 0 && box_distance2(qb, s.box) < limit * limit) best = std::min(best, upper_sqrt(segment_distance2_upper(q, s)));
  }
  return best;
}

// Lower bound of the signed distance from the piece to the zone; a zone or edge whose box is
// outside the piece's box and at least cap away counts as its box distance.
double piece_lower(const ZoneGeometry& z, const CurvePiece& piece, const ExactPoint& exact_start, double cap) {
  const std::array<double, 4> pb = piece.box();
  const double zone_gap = box_gap(pb, z.box);
  if (zone_gap > 0 && zone_gap >= cap) return zone_gap;
  if (z.disc) {
    // min |q - c| over the hull (by the axis from the centre towards the piece) minus R.
    const CI u = interval_point(piece.centre() - z.centre);
    const Interval len = sqrt_of(norm2(u));
    double nearest = 0;
    if (len.inf() > 0)
      nearest = std::max(0.0, ((Interval(piece.support(u).first) - dot(interval_point(z.centre), u)) / len).inf());
    return (Interval(nearest) - Interval(z.radius)).inf();
  }
  double boundary_gap = kInf;
  for (const Segment& s : z.edges) {
    const double gap = box_gap(pb, s.box);
    boundary_gap = std::min(boundary_gap, gap > 0 && gap >= cap ? gap : std::max(gap, segment_lower(piece, s)));
  }
  // A hull that meets no edge lies wholly outside or wholly inside.
  if (boundary_gap > 0 && (zone_gap > 0 || !point_inside(z, piece.p[0], exact_start))) return boundary_gap;
  return -depth_upper(piece, z);
}

// The exact point of xy at the binary64 parameter t.
Complex<Rational> point_of(const ExactXY& xy, double t) {
  const Rational r(t);
  return {xy[0](r), xy[1](r)};
}

// ---- The exact decision: signed distance >= d on a piece, for one zone --------------------

using Outcome = ClearanceOutcome;
using Violation = ClearanceViolation;
using Decision = ClearanceDecision;
const Decision kHolds{Outcome::holds, std::nullopt};
const Decision kUndecided{Outcome::undecided, std::nullopt};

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

Rational squared_length(const Segment& s) {
  const Rational ex = Rational(s.b.re) - Rational(s.a.re), ey = Rational(s.b.im) - Rational(s.a.im);
  return ex * ex + ey * ey;
}

CurvePiece hull_of(const ExactXY& xy, double a, double b) {
  CurvePiece piece{a, b, {}};
  for (int i = 0; i < 6; ++i) piece.p[i] = {to_interval(xy[0][i]), to_interval(xy[1][i])};
  return piece;
}

RationalPolynomial product(const RationalPolynomial& p, const RationalPolynomial& q) {
  RationalPolynomial r(p.size() + q.size() - 1, Rational(0));
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < q.size(); ++j) r[i + j] += p[i] * q[j];
  return r;
}

// A point s of [0, 1] with f(s) > 0 and g(s) > 0, exactly. Between the sign changes of f and
// g (the real roots of their odd-multiplicity parts, isolated together) the signs are constant
// up to isolated zeros; one cell is probed at a single point only where two isolating
// intervals touch, and if that point is such a zero the answer is `undecided`.
struct CommonPositive {
  std::optional<Rational> at;
  bool undecided = false;
};
CommonPositive common_positive_point(const RationalPolynomial& f0, const RationalPolynomial& g0) {
  const RationalPolynomial f = trimmed(f0), g = trimmed(g0);
  if (f.empty() || g.empty()) return {};
  const RationalPolynomial odd_f = odd_multiplicity_part(f), odd_g = odd_multiplicity_part(g);
  // f / odd_f has real roots of even multiplicity only: its sign is that of its leading term.
  const int sf = sgn(f.back()) * sgn(odd_f.back()), sg = sgn(g.back()) * sgn(odd_g.back());
  const auto positive_cell = [&](const Rational& s) {
    return sf * sgn(evaluate(odd_f, s)) > 0 && sg * sgn(evaluate(odd_g, s)) > 0;
  };
  const auto positive = [&](const Rational& s) { return evaluate(f, s) > 0 && evaluate(g, s) > 0; };
  const RationalPolynomial changes = product(odd_f, odd_g);
  std::vector<Rational> cuts{Rational(0)};
  for (const auto& [lo, hi] : isolate_roots(changes, Rational(0), Rational(1), Rational(1, 8))) {
    cuts.push_back(lo);
    cuts.push_back(hi);
  }
  cuts.push_back(Rational(1));
  CommonPositive out;
  for (std::size_t i = 0; i + 1 < cuts.size(); i += 2) {
    const Rational &x = cuts[i], &y = cuts[i + 1];
    if (x == y) {
      if (evaluate(changes, x) == 0 || !positive_cell(x)) continue;
      if (positive(x)) return {x};
      out.undecided = true;
    } else if (positive_cell((x + y) / 2)) {
      // f and g vanish together at no more than deg f + deg g <= 10 points of the cell.
      for (int k = 1; k <= 16; ++k)
        if (const Rational s = x + (y - x) * Rational(k, 17); positive(s)) return {s};
    }
  }
  return out;
}

// The polygon in exact coordinates and its orientation (+1 counter-clockwise: the inner side
// of each edge is its left).
struct ExactPolygon {
  std::vector<ExactKernel::Point_2> points;
  int orientation;
  explicit ExactPolygon(const ZoneGeometry& z)
      : points(kernel_polygon<ExactKernel>(z.vertices)),
        orientation(CGAL::orientation_2(points.begin(), points.end(), ExactKernel()) == CGAL::COUNTERCLOCKWISE ? 1 : -1) {}
  CGAL::Bounded_side side(const Complex<Rational>& q) const {
    return CGAL::bounded_side_2(points.begin(), points.end(), ExactKernel::Point_2(q.re, q.im), ExactKernel());
  }
};

struct ExactDecider {
  double d;
  ExactXY whole;  // exact coordinates on [0, 1]
  ClearanceCertificate& cert;
  // For a spatial curve's projection (decide_lifted_clearance): z - level on [0, 1], the
  // vertical offset from the zone's footprint lifted to that level; the distances decided are
  // then 3D ones, to the footprint's boundary at that level.
  std::optional<Bernstein<Rational>> lift = std::nullopt;

  ExactXY on(double a, double b) const {
    return {whole[0].restrict(Rational(a), Rational(b)), whole[1].restrict(Rational(a), Rational(b))};
  }
  Complex<Rational> point(const Rational& t) const { return {whole[0](t), whole[1](t)}; }
  // The squared lift on [a, b] (on [0, 1] when whole), if any.
  std::optional<Bernstein<Rational>> lift2(double a, double b, bool whole_curve) const {
    if (!lift) return std::nullopt;
    const Bernstein<Rational> w = whole_curve ? *lift : lift->restrict(Rational(a), Rational(b));
    return w * w;
  }

  // Filtered proof that make(x, y, w^2) >= 0 on the dyadic interval [a, b] (see dyadic_runs):
  // enclosures of the exact polynomial on each piece (exact restriction, then rounding
  // outward), exact decision where they fail.
  template <class Make>
  NonnegativityResult prove(double a, double b, const Make& make) {
    const auto interval_on = [&](double s, double t) { return make(on(s, t), lift2(s, t, false)).template convert<Interval>(); };
    NonnegativityResult r =
        prove_nonnegative(interval_on(a, b), [&] { return make(whole, lift2(0, 1, true)); }, a, b, interval_on);
    cert.nodes += r.nodes;
    cert.exact_fallback = true;
    return r;
  }
  static Violation violation_of(const NonnegativityResult& r) {
    return {*r.witness_t, r.witness_is_exact ? std::nullopt : r.witness_exact};
  }
  template <class Make>
  Decision decide(double a, double b, const Make& make) {
    const NonnegativityResult r = prove(a, b, make);
    return r.holds ? kHolds : Decision{Outcome::fails, violation_of(r)};
  }
  using Lift2 = std::optional<Bernstein<Rational>>;
  static Bernstein<Rational> plus(Bernstein<Rational> f, const Lift2& w2) { return w2 ? f + *w2 : f; }

  // sd >= d for a disc: |r - c|^2 - (R + d)^2 >= 0. Lifted, for r outside the disc:
  // (|r - c| - R)^2 + w^2 >= d^2, i.e. G = |r - c|^2 - R^2 - d^2 + w^2 >= 0 and
  // G^2 - 4 R^2 (d^2 - w^2) >= 0 (docs/math.md).
  Decision disc(double a, double b, const ZoneGeometry& z) {
    const Rational rr = Rational(z.radius) + Rational(d);
    if (!lift) return decide(a, b, [&](const ExactXY& xy, const Lift2&) { return squared_distance_minus(xy, z.centre, rr * rr); });
    const Rational r2 = Rational(z.radius) * Rational(z.radius), d2 = Rational(d) * Rational(d);
    const auto g = [&](const ExactXY& xy, const Lift2& w2) { return squared_distance_minus(xy, z.centre, r2 + d2) + *w2; };
    if (const Decision first = decide(a, b, g); first.outcome != Outcome::holds) return first;
    return decide(a, b, [&](const ExactXY& xy, const Lift2& w2) {
      const Bernstein<Rational> gv = g(xy, w2);
      return gv * gv - Rational(4) * r2 * (Bernstein<Rational>::constant(d2) - *w2);
    });
  }

  // dist(r, segment) >= d on [a, b] (d > 0). Where the projection onto the edge's line
  // certainly falls before a, after b, or inside, the distance is |r - a|, |r - b| or |H| / |e|,
  // each a polynomial condition. Where it straddles an end, both conditions together are
  // sufficient; failing them, the piece is halved (and left undecided past a depth cap).
  // Lifted, w^2 adds to each squared distance.
  Decision segment(double a, double b, const Segment& s, int depth = 0) {
    const auto [lmin, lmax] = edge_frame(on(a, b), s)[0].range();
    const Rational len2 = squared_length(s), d2 = Rational(d) * Rational(d);
    const auto vertex = [&](const Complex<double>& v) {
      return decide(a, b, [&](const ExactXY& p, const Lift2& w2) { return plus(squared_distance_minus(p, v, d2), w2); });
    };
    const auto interior = [&] {
      return decide(a, b, [&](const ExactXY& p, const Lift2& w2) {
        const auto f = edge_frame(p, s);
        const Bernstein<Rational> h = f[1] * f[1] - Bernstein<Rational>::constant(d2 * len2);
        return w2 ? h + len2 * *w2 : h;
      });
    };
    if (lmax < 0) return vertex(s.a);
    if (lmin > len2) return vertex(s.b);
    if (lmin > 0 && lmax < len2) return interior();
    if (interior().outcome == Outcome::holds && (lmin > 0 || vertex(s.a).outcome == Outcome::holds) &&
        (lmax < len2 || vertex(s.b).outcome == Outcome::holds))
      return kHolds;
    return halved(a, b, depth, [&](double s0, double s1, int k) { return segment(s0, s1, s, k); });
  }

  // dist(r, every edge whose gap to the hull may be below d) >= d on [a, b].
  Decision edges(double a, double b, const ZoneGeometry& z, const CurvePiece& hull) {
    bool undecided = false;
    for (const Segment& s : z.edges) {
      if (edge_gap(hull, s) >= d) continue;
      const Decision r = segment(a, b, s);
      if (r.outcome == Outcome::fails) return r;
      undecided = undecided || r.outcome == Outcome::undecided;
    }
    return undecided ? kUndecided : kHolds;
  }

  // The halves of [a, b] decided by `half`: fails if either fails, holds if both hold.
  template <class Half>
  static Decision halved(double a, double b, int depth, const Half& half) {
    const double mid = 0.5 * (a + b);
    if (depth >= kExactDepth || !(mid > a && mid < b)) return kUndecided;
    const Decision left = half(a, mid, depth + 1);
    if (left.outcome == Outcome::fails) return left;
    const Decision right = half(mid, b, depth + 1);
    if (right.outcome == Outcome::fails) return right;
    return left.outcome == Outcome::holds && right.outcome == Outcome::holds ? kHolds : kUndecided;
  }

  // sd >= 0 for a polygon on [a, b]: the curve is never strictly inside. Near the control hull
  // H, a model region W stands for the polygon P: the inner half-plane of one edge, or at a
  // vertex the wedge of its two edges (their intersection at a convex vertex, their union at a
  // reflex one). It is valid when every other edge misses H and H meets the boundary of W only
  // on the model's edges, away from their far ends: then, as H is connected, int W and int P
  // agree on H unless H misses the boundary of P altogether, and then H lies wholly inside or
  // wholly outside P, which an exact point-in-polygon test at one point tells. So the curve
  // enters P iff it enters W and the point where it does is inside P, or it never enters W and
  // r(a) is inside P (docs/math.md).
  Decision stays_outside(double a, double b, const ZoneGeometry& z, const ExactPolygon& poly, int depth = 0) {
    const ExactXY xy = on(a, b);
    const CurvePiece hull = hull_of(xy, a, b);
    std::vector<std::size_t> near;
    for (std::size_t k = 0; k < z.edges.size(); ++k)
      if (!(edge_gap(hull, z.edges[k]) > 0)) near.push_back(k);
    switch (const ModelVerdict m = enters_model(a, b, xy, z, poly, near); m.kind) {
      case ModelVerdict::kEnters: return confirm_inside(*m.at, poly);
      case ModelVerdict::kNever:
        return poly.side(point(Rational(a))) == CGAL::ON_BOUNDED_SIDE ? Decision{Outcome::fails, Violation{a, {}}}
                                                                       : kHolds;
      case ModelVerdict::kUndecided: return kUndecided;
      case ModelVerdict::kInapplicable: break;
    }
    return halved(a, b, depth, [&](double s0, double s1, int k) { return stays_outside(s0, s1, z, poly, k); });
  }

  struct ModelVerdict {
    enum Kind { kInapplicable, kNever, kEnters, kUndecided } kind;
    std::optional<Violation> at;  // kEnters: a parameter where r is strictly inside W
  };

  // A point strictly inside W is off the boundary of P (which meets H only on W's boundary),
  // so it is inside P, or else H lies wholly outside P.
  Decision confirm_inside(const Violation& v, const ExactPolygon& poly) const {
    if (poly.side(point(v.parameter())) != CGAL::ON_BOUNDED_SIDE) return kHolds;
    if (v.exact && poly.side(point(Rational(v.t))) == CGAL::ON_BOUNDED_SIDE) return {Outcome::fails, Violation{v.t, {}}};
    return {Outcome::fails, v};
  }

  ModelVerdict enters_model(double a, double b, const ExactXY& xy, const ZoneGeometry& z, const ExactPolygon& poly,
                            const std::vector<std::size_t>& near) {
    if (near.empty()) return {ModelVerdict::kNever, {}};
    const Rational outward(-poly.orientation);
    // Positive on the inner side of edge k, on the piece.
    const auto inner = [&](std::size_t k) { return Rational(poly.orientation) * edge_frame(xy, z.edges[k])[1]; };
    const auto half_plane = [&](std::size_t k) -> ModelVerdict {
      const NonnegativityResult r =
          prove(a, b, [&](const ExactXY& p, const Lift2&) { return outward * edge_frame(p, z.edges[k])[1]; });
      if (r.holds) return {ModelVerdict::kNever, {}};
      return {ModelVerdict::kEnters, violation_of(r)};
    };
    // The projections of H onto edge k's line, exactly (the control points' span).
    const auto along = [&](std::size_t k) { return edge_frame(xy, z.edges[k])[0].range(); };
    if (near.size() == 1) {
      const auto [lo, hi] = along(near[0]);
      if (lo > 0 && hi < squared_length(z.edges[near[0]])) return half_plane(near[0]);
    }
    const std::size_t n = z.edges.size();
    for (const std::size_t v : {near[0], (near[0] + 1) % n}) {
      const std::size_t in = (v + n - 1) % n, out = v;  // the edges ending and starting at vertex v
      bool local = near.size() <= 2;
      for (const std::size_t k : near) local = local && (k == in || k == out);
      if (!local || !(along(in).first > 0 && along(out).second < squared_length(z.edges[out]))) continue;
      const Segment &e_in = z.edges[in], &e_out = z.edges[out];
      const Rational turn = (Rational(e_in.b.re) - Rational(e_in.a.re)) * (Rational(e_out.b.im) - Rational(e_out.a.im)) -
                            (Rational(e_in.b.im) - Rational(e_in.a.im)) * (Rational(e_out.b.re) - Rational(e_out.a.re));
      const ModelVerdict first = half_plane(in);
      if (poly.orientation * sgn(turn) < 0)  // reflex: W is the union of the half-planes
        return first.kind == ModelVerdict::kEnters ? first : half_plane(out);
      // Convex: W is their intersection; one half-plane never entered settles it.
      if (first.kind == ModelVerdict::kNever) return first;
      if (const ModelVerdict second = half_plane(out); second.kind == ModelVerdict::kNever) return second;
      const CommonPositive c = common_positive_point(inner(in).to_power(), inner(out).to_power());
      if (c.undecided) return {ModelVerdict::kUndecided, {}};
      if (!c.at) return {ModelVerdict::kNever, {}};
      const Rational t = Rational(a) + *c.at * (Rational(b) - Rational(a));
      return {ModelVerdict::kEnters, Violation{t.get_d(), t}};
    }
    return {ModelVerdict::kInapplicable, {}};
  }
};

struct Node {
  double lower;
  CurvePiece piece;
  bool operator<(const Node& o) const { return lower > o.lower; }  // min-heap
};

}  // namespace

std::vector<std::pair<double, double>> dyadic_runs(std::vector<std::pair<double, double>> pieces) {
  std::sort(pieces.begin(), pieces.end());
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 0; i < pieces.size();) {
    double a = pieces[i].first, b = pieces[i].second;
    for (++i; i < pieces.size() && pieces[i].first == b; ++i) b = pieces[i].second;
    while (a < b) {
      double size = 1;  // the largest power of two that a is a multiple of and that fits
      while (std::fmod(a, size) != 0 || a + size > b) size *= 0.5;
      out.emplace_back(a, a + size);
      a += size;
    }
  }
  return out;
}

PlanarZoneDistance::PlanarZoneDistance(const Zone& zone) : g_(std::make_shared<const Geometry>(prepare(zone))) {}
const std::array<double, 4>& PlanarZoneDistance::box() const { return g_->box; }
double PlanarZoneDistance::upper(const Complex<Interval>& q, const ExactPoint& exact_q, double cap) const {
  return distance_upper(*g_, q, exact_q, cap);
}
double PlanarZoneDistance::lower(const CurvePiece& piece, const ExactPoint& exact_start, double cap) const {
  return piece_lower(*g_, piece, exact_start, cap);
}
bool PlanarZoneDistance::contains(const Complex<Rational>& q) const {
  if (g_->disc) {
    const Rational dx = q.re - Rational(g_->centre.re), dy = q.im - Rational(g_->centre.im), r(g_->radius);
    return dx * dx + dy * dy <= r * r;
  }
  return ExactPolygon(*g_).side(q) != CGAL::ON_UNBOUNDED_SIDE;
}
std::optional<Rational> PlanarZoneDistance::boundary_distance2(const Complex<Rational>& q) const {
  if (g_->disc) return std::nullopt;
  std::optional<Rational> best;
  for (const Segment& s : g_->edges) {
    const Rational ax(s.a.re), ay(s.a.im), ex = Rational(s.b.re) - ax, ey = Rational(s.b.im) - ay;
    const Rational qx = q.re - ax, qy = q.im - ay, len2 = ex * ex + ey * ey, along = qx * ex + qy * ey;
    Rational d2;
    if (along <= 0 || len2 == 0) d2 = qx * qx + qy * qy;
    else if (along >= len2) d2 = (qx - ex) * (qx - ex) + (qy - ey) * (qy - ey);
    else d2 = (qx * ey - qy * ex) * (qx * ey - qy * ex) / len2;
    if (!best || d2 < *best) best = d2;
  }
  return best;
}

ClearanceDecision decide_lifted_clearance(const ExactXY& xy, const Bernstein<Rational>& lift, double a, double b,
                                          const PlanarZoneDistance& zone, double d, ClearanceCertificate& cert) {
  const ZoneGeometry& z = zone.geometry();
  ExactDecider exact{d, xy, cert, lift};
  if (z.disc) return exact.disc(a, b, z);
  return exact.edges(a, b, z, hull_of(exact.on(a, b), a, b));
}

ClearanceDecision decide_planar_clearance(const ExactXY& xy, double a, double b, const PlanarZoneDistance& zone,
                                          double d, ClearanceCertificate& cert) {
  const ZoneGeometry& z = zone.geometry();
  ExactDecider exact{d, xy, cert};
  const CurvePiece piece = hull_of(exact.on(a, b), a, b);
  if (piece_lower(z, piece, [&] { return exact.point(Rational(a)); }, d) >= d) return kHolds;
  if (z.disc) return exact.disc(a, b, z);
  if (d == 0) return exact.stays_outside(a, b, z, ExactPolygon(z));
  // dist(r, boundary) >= d > 0 on the piece keeps it on one side of the boundary, the side
  // r(a) is on (in the planar certificate always the outside: r(a) was evaluated and had an
  // upper bound >= d > 0, which no point of a polygon has; not so for a spatial curve's
  // projection, which may fly over the zone).
  const ExactPolygon poly(z);
  if (poly.side(exact.point(Rational(a))) != CGAL::ON_UNBOUNDED_SIDE)
    return {Outcome::fails, Violation{a, std::nullopt}};
  return exact.edges(a, b, z, piece);
}

ClearanceCertificate certify_clearance(const PHQuintic<double>& curve, std::span<const Zone> zones,
                                       double required, double tolerance) {
  if (!(required >= 0)) throw std::invalid_argument("certify_clearance: required must be >= 0");
  ClearanceCertificate cert;
  cert.required = required;
  if (zones.empty()) {
    cert.certified = true;
    cert.lower = cert.upper = kInf;
    return cert;
  }
  CGAL::Protect_FPU_rounding<true> upward;
  std::vector<PlanarZoneDistance> planar(zones.begin(), zones.end());
  std::optional<ExactXY> exact_xy;  // built on first use
  const auto exact_at = [&](double t) {
    return [&exact_xy, &curve, t] {
      if (!exact_xy) exact_xy = curve.convert<Rational>().coordinates();
      return point_of(*exact_xy, t);
    };
  };
  ClearanceUpper best{kInf};
  const auto evaluate = [&](const CI& q, double t) {
    for (std::size_t k = 0; k < planar.size(); ++k) {
      const double d = planar[k].upper(q, exact_at(t), best.value);
      if (d < best.value) best = {d, t, static_cast<int>(k)};
    }
  };
  const auto lower_of = [&](const CurvePiece& p, double cap) {
    double lb = kInf;
    for (const PlanarZoneDistance& z : planar) lb = std::min(lb, z.lower(p, exact_at(p.a), cap));
    return lb;
  };

  const CurvePiece root = whole_curve_piece(curve);
  // Coordinates are binary64 values of up to this magnitude: no enclosure is narrower than a
  // few of their ulps (at 1e12 one ulp is 1.2e-4), so ask for no less.
  double magnitude = 0;
  for (double v : root.box()) magnitude = std::max(magnitude, std::abs(v));
  for (const PlanarZoneDistance& z : planar) for (double v : z.box()) magnitude = std::max(magnitude, std::abs(v));
  tolerance = std::max(tolerance, kUlpsOfMagnitude * std::numeric_limits<double>::epsilon() * magnitude);
  evaluate(root.p[0], 0);
  evaluate(root.p[5], 1);
  const auto pending = clearance_branch_and_bound(root, required, tolerance, best, cert, lower_of,
                                                  [&](const CurvePiece& p) { evaluate(p.p[0], p.a); });
  if (pending.empty()) return cert;

  // What is left is decided exactly, piece by piece and zone by zone.
  if (!exact_xy) exact_xy = curve.convert<Rational>().coordinates();
  decide_pending(pending, planar.size(), cert, [&](std::size_t k, double a, double b) {
    return decide_planar_clearance(*exact_xy, a, b, planar[k], required, cert);
  });
  return cert;
}

}  // namespace phplan
