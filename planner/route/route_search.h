// One UAV's global routes around restricted zones (docs/planner.md, "Routes"): the K shortest
// polylines from start to goal, one per homotopy class (which side of each zone they pass), in
// the visibility graph of the zones inflated by a clearance. A floating-point search for
// skeletons only: the chains built on them (chain_path.h) are certified.
#pragma once

#include "hermite.h"  // Pose
#include "zone.h"

#include <span>
#include <vector>

namespace phplan {

struct Route {
  std::vector<Complex<double>> corners;  // the interior corners, start and goal excluded
  double length = 0;                     // of the polyline start, corners..., goal
  // Per zone, the signed number of times the route crosses the ray from a point of the zone
  // perpendicular to the chord, away from it (+1 crossing it in the chord's direction): 0 passes
  // the zone on the chord's side, 1 on the far side. Equal signatures: the same class (the routes
  // are homologous around every zone).
  std::vector<int> signature;
};

struct RouteSearch {
  std::vector<Route> routes;  // distinct classes, shortest first
  // When no route exists: the zones (indices into the given span) that close the way around the
  // enclosed end: for each blocked sight line out of its free region, the blocking zone nearest
  // to it.
  std::vector<int> closing_zones;
};

// Up to `count` routes keeping `clearance` from every zone. Graph nodes: the start, the goal and
// the vertices of each zone's inflation by `clearance`, circumscribed (discs as 32-gons, a
// polygon's convex corners as arcs in pieces of at most pi/16, reflex corners none), so any gap
// wider than about 2.01 clearances keeps its nodes; an edge joins two nodes whose segment keeps
// the clearance (to 1e-9 relative). The search is label-setting A* over (node, signature): each
// node keeps at most `count` labels of distinct signatures, and signature entries stay 0 or 1
// (any other value winds around the zone: never the shortest of a class that matters). The direct
// segment, when clear, is the first route (no corners).
RouteSearch search_routes(const Complex<double>& start, const Complex<double>& goal, std::span<const Zone> zones,
                          double clearance, int count);

// The route with corners removed while the segment joining their neighbours keeps `clearance`
// (a smaller one than the search's: the room a chain cuts corners in) and the class stays.
Route pull_taut(const Route& route, const Complex<double>& start, const Complex<double>& goal, std::span<const Zone> zones,
                double clearance);

// The route's corners as via poses, each heading along the bisector of the route's incoming and
// outgoing directions there.
std::vector<Pose> via_poses(const Route& route, const Complex<double>& start, const Complex<double>& goal);

// The signed distance of scenario.md from p to the zone (negative inside), in binary64: for
// search objectives only.
double signed_distance_estimate(const Complex<double>& p, const Zone& zone);

}  // namespace phplan
