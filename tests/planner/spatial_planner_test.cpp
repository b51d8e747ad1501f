// The spatial planner (docs/planner.md, "Spatial planning"): the 3D length bound, a level fleet
// planned exactly as its planar version, routes over a low zone, climbs within their bounds, an
// unreachable climb reported infeasible, a fleet of equal 3D lengths certified apart, and a climb
// that turns level onto the chord first.
#include "dubins.h"
#include "plan.h"
#include "spatial_bound.h"
#include "spatial_chain.h"
#include "report.h"
#include "spatial_planner.h"
#include "verify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace phplan;

namespace {

constexpr double kDegree = std::numbers::pi / 180;

UavSpec uav(std::string id, double x0, double y0, double z0, double heading0_deg, double x1, double y1, double z1,
            double heading1_deg, double rho, double margin) {
  UavSpec u;
  u.id = std::move(id);
  u.start = {x0, y0, heading0_deg * kDegree};
  u.goal = {x1, y1, heading1_deg * kDegree};
  u.start_heading_deg = heading0_deg;
  u.goal_heading_deg = heading1_deg;
  u.start_z = z0;
  u.goal_z = z1;
  u.min_turn_radius = rho;
  u.safety_margin = margin;
  return u;
}

Scenario spatial(std::string name, std::vector<UavSpec> uavs) {
  Scenario s;
  s.name = std::move(name);
  s.uavs = std::move(uavs);
  s.spatial = true;
  return s;
}

void add_zone(Scenario& s, std::string id, Zone footprint, AltitudeRange range = {}) {
  s.zones.push_back(std::move(footprint));
  s.zone_ids.push_back(std::move(id));
  s.zone_altitudes.push_back(range);
}

PlanReport plan(const Scenario& s) { return plan_scenario(s, PlanOptions{}); }

// The exact 3D length's relative deviation from `common`.
double deviation(const UavReport& u, double common) {
  return std::abs(to_double(spatial_chain_length(u.spatial_segments)) - common) / common;
}

void expect_certified(const UavReport& u, const UavSpec& spec) {
  ASSERT_FALSE(u.spatial_segments.empty()) << u.id;
  EXPECT_TRUE(u.segments.empty()) << u.id;
  ASSERT_TRUE(u.curvature && u.climb && u.clearance) << u.id;
  EXPECT_TRUE(u.curvature->certified) << u.id;
  EXPECT_LE(u.curvature->upper, 1 / spec.min_turn_radius) << u.id;
  EXPECT_TRUE(u.climb->certified) << u.id;
  EXPECT_GE(u.climb->lower, -spec.max_descent_deg) << u.id;
  EXPECT_LE(u.climb->upper, spec.max_climb_deg) << u.id;
  EXPECT_TRUE(u.clearance->certified) << u.id;
  EXPECT_GE(u.clearance->lower, spec.safety_margin) << u.id;
  ASSERT_TRUE(u.end_error) << u.id;
  EXPECT_LE(*u.end_error, 1e-9 * 1000) << u.id;
  // The end poses: position and heading/climb of the start and goal (to rounding).
  const auto& first = u.spatial_segments.front();
  const auto& last = u.spatial_segments.back();
  EXPECT_NEAR(first.start().z, spec.start_z, 1e-12 * (1 + std::abs(spec.start_z)));
  const auto t0 = first.unit_tangent(0.0), t1 = last.unit_tangent(1.0);
  EXPECT_NEAR(std::atan2(t0.y, t0.x), spec.start.heading, 1e-9);
  EXPECT_NEAR(std::asin(t0.z), spec.start_climb_deg * kDegree, 1e-9);
  EXPECT_NEAR(std::remainder(std::atan2(t1.y, t1.x) - spec.goal.heading, 2 * std::numbers::pi), 0, 1e-9);
  EXPECT_NEAR(std::asin(t1.z), spec.goal_climb_deg * kDegree, 1e-9);
  // The 3D bound is a bound.
  ASSERT_TRUE(u.length_bound) << u.id;
  EXPECT_LE(*u.length_bound, to_double(spatial_chain_length(u.spatial_segments)) * (1 + 1e-12)) << u.id;
}

// Solved, every path certified, every exact 3D length the common length to 1e-12.
void expect_solved_fleet(const PlanReport& r, const Scenario& s) {
  ASSERT_EQ(r.status, "solved") << r.reason.value_or("");
  ASSERT_TRUE(r.common_length);
  ASSERT_EQ(r.uavs.size(), s.uavs.size());
  for (std::size_t i = 0; i < s.uavs.size(); ++i) {
    expect_certified(r.uavs[i], s.uavs[i]);
    EXPECT_LE(deviation(r.uavs[i], *r.common_length), 1e-12);
    ASSERT_TRUE(r.uavs[i].common_length_deviation);
    EXPECT_LE(std::abs(*r.uavs[i].common_length_deviation), 1e-12);
  }
}

}  // namespace

