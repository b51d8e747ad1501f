// verify on spatial reports (report.md, "Spatial paths"): hand-built foreign reports (start +
// preimage per segment only) of lifted planar curves and spatial Hermite interpolants whose
// claims hold, and one that breaks each claim.
#include "chain_fixtures.h"
#include "spatial_hermite.h"
#include "verify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace phplan {
namespace {

using nlohmann::json;
using Path = std::vector<SpatialPHQuintic<double>>;

constexpr double kDeg = 180 / std::numbers::pi;

Vec3<double> rounded(const Vec3<Rational>& p) { return {round_to_nearest(p.x), round_to_nearest(p.y), round_to_nearest(p.z)}; }

json pose(const Vec3<double>& p, const Vec3<double>& direction) {
  return {{"x", p.x}, {"y", p.y}, {"z", p.z}, {"heading_deg", std::atan2(direction.y, direction.x) * kDeg},
          {"climb_deg", std::atan2(direction.z, std::hypot(direction.x, direction.y)) * kDeg}};
}

// A UAV whose start and goal are its path's (goal: the exact end, rounded).
json uav_for(const std::string& id, const Path& path) {
  return {{"id", id},
          {"start", pose(path.front().start(), rotate_i(path.front().preimage()[0]))},
          {"goal", pose(rounded(path.back().convert<Rational>().end()), rotate_i(path.back().preimage()[2]))}};
}

json scenario_doc(const std::vector<std::pair<std::string, Path>>& fleet, double rho, json zones = json::array(),
                  double separation = 0) {
  json doc = {{"name", "spatial"},
              {"defaults", {{"min_turn_radius", rho}, {"safety_margin", 2}, {"max_climb_deg", 15}, {"max_descent_deg", 15}}},
              {"uavs", json::array()},
              {"zones", std::move(zones)},
              {"separation", separation}};
  for (const auto& [id, path] : fleet) doc["uavs"].push_back(uav_for(id, path));
  return doc;
}

json quaternion(const Quaternion<double>& q) { return {q.a, q.x, q.y, q.z}; }
json curve_json(const SpatialPHQuintic<double>& c) {
  const auto& a = c.preimage();
  return {{"start", {c.start().x, c.start().y, c.start().z}},
          {"preimage", {{"A0", quaternion(a[0])}, {"A1", quaternion(a[1])}, {"A2", quaternion(a[2])}}}};
}
// A foreign report: per UAV its id and start + preimage (per segment for a chain), nothing else.
json foreign_report(const std::vector<std::pair<std::string, Path>>& fleet) {
  json uavs = json::array();
  for (const auto& [id, path] : fleet) {
    json u = {{"id", id}};
    if (path.size() == 1) {
      u.update(curve_json(path[0]));
    } else {
      u["segments"] = json::array();
      for (const auto& c : path) u["segments"].push_back(curve_json(c));
    }
    uavs.push_back(u);
  }
  return {{"uavs", uavs}};
}

Verification verify(const json& scenario, const json& report) {
  return verify_report(parse_scenario(scenario, UnsafeEnds::accept), parse_report(report));
}

bool has_failure(const Verification& v, const std::string& text) {
  for (const std::string& f : v.failures)
    if (f.find(text) != std::string::npos) return true;
  return false;
}
std::string failures(const Verification& v) {
  std::string all;
  for (const std::string& f : v.failures) all += f + "\n";
  return all;
}

const PHQuintic<double>& planar_bend() {
  static const PHQuintic<double> c = fixtures::short_gentle_path(3.0).second;  // |kappa| < 1/3
  return c;
}
constexpr double kGamma = 5 / kDeg;
// The S-bend climbing at 5 degrees from z = 10: kappa = kappa_planar cos^2(5 deg).
SpatialPHQuintic<double> climbing_bend(double z0 = 10) { return lifted_helix(planar_bend(), z0, kGamma); }

// A square footprint over the whole bend, between floor and ceiling.
json slab(double floor, double ceiling) {
  json z = {{"id", "SLAB"}, {"polygon", {{-5, -10}, {30, -10}, {30, 15}, {-5, 15}}}};
  if (std::isfinite(floor)) z["floor"] = floor;
  if (std::isfinite(ceiling)) z["ceiling"] = ceiling;
  return z;
}

TEST(SpatialVerify, ALiftedBendUnderAZonesFloorHoldsEveryClaim) {
  const Path path{climbing_bend()};
  // The bend climbs from 10 to about 12; the slab's floor is 20 (more than d_s = 2 above).
  const json scenario = scenario_doc({{"A", path}}, 3.0, json::array({slab(20, 60)}));
  const Verification v = verify(scenario, foreign_report({{"A", path}}));
  EXPECT_TRUE(v.ok()) << failures(v);
  ASSERT_EQ(v.uavs.size(), 1u);
  const VerifiedUav& u = v.uavs[0];
  EXPECT_TRUE(u.pose_ok);
  ASSERT_TRUE(u.uav.climb);
  EXPECT_TRUE(u.uav.climb->certified);
  EXPECT_LE(u.uav.climb->lower, 5.0 + 1e-9);
  EXPECT_GE(u.uav.climb->upper, 5.0 - 1e-9);
  EXPECT_NEAR(u.uav.climb->upper - u.uav.climb->lower, 0, 1e-8);  // a constant flight-path angle
  // The 3D length is the planar one times sec(gamma), exactly the rational sum's rounding.
  EXPECT_EQ(u.length, round_to_nearest(path[0].convert<Rational>().arc_length()));
  EXPECT_NEAR(u.length, round_to_nearest(planar_bend().convert<Rational>().arc_length()) / std::cos(kGamma), 1e-12 * u.length);
  // 3D curvature: kappa_planar cos^2 gamma.
  const CurvatureCertificate planar = certify_curvature(planar_bend(), 1.0 / 3);
  EXPECT_NEAR(u.uav.curvature->upper, planar.upper * std::cos(kGamma) * std::cos(kGamma), 1e-8);
  // Clearance: the floor is 20 - z above the path; least over the path at its top, ~8.
  EXPECT_TRUE(u.uav.clearance->certified);
  EXPECT_NEAR(u.uav.clearance->lower, 20 - rounded(path[0].convert<Rational>().end()).z, 1e-8);
}

TEST(SpatialVerify, ThroughTheZoneTheClearanceFailsWithItsWitness) {
  const Path path{climbing_bend()};
  const Verification v = verify(scenario_doc({{"A", path}}, 3.0, json::array({slab(11, 60)})), foreign_report({{"A", path}}));
  EXPECT_FALSE(v.ok());
  EXPECT_TRUE(has_failure(v, "A: clearance 2 not certified (min clearance in [")) << failures(v);
  EXPECT_TRUE(has_failure(v, "zone SLAB, witness t = ")) << failures(v);
  EXPECT_LT(v.uavs[0].uav.clearance->upper, 0);  // it enters the slab
  // The same footprint as an infinite prism: inside it, whatever the altitude.
  const Verification infinite =
      verify(scenario_doc({{"A", path}}, 3.0, json::array({slab(-INFINITY, INFINITY)})), foreign_report({{"A", path}}));
  EXPECT_TRUE(has_failure(infinite, "A: clearance 2 not certified"));
}

TEST(SpatialVerify, CurvatureFailsForATighterTurnRadius) {
  const Path path{climbing_bend()};
  const Verification v = verify(scenario_doc({{"A", path}}, 40.0), foreign_report({{"A", path}}));
  EXPECT_TRUE(has_failure(v, "A: curvature bound 1/40 not certified (max |kappa| in [")) << failures(v);
  EXPECT_TRUE(has_failure(v, "witness t = ")) << failures(v);
}

TEST(SpatialVerify, TheClimbBoundFailsOnASteepMiddle) {
  // Level ends, 12 up over about 25 along: steeper than 15 degrees in the middle.
  SpatialHermiteData d;
  d.p0 = {0, 0, 0};
  d.p5 = {25, 0, 12};
  d.d0 = {25, 0, 0};
  d.d5 = {25, 0, 0};
  const Path path{spatial_hermite(d, 0, 0)};
  const Verification v = verify(scenario_doc({{"A", path}}, 1.0), foreign_report({{"A", path}}));
  EXPECT_TRUE(has_failure(v, "A: flight-path angle bounds [-15, 15] deg not certified (gamma in [")) << failures(v);
  EXPECT_TRUE(has_failure(v, "witness t = ")) << failures(v);
  ASSERT_TRUE(v.uavs[0].uav.climb);
  EXPECT_GT(v.uavs[0].uav.climb->upper, 15);
  const double t = *v.uavs[0].uav.climb->witness_t;
  EXPECT_GT(climb_angle(path[0], t) * kDeg, 15);  // the witness is a real violation
  // With a steeper bound the same path holds.
  json scenario = scenario_doc({{"A", path}}, 1.0);
  scenario["defaults"]["max_climb_deg"] = 60;
  EXPECT_TRUE(verify(scenario, foreign_report({{"A", path}})).ok()) << failures(verify(scenario, foreign_report({{"A", path}})));
}

TEST(SpatialVerify, PosesIncludeAltitudeAndFlightPathAngle) {
  const Path path{climbing_bend()};
  json scenario = scenario_doc({{"A", path}}, 3.0);
  scenario["uavs"][0]["goal"]["z"] = scenario["uavs"][0]["goal"]["z"].get<double>() + 1e-6;
  Verification v = verify(scenario, foreign_report({{"A", path}}));
  EXPECT_TRUE(has_failure(v, "A: pose not met")) << failures(v);
  EXPECT_FALSE(v.uavs[0].pose_ok);
  scenario = scenario_doc({{"A", path}}, 3.0);
  scenario["uavs"][0]["goal"]["climb_deg"] = 0;  // the path arrives climbing at 5 degrees
  v = verify(scenario, foreign_report({{"A", path}}));
  EXPECT_TRUE(has_failure(v, "flight-path angle errors ")) << failures(v);
  EXPECT_NEAR(v.uavs[0].goal_climb_error, kGamma, 1e-12);
  EXPECT_EQ(v.uavs[0].start_climb_error <= kPoseTolerance, true);
  scenario = scenario_doc({{"A", path}}, 3.0);
  scenario["uavs"][0]["start"]["z"] = 10.5;
  EXPECT_TRUE(has_failure(verify(scenario, foreign_report({{"A", path}})), "A: pose not met (start error 0.5"));
}

// The bend's quarters, each lifted at gamma from the exact height where the previous one ends.
Path lifted_quarters(double gamma_of_last) {
  Path chain;
  const std::vector<PHQuintic<double>> pieces = fixtures::quarters(planar_bend());
  double z = 10;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    chain.push_back(lifted_helix(pieces[k], z, k + 1 == pieces.size() ? gamma_of_last : kGamma));
    z = round_to_nearest(chain.back().convert<Rational>().end().z);
  }
  return chain;
}

