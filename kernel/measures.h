// Measures of a PH quintic that need more than field operations: the arc-length inverse, the
// closed-form bending energy and the rotation index. The curve's defining data are exact; the
// results are binary64.
#pragma once

#include "ph_quintic.h"

#include <array>

namespace phplan {

// t(s): the parameter at arc length s in [0, L]. Bracketed Newton on s(t) - s, with s(t)
// evaluated in double-double from its exact coefficients, so t is accurate to rounding even
// where sigma is tiny and t(s) ill-conditioned. Build one per curve for repeated use; must run
// in round-to-nearest mode.
class ArcLengthInverse {
 public:
  explicit ArcLengthInverse(const PHQuintic<double>& curve);
  // From the exact arc-length polynomial s(t) of any PH curve (degree 5, s(0) = 0), e.g. a
  // spatial PH quintic's.
  explicit ArcLengthInverse(const Bernstein<Rational>& arc_length);
  double operator()(double s) const;  // throws std::invalid_argument outside [0, L]
  double length() const { return length_; }  // L rounded to nearest

 private:
  struct DoubleDouble { double hi, lo; };
  DoubleDouble minus_s_at(double t, double s) const;  // s(t) - s
  std::array<DoubleDouble, 6> power_;  // s(t) in the power basis
  std::array<double, 5> speed_;        // sigma = s'(t) in the power basis (Newton's slope only)
  double length_;
};
double parameter_at_arc_length(const PHQuintic<double>& curve, double s);

// The exact rational arc length of the curve's exact defining data, rounded to nearest (the
// `length` a report states; GMP's get_d would truncate).
double exact_arc_length(const PHQuintic<double>& curve);

// Bending energy E = integral of kappa^2 ds = integral 4 Im(conj(w) w')^2 / sigma^3 dt, in
// closed form by partial fractions over the roots of sigma = w conj(w). +infinity when w
// vanishes on [0, 1] (a cusp).
double bending_energy(const PHQuintic<double>& curve);

// Total turning of the tangent over [0, 1] divided by 2 pi: (1/2pi) integral kappa ds
// = (1/pi) times the change of arg w(t).
double rotation_index(const PHQuintic<double>& curve);

// max |kappa| over [from, to] estimated by n + 1 samples plus golden-section refinement of each
// local maximum (not a certificate); its parameter goes to *argmax when given.
double max_abs_curvature_estimate(const PHQuintic<double>& curve, double* argmax = nullptr, double from = 0,
                                  double to = 1, int n = 256);

}  // namespace phplan
