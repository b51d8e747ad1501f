// Separation of two spatial paths (../shared/spec/scenario.md, "Spatial (3D) scenarios"): the
// 3D distance at equal time, vertical separation counting, with the planar certificate's
// semantics (certificates.h).
#pragma once

#include "certificates.h"
#include "spatial_ph_quintic.h"

#include <span>

namespace phplan {

// 3D distance at equal time between two spatial paths (chains) leaving together at constant
// speeds; the same semantics and fields as certify_separation for chains (certificates.h).
SeparationCertificate certify_spatial_separation(std::span<const SpatialPHQuintic<double>> a,
                                                 std::span<const SpatialPHQuintic<double>> b, double required,
                                                 double tolerance = 1e-9, SeparationSpeeds speeds = {});

}  // namespace phplan
