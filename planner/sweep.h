// `phplan sweep`: plan every scenario of a folder on a pool of threads, each into its own
// output directory, and summarise the outcomes in one CSV (docs/formats.md, "summary.csv").
//
// OUT/<stem>/ holds exactly what `phplan plan SCENARIO --output OUT/<stem> --timing` writes
// (report.json last, so a directory with a report is complete). A scenario counts as done, and
// is skipped when the sweep is run again, when OUT/<stem>/report.json parses, its mode is the
// one asked for and OUT/<stem>/scenario.json has the scenario file's bytes (an edited scenario
// is planned again). Bad input and errors are retried on every run: they fail before planning,
// in milliseconds, and a fixed file is picked up without deleting a marker.
//
// `merge_sweep` builds the same summary from directories written by `phplan plan` runs (GNU
// parallel, a Slurm array job).
#pragma once

#include "plan.h"
#include "plan_output.h"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace phplan {

// missing: merge only, a valid scenario with no plan in OUT yet.
enum class SweepStatus { solved, infeasible, bad_input, error, missing };
const char* to_string(SweepStatus status);  // "solved", "infeasible", "bad_input", "error", "missing"

struct SweepRow {
  std::string scenario;  // the scenario file's stem, which names its output directory
  SweepStatus status = SweepStatus::error;
  std::optional<double> common_length;           // solved plans of equal lengths
  std::optional<double> arrival_time;            // solved plans under an arrival schedule: T
  std::optional<double> max_length_over_dubins;  // solved plans: the largest L / L_Dubins of a UAV
  std::optional<double> seconds;                 // planning wall time, when timing.json has it
  long certificate_nodes = 0;  // nodes of the report's certificates: every UAV's curvature and
                               // clearance, and the fleet's separation
  std::string message;         // bad_input, error: the message; infeasible: the report's reason
  bool resumed = false;        // taken from outputs already there, not planned by this run
};

struct SweepCounts {
  int total = 0, done = 0;
  int solved = 0, infeasible = 0, bad_input = 0, error = 0, missing = 0;
  int resumed = 0;
  void add(const SweepRow& row);
};

struct SweepSummary {
  std::vector<SweepRow> rows;  // in the order of the scenario files (sorted by name)
  SweepCounts counts;
};

struct SweepOptions {
  PlanMode mode = PlanMode::optimal;
  double speed = 1, dt = 0.1;  // the trajectories' (as `phplan plan --speed --dt`)
  unsigned jobs = 0;           // threads; 0: the hardware's
  // Called after each scenario, one call at a time, with the counts so far and its row.
  std::function<void(const SweepCounts&, const SweepRow&)> progress;
  // Adds files to a plan's outputs before they are written (the CLI's --figures: plan.png,
  // profiles.png). Called from the worker threads, concurrently.
  std::function<void(const Scenario&, const PlanReport&, PlanOutputs&)> more_outputs;
};

// The *.json files directly in dir, sorted by name. InputError when dir is not a readable
// folder or holds none.
std::vector<std::filesystem::path> sweep_scenarios(const std::string& dir);

// Plans every scenario of scenario_dir not already done into output_dir/<stem>/. A scenario
// that fails becomes a row (bad_input, error); the sweep goes on. Throws InputError for a bad
// folder or options, before planning anything.
SweepSummary run_sweep(const std::string& scenario_dir, const std::string& output_dir, const SweepOptions& options);

// The summary of outputs already written. With a scenario_dir, one row per scenario file, in
// the sweep's order and with its resume rule (any mode), a scenario without a plan being
// bad_input (with the reader's message) or missing; without one, a row per subdirectory of
// output_dir holding a report.json.
SweepSummary merge_sweep(const std::string& output_dir, const std::string& scenario_dir = {});

// summary.csv: header `scenario,status,common_length,arrival_time,max_length_over_dubins,
// seconds,certificate_nodes,message`, one line per row; numbers in shortest round-trip form, seconds to
// the millisecond, absent values empty, text quoted as RFC 4180 asks.
std::string summary_csv(const std::vector<SweepRow>& rows);
// Writes output_dir/summary.csv atomically. Throws OutputError.
void write_summary(const std::string& output_dir, const SweepSummary& summary);

// "[########............] 12/40 solved 10 infeasible 1 bad 1 error 0 resumed 0"
std::string progress_bar(const SweepCounts& counts, int width = 30);

}  // namespace phplan
