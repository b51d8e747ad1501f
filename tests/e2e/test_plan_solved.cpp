// `phplan plan` on the sample scenario and on the embedded default: exit code, a certified and
// verified plan, the files written (scenario.json byte-identical to the input), paper-mode
// stages, determinism, --quiet, exit 3 and the d_s <= rho warning.
#include "e2e_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <sstream>

namespace phplan::e2e {
namespace {

const fs::path kSample = data_dir() / "two-uav-sample.json";

// Plans into dir/out and checks a solved, certified, verified plan with exactly the spec's files.
void expect_solved_run(const std::vector<std::string>& args, const fs::path& dir,
                       const std::string& input_text) {
  const RunResult r = run_phplan(args, dir);
  ASSERT_EQ(r.code, 0) << r.describe();
  EXPECT_FALSE(r.err.empty()) << "no progress lines on stderr without --quiet" << r.describe();
  const fs::path out = dir / "out";
  const std::string written = read_file(out / "scenario.json");
  if (!input_text.empty()) {
    EXPECT_EQ(written, input_text) << "scenario.json is not the input file byte for byte";
  }
  const ScenarioSpec sc = parse_scenario(json::parse(written));
  std::vector<std::string> expected = {"report.json", "scenario.json"};
  for (const auto& u : sc.uavs) expected.push_back(u.id + ".csv");
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(list_dir(out), expected) << "files written with --no-figures";
  expect_solved_plan(out, sc, r.command);
}

void expect_paper_stages(const fs::path& out) {
  const json rep = json::parse(read_file(out / "report.json"));
  const json sc = json::parse(read_file(out / "scenario.json"));
  ASSERT_TRUE(rep.contains("stages")) << "paper mode report without stages";
  const std::vector<std::string> names = {"initial", "curvature", "safety", "equal_length"};
  ASSERT_EQ(rep["stages"].size(), names.size()) << rep["stages"].dump().substr(0, 400);
  for (std::size_t k = 0; k < names.size(); ++k) {
    const json& st = rep["stages"][k];
    EXPECT_EQ(st.value("name", ""), names[k]);
    ASSERT_EQ(st.at("uavs").size(), sc["uavs"].size()) << "stage " << names[k];
    for (std::size_t i = 0; i < sc["uavs"].size(); ++i)
      EXPECT_EQ(st["uavs"][i].value("id", ""), sc["uavs"][i]["id"].get<std::string>()) << "stage " << names[k];
  }
}

TEST(PlanSample, OptimalSolvedCertifiedVerified) {
  const fs::path dir = fresh_work_dir();
  expect_solved_run({"plan", kSample.string(), "--mode", "optimal", "--output", "out", "--no-figures"}, dir,
                    read_file(kSample));
}

TEST(PlanSample, PaperSolvedCertifiedVerifiedWithStages) {
  const fs::path dir = fresh_work_dir();
  expect_solved_run({"plan", kSample.string(), "--mode", "paper", "--output", "out", "--no-figures"}, dir,
                    read_file(kSample));
  expect_paper_stages(dir / "out");
}

TEST(PlanDefault, OptimalSolvedCertifiedVerified) {
  const fs::path dir = fresh_work_dir();
  // No --mode: optimal is the default.
  expect_solved_run({"plan", "--output", "out", "--no-figures"}, dir, "");
}

TEST(PlanDefault, PaperSolvedCertifiedVerifiedWithStages) {
  const fs::path dir = fresh_work_dir();
  expect_solved_run({"plan", "--mode", "paper", "--output", "out", "--no-figures"}, dir, "");
  expect_paper_stages(dir / "out");
}

TEST(PlanDefault, WritesToDotOutByDefault) {
  const fs::path dir = fresh_work_dir();
  const RunResult r = run_phplan({"plan", "--quiet"}, dir);
  ASSERT_EQ(r.code, 0) << r.describe();
  EXPECT_TRUE(fs::exists(dir / "out" / "report.json"));
  EXPECT_TRUE(fs::exists(dir / "out" / "scenario.json"));
  for (const char* figure : {"plan.png", "profiles.png"})  // figures unless --no-figures
    EXPECT_EQ(read_file(dir / "out" / figure).substr(0, 8), "\x89PNG\r\n\x1a\n") << figure;
  EXPECT_TRUE(r.err.empty()) << "--quiet still prints" << r.describe();
}

// Two runs of the same command (into two directories) write the same bytes.
void expect_deterministic(const std::vector<std::string>& args) {
  const fs::path dir = fresh_work_dir();
  std::vector<std::string> a = args, b = args;
  a.insert(a.end(), {"--output", "one", "--quiet"});
  b.insert(b.end(), {"--output", "two", "--quiet"});
  const RunResult ra = run_phplan(a, dir), rb = run_phplan(b, dir);
  ASSERT_EQ(ra.code, rb.code) << ra.describe() << rb.describe();
  EXPECT_TRUE(ra.err.empty()) << "--quiet still prints" << ra.describe();
  ASSERT_EQ(list_dir(dir / "one"), list_dir(dir / "two"));
  for (const auto& name : list_dir(dir / "one"))
    EXPECT_EQ(read_file(dir / "one" / name), read_file(dir / "two" / name)) << name << " differs between runs";
}

TEST(PlanDeterminism, SampleOptimalByteIdentical) {
  expect_deterministic({"plan", kSample.string(), "--mode", "optimal", "--no-figures"});
}

TEST(PlanDeterminism, DefaultPaperByteIdentical) {
  expect_deterministic({"plan", "--mode", "paper", "--no-figures", "--speed", "1.5", "--dt", "0.2"});
}

TEST(PlanOutput, UnwritableDirectoryExits3) {
  const fs::path dir = fresh_work_dir();
  write_file(dir / "blocker", "a file, not a directory\n");
  const RunResult r = run_phplan({"plan", kSample.string(), "--output", "blocker/out", "--quiet"}, dir);
  EXPECT_EQ(r.code, 3) << r.describe();
  EXPECT_FALSE(r.err.empty()) << "no message for an unwritable output" << r.describe();
}

// scenario.md: d_s <= rho is accepted with a warning on stderr naming the UAV.
TEST(PlanWarnings, SafetyMarginNotAboveTurnRadiusWarnsNamingTheUav) {
  const fs::path dir = fresh_work_dir();
  const std::string text = R"({
  "name": "low-margin",
  "uavs": [ { "id": "Lowmargin7", "min_turn_radius": 3, "safety_margin": 1,
              "start": { "x": 0, "y": 0, "heading_deg": 0 },
              "goal":  { "x": 30, "y": 5, "heading_deg": 0 } } ],
  "zones": [ { "id": "D", "circle": { "center": [15, 12], "radius": 2 } } ]
}
)";
  write_file(dir / "s.json", text);
  const RunResult r = run_phplan({"plan", "s.json", "--output", "out", "--no-figures"}, dir);
  ASSERT_EQ(r.code, 0) << r.describe();
  bool warned = false;
  std::istringstream lines(r.err);
  for (std::string l; std::getline(lines, l);) {
    std::string lower = l;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower.find("warn") != std::string::npos && l.find("Lowmargin7") != std::string::npos) warned = true;
  }
  EXPECT_TRUE(warned) << "no warning line naming the UAV" << r.describe();
  expect_solved_plan(dir / "out", parse_scenario(json::parse(text)), r.command);
}

}  // namespace
}  // namespace phplan::e2e
