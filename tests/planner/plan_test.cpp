// The planner: the embedded paper scenario's stages show what the seed paper's Figs. 5-8 show,
// optimal mode beats the paper's common length, every solved plan is certified and verifies,
// and the planner's accelerations (zone index, separation broad phase) decide as the plain
// certificates do.
#include "chain_fixtures.h"
#include "fleet_separation.h"
#include "chain_path.h"
#include "hermite.h"
#include "measures.h"
#include "ph_chain.h"
#include "plan.h"
#include "stretch_cases.h"
#include "swarm_families.h"
#include "trajectory.h"
#include "uav_problem.h"
#include "verify.h"
#include "zone_index.h"

#include <CGAL/FPU.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <regex>
#include <sstream>

namespace phplan {
namespace {

Scenario paper_scenario() { return parse_scenario(parse_json_text(default_scenario_json(), "default")); }

const PlanReport& paper_plan() {
  static const PlanReport r = plan_scenario(paper_scenario(), {PlanMode::paper, {}});
  return r;
}
const PlanReport& optimal_plan() {
  static const PlanReport r = plan_scenario(paper_scenario(), {PlanMode::optimal, {}});
  return r;
}

const UavReport& stage_uav(const PlanReport& r, const std::string& stage, const std::string& id) {
  for (const StageReport& s : r.stages)
    if (s.name == stage)
      for (const UavReport& u : s.uavs)
        if (u.id == id) return u;
  throw std::runtime_error("no " + stage + "/" + id);
}

void expect_solved_and_verified(const Scenario& scenario, const PlanReport& r) {
  ASSERT_EQ(r.status, "solved") << r.reason.value_or("");
  ASSERT_TRUE(r.common_length);
  for (const UavReport& u : r.uavs) {
    EXPECT_TRUE(u.curvature->certified) << u.id;
    EXPECT_TRUE(u.clearance->certified) << u.id;
    const Rational length = chain_length(u.segments);
    EXPECT_LE(std::abs(Rational((length - Rational(*r.common_length)) / Rational(*r.common_length)).get_d()),
              kCommonLengthTolerance)
        << u.id;
  }
  if (scenario.separation > 0) {
    ASSERT_TRUE(r.separation);
    EXPECT_TRUE(r.separation->certified);
  }
  // The report as written, read back and re-derived from start + preimage alone.
  const Verification v = verify_report(scenario, parse_report(to_json(r)));
  EXPECT_TRUE(v.ok()) << (v.failures.empty() ? "" : v.failures.front());
}

TEST(PaperScenario, StagesShowWhatThePapersFiguresShow) {
  const PlanReport& r = paper_plan();
  ASSERT_EQ(r.stages.size(), 4u);
  const char* names[] = {"initial", "curvature", "safety", "equal_length"};
  for (int k = 0; k < 4; ++k) EXPECT_EQ(r.stages[k].name, names[k]);
  for (const char* id : {"UAV1", "UAV2"}) {
    // Fig. 5: the initial paths break the curvature bound and fly over zones.
    const UavReport& initial = stage_uav(r, "initial", id);
    EXPECT_FALSE(initial.curvature->certified) << id;
    EXPECT_GT(initial.curvature->lower, initial.curvature->limit) << id;
    EXPECT_LT(initial.clearance->upper, 0) << id;
    // Fig. 6: within the curvature bound.
    EXPECT_TRUE(stage_uav(r, "curvature", id).curvature->certified) << id;
    // Fig. 7: certified safe.
    const UavReport& safe = stage_uav(r, "safety", id);
    EXPECT_TRUE(safe.curvature->certified && safe.clearance->certified) << id;
  }
  // Fig. 6: UAV1 crosses a zone, UAV2 is inside the margin without entering a zone.
  const ClearanceCertificate& c1 = *stage_uav(r, "curvature", "UAV1").clearance;
  const ClearanceCertificate& c2 = *stage_uav(r, "curvature", "UAV2").clearance;
  EXPECT_LT(c1.upper, 0);
  EXPECT_GT(c2.lower, 0);
  EXPECT_LT(c2.upper, c2.required);
  // Fig. 7: UAV1 is the longer; Fig. 8: equal lengths, the longer one's.
  const double l1 = stage_uav(r, "safety", "UAV1").segments.front().arc_length();
  const double l2 = stage_uav(r, "safety", "UAV2").segments.front().arc_length();
  EXPECT_GT(l1, l2);
  EXPECT_NEAR(*r.common_length, l1, 1e-9 * l1);
  // The paper's lengths are 35.96/35.92 -> 40.69/37.13 -> 42.57/41.12 -> 42.57: the same range.
  for (const StageReport& s : r.stages)
    for (const UavReport& u : s.uavs) {
      EXPECT_GT(u.segments.front().arc_length(), 33) << s.name << " " << u.id;
      EXPECT_LT(u.segments.front().arc_length(), 45) << s.name << " " << u.id;
    }
  expect_solved_and_verified(paper_scenario(), r);
}

TEST(PaperScenario, ThePapersOffsetTestMissesAZoneBetweenTheOffsets) {
  // UAV2's initial path flies over Z2, which lies wholly between its offsets (erratum 4).
  const UavReport& u = stage_uav(paper_plan(), "initial", "UAV2");
  ASSERT_TRUE(u.paper_offset_test);
  EXPECT_FALSE(u.paper_offset_test->result.crosses);
  EXPECT_LT(u.clearance->upper, 0);
  EXPECT_EQ(u.nearest_zone_id, "Z2");
}

TEST(PaperScenario, OptimalModeIsShorterThanThePaperPipeline) {
  const PlanReport& opt = optimal_plan();
  expect_solved_and_verified(paper_scenario(), opt);
  EXPECT_LT(*opt.common_length, *paper_plan().common_length);
  for (const UavReport& u : opt.uavs) {
    ASSERT_TRUE(u.dubins_length);
    EXPECT_GE(u.segments.front().arc_length(), *u.dubins_length);  // Dubins is a lower bound
  }
}

TEST(PaperScenario, PlansAreDeterministic) {
  const PlanReport again = plan_scenario(paper_scenario(), {PlanMode::optimal, {}});
  EXPECT_EQ(to_ordered_json(again).dump(), to_ordered_json(optimal_plan()).dump());
}

TEST(PaperScenario, PlanningRestoresTheRoundingMode) {
  // Interval code switches the FPU to upward rounding; the planner's own binary64 arithmetic
  // (Hermite solutions, arc-length inversion) assumes round-to-nearest afterwards.
  ASSERT_EQ(CGAL::FPU_get_cw(), CGAL_FE_TONEAREST);
  plan_scenario(paper_scenario(), {PlanMode::optimal, {}});
  EXPECT_EQ(CGAL::FPU_get_cw(), CGAL_FE_TONEAREST);
  plan_scenario(paper_scenario(), {PlanMode::paper, {}});
  EXPECT_EQ(CGAL::FPU_get_cw(), CGAL_FE_TONEAREST);
}

TEST(Planner, SampleScenarioBothModes) {
  const Scenario s = load_scenario(std::string(PHPLAN_TEST_DATA) + "/two-uav-sample.json");
  expect_solved_and_verified(s, plan_scenario(s, {PlanMode::optimal, {}}));
  // The paper's own pipeline ignores separation and on this scenario its paths of the
  // reference length come too close: the equal-length stage raises the common length.
  const PlanReport paper = plan_scenario(s, {PlanMode::paper, {}});
  expect_solved_and_verified(s, paper);
  double reference = 0;
  for (const UavReport& u : paper.stages[2].uavs) reference = std::max(reference, u.segments.front().arc_length());
  EXPECT_GT(*paper.common_length, reference);
}

TEST(Planner, CoordinatesOf1e12NeitherHangNorChangeThePlan) {
  // Enclosures cannot be narrower than the coordinates' ulps (1.2e-4 at 1e12); asking for 1e-9
  // there must not subdivide forever.
  Scenario far = paper_scenario();
  const double shift = 1e12;
  for (UavSpec& u : far.uavs) {
    u.start.x += shift, u.start.y += shift;
    u.goal.x += shift, u.goal.y += shift;
  }
  for (Zone& z : far.zones)
    for (auto& v : std::get<PolygonZone>(z).vertices) v = v + Complex<double>(shift, shift);
  const PlanReport r = plan_scenario(far, {PlanMode::optimal, {}});
  expect_solved_and_verified(far, r);
  EXPECT_NEAR(*r.common_length, *optimal_plan().common_length, 1e-6 * *r.common_length);
}

TEST(Planner, UavThatNoPathCanServeIsInfeasibleWithTheReason) {
  // The goal is boxed in by four zones whose gaps (0.4) are narrower than twice the margin:
  // no path can reach it with clearance 0.5.
  const PlanReport r = plan_scenario(load_scenario(std::string(PHPLAN_TEST_DATA) + "/boxed-scenario.json"), {PlanMode::optimal, {}});
  EXPECT_EQ(r.status, "infeasible");
  ASSERT_TRUE(r.reason);
  EXPECT_NE(r.reason->find("A:"), std::string::npos);
  EXPECT_NE(r.reason->find("clearance"), std::string::npos);
  // A proven blockage (no route keeps the margin), naming the four walls that close it.
  EXPECT_NE(r.reason->find("top, bottom, left, right close the way"), std::string::npos) << *r.reason;
  ASSERT_EQ(r.uavs.size(), 1u);
  EXPECT_EQ(r.uavs[0].status, "infeasible");
  EXPECT_FALSE(r.common_length);
}

TEST(Planner, ReversalNoQuinticCanServePlansAsAChain) {
  // A full reversal within 4 units under rho = 30: no single PH quintic meets the bound (its
  // (c0, c5) map has no feasible point), a chain on the Dubins skeleton does.
  const Scenario s = parse_scenario(nlohmann::json::parse(R"({"name": "tight", "defaults": {"min_turn_radius": 30, "safety_margin": 0},
    "uavs": [{"id": "A", "start": {"x": 0, "y": 0, "heading_deg": 0}, "goal": {"x": 0, "y": 4, "heading_deg": 180}}]})"));
  const PlanReport r = plan_scenario(s, {PlanMode::optimal, {}});
  ASSERT_EQ(r.status, "solved") << r.reason.value_or("");
  const UavReport& u = r.uavs[0];
  EXPECT_EQ(u.search->feasible_points, 0);
  EXPECT_GT(u.segments.size(), 1u);
  EXPECT_EQ(u.segment_certificates.size(), u.segments.size());
  const Verification v = verify_report(s, r);
  EXPECT_TRUE(v.ok()) << (v.failures.empty() ? "" : v.failures[0]);
  // Dubins is a lower bound; the chain stays within 10 % of it.
  const double length = round_to_nearest(chain_length(u.segments));
  EXPECT_GE(length, *u.dubins_length);
  EXPECT_LE(length, 1.1 * *u.dubins_length);
}

// A known G2 chain around a bump: a chain through a via pose above the middle of the straight
// line from start to goal (chain_path.h: knots on the Dubins legs, refined under the curvature
// bound alone); a disc is then planted across that straight line, as large as keeps the chain
// margin + slack away. So a solution exists, and no path near the line does.
struct PlantedAcross {
  Scenario scenario;
  std::vector<PHQuintic<double>> known;
};

std::optional<PlantedAcross> plant_zone_across(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const double rho = 3, margin = 1, slack = 0.2;
  const double distance = 30 + 20 * u(rng), height = 6 + 4 * u(rng), heading = 0.6 * (u(rng) - 0.5);
  const std::vector<Pose> route{{0, 0, heading}, {distance / 2, height, 0}, {distance, 0, -heading}};
  const auto knots = route_knots(route, 1.2 * rho);
  const auto fitted = knots ? fit_chain(*knots, 1 / rho) : std::nullopt;
  if (!fitted) return std::nullopt;
  const auto bending = [&](const PHQuintic<double>& s) {
    return std::max(0.0, max_abs_curvature_estimate(s, nullptr, 0, 1, 64) * rho - (1 - 1e-3));
  };
  PlantedAcross p;
  p.known = refine_chain(*fitted, 1 / rho, rho, bending).segments;
  if (!certify_chain_curvature(p.known, 1 / rho).path.certified) return std::nullopt;
  // The disc: centred below the line, its radius the chain's clearance from the centre less
  // margin + slack (a point zone's clearance is the distance to the centre).
  const Complex<double> centre{distance / 2, -2 - 2 * u(rng)};
  const std::vector<Zone> point{DiscZone{centre, 0}};
  const double radius = certify_chain_clearance(p.known, point, 0).path.lower - margin - slack;
  if (!(radius > -centre.im + 1)) return std::nullopt;  // must cross the line by at least 1
  p.scenario.name = "zone-across";
  UavSpec spec;
  spec.id = "A";
  spec.start = route.front();
  spec.goal = route.back();
  spec.min_turn_radius = rho;
  spec.safety_margin = margin;
  p.scenario.uavs.push_back(spec);
  p.scenario.zones.push_back(DiscZone{centre, radius});
  p.scenario.zone_ids.push_back("Z");
  return p;
}

TEST(Planner, ZoneAcrossTheLinePlansWithinTwoPercentOfAKnownChain) {
  int planted = 0;
  for (unsigned seed = 1; planted < 6 && seed < 40; ++seed) {
    const auto p = plant_zone_across(seed);
    if (!p) continue;
    ++planted;
    // The known chain meets every constraint.
    const ZoneIndex index(p->scenario.zones);
    const UavProblem problem(p->scenario.uavs[0], index, "uavs[0]");
    Candidate known;
    known.chain = std::make_shared<const ChainCandidate>(ChainCandidate{{}, {}, p->known, round_to_nearest(chain_length(p->known))});
    known.length = known.chain->length;
    ASSERT_TRUE(problem.feasible(known)) << seed;

    const PlanReport r = plan_scenario(p->scenario, {PlanMode::optimal, {}});
    ASSERT_EQ(r.status, "solved") << "seed " << seed << ": " << r.reason.value_or("");
    EXPECT_LE(*r.common_length, 1.02 * known.length) << "seed " << seed;
    EXPECT_GT(r.uavs[0].segments.size(), 1u) << "seed " << seed;
    const Verification v = verify_report(p->scenario, r);
    EXPECT_TRUE(v.ok()) << "seed " << seed << ": " << (v.failures.empty() ? "" : v.failures[0]);
  }
  EXPECT_EQ(planted, 6);
}

UavSpec route_uav(const std::string& id, const Pose& from, const Pose& to) {
  UavSpec u;
  u.id = id;
  u.start = from;
  u.goal = to;
  u.min_turn_radius = 3;
  u.safety_margin = 0.5;
  return u;
}

Zone box(double x0, double y0, double x1, double y1) { return PolygonZone{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}; }

// The lowest and highest y of a path over the x range [x0, x1], sampled densely (a property of
// the plan that the zones force: checked on samples, the path's safety is certified).
std::pair<double, double> y_range_over(const std::vector<PHQuintic<double>>& path, double x0, double x1) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& s : path)
    for (int k = 0; k <= 2000; ++k) {
      const auto p = s.point(k / 2000.0);
      if (p.re >= x0 && p.re <= x1) { lo = std::min(lo, p.im); hi = std::max(hi, p.im); }
    }
  return {lo, hi};
}

