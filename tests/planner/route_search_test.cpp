// The route search on its own (route_search.h): shortest routes against hand-computed shortest
// paths around inflated zones (the graph's circumscribed inflations bound them from above: the
// taut string around a convex set grows with the set), the K routes distinct classes shortest
// first, a route through the one gap of a wall, and a blockage naming the zones that close it.
#include "route_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace phplan {
namespace {

using P = Complex<double>;
const double kCircumscribed = 1 / std::cos(std::numbers::pi / 32);  // the graph's inflation, at most

// The shortest path from (0, 0) to (2 d, 0) around a disc of radius r centred at (d, 0): two
// tangents and the arc between them.
double around_disc(double d, double r) { return 2 * std::sqrt(d * d - r * r) + r * (std::numbers::pi - 2 * std::acos(r / d)); }

TEST(RouteSearch, DiscAcrossTheLineHasTwoClassesAsLongAsTheTautString) {
  const std::vector<Zone> zones{DiscZone{{10, 0}, 3}};
  const RouteSearch s = search_routes({0, 0}, {20, 0}, zones, 1, 4);
  ASSERT_EQ(s.routes.size(), 2u);  // above or below; winding around is no class of its own
  for (const Route& r : s.routes) {
    EXPECT_GE(r.length, around_disc(10, 4) * (1 - 1e-12));
    EXPECT_LE(r.length, around_disc(10, 4 * kCircumscribed));
    EXPECT_FALSE(r.corners.empty());
  }
  EXPECT_NE(s.routes[0].signature, s.routes[1].signature);
  EXPECT_LE(s.routes[0].length, s.routes[1].length);
  // One passes above, one below.
  EXPECT_LT(s.routes[0].corners[0].im * s.routes[1].corners[0].im, 0);
}

TEST(RouteSearch, SquareAcrossTheLineAsLongAsTheTautStringOverIt) {
  // Square [8, 12] x [-2, 2], clearance 1: over the top, tangent to the rounded corner at
  // (8, 2), along y = 3, tangent from the corner at (12, 2) down to the goal.
  const std::vector<Zone> zones{PolygonZone{{{8, -2}, {12, -2}, {12, 2}, {8, 2}}}};
  const auto taut = [](double r) {
    const double d = std::hypot(8.0, 2.0);
    return 2 * (std::sqrt(d * d - r * r) + r * (std::atan2(2.0, 8.0) + std::asin(r / d))) + 4;
  };
  const RouteSearch s = search_routes({0, 0}, {20, 0}, zones, 1, 2);
  ASSERT_EQ(s.routes.size(), 2u);
  for (const Route& r : s.routes) {
    EXPECT_GE(r.length, taut(1) * (1 - 1e-12));
    EXPECT_LE(r.length, taut(kCircumscribed));
  }
  EXPECT_NE(s.routes[0].signature, s.routes[1].signature);
}

TEST(RouteSearch, ClearLineIsTheFirstRoute) {
  const std::vector<Zone> zones{DiscZone{{10, 5}, 1}};
  const RouteSearch s = search_routes({0, 0}, {20, 0}, zones, 1, 3);
  ASSERT_FALSE(s.routes.empty());
  EXPECT_TRUE(s.routes[0].corners.empty());
  EXPECT_DOUBLE_EQ(s.routes[0].length, 20);
  for (std::size_t k = 1; k < s.routes.size(); ++k) {
    EXPECT_GE(s.routes[k].length, s.routes[k - 1].length);
    EXPECT_NE(s.routes[k].signature, s.routes[0].signature);
  }
}

TEST(RouteSearch, WallWithOneGapIsCrossedThroughTheGapFirst) {
  // Discs of radius 0.9 every 2 along x = 10 from y = -16 to 16, the one at y = 6 missing: the
  // other gaps (0.2) are narrower than two clearances (1), that one (2.2) is not.
  std::vector<Zone> zones;
  for (int k = -8; k <= 8; ++k)
    if (k != 3) zones.push_back(DiscZone{{10, 2.0 * k}, 0.9});
  const RouteSearch s = search_routes({0, 0}, {20, 0}, zones, 0.5, 3);
  ASSERT_EQ(s.routes.size(), 3u);
  const Route& gap = s.routes[0];
  // Through the gap: below the line via (10, 6), which keeps the clearance; above the one via
  // the gap's lower edge (10, 5.4).
  EXPECT_GE(gap.length, 2 * std::hypot(10.0, 5.4));
  EXPECT_LE(gap.length, 2 * std::hypot(10.0, 6.0));
  // The others go round an end of the wall (at y = +-(16.9 + 0.5)), distinct classes.
  for (std::size_t k = 1; k < 3; ++k) {
    EXPECT_GE(s.routes[k].length, 2 * std::hypot(10.0, 17.4));
    EXPECT_GE(s.routes[k].length, s.routes[k - 1].length);
    for (std::size_t j = 0; j < k; ++j) EXPECT_NE(s.routes[k].signature, s.routes[j].signature);
  }
  // Pulled taut within a smaller clearance, still through the gap and no longer.
  const Route taut = pull_taut(gap, {0, 0}, {20, 0}, zones, 0.45);
  EXPECT_LE(taut.length, gap.length * (1 + 1e-12));
  EXPECT_GE(taut.length, 2 * std::hypot(10.0, 4.9 + 0.45));
  EXPECT_LE(taut.corners.size(), gap.corners.size());
}

TEST(RouteSearch, GoalBoxedInNamesTheZonesThatCloseTheWay) {
  // Four walls around the goal with gaps of 0.4 < 2 clearances, and a zone elsewhere.
  const std::vector<Zone> zones{PolygonZone{{{-4.8, 4}, {4.8, 4}, {4.8, 5}, {-4.8, 5}}},
                                PolygonZone{{{-4.8, -5}, {4.8, -5}, {4.8, -4}, {-4.8, -4}}},
                                PolygonZone{{{-5, -3.6}, {-4, -3.6}, {-4, 3.6}, {-5, 3.6}}},
                                PolygonZone{{{4, -3.6}, {5, -3.6}, {5, 3.6}, {4, 3.6}}}, DiscZone{{-20, 8}, 2}};
  const RouteSearch s = search_routes({-30, 0}, {0, 0}, zones, 0.5, 3);
  EXPECT_TRUE(s.routes.empty());
  EXPECT_EQ(s.closing_zones, (std::vector<int>{0, 1, 2, 3}));
  // A wider gap in the right wall (1.2 > 1) opens it.
  std::vector<Zone> opened = zones;
  opened[3] = PolygonZone{{{4, -3.6}, {5, -3.6}, {5, 2.8}, {4, 2.8}}};
  EXPECT_FALSE(search_routes({-30, 0}, {0, 0}, opened, 0.5, 1).routes.empty());
}

TEST(RouteSearch, ViaPosesHeadAlongTheBisectors) {
  Route r;
  r.corners = {{10, 10}};
  const std::vector<Pose> v = via_poses(r, {0, 0}, {20, 0});
  ASSERT_EQ(v.size(), 1u);
  EXPECT_DOUBLE_EQ(v[0].x, 10);
  EXPECT_NEAR(v[0].heading, 0, 1e-15);
}


TEST(RouteSearch, ViaPosesMergeAWrapIntoOnePoseAtItsMiddle) {
  // The route over a disc on the chord wraps it in several corners; by symmetry the middle of
  // the wrap is above the centre, heading along the chord.
  const std::vector<Zone> zones{DiscZone{{10, 0}, 3}};
  const RouteSearch s = search_routes({0, 0}, {20, 0}, zones, 1, 1);
  ASSERT_EQ(s.routes.size(), 1u);
  const Route& r = s.routes[0];
  ASSERT_GE(r.corners.size(), 3u);
  EXPECT_EQ(via_poses(r, {0, 0}, {20, 0}).size(), r.corners.size());
  const std::vector<Pose> merged = via_poses(r, {0, 0}, {20, 0}, 100, std::numbers::pi);
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_NEAR(merged[0].x, 10, 1e-9);
  EXPECT_GE(std::abs(merged[0].y), 4 - 1e-9);  // on the circumscribed polygon of radius 4
  EXPECT_NEAR(merged[0].heading, 0, 1e-9);
  // A wrap that may turn at most pi/6 in all is cut into runs: more poses, each a run's middle.
  EXPECT_GT(via_poses(r, {0, 0}, {20, 0}, 100, std::numbers::pi / 6).size(), 1u);
}

// Brute force: the arc of radius r turned by alpha (either side), then the straight to p when
// the heading there points at p; the least over a fine grid of alpha.
double brute_turn_then_straight(const Pose& from, const Complex<double>& p, double r) {
  double best = INFINITY;
  constexpr int kSteps = 200000;
  for (double side : {1.0, -1.0})
    for (int k = 0; k < kSteps; ++k) {
      const double alpha = 2 * std::numbers::pi * k / kSteps, h = from.heading + side * alpha;
      const double cx = from.x - side * r * std::sin(from.heading), cy = from.y + side * r * std::cos(from.heading);
      const double qx = cx + side * r * std::sin(h), qy = cy - side * r * std::cos(h);
      const double dx = p.re - qx, dy = p.im - qy, d = std::hypot(dx, dy);
      const double cross = std::cos(h) * dy - std::sin(h) * dx, along = std::cos(h) * dx + std::sin(h) * dy;
      if (along >= 0 && std::abs(cross) <= 1e-4 * std::max(d, 1.0)) best = std::min(best, r * alpha + d);
    }
  return best;
}

TEST(RouteSearch, TurnThenStraightMatchesABruteForceSearchOfTheArc) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 20; ++k) {
    const Pose from{3 * u(rng), 3 * u(rng), 3.1 * u(rng)};
    const Complex<double> p{12 * u(rng), 12 * u(rng)};
    const double r = 2 + u(rng);
    const double exact = turn_then_straight(from, p, r);
    EXPECT_GE(exact, std::hypot(p.re - from.x, p.im - from.y) - 1e-12) << k;
    EXPECT_NEAR(exact, brute_turn_then_straight(from, p, r), 2e-3 * r) << k;
  }
  // Straight ahead costs the distance.
  EXPECT_NEAR(turn_then_straight({0, 0, 0}, {10, 0}, 1), 10, 1e-12);
}

TEST(RouteSearch, RoutesLeaveWithTheStartHeading) {
  // A disc across the chord: without headings the two sides tie; a start heading up makes the
  // way over the top the shorter one, and its first leg pays for the turn.
  const std::vector<Zone> zones{DiscZone{{10, 0}, 3}};
  const RouteTurns up{std::numbers::pi / 2, 0, 2};
  const RouteSearch s = search_routes({0, 0}, {20, 0}, zones, 1, 2, up);
  ASSERT_EQ(s.routes.size(), 2u);
  EXPECT_GT(s.routes[0].corners.front().im, 0);
  EXPECT_LT(s.routes[1].corners.front().im, 0);
  const RouteSearch plain = search_routes({0, 0}, {20, 0}, zones, 1, 2);
  EXPECT_GT(s.routes[0].length, plain.routes[0].length);
  EXPECT_GT(s.routes[1].length - s.routes[0].length, 1);
}

}  // namespace
}  // namespace phplan