TEST(SpatialLengthBound, HorizontalRadiusAndSteepestClimb) {
  UavSpec u = uav("A", 0, 0, 0, 0, 100, 0, 30, 0, 10, 1);
  u.max_climb_deg = 15;
  u.max_descent_deg = 20;
  const SpatialLengthBound b = spatial_length_bound(u);
  // Turns down to rho cos^2 of the steeper bound (20 deg, the descent: a path may dive on the way).
  EXPECT_DOUBLE_EQ(b.horizontal_radius, 10 * std::pow(std::cos(20 * kDegree), 2));
  EXPECT_DOUBLE_EQ(b.horizontal_dubins, 100);  // straight ahead
  // 30 up at most 15 deg: 30 / sin 15 deg = 115.9 > hypot(100, 30) = 104.4.
  EXPECT_NEAR(b.length, 30 / std::sin(15 * kDegree), 1e-12);
  // A reversal: the Dubins part with the smaller radius is below the planar Dubins length with rho.
  UavSpec back = uav("B", 0, 0, 0, 0, 0, 5, 0, 180, 10, 1);
  const SpatialLengthBound r = spatial_length_bound(back);
  EXPECT_LT(r.length, dubins_shortest_path(back.start, back.goal, 10).length());
  EXPECT_DOUBLE_EQ(r.length, dubins_shortest_path(back.start, back.goal, r.horizontal_radius).length());
}

TEST(SpatialPlanner, ZoneInTheWayOnlyAtTheAltitudesFlown) {
  EXPECT_TRUE(in_the_way(AltitudeRange{}, 1e6, 10));
  EXPECT_TRUE(in_the_way(AltitudeRange{-INFINITY, 60}, 69.9, 10));
  EXPECT_FALSE(in_the_way(AltitudeRange{-INFINITY, 60}, 70, 10));  // exactly d_s above: clear
  EXPECT_FALSE(in_the_way(AltitudeRange{150, INFINITY}, 140, 10));
  EXPECT_TRUE(in_the_way(AltitudeRange{150, INFINITY}, 140.5, 10));
}

// The spec's requirement: no floors or ceilings, every UAV level at one altitude: the same
// paths as the planar version, bit for bit.
TEST(SpatialPlanner, LevelFleetWithUnboundedZonesFliesThePlanarPlan) {
  Scenario planar;
  planar.name = "flat";
  planar.uavs = {uav("A", 0, 0, 0, 90, 30, 24, 0, 0, 3, 3.01), uav("B", 4, 0, 0, 90, 30, 18, 0, 0, 3, 3.01)};
  planar.zones = {PolygonZone{{{10, 6}, {16, 6}, {16, 13}, {10, 13}}}, DiscZone{{22, 8}, 2}};
  planar.zone_ids = {"Z1", "R1"};
  planar.separation = 1;
  Scenario lifted = planar;
  lifted.spatial = true;
  lifted.zone_altitudes.assign(2, AltitudeRange{});
  for (UavSpec& u : lifted.uavs) u.start_z = u.goal_z = 75;

  const PlanReport p = plan(planar), s = plan(lifted);
  ASSERT_EQ(p.status, "solved") << p.reason.value_or("");
  ASSERT_EQ(s.status, "solved") << s.reason.value_or("");
  ASSERT_EQ(s.common_length, p.common_length);
  ASSERT_EQ(s.uavs.size(), p.uavs.size());
  for (std::size_t i = 0; i < p.uavs.size(); ++i) {
    const auto& a = p.uavs[i].segments;
    const auto& b = s.uavs[i].spatial_segments;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      // The planar preimage w = u + i v is the quaternion u + v k, exactly.
      EXPECT_EQ(b[k].start(), Vec3<double>(a[k].start().re, a[k].start().im, 75.0));
      for (int j = 0; j < 3; ++j)
        EXPECT_EQ(b[k].preimage()[j], Quaternion<double>(a[k].preimage()[j].re, 0.0, 0.0, a[k].preimage()[j].im));
    }
    expect_certified(s.uavs[i], lifted.uavs[i]);
    // Level: the climb enclosure is [0, 0] to its 1e-9 degree tolerance.
    EXPECT_NEAR(s.uavs[i].climb->lower, 0, 1e-9);
    EXPECT_NEAR(s.uavs[i].climb->upper, 0, 1e-9);
  }
  ASSERT_TRUE(s.separation && p.separation);
  EXPECT_TRUE(s.separation->certified);
}