TEST(Planner, UavSlalomsBetweenTwoZones) {
  // Two walls from far below and far above, overlapping the straight line by 3: a safe path goes
  // over the first and under the second (going round a wall's far end is 60 longer).
  Scenario s;
  s.name = "slalom";
  s.uavs.push_back(route_uav("A", {0, 0, 0}, {40, 0, 0}));
  s.zones = {box(12, -30, 14, 3), box(26, -3, 28, 30)};
  s.zone_ids = {"low", "high"};
  const PlanReport r = plan_scenario(s, {PlanMode::optimal, {}});
  expect_solved_and_verified(s, r);
  EXPECT_GT(y_range_over(r.uavs[0].segments, 12, 14).first, 3.5);
  EXPECT_LT(y_range_over(r.uavs[0].segments, 26, 28).second, -3.5);
  EXPECT_LT(*r.common_length, 60);
}

TEST(Planner, LongCrossingThreadsSmallZonesNearItsChord) {
  // 240 (80 turn radii) with three small discs across the straight line, 60 apart: the legs
  // between them are long and nearly straight (a city crossing). Any safe path crosses x = 60,
  // 120, 180 outside the discs grown by d_s, so the shortest polyline through such crossing
  // points (over the 8 choices of sides) is a lower bound on its length.
  Scenario s;
  s.name = "long-crossing";
  UavSpec u = route_uav("A", {0, 0, 0}, {240, 0, 0});
  u.safety_margin = 1;
  s.uavs.push_back(u);
  const double xs[] = {60, 120, 180}, ys[] = {0.6, -0.4, 0.8}, radius = 1;
  for (int k = 0; k < 3; ++k) s.zones.push_back(DiscZone{{xs[k], ys[k]}, radius});
  s.zones.push_back(DiscZone{{90, 5}, 1.5});  // distractors beside the way
  s.zones.push_back(DiscZone{{150, -5}, 1.5});
  s.zone_ids = {"Z1", "Z2", "Z3", "D1", "D2"};
  double bound = INFINITY;
  for (int sides = 0; sides < 8; ++sides) {
    double length = 0, x = 0, y = 0;
    for (int k = 0; k < 3; ++k) {
      const double reach = radius + u.safety_margin, ny = (sides >> k & 1) ? ys[k] + reach : ys[k] - reach;
      length += std::hypot(xs[k] - x, ny - y);
      x = xs[k], y = ny;
    }
    bound = std::min(bound, length + std::hypot(240 - x, y));
  }
  const PlanReport r = plan_scenario(s, {PlanMode::optimal, {}});
  ASSERT_NO_FATAL_FAILURE(expect_solved_and_verified(s, r));
  EXPECT_GE(*r.common_length, bound);
  EXPECT_LE(*r.common_length, 1.002 * bound);
  EXPECT_LE(r.uavs[0].segments.size(), 8u);  // a few segments per zone passed, not a cusp per leg
}

