// Certified predicates on the exact spatial curve a SpatialPHQuintic<double> names (start point
// and quaternion preimage taken as exact dyadic rationals), with the planar certificates'
// guarantees: every `certified` flag is a theorem about every t in [0, 1], decided by interval
// Bernstein coefficients first and exact rationals (root isolation) where they cannot.
#pragma once

#include "certificates.h"
#include "spatial_ph_quintic.h"

#include <optional>
#include <string>

namespace phplan {

// Decides max kappa <= kappa_max (kappa the unsigned 3D curvature) through
// kappa_max^2 sigma^4 - rho >= 0 (degree 16) and encloses max kappa to a width of at most
// tolerance * max(1, max kappa). As in the plane, a curve whose preimage vanishes on [0, 1]
// (a cusp) is never certified: `cusp`, upper = +infinity, witness_t the cusp parameter.
CurvatureCertificate certify_spatial_curvature(const SpatialPHQuintic<double>& curve, double kappa_max,
                                               double tolerance = 1e-9);
CurvatureDecision decide_spatial_curvature(const SpatialPHQuintic<double>& curve, double kappa_max);

// The flight-path angle gamma(t) = asin(z'(t) / sigma(t)), in degrees.
struct ClimbCertificate {
  bool certified = false;  // proven: -max_descent_deg <= gamma(t) <= max_climb_deg for all t
  // lower <= min gamma <= lowest and highest <= max gamma <= upper; [lower, upper] is report.md's
  // `climb` enclosure of the range of gamma, each end within `tolerance` degrees of the extreme.
  double lower = 0, lowest = 0, highest = 0, upper = 0;
  double max_descent_deg = 0, max_climb_deg = 0;
  std::optional<double> witness_t;  // on failure: gamma(witness_t) outside the limits, proven
  std::optional<std::string> witness_exact;  // as for CurvatureCertificate
  bool cusp = false;       // the preimage vanishes on [0, 1]: gamma is undefined there (the
                           // enclosure is then the vacuous [-90, 90])
  long nodes = 0;
  bool exact_fallback = false;
  std::optional<int> segment;  // a chain's combined certificate (spatial_chain.h), as for curvature
};

// Limits in (0, 90) degrees, else std::invalid_argument. sin of the limits is enclosed by
// correctly rounded MPFR bounds (exact at 30 and 90 degrees); should the extreme agree with a
// limit to 2^-2048, the bound counts as unproven (certified false without a witness).
ClimbCertificate certify_climb(const SpatialPHQuintic<double>& curve, double max_descent_deg, double max_climb_deg,
                               double tolerance = 1e-9);

struct ClimbDecision {
  bool holds = false;
  std::optional<double> witness_t;  // when !holds and a violation is proven
  long nodes = 0;
};
ClimbDecision decide_climb(const SpatialPHQuintic<double>& curve, double max_descent_deg, double max_climb_deg);

}  // namespace phplan