// Level above a stadium's ceiling by more than d_s: the zone is not in the way, the path
// flies straight over it (the planar plan without the zone), certified in 3D.
TEST(SpatialPlanner, LevelFlightOverALowZone) {
  Scenario s = spatial("over", {uav("A", 0, 0, 80, 0, 400, 0, 80, 0, 30, 10)});
  add_zone(s, "STADIUM", DiscZone{{200, 0}, 60}, {-INFINITY, 60});
  add_zone(s, "CTR", PolygonZone{{{100, -200}, {300, -200}, {300, 200}, {100, 200}}}, {150, INFINITY});
  const PlanReport r = plan(s);
  ASSERT_EQ(r.status, "solved") << r.reason.value_or("");
  const UavReport& u = r.uavs.front();
  expect_certified(u, s.uavs.front());
  ASSERT_TRUE(r.common_length);
  EXPECT_NEAR(*r.common_length, 400, 1e-9);  // straight over both (under the control zone)
  const auto mid = u.spatial_segments.front().point(0.5);
  EXPECT_LT(std::hypot(mid.x - 200, mid.y), 60);  // over the stadium's footprint
  EXPECT_GE(mid.z, 60 + 10);
  EXPECT_GE(u.clearance->lower, 10);
}

// Climbing from below the stadium's ceiling to above it: the path crosses over the stadium
// (a zone is an obstacle only at the altitudes flown), climb and clearance certified.
TEST(SpatialPlanner, ClimbOverALowZone) {
  UavSpec a = uav("A", 0, 0, 50, 0, 600, 0, 120, 0, 30, 10);
  Scenario s = spatial("climb-over", {a});
  add_zone(s, "STADIUM", DiscZone{{300, 0}, 60}, {-INFINITY, 60});
  const PlanReport r = plan(s);
  ASSERT_EQ(r.status, "solved") << r.reason.value_or("");
  const UavReport& u = r.uavs.front();
  expect_certified(u, a);
  bool over = false;
  for (int k = 0; k <= 200; ++k) {
    const auto& c = u.spatial_segments.front();
    const auto p = c.point(k / 200.0);
    if (std::hypot(p.x - 300, p.y) < 60) {
      over = true;
      EXPECT_GE(p.z, 60 + 10) << "t = " << k / 200.0;
    }
  }
  EXPECT_TRUE(over);
  EXPECT_GT(u.climb->upper, 0);
  ASSERT_TRUE(u.length_bound);
  EXPECT_LT(*r.common_length, 1.05 * *u.length_bound);
}

// A climb and a descent within their bounds, with a turn and non-level end poses.
TEST(SpatialPlanner, ClimbWithinBoundsAndClimbingEnds) {
  UavSpec a = uav("A", 0, 0, 0, 90, 300, 300, 60, 0, 40, 5);
  a.goal_climb_deg = 5;
  UavSpec b = uav("B", 0, -100, 100, 0, 350, 150, 40, 45, 40, 5);
  b.start_climb_deg = -3;
  b.max_descent_deg = 12;
  Scenario s = spatial("climbs", {a, b});
  const PlanReport r = plan(s);
  expect_solved_fleet(r, s);
  if (HasFatalFailure()) return;
  EXPECT_GT(r.uavs[0].climb->upper, 5);   // it climbs, and ends climbing at 5 deg
  EXPECT_LT(r.uavs[1].climb->lower, -3);  // it descends more steeply than it starts
}

