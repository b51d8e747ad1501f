// A lower bound on the 3D length of any path a UAV may fly between its poses (docs/math.md,
// "A 3D length bound"): curvature at most 1/rho and flight-path angle within
// [-max_descent, max_climb] everywhere. The planar Dubins length with rho is no bound in 3D (a
// climbing path turns horizontally tighter than rho).
#pragma once

#include "scenario.h"

namespace phplan {

struct SpatialLengthBound {
  double horizontal_radius = 0;  // rho cos^2 gamma*, gamma* the larger of the two angle bounds
  double horizontal_dubins = 0;  // the planar Dubins length of the projected poses for that radius
  double length = 0;             // max(sqrt(D^2 + dz^2), |dz| / sin gamma), gamma the bound in dz's direction
};

SpatialLengthBound spatial_length_bound(const UavSpec& spec);

}  // namespace phplan