TEST(Planner, UavWhoseRouteWrapsZonesSmallerThanItsTurnNearTheGoalPlans) {
  // A lone UAV of a generated cluttered fleet (cluttered_fleet.h, seed 36): its routes wrap discs
  // smaller than the turn radius close to the goal, and their corners headed along the route
  // made every Dubins leg a loop (no certified chain). The fleet's known solution flies it
  // certified at 54.716216, so the least length is at most that; the Dubins length is a bound.
  const Scenario s = load_scenario(std::string(PHPLAN_TEST_DATA) + "/small-zone-near-goal.json");
  const PlanReport r = plan_scenario(s, {PlanMode::optimal, {}});
  ASSERT_NO_FATAL_FAILURE(expect_solved_and_verified(s, r));
  const UavSpec& u = s.uavs[0];
  EXPECT_GE(*r.common_length, dubins_shortest_path(u.start, u.goal, u.min_turn_radius).length());
  EXPECT_LE(*r.common_length, 54.716216262934516);
}

TEST(Planner, UavWhoseChainSetsTheCommonLengthFliesIt) {
  // Two UAVs of a generated cluttered fleet (seed 27): U6's shortest certified chain sets the
  // common length, but its sampled excess is a little above 0 (the estimates' margin), which the
  // length solver refused: U6 could not fly its own length, nor any longer one tried.
  const Scenario s = load_scenario(std::string(PHPLAN_TEST_DATA) + "/chain-sets-the-length.json");
  const PlanReport r = plan_scenario(s, {PlanMode::optimal, {}});
  ASSERT_NO_FATAL_FAILURE(expect_solved_and_verified(s, r));
  for (const UavSpec& u : s.uavs)
    EXPECT_GE(*r.common_length, dubins_shortest_path(u.start, u.goal, u.min_turn_radius).length()) << u.id;
  const auto six = std::find_if(r.uavs.begin(), r.uavs.end(), [](const UavReport& u) { return u.id == "U6"; });
  ASSERT_NE(six, r.uavs.end());
  EXPECT_GT(six->segments.size(), 1u);  // a chain: no single quintic clears its zones
}

