// Via poses around restricted zones, and the floating geometry they need: the shortest polyline from start to goal in the visibility
// graph of the zones inflated by a clearance (a chain's skeleton then runs through its corners,
// chain_path.h). A floating-point search for a skeleton only: the chain built on it is certified.
#pragma once

#include "hermite.h"  // Pose
#include "zone.h"

#include <span>
#include <vector>

namespace phplan {

// The interior corners of the shortest route, as poses heading along the bisector of the
// route's incoming and outgoing directions; empty when the straight line from start to goal
// keeps `clearance` from every zone, or when no route is found. Graph nodes: each convex polygon
// vertex pushed out along its outer bisector and the corners of each disc's circumscribed
// octagon, both 1.2 times the clearance out (a chain cuts the corners); an edge joins two nodes
// whose segment keeps the clearance from every zone.
std::vector<Pose> via_route(const Pose& from, const Pose& to, std::span<const Zone> zones, double clearance);

// The signed distance of scenario.md from p to the zone (negative inside), in binary64: for
// search objectives only.
double signed_distance_estimate(const Complex<double>& p, const Zone& zone);

}  // namespace phplan
