// Helpers for the end-to-end tests of `phplan plan`: running the binary, reading the files it
// writes, and checking them against the specification (../shared/spec) with the independent
// MPFR oracle (tests/oracle/mp_oracle.h). Nothing here uses the planner's code.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "mp_oracle.h"

namespace phplan::e2e {

namespace fs = std::filesystem;
using nlohmann::json;

// ---- running the binary -------------------------------------------------------------------
struct RunResult {
  std::string command;  // shell-like rendering, for failure messages
  int code = -1;        // exit code; 128 + signal when killed
  std::string out, err;
  // "command / exit code / stderr" for failure messages.
  std::string describe() const;
};
// Runs the phplan binary with `args` in the working directory `cwd`.
RunResult run_phplan(const std::vector<std::string>& args, const fs::path& cwd);

// A fresh, empty directory under the build tree named after the running test.
fs::path fresh_work_dir();
fs::path data_dir();
std::string read_file(const fs::path& p);
void write_file(const fs::path& p, const std::string& text);
// Sorted names of the entries of a directory.
std::vector<std::string> list_dir(const fs::path& dir);

// Shortest decimal that reads back to the same binary64 (what the report uses, too).
std::string num(double v);
// A report number: JSON number or one of the strings "Infinity", "-Infinity", "NaN".
double report_number(const json& j);

// ---- the scenario as the specification defines it -----------------------------------------
struct UavSpec {
  std::string id;
  double sx = 0, sy = 0, sh = 0;  // start x, y, heading (deg)
  double gx = 0, gy = 0, gh = 0;  // goal
  double rho = 0, ds = 0;         // min turn radius, safety margin
};
struct ScenarioSpec {
  std::string name;
  std::vector<UavSpec> uavs;
  std::vector<Zone> zones;
  std::vector<std::string> zone_ids;
  double separation = 0;
};
// Reads a valid scenario (per scenario.md; defaults applied).
ScenarioSpec parse_scenario(const json& j);

// ---- a reported path, rebuilt exactly from `start` + `preimage` (or `segments`) ------------
struct PathModel {
  std::vector<oracle::OracleCurve> segments;
  std::vector<oracle::Mp> cumulative;  // arc length before each segment
  oracle::Mp length;                   // exact total length
  // The segment holding arc length s and the parameter there.
  std::pair<std::size_t, oracle::Mp> locate(const oracle::Mp& s) const;
  // Binary64 point at arc length s (for dense sampling only).
  std::complex<double> point_d(double s) const;
  double scale() const;  // max(1, largest control-point coordinate)
};
PathModel path_from_report(const json& uav);

// Degrees, reduced to (-180, 180].
double angle_diff_deg(double a, double b);
// Heading of r' in degrees (MPFR evaluation, rounded).
double heading_deg(const oracle::OracleCurve& c, const oracle::Mp& t);

// ---- checks (gtest non-fatal failures, each message prefixed by `context`) ---------------
// A solved plan in `dir`: report status and certificates, exact lengths vs common_length,
// end poses, independent oracle bounds (curvature, clearance, sampled separation), and
// `phplan verify dir/scenario.json dir/report.json` exit 0.
void expect_solved_plan(const fs::path& dir, const ScenarioSpec& sc, const std::string& context);
// Every <id>.csv in `dir` against the exact curves of dir/report.json (report.md "Trajectories").
void expect_trajectories(const fs::path& dir, const ScenarioSpec& sc, double speed, double dt,
                         const std::string& context);

// ---- deterministic randomness (platform-independent, unlike std distributions) -----------
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next();
  double uniform(double a, double b);  // [a, b)
  int integer(int lo, int hi);         // [lo, hi]
 private:
  std::uint64_t s_;
};

}  // namespace phplan::e2e
