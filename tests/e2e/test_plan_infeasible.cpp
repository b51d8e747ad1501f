// Provably infeasible scenarios (exit 1): report.json is written with status "infeasible" and a
// reason naming the UAV and the constraint; scenario.json is still the input byte for byte.
#include "e2e_util.h"

#include <gtest/gtest.h>

#include <regex>

namespace phplan::e2e {
namespace {

// A closed square frame of four overlapping rectangles: inner box [x0, x1] x [y0, y1], thickness 2.
std::string frame_zones(const std::string& prefix, double x0, double y0, double x1, double y1) {
  auto rect = [](const std::string& id, double a, double b, double c, double d) {
    return "    { \"id\": \"" + id + "\", \"polygon\": [[" + num(a) + ", " + num(b) + "], [" + num(c) + ", " +
           num(b) + "], [" + num(c) + ", " + num(d) + "], [" + num(a) + ", " + num(d) + "]] }";
  };
  const double t = 2;
  return rect(prefix + "S", x0 - t, y0 - t, x1 + t, y0) + ",\n" + rect(prefix + "N", x0 - t, y1, x1 + t, y1 + t) +
         ",\n" + rect(prefix + "W", x0 - t, y0 - t, x0, y1 + t) + ",\n" + rect(prefix + "E", x1, y0 - t, x1 + t, y1 + t);
}

void expect_infeasible(const std::string& text, const std::string& uav, const std::string& constraint_pattern) {
  const fs::path dir = fresh_work_dir();
  write_file(dir / "s.json", text);
  const RunResult r = run_phplan({"plan", "s.json", "--output", "out", "--no-figures"}, dir);
  ASSERT_EQ(r.code, 1) << r.describe();
  ASSERT_TRUE(fs::exists(dir / "out" / "report.json")) << r.describe();
  EXPECT_EQ(read_file(dir / "out" / "scenario.json"), text) << "scenario.json is not the input byte for byte";
  const json rep = json::parse(read_file(dir / "out" / "report.json"));
  EXPECT_EQ(rep.value("status", ""), "infeasible");
  ASSERT_TRUE(rep.contains("reason") && rep["reason"].is_string()) << "no reason in the report";
  const std::string reason = rep["reason"].get<std::string>();
  EXPECT_NE(reason.find(uav), std::string::npos) << "reason does not name " << uav << ": " << reason;
  EXPECT_TRUE(std::regex_search(reason, std::regex(constraint_pattern, std::regex::icase)))
      << "reason does not name the constraint (/" << constraint_pattern << "/): " << reason;
}

// Turning from heading 0 to 180 with |kappa| <= 1/1000 needs a sideways excursion of at least
// rho = 1000; the frame leaves 38 (the y extent 40 less twice d_s). Infeasible for any chain.
TEST(PlanInfeasible, HairpinWithHugeTurnRadiusInsideABox) {
  const std::string text = "{\n  \"name\": \"boxed-hairpin\",\n  \"uavs\": [\n"
                           "    { \"id\": \"Hairpin\", \"min_turn_radius\": 1000, \"safety_margin\": 1,\n"
                           "      \"start\": { \"x\": 0, \"y\": 0, \"heading_deg\": 0 },\n"
                           "      \"goal\": { \"x\": 10, \"y\": 0, \"heading_deg\": 180 } }\n  ],\n"
                           "  \"zones\": [\n" +
                           frame_zones("B", -20, -20, 30, 20) + "\n  ]\n}\n";
  expect_infeasible(text, "Hairpin", "curvature|turn|radius|clearance|zone|safety|margin");
}

// The goal of one UAV is walled in (8 units inside a closed frame, d_s = 1); the other UAV is
// free. The reason must name the walled-in UAV.
TEST(PlanInfeasible, GoalWalledOffCompletely) {
  const std::string text = "{\n  \"name\": \"walled-goal\",\n"
                           "  \"defaults\": { \"min_turn_radius\": 3, \"safety_margin\": 1 },\n  \"uavs\": [\n"
                           "    { \"id\": \"Free\",\n"
                           "      \"start\": { \"x\": 0, \"y\": 40, \"heading_deg\": 0 },\n"
                           "      \"goal\": { \"x\": 40, \"y\": 40, \"heading_deg\": 0 } },\n"
                           "    { \"id\": \"Trapped\",\n"
                           "      \"start\": { \"x\": 0, \"y\": 0, \"heading_deg\": 0 },\n"
                           "      \"goal\": { \"x\": 30, \"y\": 0, \"heading_deg\": 0 } }\n  ],\n"
                           "  \"zones\": [\n" +
                           frame_zones("W", 22, -8, 38, 8) + "\n  ]\n}\n";
  expect_infeasible(text, "Trapped", "clearance|zone|safety|margin");
}

}  // namespace
}  // namespace phplan::e2e
