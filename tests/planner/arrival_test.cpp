// Arrival schedules (scenario.md "arrival", report.md): per-UAV speeds and arrival offsets,
// planned in the fleet's arrival time T, each UAV's length v (T + o), separation at equal time.
#include "arrival_schedule.h"
#include "plan.h"
#include "plan_output.h"
#include "ph_chain.h"
#include "trajectory.h"
#include "verify.h"

#include <gtest/gtest.h>

#include <sstream>

using namespace phplan;

namespace {

const std::string kData = PHPLAN_TEST_DATA;

// The last line of a CSV's text, split at commas.
std::vector<std::string> last_row(const std::string& csv) {
  std::string line, last;
  std::istringstream in(csv);
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::vector<std::string> cells;
  std::istringstream row(last);
  for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
  return cells;
}

// One gentle UAV, no zones: plans in well under a second.
nlohmann::json gentle() {
  return nlohmann::json::parse(R"({
    "name": "gentle", "defaults": {"min_turn_radius": 3.0, "safety_margin": 0.5},
    "uavs": [{"id": "A", "start": {"x": 0, "y": 0, "heading_deg": 90}, "goal": {"x": 20, "y": 15, "heading_deg": 0}}]})");
}

// The InputError message `run` throws ("no error" when it throws none).
template <class Run>
std::string error_of(Run run) {
  try {
    run();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(ArrivalSchedule, UnitSpeedsWithoutOffsetsIsTheLengthItself) {
  const ArrivalSchedule unit{{1, 1}, {0, 0}};
  EXPECT_TRUE(unit.unit_equivalent());
  EXPECT_EQ(unit.length(1, 41.07), 41.07);
  EXPECT_EQ(unit.least_arrival(0, 41.07), 41.07);
  const ArrivalSchedule merge{{1, 2}, {0, 3}};
  EXPECT_FALSE(merge.equal_lengths());
  EXPECT_EQ(merge.length(1, 10), 26);
  EXPECT_EQ(merge.least_arrival(1, 26), 10);
  EXPECT_EQ(merge.latest_offset(), 3);
}

// 8 UAVs at three speeds (1, 1.5, 2) arriving 2 s apart at goals along a line: plans, each length
// is v (T + o) (checked in exact rationals), separation is certified at equal time, and every
// trajectory steps at its own speed to its scheduled arrival.
TEST(ArrivalSchedule, MergeSequenceOfEightAtThreeSpeedsPlansAndVerifies) {
  const Scenario s = load_scenario(kData + "/merge-8.json");
  ASSERT_TRUE(s.has_arrival_schedule());
  const PlanReport r = plan_scenario(s, {PlanMode::optimal, {}});
  ASSERT_EQ(r.status, "solved") << r.reason.value_or("");
  ASSERT_TRUE(r.arrival_time);
  EXPECT_FALSE(r.common_length);  // the lengths differ
  const double T = *r.arrival_time;
  for (std::size_t i = 0; i < s.uavs.size(); ++i) {
    const UavReport& u = r.uavs[i];
    EXPECT_EQ(u.speed, s.uavs[i].speed);
    EXPECT_EQ(u.arrival_time, T + s.uavs[i].arrival_offset);
    const Rational target = Rational(s.uavs[i].speed) * Rational(*u.arrival_time);
    const Rational deviation = abs(chain_length(u.segments) - target);
    EXPECT_LE(deviation, Rational(1e-12) * target) << u.id;
  }
  ASSERT_TRUE(r.separation);
  EXPECT_TRUE(r.separation->certified);

  const Verification v = verify_report(s, r);
  EXPECT_TRUE(v.ok()) << (v.failures.empty() ? "" : v.failures[0]);
  EXPECT_TRUE(v.schedule_ok);
  EXPECT_EQ(v.arrival_time, T);
  ASSERT_EQ(v.separations.size(), 28u);
  for (const SeparationCertificate& c : v.separations) EXPECT_TRUE(c.certified);

  const PlanOutputs out = compose_outputs(r, "{}", 7.0, 0.25);  // --speed 7 is not the scenario's
  for (std::size_t i = 0; i < s.uavs.size(); ++i) {
    const UavReport& u = r.uavs[i];
    std::string csv;
    for (const auto& [name, text] : out.files)
      if (name == u.id + ".csv") csv = text;
    const auto last = last_row(csv);
    ASSERT_GE(last.size(), 2u);
    EXPECT_EQ(last[0], shortest_decimal(*u.arrival_time)) << u.id;
    EXPECT_EQ(std::stod(last[1]), round_to_nearest(chain_length(u.segments))) << u.id;
    const auto rows = trajectory_rows(u.segments, *u.speed, 0.25, u.arrival_time);
    EXPECT_EQ(rows[1].s, *u.speed * 0.25);
    EXPECT_EQ(csv.size(), trajectory_csv(u.segments, *u.speed, 0.25, u.arrival_time).size());
  }
}

// A schedule of one speed and no offsets is today's equal-length plan, bit for bit: the same
// paths as without the keys; the report only adds the schedule's fields.
TEST(ArrivalSchedule, OneSpeedNoOffsetsPlansExactlyAsWithoutTheKeys) {
  const Scenario plain = parse_scenario(gentle());
  nlohmann::json doc = gentle();
  doc["defaults"]["speed"] = 2.5;
  const Scenario scheduled = parse_scenario(doc);
  const PlanReport a = plan_scenario(plain, {PlanMode::optimal, {}});
  const PlanReport b = plan_scenario(scheduled, {PlanMode::optimal, {}});
  ASSERT_EQ(a.status, "solved");
  EXPECT_FALSE(a.arrival_time);
  EXPECT_FALSE(a.uavs[0].speed);
  EXPECT_EQ(to_ordered_json(a).dump().find("arrival_time"), std::string::npos);
  ASSERT_EQ(b.status, "solved");
  EXPECT_EQ(b.common_length, a.common_length);
  EXPECT_EQ(to_ordered_json(b.uavs[0])["preimage"], to_ordered_json(a.uavs[0])["preimage"]);
  EXPECT_EQ(b.arrival_time, *a.common_length / 2.5);
  EXPECT_EQ(b.uavs[0].speed, 2.5);
  EXPECT_TRUE(verify_report(scheduled, b).ok());
}

TEST(ArrivalSchedule, SpeedOptionAppliesOnlyWithoutSpeeds) {
  nlohmann::json doc = gentle();
  doc["uavs"][0]["arrival_offset"] = 4;
  Scenario offsets_only = parse_scenario(doc);
  EXPECT_TRUE(apply_speed_option(offsets_only, 3));
  EXPECT_EQ(offsets_only.uavs[0].speed, 3);
  doc["uavs"][0]["speed"] = 1.5;
  Scenario with_speed = parse_scenario(doc);
  EXPECT_FALSE(apply_speed_option(with_speed, 3));  // ignored: the scenario's speed stands
  EXPECT_EQ(with_speed.uavs[0].speed, 1.5);
}

TEST(ArrivalSchedule, PaperModeRefusesASchedulePaperCannotFlyNamingTheKey) {
  nlohmann::json doc = gentle();
  doc["uavs"].push_back(doc["uavs"][0]);
  doc["uavs"][1]["id"] = "B";
  doc["uavs"][1]["start"]["x"] = 30;
  doc["uavs"][1]["goal"]["x"] = 50;
  doc["uavs"][1]["arrival_offset"] = 2;
  const auto paper = [&] { plan_scenario(parse_scenario(doc), {PlanMode::paper, {}}); };
  EXPECT_EQ(error_of(paper).rfind("uavs[1].arrival_offset: paper mode", 0), 0u) << error_of(paper);
  doc["uavs"][1].erase("arrival_offset");
  doc["uavs"][1]["speed"] = 2;
  EXPECT_EQ(error_of(paper).rfind("uavs[1].speed: paper mode", 0), 0u) << error_of(paper);
}

TEST(ArrivalSchedule, BadValuesNameTheirJsonPath) {
  nlohmann::json doc = gentle();
  const auto error_path = [](const nlohmann::json& d) { return error_of([&] { parse_scenario(d); }); };
  doc["uavs"][0]["speed"] = 0;
  EXPECT_EQ(error_path(doc).rfind("uavs[0].speed: must be > 0", 0), 0u) << error_path(doc);
  doc["uavs"][0]["speed"] = "fast";
  EXPECT_EQ(error_path(doc).rfind("uavs[0].speed: expected a finite number", 0), 0u) << error_path(doc);
  doc = gentle();
  doc["defaults"]["speed"] = -1;
  EXPECT_EQ(error_path(doc).rfind("defaults.speed: must be > 0", 0), 0u) << error_path(doc);
  doc = gentle();
  doc["uavs"][0]["arrival_offset"] = -0.5;
  EXPECT_EQ(error_path(doc).rfind("uavs[0].arrival_offset: must be >= 0", 0), 0u) << error_path(doc);
  doc = gentle();
  doc["uavs"][0]["arival_offset"] = 1;
  EXPECT_EQ(error_path(doc).rfind("uavs[0].arival_offset: unknown key", 0), 0u) << error_path(doc);
}

TEST(ArrivalSchedule, VerifyRejectsALengthOffTheSchedule) {
  nlohmann::json doc = gentle();
  doc["uavs"][0]["speed"] = 2;
  const Scenario s = parse_scenario(doc);
  PlanReport r = plan_scenario(s, {PlanMode::optimal, {}});
  ASSERT_EQ(r.status, "solved");
  ASSERT_TRUE(verify_report(s, r).ok());
  *r.arrival_time *= 1 + 1e-9;  // the length no longer matches speed x arrival time
  r.uavs[0].arrival_time.reset();
  const Verification v = verify_report(s, r);
  EXPECT_FALSE(v.schedule_ok);
  ASSERT_FALSE(v.failures.empty());
  EXPECT_NE(v.failures[0].find("is not speed x arrival time"), std::string::npos) << v.failures[0];
  r.uavs[0].speed = 3;  // a report's speed must be the scenario's
  EXPECT_NE(verify_report(s, r).failures[0].find("speed 3 in the report, the scenario's is 2"), std::string::npos);
}
