// Restricted zones in 3D (../shared/spec/scenario.md, "Spatial (3D) scenarios"): the closed
// prism over a planar zone's footprint between a floor and a ceiling. A zone without floor and
// ceiling is the infinite prism, whose 3D clearance is the planar one.
#pragma once

#include "zone.h"

#include <limits>

namespace phplan {

struct AltitudeRange {
  double floor = -std::numeric_limits<double>::infinity();
  double ceiling = std::numeric_limits<double>::infinity();
  bool unbounded() const { return floor == -std::numeric_limits<double>::infinity() &&
                                  ceiling == std::numeric_limits<double>::infinity(); }
};

struct Prism {
  Zone footprint;
  AltitudeRange altitude;
};

}  // namespace phplan
