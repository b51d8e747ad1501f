// Certified predicates on the exact curve a PHQuintic<double> names (its start point and
// preimage coefficients taken as exact dyadic rationals). Every `certified` flag is a theorem
// about every t in [0, 1]: interval arithmetic decides where it can, exact rational arithmetic
// (with exact real-root isolation at tangencies) where it cannot. Enclosures [lower, upper]
// always contain the true extreme value.
#pragma once

#include "ph_quintic.h"
#include "zone.h"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace phplan {

struct CurvatureCertificate {
  bool certified = false;        // proven: max_t |kappa(t)| <= limit
  double lower = 0, upper = 0;   // lower <= max_t |kappa(t)| <= upper
  double limit = 0;
  std::optional<double> witness_t;  // on failure: |kappa(witness_t)| > limit, proven
  // When the violation is proven only at a rational parameter that no nearby binary64 shows
  // (a region narrower than rounding), that parameter as "p/q"; witness_t is then its rounding.
  std::optional<std::string> witness_exact;
  bool cusp = false;             // w vanishes on [0, 1]: no curvature bound holds
  long nodes = 0;                // subdivision nodes visited (all phases)
  bool exact_fallback = false;   // exact rational arithmetic was needed to decide
  // A chain's combined certificate (ph_chain.h): the segment witness_t is on (or, when the
  // bound holds, the segment attaining `upper`). Empty for a single curve.
  std::optional<int> segment;
};

// Decides max |kappa| <= kappa_max and encloses max |kappa| to a width of at most
// tolerance * max(1, max |kappa|). A curve whose w vanishes on [0, 1] (a cusp: zero speed) is
// never certified; its upper bound is +infinity and witness_t the (rounded) cusp parameter.
CurvatureCertificate certify_curvature(const PHQuintic<double>& curve, double kappa_max,
                                       double tolerance = 1e-9);

// The decision alone (no enclosure): max |kappa| <= kappa_max, proven either way.
struct CurvatureDecision {
  bool holds = false;
  std::optional<double> witness_t;  // when !holds: |kappa(witness_t)| > kappa_max, proven
  long nodes = 0;
};
CurvatureDecision decide_curvature(const PHQuintic<double>& curve, double kappa_max);

// sd(q, zone) is the signed distance of ../shared/spec/scenario.md: the distance from q to the
// closed zone when q is outside, 0 on its boundary, minus the distance to the boundary (the
// depth) when q is inside.
struct ClearanceCertificate {
  bool certified = false;        // proven: sd(r(t), zone) >= required for all t, all zones
  double lower = 0, upper = 0;   // lower <= min_{t, zone} sd(r(t), zone) <= upper (< 0: enters)
  double required = 0;
  int nearest_zone = -1;         // index of the zone attaining `upper` (-1: no zones)
  std::optional<double> witness_t;  // on failure: sd(r(witness_t), zone) < required, proven
  std::optional<std::string> witness_exact;  // as for CurvatureCertificate
  long nodes = 0;
  bool exact_fallback = false;
  std::optional<int> segment;    // as for CurvatureCertificate
};

// Decides min_{t, zone} sd(r(t), zone) >= required (required >= 0, else std::invalid_argument)
// and encloses that minimum to a width of at most tolerance, also when it is negative (the
// deepest point's depth). A path that enters a zone is never certified; with required = 0 one
// that touches a boundary from outside is. With no zones the clearance is +infinity and the
// certificate holds.
ClearanceCertificate certify_clearance(const PHQuintic<double>& curve, std::span<const Zone> zones,
                                       double required, double tolerance = 1e-9);

struct SeparationCertificate {
  // proven: |r_a(t_a(v_a tau)) - r_b(t_b(v_b tau))| >= required for tau in [0, min L / v]
  bool certified = false;
  double lower = 0, upper = 0;   // enclosure of the minimum distance over tau
  double required = 0;
  // On failure, the instant of the closest approach found (the distance there is < required):
  // witness_time is the time tau, witness_s = v_a tau (rounded), a's arc length then (at unit
  // speeds the two agree).
  // When the violation is proven only at a rational instant (the exact fallback), witness_time
  // is its nearest binary64.
  std::optional<double> witness_time, witness_s;
  long nodes = 0;
  bool exact_fallback = false;   // exact rational arithmetic was needed to decide
};

// The UAVs' constant speeds (finite, > 0, else std::invalid_argument).
struct SeparationSpeeds { double a = 1, b = 1; };

// Two UAVs leaving together at constant speeds v_a, v_b: at time tau they are at
// r_a(t_a(v_a tau)) and r_b(t_b(v_b tau)); the minimum is over tau in
// [0, min(L_a / v_a, L_b / v_b)] (while both fly). The decision is complete: where intervals
// cannot separate the minimum from `required` (within rounding of it, or equal: a touch, which
// counts as separated) it is decided in exact rational arithmetic. The enclosure meets `tolerance` unless a
// node budget runs out (nearly uniform, sharply curved relative motion); it is valid either way.
SeparationCertificate certify_separation(const PHQuintic<double>& a, const PHQuintic<double>& b,
                                         double required, double tolerance = 1e-9, SeparationSpeeds speeds = {});
// The same for paths that are chains of PH quintics (ph_chain.h), flown in order: s runs along
// the whole chain. Pieces of time that contain a joint of either path are bounded by boxes only
// (the stored joints are G1 only to rounding, so the second-order bound does not apply there).
SeparationCertificate certify_separation(std::span<const PHQuintic<double>> a, std::span<const PHQuintic<double>> b,
                                         double required, double tolerance = 1e-9, SeparationSpeeds speeds = {});

// The seed paper's safety test: do the offset curves r +- d N meet the boundary of a zone?
// Decided exactly on the rational offsets. `crosses` false is the paper's "safe".
struct OffsetCrossing {
  bool crosses = false;
  int zone = -1;                 // the lowest-index zone whose boundary an offset meets
  int side = 0;                  // +1: r + d N, -1: r - d N
  std::optional<double> t;       // a parameter near which the offset meets the boundary
};
OffsetCrossing paper_offset_test(const PHQuintic<double>& curve, std::span<const Zone> zones, double d);

}  // namespace phplan