TEST(SpatialVerify, ChainsAreG2In3DAndABrokenJointIsNamed) {
  const Path chain = lifted_quarters(kGamma);
  const Verification v = verify(scenario_doc({{"A", chain}}, 3.0), foreign_report({{"A", chain}}));
  EXPECT_TRUE(v.ok()) << failures(v);
  ASSERT_EQ(v.uavs[0].joints.size(), 3u);
  ASSERT_EQ(v.uavs[0].uav.segment_certificates.size(), 4u);
  for (const SegmentReport& s : v.uavs[0].uav.segment_certificates) EXPECT_TRUE(s.climb && s.climb->certified);
  // The same exact length as the single lifted bend, to rounding of the pieces' data.
  EXPECT_NEAR(v.uavs[0].length, verify(scenario_doc({{"A", {climbing_bend()}}}, 3.0), foreign_report({{"A", {climbing_bend()}}})).uavs[0].length,
              1e-12);
  // The last quarter climbs at 8 degrees: the tangent turns at joint 2.
  const Path broken = lifted_quarters(8 / kDeg);
  const Verification b = verify(scenario_doc({{"A", broken}}, 3.0), foreign_report({{"A", broken}}));
  EXPECT_TRUE(has_failure(b, "A: joint 2 (segments[2] -> segments[3]) is not G2: tangent angle")) << failures(b);
  EXPECT_FALSE(has_failure(b, "joint 0"));
}

