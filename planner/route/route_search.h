// One UAV's global routes around restricted zones (docs/planner.md, "Routes"): the K shortest
// polylines from start to goal, one per homotopy class (which side of each zone they pass), in
// the visibility graph of the zones inflated by a clearance. A floating-point search for
// skeletons only: the chains built on them (chain_path.h) are certified.
#pragma once

#include "hermite.h"  // Pose
#include "zone.h"

#include <optional>
#include <span>
#include <vector>

namespace phplan {

struct Route {
  std::vector<Complex<double>> corners;  // the interior corners, start and goal excluded
  // Of the polyline start, corners..., goal; given RouteTurns, its first and last legs (or the
  // direct leg: the Dubins distance of the two poses) measured as they say.
  double length = 0;
  // Per zone, the signed number of times the route crosses the ray from a point of the zone
  // perpendicular to the chord, away from it (+1 crossing it in the chord's direction): 0 passes
  // the zone on the chord's side, 1 on the far side. Equal signatures: the same class (the routes
  // are homologous around every zone).
  std::vector<int> signature;
};

// The headings a vehicle leaves and arrives with and its turn radius: with them the first and
// last legs of a route cost the shortest turn-then-straight path (an arc of the turn radius
// from the start pose, then a straight to the first corner; the same backwards from the goal),
// so a route that starts against the start heading pays for turning round. Without them every
// leg costs its straight length.
struct RouteTurns {
  double start_heading = 0, goal_heading = 0, radius = 0;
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
// segment, when clear, is the first route (no corners). Zones join the search as its routes meet
// them, then those reaching into the ellipse of the count-th route's length: the same routes as
// a search among all zones, at the cost of the zones near them.
RouteSearch search_routes(const Complex<double>& start, const Complex<double>& goal, std::span<const Zone> zones,
                          double clearance, int count, const std::optional<RouteTurns>& turns = std::nullopt);

// The route with corners removed while the segment joining their neighbours keeps `clearance`
// (a smaller one than the search's: the room a chain cuts corners in), the class stays and,
// given `turns`, the route's length does not grow (a shortcut from the start may need a longer
// turn).
Route pull_taut(const Route& route, const Complex<double>& start, const Complex<double>& goal, std::span<const Zone> zones,
                double clearance, const std::optional<RouteTurns>& turns = std::nullopt);

// The route's corners as via poses, each heading along the bisector of the route's incoming and
// outgoing directions there; a run of corners each closer than `merge_spacing` to the next
// (a wrap round one zone) that turns at most `merge_turn` radians in all is one pose, at the
// middle of the run's polyline, heading along it (0 keeps every corner).
std::vector<Pose> via_poses(const Route& route, const Complex<double>& start, const Complex<double>& goal,
                            double merge_spacing = 0, double merge_turn = 0);

// The shortest path that turns at radius r from `from` and then flies straight to p: over both
// turning directions, the arc to the tangent point of p plus the tangent (docs/math.md,
// "Routes"). A point inside one turning circle has no such path on that side; the other side
// always has one.
double turn_then_straight(const Pose& from, const Complex<double>& p, double r);

// The signed distance of scenario.md from p to the zone (negative inside), in binary64: for
// search objectives only.
double signed_distance_estimate(const Complex<double>& p, const Zone& zone);

}  // namespace phplan
