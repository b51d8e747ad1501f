// An independent MPFR oracle for spatial PH quintics, from report.md's definitions alone:
// A(t) = A0 (1-t)^2 + 2 A1 (1-t) t + A2 t^2, r' = (a^2 + ax^2 - ay^2 - az^2, 2(a az + ax ay),
// 2(ax az - a ay)), r'' by the product rule on those formulas, kappa = |r' x r''| / |r'|^3 and
// gamma = asin(z' / |r'|) (|r'| itself from the three components, not from |A|^2). Only the
// accessors start() / preimage() of SpatialPHQuintic<double> are used, so nothing evaluates
// through phplan's polynomial code. Precision and error budget as in mp_oracle.h (kPrec bits;
// extrema by a binary64 grid refined by golden section in MPFR).
#pragma once

#include "mp_oracle.h"
#include "spatial_ph_quintic.h"

#include <array>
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

  Extremum max_curvature() const;
  Extremum max_climb() const;
  Extremum min_climb() const;

  double curvature_d(double t) const;
  double climb_d(double t) const;
  std::vector<double> grid(int n = 4096, int local = 256) const;  // refined around minima of |r'|
  std::string describe() const;

 private:
  std::array<std::array<double, 4>, 3> A_{};
  std::array<double, 3> p0_{};
};

}  // namespace phplan::oracle
