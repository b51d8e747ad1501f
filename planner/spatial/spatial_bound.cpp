#include "spatial_bound.h"

#include "dubins.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace phplan {

SpatialLengthBound spatial_length_bound(const UavSpec& spec) {
  const double degree = std::numbers::pi / 180;
  // The horizontal projection of a path with |gamma| <= gamma* has curvature at most
  // kappa / cos^2 gamma*, whichever way the path climbs or descends on the way.
  const double steepest = std::max(spec.max_climb_deg, spec.max_descent_deg) * degree;
  SpatialLengthBound b;
  b.horizontal_radius = spec.min_turn_radius * std::cos(steepest) * std::cos(steepest);
  b.horizontal_dubins = dubins_shortest_path(spec.start, spec.goal, b.horizontal_radius).length();
  const double dz = spec.goal_z - spec.start_z;
  // The net altitude change is gained at most at the bound in its direction.
  const double toward = (dz >= 0 ? spec.max_climb_deg : spec.max_descent_deg) * degree;
  b.length = std::max(std::hypot(b.horizontal_dubins, dz), std::abs(dz) / std::sin(toward));
  return b;
}

}  // namespace phplan