TEST(Skeleton, TurnablePosesAreTheLeastDubinsLengthOverTheirHeadings) {
  // Brute force over the same candidates (each via pose's own heading and 32 spread ones):
  // poses round a disc of radius 0.8 r, headed along it, and one pose too near to keep.
  const double r = 3;
  std::vector<Pose> poses{{0, -6, 0}};
  for (double a : {-0.9, 0.0, 0.9}) poses.push_back({2.4 * std::sin(a), -2.4 * std::cos(a), a});
  poses.insert(poses.begin() + 2, Pose{poses[1].x + 0.4 * r, poses[1].y, 0.3});  // 0.4 r from the one before
  poses.push_back({8, 6, 1.2});
  const std::vector<Pose> turnable = turnable_poses(poses, r);
  ASSERT_EQ(turnable.size(), poses.size() - 1);
  const auto total = [&](const std::vector<Pose>& p) {
    double sum = 0;
    for (std::size_t k = 0; k + 1 < p.size(); ++k) sum += dubins_shortest_path(p[k], p[k + 1], r).length();
    return sum;
  };
  std::vector<Pose> kept{poses[0], poses[1], poses[3], poses[4], poses[5]};
  for (std::size_t k = 0; k < kept.size(); ++k) {
    EXPECT_EQ(turnable[k].x, kept[k].x);
    EXPECT_EQ(turnable[k].y, kept[k].y);
  }
  double best = INFINITY;
  std::vector<Pose> trial = kept;
  const auto heading = [&](std::size_t k, int h) { return h == 0 ? kept[k].heading : 2 * std::numbers::pi * (h - 1) / 32; };
  for (int a = 0; a <= 32; ++a)
    for (int b = 0; b <= 32; ++b)
      for (int c = 0; c <= 32; ++c) {
        trial[1].heading = heading(1, a), trial[2].heading = heading(2, b), trial[3].heading = heading(3, c);
        best = std::min(best, total(trial));
      }
  EXPECT_NEAR(total(turnable), best, 1e-9 * best);
  EXPECT_LT(total(turnable), total(kept) - 2 * std::numbers::pi * r);  // the headings along the disc loop
}

