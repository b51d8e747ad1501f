// Signed 3D clearance of spatial PH quintics to prisms (../shared/spec/scenario.md, "Spatial
// (3D) scenarios"), with the planar certificate's guarantees (certificates.h): every
// `certified` flag is a theorem about every t in [0, 1].
#pragma once

#include "certificates.h"
#include "prism.h"
#include "spatial_ph_quintic.h"

#include <span>

namespace phplan {

// Signed 3D clearance (scenario.md): sd(q, P) = distance from q to the closed prism P when q is
// outside, minus the distance to P's boundary when inside. With h the planar signed distance of
// q's horizontal projection to the footprint and v = max(floor - z, z - ceiling) the signed
// vertical one, sd = sqrt(max(h, 0)^2 + max(v, 0)^2) when max(h, v) > 0, else max(h, v)
// (docs/math.md). Same guarantees and fields as certify_clearance (certificates.h): decides
// min_{t, zone} sd(r(t), zone) >= required (required >= 0, else std::invalid_argument),
// encloses that minimum to `tolerance`, witness_t on failure, nearest_zone, nodes,
// exact_fallback. An unbounded prism's clearance is the planar signed distance of the
// horizontal projection.
ClearanceCertificate certify_spatial_clearance(const SpatialPHQuintic<double>& curve, std::span<const Prism> zones,
                                               double required, double tolerance = 1e-9);

// A chain flown in order: the segments' certificates, combined as ph_chain.h does for planar
// chains (segment set to the segment of the witness / extreme).
ClearanceCertificate certify_spatial_chain_clearance(std::span<const SpatialPHQuintic<double>> chain,
                                                     std::span<const Prism> zones, double required,
                                                     double tolerance = 1e-9);

}  // namespace phplan
