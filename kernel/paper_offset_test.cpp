// The seed paper's safety test, decided exactly: does an offset curve r +- d N meet a zone's
// boundary? Each offset is X(t) / W(t) with degree-9 rational numerators; meeting an edge's
// line is a root of cross(e, X - a W) (degree 9) and meeting a circle a root of
// |X - c W|^2 - R^2 W^2 (degree 18). Roots are isolated exactly (Sturm), and an edge root
// counts when its point projects into the edge.
#include "certificates.h"
#include "offset.h"
#include "real_roots.h"


#include <CGAL/FPU.h>

#include <algorithm>
#include <variant>

namespace phplan {
namespace {

using B = Bernstein<Rational>;

B constant(double v) { return B::constant(Rational(v)); }

// Coefficient box of the offset's control points X_i / W_i (weights sigma_i > 0): the
// offset lies in their hull.
std::array<double, 4> offset_box(const RationalBezier<Rational>& o) {
  std::array<double, 4> b{1e308, 1e308, -1e308, -1e308};
  for (int i = 0; i <= o.w.degree(); ++i) {
    const Interval x = to_interval(Rational(o.x[i] / o.w[i])), y = to_interval(Rational(o.y[i] / o.w[i]));
    b[0] = std::min(b[0], x.inf()); b[2] = std::max(b[2], x.sup());
    b[1] = std::min(b[1], y.inf()); b[3] = std::max(b[3], y.sup());
  }
  return b;
}

bool boxes_overlap(const std::array<double, 4>& u, const std::array<double, 4>& v) {
  return u[0] <= v[2] && v[0] <= u[2] && u[1] <= v[3] && v[1] <= u[3];
}

// What interval subdivision of p on [0, 1] shows: no root at all, a certain sign change (a
// root) at parameter t, or neither (then exact isolation decides).
struct RootScan {
  bool no_root = false;
  std::optional<double> sign_change;
};
RootScan scan_roots(const B& p) {
  CGAL::Protect_FPU_rounding<true> upward;
  struct Piece { Bernstein<Interval> f; double a, b; int depth; };
  std::vector<Piece> stack{{p.convert<Interval>(), 0, 1, 0}};
  RootScan out;
  while (!stack.empty()) {
    Piece q = std::move(stack.back());
    stack.pop_back();
    const auto [lo, hi] = q.f.range();
    if (lo.inf() > 0 || hi.sup() < 0) continue;  // one strict sign: no root here
    const int n = q.f.degree();
    if ((q.f[0].sup() < 0 && q.f[n].inf() > 0) || (q.f[0].inf() > 0 && q.f[n].sup() < 0)) {
      // Bisect towards the root while the sign at the midpoint is certain.
      const bool rising = q.f[0].sup() < 0;
      for (int k = 0; k < 60 && q.b - q.a > 0x1p-45; ++k) {
        auto [left, right] = q.f.split(Interval(0.5));
        const Interval at_mid = left[n];
        const double mid = 0.5 * (q.a + q.b);
        if (at_mid.inf() > 0) q = rising ? Piece{std::move(left), q.a, mid, 0} : Piece{std::move(right), mid, q.b, 0};
        else if (at_mid.sup() < 0) q = rising ? Piece{std::move(right), mid, q.b, 0} : Piece{std::move(left), q.a, mid, 0};
        else break;
      }
      out.sign_change = 0.5 * (q.a + q.b);
      return out;
    }
    if (q.depth == 16) return out;  // undecided: leave it to exact isolation
    auto [left, right] = q.f.split(Interval(0.5));
    const double mid = 0.5 * (q.a + q.b);
    stack.push_back({std::move(right), mid, q.b, q.depth + 1});
    stack.push_back({std::move(left), q.a, mid, q.depth + 1});
  }
  out.no_root = true;
  return out;
}

// A root of p in [0, 1] (isolated to a tiny interval) at which the predicate `counts` holds,
// judged on the whole isolating interval by Bernstein ranges. `any_root` says every root
// counts, so a sign change seen in intervals settles it.
std::optional<double> counted_root(const B& p, const std::function<bool(const Rational&, const Rational&)>& counts,
                                   bool any_root = false) {
  const RootScan scan = scan_roots(p);
  if (scan.no_root) return std::nullopt;
  if (any_root && scan.sign_change) return scan.sign_change;
  for (const auto& [lo, hi] : isolate_roots(p.to_power(), Rational(0), Rational(1), Rational(1, 1L << 40)))
    if (counts(lo, hi)) return Rational((lo + hi) / 2).get_d();
  return std::nullopt;
}

}  // namespace

OffsetCrossing paper_offset_test(const PHQuintic<double>& curve, std::span<const Zone> zones, double d) {
  const PHQuintic<Rational> exact = curve.convert<Rational>();
  const std::array<RationalBezier<Rational>, 2> offsets{offset_curve(exact, Rational(d)), offset_curve(exact, Rational(-d))};
  const std::array<std::array<double, 4>, 2> boxes{offset_box(offsets[0]), offset_box(offsets[1])};
  // Zones in order, both sides of each: the report names the lowest-index zone met.
  for (std::size_t k = 0; k < zones.size(); ++k) {
    for (int s = 0; s < 2; ++s) {
      const int side = s == 0 ? +1 : -1;
      const RationalBezier<Rational>& o = offsets[s];
      const auto& box = boxes[s];
      std::optional<double> t;
      if (const auto* disc = std::get_if<DiscZone>(&zones[k])) {
        const std::array<double, 4> zb{disc->center.re - disc->radius, disc->center.im - disc->radius,
                                       disc->center.re + disc->radius, disc->center.im + disc->radius};
        if (!boxes_overlap(box, zb)) continue;
        const B dx = o.x - constant(disc->center.re) * o.w, dy = o.y - constant(disc->center.im) * o.w;
        const B g = dx * dx + dy * dy - (Rational(disc->radius) * Rational(disc->radius)) * (o.w * o.w);
        t = counted_root(g, [](const Rational&, const Rational&) { return true; }, true);
      } else {
        const auto& v = std::get<PolygonZone>(zones[k]).vertices;
        for (std::size_t i = 0; i < v.size() && !t; ++i) {
          const Complex<double> a = v[i], b = v[(i + 1) % v.size()];
          const std::array<double, 4> eb{std::min(a.re, b.re), std::min(a.im, b.im), std::max(a.re, b.re),
                                         std::max(a.im, b.im)};
          if (!boxes_overlap(box, eb)) continue;
          const Rational ex = Rational(b.re) - Rational(a.re), ey = Rational(b.im) - Rational(a.im);
          const B dx = o.x - constant(a.re) * o.w, dy = o.y - constant(a.im) * o.w;
          const B side_of_line = ex * dy - ey * dx;              // cross(e, o - a) W
          const B along = ex * dx + ey * dy;                     // dot(e, o - a) W
          const B beyond = along - (ex * ex + ey * ey) * o.w;    // (dot - |e|^2) W
          // The root's point lies on the edge unless `along` or `beyond` certainly has the
          // wrong sign over the isolating interval (touching an end counts as meeting).
          t = counted_root(side_of_line, [&](const Rational& lo, const Rational& hi) {
            const B al = lo == hi ? B::constant(along(lo)) : along.restrict(lo, hi);
            const B be = lo == hi ? B::constant(beyond(lo)) : beyond.restrict(lo, hi);
            return !(al.range().second < 0) && !(be.range().first > 0);
          });
        }
      }
      if (t) return {true, static_cast<int>(k), side, t};
    }
  }
  return {};
}

}  // namespace phplan
