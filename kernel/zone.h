// Restricted zones: closed simple polygons (either orientation) and closed discs.
#pragma once

#include "number.h"

#include <variant>
#include <vector>

namespace phplan {

struct PolygonZone {
  std::vector<Complex<double>> vertices;  // closing vertex not repeated
};
struct DiscZone {
  Complex<double> center;
  double radius = 0;
};
using Zone = std::variant<PolygonZone, DiscZone>;

}  // namespace phplan
