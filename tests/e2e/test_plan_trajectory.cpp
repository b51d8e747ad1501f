// Trajectory CSVs (report.md "Trajectories") against the exact curves the report names, rebuilt
// in MPFR from `start` + `preimage`: times, arc lengths, positions, headings, curvatures, and
// the start and goal poses.
#include "e2e_util.h"

#include <gtest/gtest.h>

namespace phplan::e2e {
namespace {

void plan_and_check_trajectories(std::vector<std::string> args, double speed, double dt) {
  const fs::path dir = fresh_work_dir();
  args.insert(args.end(), {"--output", "out", "--quiet", "--no-figures"});
  const RunResult r = run_phplan(args, dir);
  ASSERT_EQ(r.code, 0) << r.describe();
  const ScenarioSpec sc = parse_scenario(json::parse(read_file(dir / "out" / "scenario.json")));
  expect_trajectories(dir / "out", sc, speed, dt, r.command);
}

const std::string kSample = (data_dir() / "two-uav-sample.json").string();

TEST(PlanTrajectory, SampleOptimalDefaultSpeedAndStep) {
  plan_and_check_trajectories({"plan", kSample}, 1.0, 0.1);
}

TEST(PlanTrajectory, SampleOptimalFastCoarse) {
  plan_and_check_trajectories({"plan", kSample, "--speed", "2.5", "--dt", "0.37"}, 2.5, 0.37);
}

// One UAV (no separation to meet), so the paper pipeline's own paths are exercised.
TEST(PlanTrajectory, OneUavPaperSlowFine) {
  plan_and_check_trajectories({"plan", (data_dir() / "one-uav.json").string(), "--mode", "paper", "--speed", "0.8",
                               "--dt", "0.05"},
                              0.8, 0.05);
}

TEST(PlanTrajectory, DefaultScenarioOptimalOddStep) {
  plan_and_check_trajectories({"plan", "--speed", "3", "--dt", "0.7"}, 3.0, 0.7);
}

}  // namespace
}  // namespace phplan::e2e
