#include "spatial_chain.h"

#include "chain_combine.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace phplan {
namespace {

double magnitude(const Vec3<double>& p) { return std::max({1.0, std::abs(p.x), std::abs(p.y), std::abs(p.z)}); }

}  // namespace

std::vector<JointCheck> check_spatial_joints(std::span<const SpatialPHQuintic<double>> chain, double kappa_max) {
  std::vector<JointCheck> out;
  for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
    const SpatialPHQuintic<Rational> a = chain[k].convert<Rational>(), b = chain[k + 1].convert<Rational>();
    JointCheck j;
    j.joint = static_cast<int>(k);
    const Rational gap2 = norm2(b.start() - a.end());
    const Rational allowed(kJointPositionTolerance * std::max(magnitude(chain[k + 1].start()), magnitude(chain[k].end())));
    j.position_gap = std::sqrt(round_to_nearest(gap2));
    j.position_ok = gap2 <= allowed * allowed;

    // Equal directions: |ta x tb| <= tol (ta . tb) with ta . tb > 0.
    const Vec3<Rational> ta = a.hodograph_at(Rational(1)), tb = b.hodograph_at(Rational(0));
    const Rational c2 = norm2(cross(ta, tb)), d = dot(ta, tb);
    const bool moving = norm2(ta) > 0 && norm2(tb) > 0;
    j.tangent_angle = moving ? std::atan2(std::sqrt(round_to_nearest(c2)), round_to_nearest(d)) : std::numbers::pi;
    const Rational tan_tol(kJointTangentTolerance);
    j.tangent_ok = moving && d > 0 && c2 <= tan_tol * tan_tol * d * d;

    if (moving) {
      const Rational gap_k2 = norm2(b.curvature_vector(Rational(0)) - a.curvature_vector(Rational(1)));
      const Rational allowed_k = Rational(kJointCurvatureTolerance) * Rational(kappa_max);
      j.curvature_gap = std::sqrt(round_to_nearest(gap_k2));
      j.curvature_ok = gap_k2 <= allowed_k * allowed_k;
    } else {
      j.curvature_gap = std::numeric_limits<double>::infinity();
    }
    out.push_back(j);
  }
  return out;
}

Rational spatial_chain_length(std::span<const SpatialPHQuintic<double>> chain) {
  Rational sum(0);
  for (const auto& c : chain) sum += c.convert<Rational>().arc_length();
  return sum;
}

ClimbCertificate combine_climb(std::span<const ClimbCertificate> segments) {
  if (segments.empty()) throw std::invalid_argument("chain: expected at least one segment");
  if (segments.size() == 1) return segments.front();
  std::size_t extreme = 0;
  for (std::size_t k = 1; k < segments.size(); ++k)
    if (segments[k].upper > segments[extreme].upper) extreme = k;
  ClimbCertificate out = combined(segments, extreme);
  out.max_descent_deg = segments.front().max_descent_deg;
  out.max_climb_deg = segments.front().max_climb_deg;
  out.upper = segments[extreme].upper;
  out.lower = segments.front().lower;
  out.lowest = segments.front().lowest;
  out.highest = segments.front().highest;
  for (const ClimbCertificate& s : segments) {
    out.lower = std::min(out.lower, s.lower);
    out.lowest = std::min(out.lowest, s.lowest);
    out.highest = std::max(out.highest, s.highest);
    out.cusp = out.cusp || s.cusp;
  }
  return out;
}

ChainCurvature certify_spatial_chain_curvature(std::span<const SpatialPHQuintic<double>> chain, double kappa_max,
                                               double tolerance) {
  ChainCurvature out;
  for (const auto& c : chain) out.segments.push_back(certify_spatial_curvature(c, kappa_max, tolerance));
  out.path = combine_curvature(out.segments);
  return out;
}

SpatialChainClimb certify_spatial_chain_climb(std::span<const SpatialPHQuintic<double>> chain, double max_descent_deg,
                                              double max_climb_deg, double tolerance) {
  SpatialChainClimb out;
  for (const auto& c : chain) out.segments.push_back(certify_climb(c, max_descent_deg, max_climb_deg, tolerance));
  out.path = combine_climb(out.segments);
  return out;
}

}  // namespace phplan
