#include "ph_chain.h"

#include "chain_combine.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace phplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double magnitude(const Complex<double>& z) { return std::max({1.0, std::abs(z.re), std::abs(z.im)}); }

}  // namespace

std::vector<JointCheck> check_joints(std::span<const PHQuintic<double>> chain, double kappa_max) {
  std::vector<JointCheck> out;
  for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
    const PHQuintic<Rational> a = chain[k].convert<Rational>(), b = chain[k + 1].convert<Rational>();
    JointCheck j;
    j.joint = static_cast<int>(k);
    const Complex<Rational> gap = b.start() - a.end();
    const Rational gap2 = norm2(gap);
    const Rational allowed(kJointPositionTolerance * std::max(magnitude(chain[k + 1].start()), magnitude(chain[k].end())));
    j.position_gap = std::sqrt(round_to_nearest(gap2));
    j.position_ok = gap2 <= allowed * allowed;

    // Tangent directions r'(1) of a and r'(0) of b: equal directions have a zero cross product
    // and a positive dot product.
    const Complex<Rational> ta = a.hodograph_at(Rational(1)), tb = b.hodograph_at(Rational(0));
    const Rational c = cross(ta, tb), d = dot(ta, tb);
    const bool moving = norm2(ta) > 0 && norm2(tb) > 0;
    j.tangent_angle = moving ? std::atan2(std::abs(round_to_nearest(c)), round_to_nearest(d)) : std::numbers::pi;
    const Rational tan_tol(kJointTangentTolerance);
    j.tangent_ok = moving && d > 0 && c * c <= tan_tol * tan_tol * d * d;

    if (moving) {
      const Rational gap_k = abs(Rational(b.curvature(Rational(0)) - a.curvature(Rational(1))));
      j.curvature_gap = round_to_nearest(gap_k);
      j.curvature_ok = gap_k <= Rational(kJointCurvatureTolerance) * Rational(kappa_max);
    } else {
      j.curvature_gap = kInf;
    }
    out.push_back(j);
  }
  return out;
}

PHQuintic<double> g2_successor(const PHQuintic<double>& prev, double lambda, double along, Complex<double> w2_next) {
  const auto& w = prev.preimage();
  const Complex<double> w2 = w[2];
  const double across = -lambda * lambda * lambda * cross(w2, w[1]) / norm2(w2);
  const Complex<double> w1_next = along * w2 + across * Complex<double>(-w2.im, w2.re);
  const auto end = prev.convert<Rational>().end();
  return PHQuintic<double>({round_to_nearest(end.re), round_to_nearest(end.im)}, lambda * w2, w1_next, w2_next);
}

Rational chain_length(std::span<const PHQuintic<double>> chain) {
  Rational sum(0);
  for (const auto& c : chain) sum += c.convert<Rational>().arc_length();
  return sum;
}

namespace {
template <class Curve>
std::vector<Bernstein<Rational>> arc_length_polynomials(std::span<const Curve> chain) {
  std::vector<Bernstein<Rational>> out;
  for (const Curve& c : chain) out.push_back(c.template convert<Rational>().arc_length_polynomial());
  return out;
}
}  // namespace

ChainArcLength::ChainArcLength(std::span<const PHQuintic<double>> chain) : ChainArcLength(arc_length_polynomials(chain)) {}
ChainArcLength::ChainArcLength(std::span<const SpatialPHQuintic<double>> chain)
    : ChainArcLength(arc_length_polynomials(chain)) {}

ChainArcLength::ChainArcLength(const std::vector<Bernstein<Rational>>& arc_lengths) {
  if (arc_lengths.empty()) throw std::invalid_argument("chain: expected at least one segment");
  Rational sum(0);
  offsets_.push_back(0);
  for (const Bernstein<Rational>& s : arc_lengths) {
    inverses_.emplace_back(s);
    sum += s(Rational(1));
    offsets_.push_back(round_to_nearest(sum));
  }
}

ChainArcLength::Location ChainArcLength::locate(double s) const {
  if (!(s >= 0 && s <= length())) throw std::invalid_argument("s: outside [0, length]");
  if (s == length()) return {inverses_.size() - 1, 1.0};  // the arrival, whatever the offsets' rounding
  // The last segment whose start is at or before s (the first one for s = 0).
  const auto it = std::upper_bound(offsets_.begin() + 1, offsets_.end() - 1, s);
  const std::size_t k = static_cast<std::size_t>(it - offsets_.begin()) - 1;
  const ArcLengthInverse& inverse = inverses_[k];
  const double local = std::clamp(s - offsets_[k], 0.0, inverse.length());
  return {k, inverse(local)};
}

CurvatureCertificate combine_curvature(std::span<const CurvatureCertificate> segments) {
  if (segments.empty()) throw std::invalid_argument("chain: expected at least one segment");
  if (segments.size() == 1) return segments.front();
  std::size_t extreme = 0;
  for (std::size_t k = 1; k < segments.size(); ++k)
    if (segments[k].upper > segments[extreme].upper) extreme = k;
  CurvatureCertificate out = combined(segments, extreme);
  out.limit = segments.front().limit;
  out.upper = segments[extreme].upper;
  out.lower = -kInf;
  for (const CurvatureCertificate& s : segments) {
    out.lower = std::max(out.lower, s.lower);
    out.cusp = out.cusp || s.cusp;
  }
  return out;
}

ClearanceCertificate combine_clearance(std::span<const ClearanceCertificate> segments) {
  if (segments.empty()) throw std::invalid_argument("chain: expected at least one segment");
  if (segments.size() == 1) return segments.front();
  std::size_t nearest = 0;
  for (std::size_t k = 1; k < segments.size(); ++k)
    if (segments[k].upper < segments[nearest].upper) nearest = k;
  ClearanceCertificate out = combined(segments, nearest);
  out.required = segments.front().required;
  out.upper = segments[nearest].upper;
  out.nearest_zone = segments[nearest].nearest_zone;
  out.lower = kInf;
  for (const ClearanceCertificate& s : segments) out.lower = std::min(out.lower, s.lower);
  return out;
}

ChainCurvature certify_chain_curvature(std::span<const PHQuintic<double>> chain, double kappa_max,
                                       double tolerance) {
  ChainCurvature out;
  for (const auto& c : chain) out.segments.push_back(certify_curvature(c, kappa_max, tolerance));
  out.path = combine_curvature(out.segments);
  return out;
}

ChainClearance certify_chain_clearance(std::span<const PHQuintic<double>> chain, std::span<const Zone> zones,
                                       double required, double tolerance) {
  ChainClearance out;
  for (const auto& c : chain) out.segments.push_back(certify_clearance(c, zones, required, tolerance));
  out.path = combine_clearance(out.segments);
  return out;
}

}  // namespace phplan