TEST(SpatialVerify, EqualLengthsAndSeparationIn3DWhereVerticalSeparationCounts) {
  const SpatialPHQuintic<double> low = climbing_bend(10), high = climbing_bend(30);  // 20 straight above
  const std::vector<std::pair<std::string, Path>> fleet{{"A", {low}}, {"B", {high}}};
  Verification v = verify(scenario_doc(fleet, 3.0, json::array(), 10), foreign_report(fleet));
  EXPECT_TRUE(v.ok()) << failures(v);
  EXPECT_TRUE(v.equal_lengths);
  EXPECT_EQ(v.length_spread, 0);
  ASSERT_EQ(v.separations.size(), 1u);
  EXPECT_TRUE(v.separations[0].certified);
  EXPECT_NEAR(v.separations[0].lower, 20, 1e-8);  // the same horizontal track: only altitude separates
  // 5 above: too close for separation 10, at every time.
  const std::vector<std::pair<std::string, Path>> close{{"A", {low}}, {"B", {climbing_bend(15)}}};
  v = verify(scenario_doc(close, 3.0, json::array(), 10), foreign_report(close));
  EXPECT_TRUE(has_failure(v, "A/B: separation 10 not certified (min distance in [")) << failures(v);
  EXPECT_NEAR(v.separations[0].upper, 5, 1e-8);
  // Different lengths: a straighter, shorter B.
  SpatialHermiteData d;
  d.p0 = {0, 40, 10};
  d.p5 = {20, 40, 11};
  d.d0 = {20, 0, 1};
  d.d5 = {20, 0, 1};
  const std::vector<std::pair<std::string, Path>> unequal{{"A", {low}}, {"B", {spatial_hermite(d, 0, 0)}}};
  v = verify(scenario_doc(unequal, 3.0), foreign_report(unequal));
  EXPECT_FALSE(v.equal_lengths);
  EXPECT_TRUE(has_failure(v, "lengths differ by ")) << failures(v);
}

TEST(SpatialVerify, APlanarReportForASpatialScenarioIsMalformed) {
  const Path path{climbing_bend()};
  const Scenario spatial = parse_scenario(scenario_doc({{"A", path}}, 3.0));
  const auto& w = planar_bend().preimage();
  const json planar = {{"uavs", {{{"id", "A"}, {"start", {0, 0}},
                                  {"preimage", {{"w0", {w[0].re, w[0].im}}, {"w1", {w[1].re, w[1].im}}, {"w2", {w[2].re, w[2].im}}}}}}}};
  EXPECT_THROW(verify_report(spatial, parse_report(planar)), InputError);
  EXPECT_THROW(verify_report(fixtures::short_gentle_path(3.0).first, parse_report(foreign_report({{"A", path}}))), InputError);
}

}  // namespace
}  // namespace phplan
