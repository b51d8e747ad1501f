// Measures of a PH quintic that need more than field operations: the arc-length inverse, the
// closed-form bending energy and the rotation index. The curve's defining data are exact; the
// results are binary64.
#pragma once

#include "ph_quintic.h"

namespace phplan {

// t(s): the parameter at arc length s in [0, L] (bracketed Newton; relative error <= 1e-14).
double parameter_at_arc_length(const PHQuintic<double>& curve, double s);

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
