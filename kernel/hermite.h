// First-order Hermite interpolation by PH quintics (Farouki & Neff 1995): end points p0, p5 and
// end derivatives d0 = r'(0), d5 = r'(1) admit four PH quintics; phplan keeps the one of least
// bending energy.
#pragma once

#include "ph_quintic.h"

#include <array>
#include <optional>

namespace phplan {

struct HermiteData {
  Complex<double> p0, p5, d0, d5;
};

// A pose: position and heading (radians, counter-clockwise from +x).
struct Pose {
  double x = 0, y = 0, heading = 0;
};

// The seed paper's pose form: d0 = c0 (cos th0, sin th0), d5 = c5 (cos th5, sin th5).
// c0 and c5 are the parametric speeds |r'(0)|, |r'(1)|; they must be finite and > 0.
HermiteData pose_hermite(const Pose& from, const Pose& to, double c0, double c5);

// Branch k (0..3): w0 = sqrt(d0) (principal root), w2 = s2 sqrt(d5), and the root term taken
// with sign sr, where s2 = (k & 2) ? -1 : +1 and sr = (k & 1) ? -1 : +1.
struct HermiteBranches {
  std::array<PHQuintic<double>, 4> curves;
  std::array<double, 4> bending_energy;
  int chosen = 0;  // least bending energy; exact ties go to the lowest index (see docs/math.md)
};

// Throws std::invalid_argument (message names the offending input) on non-finite numbers, zero
// end derivatives, or p0 = p5 with d0 = d5.
HermiteBranches hermite_branches(const HermiteData& data);
// Branch k alone (no bending energies): for following one branch continuously as the data vary.
PHQuintic<double> hermite_branch(const HermiteData& data, int k);
PHQuintic<double> hermite_least_energy(const HermiteData& data);

// Energies closer than this (relative) count as tied: mirror branches of centrally symmetric
// data tie exactly in exact arithmetic and differ only by rounding in double.
inline constexpr double kEnergyTieTolerance = 1e-9;

// Second-order (G2) Hermite data in pose form: end poses and signed end curvatures. A PH quintic
// has eight degrees of freedom, so the poses and curvatures determine it up to the finitely
// many solutions of two equations in (c0, c5) on each branch: kappa(0) = kappa0, kappa(1) = kappa5.
struct G2HermiteSegment {
  PHQuintic<double> curve;
  double c0 = 0, c5 = 0;
  int branch = 0;
};
// Newton's method in (log c0, log c5) on branch `branch` from the guess, with a finite-difference
// Jacobian and a backtracking line search, to |kappa - target| <= 1e-13 / distance at both ends
// (distance: between the poses). nullopt when it does not converge (no solution near the guess
// on that branch) or the data have no interpolant.
std::optional<G2HermiteSegment> g2_hermite(const Pose& from, double kappa0, const Pose& to, double kappa5, double c0,
                                           double c5, int branch);

// |p5(curve) - target| computed exactly from the curve's exact (dyadic) defining data.
double end_point_error(const PHQuintic<double>& curve, const Complex<double>& target);

}  // namespace phplan
