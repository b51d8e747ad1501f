// The output directory of `phplan plan`: report.json, scenario.json (the scenario exactly as
// given, so `phplan verify DIR/scenario.json DIR/report.json` checks a directory on its own)
// and, for a solved plan, one <id>.csv trajectory per UAV. Everything is composed in memory
// first, so a problem found on the way leaves no partial output.
#pragma once

#include "report.h"

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace phplan {

struct PlanOutputs {
  // File name, contents; written in this order, report.json last.
  std::vector<std::pair<std::string, std::string>> files;
};

// A trajectory longer than this many rows is refused (InputError naming --dt): it would be
// gigabytes, and is almost certainly a wrong --dt or --speed.
inline constexpr long kMaxTrajectoryRows = 1'000'000;

// Each UAV's trajectory steps at its report `speed` (an arrival schedule's) and ends at its
// `arrival_time`; a UAV without steps at `speed` (the command line's --speed).
PlanOutputs compose_outputs(const PlanReport& report, std::string_view scenario_text, double speed, double dt);

// Another file of the directory (e.g. a figure), written before report.json.
void add_output(PlanOutputs& outputs, std::string name, std::string contents);

// timing.json, {"seconds": the planning wall time}: apart from report.json, which stays
// byte-deterministic. Written by `phplan plan --timing` and by every sweep.
inline constexpr const char* kTimingFile = "timing.json";
void add_timing(PlanOutputs& outputs, double seconds);

// Creates `dir` (and its parents) when missing and writes each file atomically. Throws
// OutputError.
void write_outputs(const std::string& dir, const PlanOutputs& outputs);

}  // namespace phplan
