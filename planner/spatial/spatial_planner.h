// Optimal-mode planning of spatial scenarios (docs/planner.md, "Spatial planning"): per UAV
// certified spatial PH paths of the fleet's common 3D length, clearance to the zones as prisms,
// climb within its bounds, 3D separation. A fleet flying level at one altitude is the planar
// planner's plan lifted to that altitude (the zones not in its way dropped), path for path.
#pragma once

#include "plan.h"

namespace phplan {

PlanReport plan_spatial(const Scenario& scenario, const PlanOptions& options);

// Whether a zone with altitude range `range` can come within `margin` of a path flying level
// at altitude z (a zone is an obstacle only at the altitudes the path flies).
bool in_the_way(const AltitudeRange& range, double z, double margin);

}  // namespace phplan
