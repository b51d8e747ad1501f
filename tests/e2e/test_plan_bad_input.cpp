// Bad input (exit 2): an error on stderr naming the offending JSON path (or option), and nothing
// written: no report, no CSV, no output directory.
#include "e2e_util.h"

#include <gtest/gtest.h>

#include <functional>
#include <regex>

namespace phplan::e2e {
namespace {

using ojson = nlohmann::ordered_json;

struct BadCase {
  std::string name;
  std::function<std::string()> input;  // scenario file text
  std::vector<std::string> options;    // extra command-line options
  std::string pattern;                 // ECMAScript regex stderr must contain
  bool default_output = false;         // no --output: ./out must not appear either
};

std::string sample_text() { return read_file(data_dir() / "two-uav-sample.json"); }

// The sample with one change applied to its JSON tree.
std::function<std::string()> edit(std::function<void(ojson&)> f) {
  return [f] {
    ojson j = ojson::parse(sample_text());
    f(j);
    return j.dump(2);
  };
}

// The sample text with the first occurrence of `from` replaced (for what a JSON tree cannot hold).
std::function<std::string()> replace_text(std::string from, std::string to) {
  return [from, to] {
    std::string s = sample_text();
    const auto at = s.find(from);
    if (at == std::string::npos) throw std::logic_error("replace_text: '" + from + "' not in the sample");
    return s.replace(at, from.size(), to);
  };
}

const std::function<std::string()> kSample = sample_text;

std::vector<BadCase> cases() {
  return {
      {"malformed_json", [] { return sample_text().substr(0, 200); }, {}, "."},
      {"comment", [] { return "// a comment\n" + sample_text(); }, {}, "."},
      {"nan_literal", replace_text("\"heading_deg\": 90.0", "\"heading_deg\": NaN"), {}, "."},
      {"unknown_key", edit([](ojson& j) { j["uavs"][0]["start"]["headng_deg"] = 5; }), {},
       R"(uavs\[0\]\.start\.headng_deg)"},
      {"unknown_top_level_key", edit([](ojson& j) { j["separaton"] = 1; }), {}, "separaton"},
      {"missing_key", edit([](ojson& j) { j["uavs"][1]["goal"].erase("y"); }), {},
       R"(uavs\[1\]\.goal(\.y\b|.*\by\b))"},
      {"missing_name", edit([](ojson& j) { j.erase("name"); }), {}, R"(\bname\b)"},
      {"duplicate_key", replace_text("\"name\": \"two-uav-sample\",", "\"name\": \"a\", \"name\": \"b\","), {},
       R"(\bname\b)"},
      {"overflowing_number", replace_text("\"x\": 30.0", "\"x\": 1e400"), {}, R"(uavs\[0\]\.goal\.x)"},
      {"nan_string", edit([](ojson& j) { j["uavs"][0]["start"]["heading_deg"] = "NaN"; }), {},
       R"(uavs\[0\]\.start\.heading_deg)"},
      {"infinity_string", edit([](ojson& j) { j["uavs"][1]["start"]["x"] = "Infinity"; }), {},
       R"(uavs\[1\]\.start\.x)"},
      {"number_as_string", edit([](ojson& j) { j["uavs"][0]["start"]["x"] = "0"; }), {}, R"(uavs\[0\]\.start\.x)"},
      {"rho_zero_default", edit([](ojson& j) { j["defaults"]["min_turn_radius"] = 0; }), {},
       R"(defaults\.min_turn_radius|uavs\[0\]\.min_turn_radius)"},
      {"rho_negative", edit([](ojson& j) { j["uavs"][1]["min_turn_radius"] = -1; }), {},
       R"(uavs\[1\]\.min_turn_radius)"},
      {"safety_margin_negative", edit([](ojson& j) { j["uavs"][1]["safety_margin"] = -0.5; }), {},
       R"(uavs\[1\]\.safety_margin)"},
      {"separation_negative", edit([](ojson& j) { j["separation"] = -1; }), {}, R"(\bseparation\b)"},
      {"polygon_two_vertices", edit([](ojson& j) { j["zones"][0]["polygon"] = ojson::parse("[[10,6],[16,6]]"); }),
       {}, R"(zones\[0\]\.polygon)"},
      {"polygon_self_intersecting",
       edit([](ojson& j) { j["zones"][0]["polygon"] = ojson::parse("[[10,6],[16,13],[16,6],[10,13]]"); }), {},
       R"(zones\[0\]\.polygon)"},
      {"circle_radius_zero", edit([](ojson& j) { j["zones"][1]["circle"]["radius"] = 0; }), {},
       R"(zones\[1\]\.circle\.radius)"},
      {"duplicate_uav_ids", edit([](ojson& j) { j["uavs"][1]["id"] = "UAV1"; }), {}, R"(uavs\[1\]\.id)"},
      {"duplicate_zone_ids", edit([](ojson& j) { j["zones"][1]["id"] = "Z1"; }), {}, R"(zones\[1\]\.id)"},
      {"empty_fleet", edit([](ojson& j) { j["uavs"] = ojson::array(); }), {}, R"(\buavs\b)"},
      {"start_inside_zone", edit([](ojson& j) { j["uavs"][0]["start"] = {{"x", 12}, {"y", 8}, {"heading_deg", 90}}; }),
       {}, R"(uavs\[0\]\.start)"},
      {"goal_inside_disc", edit([](ojson& j) { j["uavs"][1]["goal"] = {{"x", 22}, {"y", 8}, {"heading_deg", 0}}; }),
       {}, R"(uavs\[1\]\.goal)"},
      // 1.5 from Z1 with d_s = 3.01: the start itself breaks the margin.
      {"start_within_safety_margin",
       edit([](ojson& j) { j["uavs"][0]["start"] = {{"x", 8.5}, {"y", 8}, {"heading_deg", 90}}; }), {},
       R"(uavs\[0\]\.start)"},
      {"uav_id_path_traversal", edit([](ojson& j) { j["uavs"][0]["id"] = "../x"; }), {}, R"(uavs\[0\]\.id)"},
      {"uav_id_dotdot", edit([](ojson& j) { j["uavs"][1]["id"] = ".."; }), {}, R"(uavs\[1\]\.id)"},
      {"name_with_slash", edit([](ojson& j) { j["name"] = "a/b"; }), {}, R"(\bname\b)"},
      {"dt_zero", kSample, {"--dt", "0"}, "--dt"},
      {"dt_negative", kSample, {"--dt=-1"}, "--dt"},
      {"dt_nan", kSample, {"--dt", "nan"}, "--dt"},
      {"dt_zero_default_output", kSample, {"--dt", "0"}, "--dt", true},
      {"speed_zero", kSample, {"--speed", "0"}, "--speed"},
      {"mode_unknown", kSample, {"--mode", "fastest"}, "--mode"},
  };
}

class PlanBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(PlanBadInput, Exit2NamesThePathWritesNothing) {
  const BadCase& c = GetParam();
  const fs::path dir = fresh_work_dir();
  write_file(dir / "input.json", c.input());
  std::vector<std::string> args = {"plan", "input.json"};
  if (!c.default_output) args.insert(args.end(), {"--output", "out/nested"});
  args.insert(args.end(), c.options.begin(), c.options.end());
  const RunResult r = run_phplan(args, dir);
  EXPECT_EQ(r.code, 2) << r.describe();
  EXPECT_TRUE(std::regex_search(r.err, std::regex(c.pattern)))
      << "stderr does not name the offending path (/" << c.pattern << "/)" << r.describe();
  EXPECT_EQ(list_dir(dir), std::vector<std::string>{"input.json"}) << "something was written" << r.describe();
}

TEST(PlanBadInputFile, MissingScenarioFile) {
  const fs::path dir = fresh_work_dir();
  const RunResult r = run_phplan({"plan", "no-such-scenario.json", "--output", "out"}, dir);
  EXPECT_EQ(r.code, 2) << r.describe();
  EXPECT_NE(r.err.find("no-such-scenario.json"), std::string::npos) << r.describe();
  EXPECT_TRUE(list_dir(dir).empty()) << "something was written" << r.describe();
}

INSTANTIATE_TEST_SUITE_P(Cases, PlanBadInput, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<BadCase>& i) { return i.param.name; });

}  // namespace
}  // namespace phplan::e2e
