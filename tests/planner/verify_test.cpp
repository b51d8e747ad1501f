// verify rebuilds curves from start + preimage only and re-derives every claim.
#include "chain_fixtures.h"
#include "hermite.h"
#include "verify.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace phplan;

namespace {

// One UAV, no zones: a gentle Hermite path whose claims all hold.
Scenario gentle_scenario(double rho) {
  return parse_scenario(nlohmann::json::parse(R"({
    "name": "gentle", "defaults": {"min_turn_radius": )" + std::to_string(rho) + R"(, "safety_margin": 0.5},
    "uavs": [{"id": "A", "start": {"x": 0, "y": 0, "heading_deg": 0}, "goal": {"x": 20, "y": 5, "heading_deg": 0}}],
    "zones": []})"));
}

// A foreign report: only id, start and preimage.
nlohmann::json foreign_report(const PHQuintic<double>& c) {
  const auto& w = c.preimage();
  return {{"uavs", {{{"id", "A"}, {"start", {c.start().re, c.start().im}},
                     {"preimage", {{"w0", {w[0].re, w[0].im}}, {"w1", {w[1].re, w[1].im}}, {"w2", {w[2].re, w[2].im}}}}}}}};
}

// A foreign report of a chain: only id and, per segment, start and preimage.
nlohmann::json foreign_chain_report(const std::vector<PHQuintic<double>>& chain) {
  nlohmann::json segments = nlohmann::json::array();
  for (const auto& c : chain) segments.push_back(foreign_report(c)["uavs"][0]);
  for (auto& seg : segments) seg.erase("id");
  return {{"uavs", {{{"id", "A"}, {"segments", segments}}}}};
}

}  // namespace

TEST(Verify, ChainOfQuartersHasTheCurvesLengthAndCertificates) {
  const auto [s, c] = fixtures::short_gentle_path(3.0);
  ASSERT_TRUE(verify_report(s, parse_report(foreign_report(c))).ok());
  const auto chain = fixtures::quarters(c);
  EXPECT_EQ(chain_length(chain), c.convert<Rational>().arc_length());  // the same exact curve
  const Verification v = verify_report(s, parse_report(foreign_chain_report(chain)));
  ASSERT_EQ(v.uavs.size(), 1u);
  EXPECT_TRUE(v.ok()) << (v.failures.empty() ? "" : v.failures[0]);
  const VerifiedUav& u = v.uavs[0];
  ASSERT_EQ(u.joints.size(), 3u);
  for (const JointCheck& j : u.joints) {
    EXPECT_TRUE(j.ok());
    EXPECT_EQ(j.curvature_gap, 0);
  }
  // Per-segment certificates, and the path's: the maximum of the segments' enclosures, which
  // encloses the single curve's maximum.
  ASSERT_EQ(u.uav.segment_certificates.size(), 4u);
  const CurvatureCertificate single = certify_curvature(c, 1.0 / 3);
  EXPECT_LE(u.uav.curvature->lower, single.upper);
  EXPECT_GE(u.uav.curvature->upper, single.lower);
  for (const SegmentReport& seg : u.uav.segment_certificates) {
    EXPECT_TRUE(seg.curvature->certified);
    EXPECT_LE(seg.curvature->upper, u.uav.curvature->upper);
  }
  EXPECT_TRUE(u.uav.curvature->segment);
}

TEST(Verify, ChainBrokenAtOneJointIsRejectedWithTheJointNamed) {
  const auto [s, c] = fixtures::short_gentle_path(3.0);
  auto chain = fixtures::quarters(c);
  // Segment 2's start curvature moved (w1 turned across w0): joint 1 is G1 but not G2.
  const auto& w = chain[2].preimage();
  chain[2] = PHQuintic<double>(chain[2].start(), w[0], w[1] + 1e-3 * Complex<double>(-w[0].im, w[0].re), w[2]);
  const Verification v = verify_report(s, parse_report(foreign_chain_report(chain)));
  EXPECT_FALSE(v.ok());
  const auto& joints = v.uavs[0].joints;
  ASSERT_EQ(joints.size(), 3u);
  EXPECT_TRUE(joints[0].ok());
  EXPECT_TRUE(joints[1].position_ok && joints[1].tangent_ok);
  EXPECT_FALSE(joints[1].curvature_ok);
  EXPECT_FALSE(joints[2].ok());  // the end of segment 2 moved with its w1
  bool named = false;
  for (const std::string& f : v.failures) named = named || f.find("joint 1 (segments[1] -> segments[2])") != std::string::npos;
  EXPECT_TRUE(named) << (v.failures.empty() ? "" : v.failures[0]);
}

TEST(Verify, ForeignMinimalReportWhoseClaimsHold) {
  const Scenario s = gentle_scenario(3.0);
  const auto c = hermite_least_energy(pose_hermite(s.uavs[0].start, s.uavs[0].goal, 20, 20));
  const Verification v = verify_report(s, parse_report(foreign_report(c)));
  ASSERT_EQ(v.uavs.size(), 1u);
  EXPECT_TRUE(v.ok()) << (v.failures.empty() ? "" : v.failures[0]);
  EXPECT_TRUE(v.uavs[0].uav.curvature->certified);
  EXPECT_TRUE(v.uavs[0].uav.clearance->certified);
  EXPECT_LE(*v.uavs[0].uav.end_error, 1e-12);
}