TEST(Planner, FleetWhoseRoutesDifferOneAndAHalfFoldPlansAtTheLongerLength) {
  // A flies 30 over open ground; B's straight line is cut by a wall it must go over (its route
  // about 1.6 times A's chord): A is stretched to B's length, both certified, separation too.
  Scenario s;
  s.name = "unequal-routes";
  s.separation = 1;
  s.uavs.push_back(route_uav("A", {0, 0, 0}, {30, 0, 0}));
  s.uavs.push_back(route_uav("B", {0, 40, 0}, {30, 40, 0}));
  s.zones = {box(13, 10, 17, 56)};
  s.zone_ids = {"wall"};
  const PlanReport r = plan_scenario(s, {PlanMode::optimal, {}});
  expect_solved_and_verified(s, r);
  EXPECT_GE(*r.common_length, 1.5 * 30);
  EXPECT_GT(y_range_over(r.uavs[1].segments, 13, 17).first, 56.5);
}

TEST(Planner, LoneUavsAreStretchedToTheLengthAPacerSets) {
  // The first cases of bench_stretch's sequence (stretch_cases.h): open ground and discs beside
  // the chord, 1.05-3x the UAV's shortest; solved at exactly the pacer's length, certified.
  for (int i = 0; i < 3; ++i) {
    const experiments::StretchCase c = experiments::stretch_case(20261217, i);
    const PlanReport alone = plan_scenario(c.scenario, {});
    ASSERT_EQ(alone.status, "solved") << i;
    const double asked = c.factor * *alone.common_length;
    const PlanReport pacer = plan_scenario(experiments::pacer_alone(c, asked), {});
    ASSERT_EQ(pacer.status, "solved") << i;
    const Scenario s = experiments::with_pacer(c, asked);
    const PlanReport r = plan_scenario(s, {});
    expect_solved_and_verified(s, r);
    EXPECT_NEAR(*r.common_length, *pacer.common_length, 1e-12 * *pacer.common_length) << i;
    EXPECT_GE(*r.common_length, 1.05 * *alone.common_length * (1 - 1e-3)) << i;
  }
}

