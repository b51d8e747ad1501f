// Constructions of spatial PH quintics (docs/math.md, "Spatial PH quintics"): first-order
// Hermite interpolation with its two free angles, the same with a prescribed arc length, and
// the lifted helix over a planar PH quintic. Their preimages involve square roots, sines and
// cosines, so the binary64 preimage returned only approximates the construction: every
// certificate is about the curve actually returned, and its end errors are computed exactly
// (spatial_end_point_error), never assumed.
#pragma once

#include "spatial_ph_quintic.h"

namespace phplan {

struct SpatialHermiteData {
  Vec3<double> p0, p5, d0, d5;  // end points and end derivatives r'(0), r'(1)
};

// The solution A of A i A* = d with free angle phi (Farouki, Giannelli, Manni, Sestini 2008):
// sqrt(|d|) Q e^{i phi}, Q the unit quaternion turning i to d/|d| by the shortest rotation
// (for d/|d| = (l, m, n) with l >= 0; for l < 0 the rotation through -i, so that the form stays
// well conditioned). Throws std::invalid_argument when d is zero or not finite.
Quaternion<double> hodograph_root(const Vec3<double>& d, double phi);

// The interpolant with A0 = hodograph_root(d0, phi0), A2 = hodograph_root(d5, phi2) and
// A1 = -(3/4)(A0 + A2) + (1/4) hodograph_root(alpha, 0),
// alpha = 120 (p5 - p0) - 15 (d0 + d5) + 5 (A0 i A2* + A2 i A0*). Its arc length
// L = (|d0| + |d5|) / 8 - Re(A0 A2*) / 12 + |alpha| / 120 depends on phi2 - phi0 only (a common
// shift of both angles rotates A by e^{i c} on the right, which leaves r' unchanged).
// Throws std::invalid_argument naming p0, p5, d0 or d5 when one is not finite or an end derivative vanishes.
SpatialPHQuintic<double> spatial_hermite(const SpatialHermiteData& data, double phi0, double phi2);
double spatial_hermite_length(const SpatialHermiteData& data, double phi0, double phi2);  // the closed form

// G1 data with a prescribed arc length: end points, unit end tangents t0, t5 and end speeds s
// and q s (q = speed_ratio > 0; 1: equal speeds, Farouki 2019) chosen so that the interpolant
// with angles phi0, phi2 has length L. With A0, A2 scaled by sqrt(s), sqrt(q s),
// alpha = 120 (p5 - p0) - s w and L = s (15 (1 + q) - 10 sqrt(q) mu) / 120 + |alpha| / 120
// (mu = Re(U0 U2*) for the unit roots), so s is the least positive root of a quadratic, which
// exists for every L > |p5 - p0| (docs/math.md). Throws std::invalid_argument otherwise.
struct PrescribedLengthHermite {
  SpatialPHQuintic<double> curve;
  double end_speed = 0;  // s
};
PrescribedLengthHermite spatial_hermite_with_length(const Vec3<double>& p0, const Vec3<double>& p5,
                                                    const Vec3<double>& t0, const Vec3<double>& t5, double length,
                                                    double phi0, double phi2, double speed_ratio = 1);

// The planar curve lifted at the constant flight-path angle gamma (radians, |gamma| < pi/2):
// z = z0 + tan(gamma) s(t). A_k = (u_k + v_k k) Q with Q = sqrt(sec gamma)(cos(gamma/2) -
// sin(gamma/2) j), since (u + v k)(i + tan(gamma) k)(u - v k) = (x', y', tan(gamma) sigma).
// Still PH: |r'| = sigma sec(gamma), kappa = kappa_planar cos^2(gamma), L = L_planar sec(gamma).
SpatialPHQuintic<double> lifted_helix(const PHQuintic<double>& planar, double z0, double gamma);

// |end(curve) - target| computed exactly from the curve's exact data, rounded to nearest.
double spatial_end_point_error(const SpatialPHQuintic<double>& curve, const Vec3<double>& target);

}  // namespace phplan
