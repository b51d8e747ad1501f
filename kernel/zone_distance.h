// The planar signed distance to one zone, as the clearance certificates bound and decide it:
// interval bounds at an interval point and over a control hull, and the exact decision on a
// piece of a polynomial plane curve (any degree-5 Bezier curve: the planar certificate's PH
// quintics and the horizontal projections of spatial ones). Private to the kernel; implemented
// in clearance_certificate.cpp, which keeps CGAL's exact point-in-polygon predicates to itself.
// Every bound needs upward rounding (CGAL::Protect_FPU_rounding<true>).
#pragma once

#include "certificates.h"
#include "curve_piece.h"

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace phplan {

// A plane curve exactly, as its two coordinates on [0, 1].
using ExactXY = std::array<Bernstein<Rational>, 2>;
// The exact point an interval point encloses; called only when rounding cannot decide.
using ExactPoint = std::function<Complex<Rational>()>;

class PlanarZoneDistance {
 public:
  explicit PlanarZoneDistance(const Zone& zone);

  // The zone's bounding box {xmin, ymin, xmax, ymax}, rounded outward.
  const std::array<double, 4>& box() const;
  // Upper bound of sd(q', zone) for every q' in q (exactly for the point exact_q when q is
  // within rounding of the boundary). Outside a polygon, edges farther than cap are skipped.
  double upper(const Complex<Interval>& q, const ExactPoint& exact_q, double cap) const;
  // Lower bound of sd over the piece's control hull; exact_start is the curve's exact point at
  // piece.a (p[0] encloses it). A zone or edge whose box is at least cap away counts as its box
  // distance.
  double lower(const CurvePiece& piece, const ExactPoint& exact_start, double cap) const;
  // Exactly: is q in the closed zone?
  bool contains(const Complex<Rational>& q) const;
  // Exactly: the squared distance from q to the zone's boundary, for a polygon (the distance to
  // a disc's boundary is not rational; empty for a disc).
  std::optional<Rational> boundary_distance2(const Complex<Rational>& q) const;

  struct Geometry;
  const Geometry& geometry() const { return *g_; }

 private:
  std::shared_ptr<const Geometry> g_;
};

// The exact decision's verdict on a piece.
enum class ClearanceOutcome { holds, fails, undecided };
// A parameter where the signed distance is proven below the margin: t itself, or the exact
// rational `exact` when no binary64 near it shows the violation (t is then its rounding).
struct ClearanceViolation {
  double t;
  std::optional<Rational> exact;
  Rational parameter() const { return exact ? *exact : Rational(t); }
};
struct ClearanceDecision {
  ClearanceOutcome outcome;
  std::optional<ClearanceViolation> violation;  // when it fails
};

// Exactly: sd(xy(t), zone) >= d (d >= 0) for every t of the dyadic interval [a, b] (see
// dyadic_runs), xy the exact curve on [0, 1]; nodes and the exact fallback go into `cert`.
ClearanceDecision decide_planar_clearance(const ExactXY& xy, double a, double b, const PlanarZoneDistance& zone,
                                          double d, ClearanceCertificate& cert);

// Exactly, for the horizontal projection xy of a spatial curve that stays outside the zone on
// [a, b] (the caller's guarantee): sqrt(dist(xy(t), zone)^2 + lift(t)^2) >= d > 0 there, i.e.
// the 3D distance from the curve to the zone's boundary lifted to a level, lift = z - level
// (the signed 3D clearance to a prism where the curve is above its ceiling or below its floor).
ClearanceDecision decide_lifted_clearance(const ExactXY& xy, const Bernstein<Rational>& lift, double a, double b,
                                          const PlanarZoneDistance& zone, double d, ClearanceCertificate& cert);

// The union of parameter pieces (each a dyadic halving of [0, 1]) as few dyadic intervals
// [k 2^-j, (k + 1) 2^-j] as possible: at a tangency the pieces left for the exact decision
// cluster, many and small, and are best decided together; dyadic, because prove_nonnegative
// halves at 0.5 (a + b) and needs that to be the exact midpoint.
std::vector<std::pair<double, double>> dyadic_runs(std::vector<std::pair<double, double>> pieces);

}  // namespace phplan