TEST(UavProblem, ABuiltChainIsSolvedToNearbyLengthsKeepingItsShape) {
  // The common-length search hands the chains one length built on to the next length it tries
  // (common_length.cpp): each must come out certified feasible at exactly the new length, with
  // its knots (so its shape) kept; a length below the chord no path has.
  UavSpec spec = route_uav("A", {0, 0, 0}, {20, 4, 0.3});
  spec.min_turn_radius = 1;
  const std::vector<Zone> no_zones;
  const ZoneIndex zones(no_zones);
  const UavProblem problem(spec, zones, "uavs[0]");
  const auto straight = problem.build(problem.scale(), problem.scale());
  ASSERT_TRUE(straight);
  const double built_at = 1.4 * std::hypot(20, 4);
  const std::vector<Candidate> built = problem.chains_of_length(*straight, built_at, 2);
  ASSERT_FALSE(built.empty());
  for (const Candidate& c : built)
    for (double target : {1.03 * built_at, 0.97 * built_at}) {
      const std::optional<Candidate> solved = problem.chain_solved_to(*c.chain, target);
      ASSERT_TRUE(solved) << target;
      const auto segments = solved->segments();
      EXPECT_EQ(segments.size(), c.segments().size());
      EXPECT_LE(std::abs(Rational(chain_length(segments) / Rational(target) - Rational(1)).get_d()), kCommonLengthTolerance);
      EXPECT_TRUE(certify_chain_curvature(segments, 1.0).path.certified);
      for (const JointCheck& j : check_joints(segments, 1.0)) EXPECT_TRUE(j.ok()) << "joint " << j.joint;
      const Complex<double> start = segments.front().point(0.0), end = segments.back().point(1.0);
      EXPECT_NEAR(start.re, 0, 1e-9);
      EXPECT_NEAR(start.im, 0, 1e-9);
      EXPECT_NEAR(end.re, 20, 1e-9);
      EXPECT_NEAR(end.im, 4, 1e-9);
    }
  EXPECT_FALSE(problem.chain_solved_to(*built.front().chain, 0.9 * std::hypot(20, 4)));
}

TEST(Planner, FormationMakingAHalfTurnIsDeconflictedAtOneLength) {
  // bench_swarms' first formation manoeuvre: five UAVs abreast, 3 apart, turning half left (rho
  // 1, separation 2); the outer UAV sets the length and the inner ones fly up to twice their
  // shortest. One search round of chains named too few UAVs and no length tried worked; with
  // the rounds every pair is certified apart, all at one length.
  const bench::SwarmCase c = bench::dubins_fleet_case("manoeuvre", 5, 0, 2026);
  const PlanReport r = plan_scenario(c.scenario, {});
  expect_solved_and_verified(c.scenario, r);
  EXPECT_GE(r.separation->lower, 2.0);
  ASSERT_TRUE(r.deconflicted_pairs);
  EXPECT_GE(*r.deconflicted_pairs, 1);
  // Equal lengths, so the inner UAVs fly far more than their shortest: some chain or loop.
  double least_dubins = INFINITY;
  for (const UavReport& u : r.uavs) least_dubins = std::min(least_dubins, *u.dubins_length);
  EXPECT_GT(*r.common_length, 1.5 * least_dubins);
}

// Three UAVs on a circle flying through its centre to the far side at one speed: every shape
// the planner tries meets at the centre at one instant, so no combination of alternatives is
// conflict-free. The plan is infeasible, naming a pair and its closest approach, and that pair's
// reported paths are refuted by the certificate itself.
// Two UAVs that start 1.5 apart (separation 2) and cross: no shape of any length separates
// them, so the plan is infeasible and names the pair with its certified closest approach.
TEST(Planner, FleetThatCannotBeDeconflictedNamesThePairAndItsClosestApproach) {
  Scenario s;
  s.name = "too-close";
  s.separation = 2;
  for (int i = 0; i < 2; ++i) {
    UavSpec u;
    u.id = "U" + std::to_string(i);
    u.start = {0, 1.5 * i, 0};
    u.goal = {30, i == 0 ? 10.0 : -10.0, 0};
    u.min_turn_radius = 3;
    s.uavs.push_back(u);
  }
  const PlanReport r = plan_scenario(s, {});
  ASSERT_EQ(r.status, "infeasible");
  ASSERT_TRUE(r.reason);
  std::smatch m;
  const std::string reason = *r.reason;
  ASSERT_TRUE(std::regex_search(reason, m, std::regex(R"((U\d)/(U\d): separation 2\.000000 not certified .*closest approach in \[([0-9.]+), ([0-9.]+)\])")))
      << reason;
  const double lower = std::stod(m[3]), upper = std::stod(m[4]);
  EXPECT_LE(lower, upper);
  EXPECT_LT(upper, 2.0);
  const auto path = [&](const std::string& id) {
    for (const UavReport& u : r.uavs)
      if (u.id == id) return std::span<const PHQuintic<double>>(u.segments);
    throw std::runtime_error("no " + id);
  };
  const SeparationCertificate refuted = certify_separation(path(m[1]), path(m[2]), 2.0);
  EXPECT_FALSE(refuted.certified);
  EXPECT_TRUE(refuted.witness_time);
  EXPECT_LE(refuted.lower, upper + 1e-6);
  // Every UAV still flies a path of the last length tried, certified on its own.
  for (const UavReport& u : r.uavs) EXPECT_TRUE(u.curvature->certified && u.clearance->certified) << u.id;
}

