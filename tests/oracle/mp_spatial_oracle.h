// An independent MPFR oracle for spatial PH quintics, from report.md's definitions alone:
// A(t) = A0 (1-t)^2 + 2 A1 (1-t) t + A2 t^2, r' = (a^2 + ax^2 - ay^2 - az^2, 2(a az + ax ay),
// 2(ax az - a ay)), r'' by the product rule on those formulas, kappa = |r' x r''| / |r'|^3 and
// gamma = asin(z' / |r'|) (|r'| itself from the three components, not from |A|^2). Only the
// accessors start() / preimage() of SpatialPHQuintic<double> are used, so nothing evaluates
// through phplan's polynomial code. Precision and error budget as in mp_oracle.h (kPrec bits;
// extrema by a binary64 grid refined by golden section in MPFR).
#pragma once

#include "mp_oracle.h"
#include "prism.h"
#include "spatial_ph_quintic.h"

#include <array>
#include <span>
#include <string>
#include <vector>

namespace phplan::oracle {

struct MpQ {
  Mp a, x, y, z;
};
struct MpV {
  Mp x, y, z;
};

class OracleSpatialCurve {
 public:
  explicit OracleSpatialCurve(const SpatialPHQuintic<double>& c);

  MpQ preimage(const Mp& t) const;
  MpQ preimage_derivative(const Mp& t) const;
  MpV derivative(const Mp& t) const;         // r'
  MpV second_derivative(const Mp& t) const;  // r''
  Mp speed(const Mp& t) const;               // |r'|
  Mp curvature(const Mp& t) const;           // |r' x r''| / |r'|^3
  Mp climb_degrees(const Mp& t) const;       // asin(z' / |r'|) * 180 / pi
  Mp arc_length() const;                     // integral of |A|^2, exactly from its power basis
  MpV end_point() const;                     // p0 + integral of r' (power basis, exact integration)
  MpV point(const Mp& t) const;              // p0 + integral_0^t r' (the same power basis)
  Mp arc_length(const Mp& t) const;          // integral_0^t |A|^2
  // t(s) by safeguarded Newton / bisection in MPFR down to |dt| < 1e-50.
  Mp parameter_at_arc_length(const Mp& s) const;

  Extremum max_curvature() const;
  Extremum max_climb() const;
  Extremum min_climb() const;

  std::array<double, 3> point_d(double t) const;
  double arc_length_d(double t) const;
  double parameter_at_arc_length_d(double s) const;
  double length_d() const { return length_d_; }
  double curvature_d(double t) const;
  double climb_d(double t) const;
  std::vector<double> grid(int n = 4096, int local = 256) const;  // refined around minima of |r'|
  std::string describe() const;

 private:
  std::array<std::array<double, 4>, 3> A_{};
  std::array<double, 3> p0_{};
  std::array<std::array<Mp, 6>, 3> r_;  // r(t) in the power basis, per coordinate
  std::array<Mp, 6> s_;                 // s(t) in the power basis
  std::array<std::array<double, 6>, 3> rd_{};  // binary64 roundings (scans only)
  std::array<double, 6> sd_{};
  double length_d_ = 0;
};

// Signed 3D distance from q to the closed prism {(x, y) in the footprint, floor <= z <= ceiling}
// (scenario.md), from its definition: outside, the distance to the nearest point of the prism,
// which is sqrt(dist(xy, footprint)^2 + dist(z, [floor, ceiling])^2) (the prism is a product);
// inside, minus the distance to its boundary, min(depth in the footprint, z - floor,
// ceiling - z).
Mp prism_signed_distance(const MpV& q, const Prism& zone);
double prism_signed_distance_d(const std::array<double, 3>& q, const Prism& zone);

// Clearance: min over t of the signed 3D distance (dense binary64 grid, MPFR golden-section
// refinement of every candidate minimum, as for the planar clearance), over all zones with the
// index attaining it; and the least signed distance at one parameter.
Extremum spatial_clearance(const OracleSpatialCurve& c, const Prism& zone);
Extremum min_spatial_clearance(const OracleSpatialCurve& c, std::span<const Prism> zones);
Mp spatial_clearance_at(const OracleSpatialCurve& c, const Mp& t, std::span<const Prism> zones);

// Separation of two single curves flown at constant speeds: the 3D distance at time tau,
// and its minimum over tau in [0, min(L_a / v_a, L_b / v_b)] (`where` is the time).
Mp spatial_separation_at(const OracleSpatialCurve& a, const OracleSpatialCurve& b, const Mp& tau, double va = 1,
                         double vb = 1);
Extremum min_spatial_separation(const OracleSpatialCurve& a, const OracleSpatialCurve& b, double va = 1,
                                double vb = 1);

}  // namespace phplan::oracle
