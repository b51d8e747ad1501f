#include "plan_output.h"

#include "ph_chain.h"
#include "spatial_chain.h"
#include "trajectory.h"

#include <cmath>
#include <filesystem>
#include <system_error>

namespace phplan {

PlanOutputs compose_outputs(const PlanReport& report, std::string_view scenario_text, double speed, double dt) {
  if (!(std::isfinite(speed) && speed > 0)) throw InputError("--speed", "expected a finite number > 0");
  if (!(std::isfinite(dt) && dt > 0)) throw InputError("--dt", "expected a finite number > 0");
  PlanOutputs out;
  out.files.emplace_back("scenario.json", std::string(scenario_text));
  if (report.status == "solved")  // no trajectory a controller could mistake for a plan
    for (const UavReport& u : report.uavs) {
      const double own_speed = u.speed.value_or(speed);
      const bool spatial = !u.spatial_segments.empty();
      const double length = round_to_nearest(spatial ? spatial_chain_length(u.spatial_segments) : chain_length(u.segments));
      const double rows = length / (own_speed * dt);
      if (!(rows <= kMaxTrajectoryRows))
        throw InputError("--dt", "UAV \"" + u.id + "\"'s trajectory would have " + std::to_string(rows) +
                                     " rows (more than " + std::to_string(kMaxTrajectoryRows) +
                                     "); choose a larger --dt or --speed");
      out.files.emplace_back(u.id + ".csv", spatial ? trajectory_csv(u.spatial_segments, own_speed, dt, u.arrival_time)
                                                    : trajectory_csv(u.segments, own_speed, dt, u.arrival_time));
    }
  // Last, so that a directory holding a report.json is complete (a sweep resumes on that).
  out.files.emplace_back("report.json", to_ordered_json(report).dump(2) + "\n");
  return out;
}

void add_output(PlanOutputs& outputs, std::string name, std::string contents) {
  // Before report.json, which is written last: a directory holding one is complete.
  outputs.files.insert(outputs.files.end() - 1, {std::move(name), std::move(contents)});
}

void add_timing(PlanOutputs& outputs, double seconds) {
  add_output(outputs, kTimingFile, nlohmann::json{{"seconds", seconds}}.dump() + "\n");
}

void write_outputs(const std::string& dir, const PlanOutputs& outputs) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw OutputError(dir + ": cannot create the output directory: " + ec.message());
  for (const auto& [name, text] : outputs.files) write_text_file_atomically((std::filesystem::path(dir) / name).string(), text);
}

}  // namespace phplan