TEST(Trajectory, RowsFollowTheCurveFromStartPoseToGoalPose) {
  const PHQuintic<double> c = hermite_least_energy(pose_hermite({1, 2, 0.3}, {25, 14, -1.2}, 20, 30));
  const double length = c.convert<Rational>().arc_length().get_d(), speed = 2.5, dt = 0.2;
  std::istringstream csv(trajectory_csv(std::span(&c, 1), speed, dt));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "time,s,x,y,heading_deg,curvature");
  std::vector<std::array<double, 6>> rows;
  while (std::getline(csv, line)) {
    std::array<double, 6> v{};
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5]), 6) << line;
    rows.push_back(v);
  }
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(std::ceil(length / (speed * dt))) + 1);
  EXPECT_EQ(rows.front()[0], 0);
  EXPECT_EQ(rows.front()[2], 1);
  EXPECT_EQ(rows.front()[3], 2);
  EXPECT_NEAR(rows.front()[4], 0.3 * 180 / M_PI, 1e-9);
  EXPECT_NEAR(rows.back()[1], length, 1e-12 * length);
  EXPECT_NEAR(rows.back()[0], length / speed, 1e-12 * length);
  EXPECT_NEAR(rows.back()[2], 25, 1e-9);
  EXPECT_NEAR(rows.back()[3], 14, 1e-9);
  EXPECT_NEAR(rows.back()[4], -1.2 * 180 / M_PI, 1e-9);
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
    EXPECT_NEAR(rows[k][0], k * dt, 1e-12);
    EXPECT_NEAR(rows[k][1], speed * rows[k][0], 1e-12);
    // Each row's point lies at its arc length: the exact length of the curve up to it.
    const double t = parameter_at_arc_length(c, rows[k][1]);
    EXPECT_NEAR(c.convert<Rational>().arc_length(Rational(t)).get_d(), rows[k][1], 1e-12 * length);
    EXPECT_NEAR(rows[k][5], c.curvature(t), 1e-12);
  }
}

TEST(Trajectory, RunsAlongAChainAsAlongItsCurve) {
  // The quarters of a curve are the same exact curve: the chain's rows are the curve's rows.
  const auto [s, c] = fixtures::short_gentle_path(3.0);
  const auto chain = fixtures::quarters(c);
  const std::string single = trajectory_csv(std::span(&c, 1), 1.5, 0.05), joined = trajectory_csv(chain, 1.5, 0.05);
  std::istringstream a(single), b(joined);
  std::string la, lb;
  int rows = 0;
  while (std::getline(a, la)) {
    ASSERT_TRUE(std::getline(b, lb));
    if (rows++ == 0) { EXPECT_EQ(la, lb); continue; }
    std::istringstream ra(la), rb(lb);
    std::string va, vb;
    for (int col = 0; std::getline(ra, va, ','); ++col) {
      ASSERT_TRUE(std::getline(rb, vb, ','));
      EXPECT_NEAR(std::stod(va), std::stod(vb), 1e-12 * 30) << "row " << rows << " column " << col;
    }
  }
  EXPECT_FALSE(std::getline(b, lb));
  EXPECT_GT(rows, 270);  // length ~21 at 1.5 per second, every 0.05 s
}

TEST(ZoneIndex, IndexedClearanceEnclosesTheMinimumOverAllZones) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Zone> zones;
  for (int k = 0; k < 60; ++k) {
    const Complex<double> c{100 * u(rng), 100 * u(rng)};
    if (k % 2) zones.push_back(DiscZone{c, 0.5 + 2 * u(rng)});
    else zones.push_back(PolygonZone{{c, c + Complex<double>(3, 0), c + Complex<double>(1, 2.5)}});
  }
  const ZoneIndex index(zones);
  for (int k = 0; k < 40; ++k) {
    const Pose a{100 * u(rng), 100 * u(rng), 6 * u(rng)}, b{100 * u(rng), 100 * u(rng), 6 * u(rng)};
    const double d = std::hypot(a.x - b.x, a.y - b.y);
    const auto c = hermite_least_energy(pose_hermite(a, b, d, d));
    const double required = 2 * u(rng);
    const ClearanceCertificate all = certify_clearance(c, zones, required);
    const ClearanceCertificate indexed = certify_clearance_indexed(c, index, required);
    EXPECT_EQ(indexed.certified, all.certified) << k;
    EXPECT_EQ(clearance_holds(c, index, required), all.certified) << k;
    // Both enclose the same minimum.
    EXPECT_LE(indexed.lower, all.upper) << k;
    EXPECT_LE(all.lower, indexed.upper) << k;
    EXPECT_EQ(indexed.nearest_zone, all.nearest_zone) << k;
  }
}

