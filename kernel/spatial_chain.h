// Spatial paths flown as chains of spatial PH quintics (report.md, "Spatial paths"): G2 in 3D,
// i.e. the same position, unit tangent and curvature vector at every joint, checked exactly;
// the chain's certificates are its segments' combined (as ph_chain.h does in the plane).
#pragma once

#include "ph_chain.h"
#include "spatial_certificates.h"

#include <span>
#include <vector>

namespace phplan {

// One check per joint with report.md's tolerances (ph_chain.h): the position gap and the
// tangent angle as in the plane, in 3D; curvature_gap = |kappa N of k+1 at 0 - kappa N of k at 1|
// (the curvature vectors), +infinity when either speed vanishes.
std::vector<JointCheck> check_spatial_joints(std::span<const SpatialPHQuintic<double>> chain, double kappa_max);

Rational spatial_chain_length(std::span<const SpatialPHQuintic<double>> chain);  // exact

// The path's climb certificate from its segments': the enclosure's union, certified when every
// segment's is; `segment` names the first failing segment (one with a proven violation first),
// else the one attaining `upper`.
ClimbCertificate combine_climb(std::span<const ClimbCertificate> segments);

struct SpatialChainClimb {
  ClimbCertificate path;
  std::vector<ClimbCertificate> segments;
};
ChainCurvature certify_spatial_chain_curvature(std::span<const SpatialPHQuintic<double>> chain, double kappa_max,
                                               double tolerance = 1e-9);
SpatialChainClimb certify_spatial_chain_climb(std::span<const SpatialPHQuintic<double>> chain, double max_descent_deg,
                                              double max_climb_deg, double tolerance = 1e-9);

}  // namespace phplan
