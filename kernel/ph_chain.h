// A path flown as a chain of PH quintics (../shared/spec/report.md, "Multi-segment paths"):
// segment k+1 starts where segment k ends, with the same tangent direction and the same signed
// curvature (G2). Each segment is an exact curve (start + preimage as exact dyadics), so the
// chain's length is an exact rational (a sum) and its certificates are the segments'
// certificates combined; a single quintic is a one-segment chain.
#pragma once

#include "certificates.h"
#include "measures.h"
#include "ph_quintic.h"
#include "spatial_ph_quintic.h"

#include <span>
#include <vector>

namespace phplan {

// Joint tolerances of report.md: stored segments are binary64, so a joint is met to rounding.
inline constexpr double kJointPositionTolerance = 1e-9;   // relative to max(1, |coordinates|)
inline constexpr double kJointTangentTolerance = 1e-9;    // radians
inline constexpr double kJointCurvatureTolerance = 1e-6;  // times kappa_max

// The joint between segments `joint` and `joint + 1`. Gaps are computed exactly and rounded;
// the three decisions are exact comparisons with the tolerances (the tangent one as
// tan(angle) <= kJointTangentTolerance, which implies the angle bound).
struct JointCheck {
  int joint = 0;
  double position_gap = 0;   // |start of k+1 - end of k|
  double tangent_angle = 0;  // between r'(1) of k and r'(0) of k+1, in [0, pi]; pi when either vanishes
  double curvature_gap = 0;  // |kappa_{k+1}(0) - kappa_k(1)|; +infinity when either speed vanishes
  bool position_ok = false, tangent_ok = false, curvature_ok = false;
  bool ok() const { return position_ok && tangent_ok && curvature_ok; }
};

// One check per joint (chain.size() - 1 of them); kappa_max scales the curvature tolerance.
std::vector<JointCheck> check_joints(std::span<const PHQuintic<double>> chain, double kappa_max);

// The G2 successor of `prev` (docs/math.md, "Chains"): w0' = lambda w2 (lambda != 0) and
// w1' = (along + i across) w2 with across = -lambda^3 Im(conj(w2) w1) / |w2|^2, so that
// kappa'(0) = kappa(1); it starts at prev's exact end rounded to binary64, and its stored
// preimage is the binary64 rounding of these (G2 to rounding; exactly when they are dyadic).
PHQuintic<double> g2_successor(const PHQuintic<double>& prev, double lambda, double along, Complex<double> w2_next);

// The exact length: the sum of the segments' exact lengths.
Rational chain_length(std::span<const PHQuintic<double>> chain);

// Arc length along the whole chain: s in [0, L] located on a segment and a parameter there
// (t(s) per segment as ArcLengthInverse; segment k covers [S_k, S_k + L_k], S_k the rounded
// exact sum of the lengths before it). Must run in round-to-nearest mode.
class ChainArcLength {
 public:
  explicit ChainArcLength(std::span<const PHQuintic<double>> chain);
  explicit ChainArcLength(std::span<const SpatialPHQuintic<double>> chain);  // 3D arc length
  struct Location {
    std::size_t segment = 0;
    double t = 0;
  };
  Location locate(double s) const;  // throws std::invalid_argument outside [0, length()]
  double length() const { return offsets_.back(); }  // the exact length rounded to nearest
  double segment_start(std::size_t k) const { return offsets_[k]; }

 private:
  std::vector<ArcLengthInverse> inverses_;
  std::vector<double> offsets_;  // S_0 = 0, ..., S_n = L
  explicit ChainArcLength(const std::vector<Bernstein<Rational>>& arc_lengths);  // each segment's exact s(t)
};

// The certificates of a chain: each segment's, and the path's combined from them (max of the
// curvature enclosures, min of the clearance enclosures; certified when every segment's is).
// The combined certificate's `segment` names the segment its witness (or, when it holds, its
// extreme) is on; its witness_t is that segment's parameter.
CurvatureCertificate combine_curvature(std::span<const CurvatureCertificate> segments);
ClearanceCertificate combine_clearance(std::span<const ClearanceCertificate> segments);

struct ChainCurvature {
  CurvatureCertificate path;
  std::vector<CurvatureCertificate> segments;
};
struct ChainClearance {
  ClearanceCertificate path;
  std::vector<ClearanceCertificate> segments;
};
ChainCurvature certify_chain_curvature(std::span<const PHQuintic<double>> chain, double kappa_max,
                                       double tolerance = 1e-9);
ChainClearance certify_chain_clearance(std::span<const PHQuintic<double>> chain, std::span<const Zone> zones,
                                       double required, double tolerance = 1e-9);

}  // namespace phplan
