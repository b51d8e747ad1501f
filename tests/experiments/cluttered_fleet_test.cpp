// The cluttered-fleet generator: its cases, read back from the JSON it writes, are proven
// solvable by their known solutions (phplan verify's checks, recomputed from the exact curves),
// every UAV's straight line is blocked by a zone, and the fleet's lengths need stretching.
#include "cluttered_fleet.h"
#include "plan.h"
#include "verify.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace phplan::bench {
namespace {

bool inside(const Zone& zone, Complex<double> q) {
  if (const auto* d = std::get_if<DiscZone>(&zone)) return std::hypot(q.re - d->center.re, q.im - d->center.im) < d->radius;
  const auto& v = std::get<PolygonZone>(zone).vertices;
  bool in = false;  // even-odd crossing rule
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
    if ((v[i].im > q.im) != (v[j].im > q.im) && q.re < v[j].re + (q.im - v[j].im) * (v[i].re - v[j].re) / (v[i].im - v[j].im))
      in = !in;
  return in;
}

// A point of the straight start-goal segment inside a zone: a witness that the line is blocked.
bool straight_line_blocked(const UavSpec& u, const std::vector<Zone>& zones) {
  for (int k = 1; k < 1000; ++k) {
    const double f = k / 1000.0;
    const Complex<double> q{u.start.x + f * (u.goal.x - u.start.x), u.start.y + f * (u.goal.y - u.start.y)};
    for (const auto& z : zones)
      if (inside(z, q)) return true;
  }
  return false;
}

TEST(ClutteredFleet, SampledCasesVerifyAfterAJsonRoundTrip) {
  double widest_ratio = 1;
  std::size_t most_uavs = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const ClutteredCase c = cluttered_fleet(seed);
    const Scenario scenario = parse_scenario(nlohmann::json::parse(scenario_json(c.scenario).dump()));
    const PlanReport solution = parse_report(nlohmann::json::parse(to_ordered_json(c.solution).dump()));
    const Verification v = verify_report(scenario, solution);
    EXPECT_TRUE(v.ok()) << (v.failures.empty() ? "" : v.failures.front());
    ASSERT_EQ(scenario.uavs.size(), solution.uavs.size());
    most_uavs = std::max(most_uavs, scenario.uavs.size());
    for (std::size_t i = 0; i < scenario.uavs.size(); ++i) {
      const auto& segments = solution.uavs[i].segments;
      EXPECT_GE(segments.size(), 2u);
      EXPECT_LE(segments.size(), 4u);
      // Exact lengths at the common length to the planner's tolerance.
      const double length = round_to_nearest(chain_length(segments));
      EXPECT_LE(std::abs(length - c.common_length), 1e-12 * c.common_length);
      EXPECT_TRUE(straight_line_blocked(scenario.uavs[i], scenario.zones)) << scenario.uavs[i].id;
    }
    const auto [shortest, longest] = std::minmax_element(c.natural_lengths.begin(), c.natural_lengths.end());
    EXPECT_EQ(*longest, c.common_length);
    EXPECT_LE(*longest / *shortest, 1.5);
    widest_ratio = std::max(widest_ratio, *longest / *shortest);
  }
  EXPECT_GT(widest_ratio, 1.2);  // some fleet needs real stretching
  EXPECT_GT(most_uavs, 3u);
}

TEST(ClutteredFleet, SameSeedSameCase) {
  EXPECT_EQ(scenario_json(cluttered_fleet(5).scenario).dump(), scenario_json(cluttered_fleet(5).scenario).dump());
  EXPECT_NE(scenario_json(cluttered_fleet(5).scenario).dump(), scenario_json(cluttered_fleet(6).scenario).dump());
}


// UAVs whose gaps are as narrow as the margin allows (d_s + 0.05..0.2 either side of the known
// path) and whose routes start against their headings: each planned alone is certified and
// verified, no longer than 1.02 times its known chain (which a shorter route may beat).
TEST(ClutteredFleet, LoneUavsThreadTheirGapsNearTheKnownChainsLength) {
  for (const auto& [seed, uav] : {std::pair{12u, 1u}, {9u, 1u}, {8u, 1u}}) {
    SCOPED_TRACE("seed " + std::to_string(seed) + ", uav " + std::to_string(uav));
    const ClutteredCase c = cluttered_fleet(seed);
    Scenario alone = c.scenario;
    alone.uavs = {c.scenario.uavs[uav]};
    const PlanReport plan = plan_scenario(alone, {});
    ASSERT_EQ(plan.status, "solved") << plan.reason.value_or("");
    const Verification v = verify_report(alone, plan);
    EXPECT_TRUE(v.ok()) << (v.failures.empty() ? "" : v.failures.front());
    EXPECT_LE(*plan.common_length, 1.02 * c.common_length);
  }
}

}  // namespace
}  // namespace phplan::bench
