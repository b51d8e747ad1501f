// A piece r([a, b]) of a PH quintic as the Bézier control points of the reparametrised piece,
// in interval arithmetic; by the convex-hull property the piece lies in their hull. Used by
// the clearance and separation certificates.
#pragma once

#include "ph_quintic.h"

#include <algorithm>
#include <array>
#include <limits>
#include <utility>

namespace phplan {

struct CurvePiece {
  double a = 0, b = 1;                      // parameter interval (binary64)
  std::array<Complex<Interval>, 6> p;       // control points on [a, b]

  // Enclosure [lo, hi] of the piece's coordinates along direction u (any vector): the support
  // of the control hull.
  std::pair<double, double> support(const Complex<Interval>& u) const {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& q : p) {
      const Interval s = dot(q, u);
      lo = std::min(lo, s.inf());
      hi = std::max(hi, s.sup());
    }
    return {lo, hi};
  }
  // Axis-aligned bounding box {xmin, ymin, xmax, ymax}.
  std::array<double, 4> box() const {
    std::array<double, 4> bb{p[0].re.inf(), p[0].im.inf(), p[0].re.sup(), p[0].im.sup()};
    for (const auto& q : p) {
      bb[0] = std::min(bb[0], q.re.inf()); bb[1] = std::min(bb[1], q.im.inf());
      bb[2] = std::max(bb[2], q.re.sup()); bb[3] = std::max(bb[3], q.im.sup());
    }
    return bb;
  }
  // A point near the piece (a heuristic: only used to choose separating directions).
  Complex<double> centre() const {
    return {0.5 * (p[0].re.inf() + p[5].re.inf()), 0.5 * (p[0].im.inf() + p[5].im.inf())};
  }

  // The halves at the parameter midpoint (de Casteljau at 1/2, exact split point).
  std::pair<CurvePiece, CurvePiece> split() const {
    auto [l, r] = halves(p);
    return {CurvePiece{a, 0.5 * (a + b), l}, CurvePiece{0.5 * (a + b), b, r}};
  }

  // De Casteljau at 1/2 on any control values (interval points or interval numbers).
  template <class P>
  static std::pair<std::array<P, 6>, std::array<P, 6>> halves(std::array<P, 6> q) {
    std::array<P, 6> left, right;
    const Interval half(0.5);
    left[0] = q[0];
    right[5] = q[5];
    for (int r = 1; r <= 5; ++r) {
      for (int i = 0; i + r <= 5; ++i) q[i] = half * (q[i] + q[i + 1]);
      left[r] = q[0];
      right[5 - r] = q[5 - r];
    }
    return {left, right};
  }
};

// The whole curve as a piece on [0, 1]: the exact control points enclosed by interval
// arithmetic on the exact (binary64) preimage. Needs upward rounding (CGAL::Protect_FPU_rounding).
inline CurvePiece whole_curve_piece(const PHQuintic<double>& curve) {
  CurvePiece piece;
  piece.p = curve.convert<Interval>().control_points();
  return piece;
}

// A lower bound of the distance between two axis-aligned boxes (0 when they overlap). Needs
// upward rounding (CGAL::Protect_FPU_rounding): CGAL's interval sqrt switches the rounding mode
// and leaves it upward.
inline double box_distance(const std::array<double, 4>& u, const std::array<double, 4>& v) {
  const auto gap = [](double lo1, double hi1, double lo2, double hi2) {
    const double g = std::max((Interval(lo2) - Interval(hi1)).inf(), (Interval(lo1) - Interval(hi2)).inf());
    return Interval(std::max(0.0, g));
  };
  const Interval dx = gap(u[0], u[2], v[0], v[2]), dy = gap(u[1], u[3], v[1], v[3]);
  return CGAL::sqrt(dx * dx + dy * dy).inf();
}

}  // namespace phplan