TEST(Verify, CurvatureViolationAndWrongGoalAreReported) {
  // rho = 1000 cannot be met by this S-bend.
  const Scenario s = gentle_scenario(1000.0);
  const auto c = hermite_least_energy(pose_hermite(s.uavs[0].start, s.uavs[0].goal, 20, 20));
  const Verification v = verify_report(s, parse_report(foreign_report(c)));
  EXPECT_FALSE(v.ok());
  EXPECT_FALSE(v.uavs[0].uav.curvature->certified);
  // The same path checked against a different goal fails the pose claim.
  Scenario moved = gentle_scenario(3.0);
  moved.uavs[0].goal.y = 5.5;
  EXPECT_FALSE(verify_report(moved, parse_report(foreign_report(c))).uavs[0].pose_ok);
}

TEST(Verify, MissingUavIsAnInputError) {
  Scenario s = gentle_scenario(3.0);
  s.uavs[0].id = "B";
  const auto c = hermite_least_energy(pose_hermite(s.uavs[0].start, s.uavs[0].goal, 20, 20));
  EXPECT_THROW(verify_report(s, parse_report(foreign_report(c))), InputError);
}

TEST(Verify, SampleScenarioInitialPathsFailAsInThePaper) {
  // The paper's Fig. 5: the minimum-energy paths before tuning violate the bounds.
  const Scenario s = parse_scenario(nlohmann::json::parse(default_scenario_json()));
  PlanReport r;
  for (const UavSpec& u : s.uavs) {
    const double c = std::hypot(u.goal.x - u.start.x, u.goal.y - u.start.y);
    UavReport entry;
    entry.id = u.id;
    entry.c0 = entry.c5 = c;
    entry.segments = {hermite_least_energy(pose_hermite(u.start, u.goal, c, c))};
    r.uavs.push_back(entry);
  }
  const Verification v = verify_report(s, r);
  EXPECT_FALSE(v.ok());
  EXPECT_EQ(v.separations.size(), 1u);
  for (const VerifiedUav& u : v.uavs) EXPECT_TRUE(u.pose_ok);
}

// A well-formed scenario whose UAV B starts 0.7547 from zone Y, inside its safety margin
// 0.75470246: no path can be safe, which `plan` refuses as bad input and `verify` judges.
nlohmann::json near_zone_scenario() {
  return nlohmann::json::parse(R"({
    "name": "near-zone", "defaults": {"min_turn_radius": 3.0, "safety_margin": 0.75470246},
    "uavs": [{"id": "A", "start": {"x": 0, "y": 0, "heading_deg": 0}, "goal": {"x": 20, "y": 5, "heading_deg": 0}},
             {"id": "B", "start": {"x": 0, "y": 27.2453, "heading_deg": 0}, "goal": {"x": 20, "y": 32.2453, "heading_deg": 0}}],
    "zones": [{"id": "Z", "circle": {"center": [10, -6], "radius": 2.0}},
              {"id": "Y", "circle": {"center": [0, 30], "radius": 2.0}}]})");
}

TEST(Verify, StartWithinTheSafetyMarginIsJudgedNotRefused) {
  EXPECT_THROW(parse_scenario(near_zone_scenario()), InputError);  // planning refuses it
  const Scenario s = parse_scenario(near_zone_scenario(), UnsafeEnds::accept);
  PlanReport r;
  for (const UavSpec& u : s.uavs) {
    UavReport entry;
    entry.id = u.id;
    entry.segments = {hermite_least_energy(pose_hermite(u.start, u.goal, 20, 20))};
    r.uavs.push_back(entry);
  }
  const Verification v = verify_report(s, r);
  ASSERT_EQ(v.uavs.size(), 2u);
  EXPECT_FALSE(v.ok());
  // A's claims are judged (and hold); B's clearance fails at its start, zone Y: exactly
  // 2.7547 - 2 from it there (an independent rational reference: the start's exact distance).
  EXPECT_TRUE(v.uavs[0].uav.curvature->certified);
  EXPECT_TRUE(v.uavs[0].uav.clearance->certified);
  const ClearanceCertificate& b = *v.uavs[1].uav.clearance;
  EXPECT_FALSE(b.certified);
  ASSERT_TRUE(b.witness_t);
  EXPECT_EQ(*b.witness_t, 0.0);
  EXPECT_EQ(v.uavs[1].uav.nearest_zone_id, "Y");
  const double start_clearance = 30 - 27.2453 - 2;
  EXPECT_LE(b.lower, start_clearance + 1e-12);
  EXPECT_LT(b.upper, 0.75470246);
  ASSERT_EQ(v.failures.size(), 1u);
  EXPECT_EQ(v.failures[0].rfind("B: clearance 0.754702", 0), 0u) << v.failures[0];
}
