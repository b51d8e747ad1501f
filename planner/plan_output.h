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
  std::vector<std::pair<std::string, std::string>> files;  // file name, contents
};

// A trajectory longer than this many rows is refused (InputError naming --dt): it would be
// gigabytes, and is almost certainly a wrong --dt or --speed.
inline constexpr long kMaxTrajectoryRows = 1'000'000;

PlanOutputs compose_outputs(const PlanReport& report, std::string_view scenario_text, double speed, double dt);

// Creates `dir` (and its parents) when missing and writes each file atomically. Throws
// OutputError.
void write_outputs(const std::string& dir, const PlanOutputs& outputs);

}  // namespace phplan