TEST(FleetSeparation, BroadPhaseDecidesAsAllPairsDo) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<PHQuintic<double>> paths;
  for (int k = 0; k < 12; ++k) {
    const Pose a{60 * u(rng), 60 * u(rng), 6 * u(rng)}, b{60 * u(rng), 60 * u(rng), 6 * u(rng)};
    const double d = std::hypot(a.x - b.x, a.y - b.y);
    paths.push_back(hermite_least_energy(pose_hermite(a, b, d, d)));
  }
  const double required = 3;
  std::vector<std::span<const PHQuintic<double>>> spans;
  for (const auto& p : paths) spans.emplace_back(&p, 1);
  const FleetSeparation fleet = check_separation(spans, required);
  double least_upper = INFINITY, least_lower = INFINITY;
  std::vector<std::pair<int, int>> failing;
  for (int i = 0; i < 12; ++i)
    for (int j = i + 1; j < 12; ++j) {
      const SeparationCertificate s = certify_separation(paths[i], paths[j], required);
      if (!s.certified) failing.emplace_back(i, j);
      least_upper = std::min(least_upper, s.upper);
      least_lower = std::min(least_lower, s.lower);
    }
  EXPECT_EQ(fleet.failing, failing);
  ASSERT_TRUE(fleet.tightest);
  EXPECT_LE(fleet.tightest->lower, least_upper);
  EXPECT_GE(fleet.tightest->upper, least_lower);
  EXPECT_LT(fleet.exact_pairs, 66);  // the broad phase spared some pairs
}

// A formation: copies of one path in lanes, alternately translated and mirrored about the
// lane's axis (mirrored copies are not translations, so their pairs are searched).
std::vector<PHQuintic<double>> formation(int n, double lane) {
  const auto bend = hermite_least_energy(pose_hermite({0, 0, 1.5707963267948966}, {30, 40, 1.0471975511965976}, 50, 50));
  std::vector<PHQuintic<double>> out;
  for (int i = 0; i < n; ++i) {
    auto w = bend.preimage();
    // Mirroring x -> -x maps r' = w^2 to -conj(w^2) = (i conj w)^2.
    if (i % 2) for (auto& z : w) z = {z.im, z.re};
    out.emplace_back(Complex<double>{lane * i + (i % 2 ? 30 : 0), 0.0}, w[0], w[1], w[2]);
  }
  return out;
}

TEST(FleetSeparation, WideMarginsAreDecidedNotEnclosed) {
  const std::vector<PHQuintic<double>> paths = formation(6, 40);
  std::vector<std::span<const PHQuintic<double>>> spans;
  for (const auto& p : paths) spans.emplace_back(&p, 1);
  // Far above the requirement: every pair is proven, the enclosure is only the proof's.
  const FleetSeparation loose = check_separation(spans, 1.0);
  EXPECT_TRUE(loose.failing.empty());
  ASSERT_TRUE(loose.tightest);
  EXPECT_TRUE(loose.tightest->certified);
  EXPECT_GE(loose.tightest->lower, 1.0);
  // Near it (the minimum within twice the requirement): enclosed to 1e-9, and the same
  // minimum as each pair's own enclosure.
  const SeparationCertificate exact = certify_separation(paths[loose.tightest_pair.first], paths[loose.tightest_pair.second], 1.0);
  double least = INFINITY;
  for (std::size_t i = 0; i < paths.size(); ++i)
    for (std::size_t j = i + 1; j < paths.size(); ++j) least = std::min(least, certify_separation(paths[i], paths[j], 1.0).upper);
  EXPECT_LE(loose.tightest->lower, least);
  EXPECT_GE(loose.tightest->upper, exact.lower);
  const double required = 0.75 * least;
  const FleetSeparation tight = check_separation(spans, required);
  ASSERT_TRUE(tight.tightest);
  EXPECT_TRUE(tight.tightest->certified);
  EXPECT_LE(tight.tightest->upper - tight.tightest->lower, 1e-9 + 4 * std::numeric_limits<double>::epsilon() * least);
  EXPECT_LE(tight.tightest->lower, least);
  EXPECT_GE(tight.tightest->upper + 1e-9, least);
}

}  // namespace
}  // namespace phplan