// 300 up over a chord of 100 horizontally with 15 deg at most takes 1120 horizontally at least;
// in a corridor too narrow to turn round in (44 wide, 2 (rho + d_s) = 50) and 370 long, no path
// exists: infeasible, the reason names the climb bound.
TEST(SpatialPlanner, UnreachableClimbIsInfeasibleWithItsReason) {
  UavSpec a = uav("A", 0, 0, 0, 0, 100, 0, 300, 0, 20, 5);
  UavSpec b = uav("B", 0, 100, 0, 0, 300, 100, 20, 0, 20, 5);  // an easy one beside it
  Scenario s = spatial("too-steep", {a, b});
  const auto box = [](double x0, double y0, double x1, double y1) {
    return PolygonZone{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
  };
  add_zone(s, "LEFT", box(-100, 22, 250, 42));
  add_zone(s, "RIGHT", box(-100, -42, 250, -22));
  add_zone(s, "END", box(250, -42, 270, 42));
  add_zone(s, "BACK", box(-120, -42, -100, 42));
  const PlanReport r = plan(s);
  EXPECT_EQ(r.status, "infeasible");
  ASSERT_TRUE(r.reason);
  EXPECT_NE(r.reason->find("A: no certified spatial path found"), std::string::npos) << *r.reason;
  EXPECT_NE(r.reason->find("climb bound [-15, 15] deg"), std::string::npos) << *r.reason;
  EXPECT_FALSE(r.common_length);
  ASSERT_EQ(r.uavs.size(), 2u);
  EXPECT_EQ(r.uavs[0].status, "infeasible");
  ASSERT_TRUE(r.uavs[0].climb);
  EXPECT_FALSE(r.uavs[0].climb->certified);
  // The other UAV shows its shortest path, certified.
  EXPECT_EQ(r.uavs[1].status, "solved");
  expect_certified(r.uavs[1], b);
}

// Two UAVs whose horizontal projections cross: one level at 50, one climbing over it from 90
// to 130. Equal 3D lengths (1e-12) and 3D separation certified: the vertical separation counts.
TEST(SpatialPlanner, FleetOfEqualLengthsSeparatedVertically) {
  Scenario s = spatial("crossing", {uav("LOW", 0, 0, 50, 0, 400, 200, 50, 0, 30, 5),
                                    uav("HIGH", 0, 200, 90, 0, 400, 0, 130, 0, 30, 5)});
  s.separation = 20;
  const PlanReport r = plan(s);
  expect_solved_fleet(r, s);
  if (HasFatalFailure()) return;
  ASSERT_TRUE(r.separation);
  EXPECT_TRUE(r.separation->certified);
  EXPECT_GE(r.separation->lower, 20);
  // The premise: horizontally the two come closer than the separation at equal arc length.
  const auto& low = r.uavs[0].spatial_segments;
  const auto& high = r.uavs[1].spatial_segments;
  double closest_xy = INFINITY;
  for (int k = 0; k <= 400; ++k) {
    const double t = k / 400.0;
    const auto p = low.front().point(t), q = high.front().point(t);  // single quintics, nearly uniform speed
    closest_xy = std::min(closest_xy, std::hypot(p.x - q.x, p.y - q.y));
  }
  EXPECT_LT(closest_xy, 20);
}

TEST(SpatialPlanner, PaperModeIsRefusedNamingTheOption) {
  PlanOptions options;
  options.mode = PlanMode::paper;
  const Scenario s = spatial("paper", {uav("A", 0, 0, 0, 0, 100, 0, 10, 0, 10, 1)});
  try {
    plan_scenario(s, options);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.json_path(), "--mode");
  }
}

// A UAV that climbs 50 m over 400 m beside a level one 520 m long: the common length is 1.3
// times its chord, beyond any single spatial quintic of its poses (it bulges past the climb
// bound some ten to thirty percent above the chord). It climbs in a vertical plane and flies a
// level chain with a detour (ClimbAndLevel): certified, G2 at every joint, of the common 3D
// length, and the report round-trips through JSON to an independent verification.
TEST(SpatialPlanner, ClimbingUavStretchedToTheCommonLength) {
  Scenario s = spatial("stretch-climb", {uav("LONG", 0, 0, 80, 0, 520, 0, 80, 0, 30, 5),
                                          uav("CLIMB", 0, 120, 80, 0, 400, 120, 130, 0, 30, 5)});
  for (UavSpec& u : s.uavs) u.max_climb_deg = u.max_descent_deg = 15;
  s.separation = 10;
  add_zone(s, "LOW", DiscZone{{200, 60}, 30}, {-INFINITY, 30});
  const PlanReport r = plan(s);
  expect_solved_fleet(r, s);
  EXPECT_NEAR(*r.common_length, 520, 1e-9);
  const UavReport& climb = r.uavs[1];
  EXPECT_GT(climb.spatial_segments.size(), 3u);  // the climb's three quintics and a level chain
  const auto joints = check_spatial_joints(climb.spatial_segments, 1 / s.uavs[1].min_turn_radius);
  for (const JointCheck& j : joints) EXPECT_TRUE(j.ok()) << "joint " << j.joint;
  // It does climb: the flight-path angle reaches well above the average slope 50 / 400.
  EXPECT_GT(climb.climb->upper, std::atan(50.0 / 400) / kDegree);
  EXPECT_NEAR(climb.spatial_segments.back().end().z, 130, 1e-9);
  const PlanReport reread = parse_report(nlohmann::json::parse(to_ordered_json(r).dump()));
  const Verification v = verify_report(s, reread);
  EXPECT_TRUE(v.ok()) << (v.failures.empty() ? "" : v.failures.front());
}

// Climbing along either end's heading runs into an unbounded zone (A on the start's, B on the
// goal's reversed), and C blocks the single quintics' bend between them: the UAV turns level
// onto the chord first, climbs along it and flies level into the goal (ClimbAndLevel's lead).
TEST(SpatialPlanner, ClimbBlockedAlongBothEndHeadingsTurnsFirst) {
  UavSpec a = uav("U", 0, 0, 80, 28, 400, 0, 130, -28, 30, 5);
  a.max_climb_deg = a.max_descent_deg = 15;
  Scenario s = spatial("climb-after-a-turn", {a});
  add_zone(s, "A", DiscZone{{88, 47}, 15});
  add_zone(s, "B", DiscZone{{312, 47}, 15});
  add_zone(s, "C", DiscZone{{200, 22}, 10});
  const PlanReport r = plan(s);
  expect_solved_fleet(r, s);
  if (HasFatalFailure()) return;
  const UavReport& u = r.uavs.front();
  const auto joints = check_spatial_joints(u.spatial_segments, 1 / a.min_turn_radius);
  for (const JointCheck& j : joints) EXPECT_TRUE(j.ok()) << "joint " << j.joint;
  // Level at 80 until it has turned onto the chord (heading 0 within 1e-9 where the climb
  // starts), then above 80; level at 130 at the end.
  std::size_t first_climbing = u.spatial_segments.size();
  for (std::size_t k = 0; k < u.spatial_segments.size() && first_climbing == u.spatial_segments.size(); ++k)
    if (std::abs(u.spatial_segments[k].end().z - 80) > 1e-9) first_climbing = k;
  ASSERT_GT(first_climbing, 0u);
  ASSERT_LT(first_climbing, u.spatial_segments.size());
  const auto turn = u.spatial_segments[first_climbing].unit_tangent(0.0);
  EXPECT_NEAR(std::atan2(turn.y, turn.x), 0, 1e-9);
  EXPECT_NEAR(turn.z, 0, 1e-12);
  EXPECT_NEAR(u.spatial_segments.back().end().z, 130, 1e-9);
  EXPECT_LT(*r.common_length, 1.02 * *u.length_bound);
  const PlanReport reread = parse_report(nlohmann::json::parse(to_ordered_json(r).dump()));
  const Verification v = verify_report(s, reread);
  EXPECT_TRUE(v.ok()) << (v.failures.empty() ? "" : v.failures.front());
}
