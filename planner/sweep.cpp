#include "sweep.h"

#include "ph_chain.h"
#include "plan_output.h"
#include "trajectory.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <system_error>
#include <thread>

namespace phplan {
namespace fs = std::filesystem;

namespace {

constexpr const char* kReportFile = "report.json";
constexpr const char* kScenarioFile = "scenario.json";

// The planning wall time timing.json records, if it is there and well formed.
std::optional<double> read_seconds(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_regular_file(dir / kTimingFile, ec)) return std::nullopt;
  try {
    const nlohmann::json j = read_json_file((dir / kTimingFile).string());
    if (j.is_object() && j.contains("seconds") && j["seconds"].is_number()) return j["seconds"].get<double>();
  } catch (const InputError&) {
  }
  return std::nullopt;
}

SweepRow row_of(const std::string& stem, const PlanReport& report, std::optional<double> seconds) {
  SweepRow row;
  row.scenario = stem;
  row.seconds = seconds;
  if (report.status == "solved") {
    row.status = SweepStatus::solved;
    row.common_length = report.common_length;
    row.arrival_time = report.arrival_time;
    for (const UavReport& u : report.uavs)
      if (u.dubins_length) {
        // As the report states it: the exact length rounded, over the Dubins length.
        const double ratio = round_to_nearest(chain_length(u.segments)) / *u.dubins_length;
        row.max_length_over_dubins = std::max(row.max_length_over_dubins.value_or(ratio), ratio);
      }
  } else if (report.status == "infeasible") {
    row.status = SweepStatus::infeasible;
    row.message = report.reason.value_or("");
  } else {
    row.status = SweepStatus::error;
    row.message = "report status \"" + report.status + "\"";
  }
  for (const UavReport& u : report.uavs)
    row.certificate_nodes += (u.curvature ? u.curvature->nodes : 0) + (u.clearance ? u.clearance->nodes : 0);
  if (report.separation) row.certificate_nodes += report.separation->nodes;
  return row;
}

SweepRow failure_row(const std::string& stem, SweepStatus status, std::string message) {
  SweepRow row;
  row.scenario = stem;
  row.status = status;
  row.message = std::move(message);
  return row;
}

// The row of a scenario already planned into dir (see sweep.h for the rule); `mode` empty: any.
std::optional<SweepRow> done_row(const fs::path& dir, const std::string& stem, const std::string& scenario_text,
                                 const std::optional<std::string>& mode) {
  std::error_code ec;
  if (!fs::is_regular_file(dir / kReportFile, ec) || !fs::is_regular_file(dir / kScenarioFile, ec)) return std::nullopt;
  try {
    if (read_text_file((dir / kScenarioFile).string()) != scenario_text) return std::nullopt;
    const PlanReport report = load_report((dir / kReportFile).string());
    if (mode && report.mode != mode) return std::nullopt;
    SweepRow row = row_of(stem, report, read_seconds(dir));
    row.resumed = true;
    return row;
  } catch (const InputError&) {
    return std::nullopt;  // unreadable or not a report: plan again
  }
}

// Plans one scenario file into dir; every failure becomes the row's status.
SweepRow plan_one(const fs::path& file, const fs::path& dir, const SweepOptions& options) {
  const std::string stem = file.stem().string();
  try {
    const std::string text = read_text_file(file.string());
    if (auto done = done_row(dir, stem, text, to_string(options.mode))) return *done;
    Scenario scenario = load_json_text(text, file.string(), [](const nlohmann::json& doc) { return parse_scenario(doc); });
    apply_speed_option(scenario, options.speed);  // ignored (as `phplan plan`'s) where the scenario gives speeds
    PlanOptions plan_options;
    plan_options.mode = options.mode;
    const auto begin = std::chrono::steady_clock::now();
    const PlanReport report = plan_scenario(scenario, plan_options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    PlanOutputs outputs = compose_outputs(report, text, options.speed, options.dt);
    add_timing(outputs, seconds);
    if (options.more_outputs) options.more_outputs(scenario, report, outputs);
    // A report left from an earlier plan must not make a half-written directory look done.
    std::error_code ec;
    fs::remove(dir / kReportFile, ec);
    write_outputs(dir.string(), outputs);
    return row_of(stem, report, seconds);
  } catch (const InputError& e) {
    return failure_row(stem, SweepStatus::bad_input, e.with_file());
  } catch (const std::exception& e) {  // OutputError, or a failure inside planning
    return failure_row(stem, SweepStatus::error, e.what());
  }
}

void require_folder(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir, "not a folder");
}

// RFC 4180: a field with a comma, quote or line break is quoted, its quotes doubled.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string optional_number(const std::optional<double>& v) { return v ? shortest_decimal(*v) : ""; }

}  // namespace

const char* to_string(SweepStatus status) {
  switch (status) {
    case SweepStatus::solved: return "solved";
    case SweepStatus::infeasible: return "infeasible";
    case SweepStatus::bad_input: return "bad_input";
    case SweepStatus::error: return "error";
    case SweepStatus::missing: return "missing";
  }
  return "error";
}

void SweepCounts::add(const SweepRow& row) {
  ++done;
  switch (row.status) {
    case SweepStatus::solved: ++solved; break;
    case SweepStatus::infeasible: ++infeasible; break;
    case SweepStatus::bad_input: ++bad_input; break;
    case SweepStatus::error: ++error; break;
    case SweepStatus::missing: ++missing; break;
  }
  if (row.resumed) ++resumed;
}

std::vector<fs::path> sweep_scenarios(const std::string& dir) {
  require_folder(dir);
  std::vector<fs::path> files;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (std::error_code gone; it->path().extension() == ".json" && it->is_regular_file(gone)) files.push_back(it->path());
  if (ec) throw InputError(dir, "cannot list the folder: " + ec.message());
  if (files.empty()) throw InputError(dir, "no *.json scenario files");
  std::sort(files.begin(), files.end());
  return files;
}

SweepSummary run_sweep(const std::string& scenario_dir, const std::string& output_dir, const SweepOptions& options) {
  const std::vector<fs::path> files = sweep_scenarios(scenario_dir);
  if (!(std::isfinite(options.speed) && options.speed > 0)) throw InputError("--speed", "expected a finite number > 0");
  if (!(std::isfinite(options.dt) && options.dt > 0)) throw InputError("--dt", "expected a finite number > 0");
  SweepSummary summary;
  summary.rows.resize(files.size());
  summary.counts.total = static_cast<int>(files.size());
  std::atomic<std::size_t> next{0};
  std::mutex report_mutex;
  auto work = [&] {
    for (std::size_t i; (i = next++) < files.size();) {
      const SweepRow row = plan_one(files[i], fs::path(output_dir) / files[i].stem(), options);
      const std::lock_guard lock(report_mutex);
      summary.rows[i] = row;
      summary.counts.add(row);
      if (options.progress) options.progress(summary.counts, row);
    }
  };
  const unsigned jobs = options.jobs ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  {
    std::vector<std::jthread> pool;
    for (unsigned k = 0; k < std::min<std::size_t>(jobs, files.size()); ++k) pool.emplace_back(work);
  }
  return summary;
}

SweepSummary merge_sweep(const std::string& output_dir, const std::string& scenario_dir) {
  require_folder(output_dir);
  SweepSummary summary;
  if (!scenario_dir.empty()) {
    for (const fs::path& file : sweep_scenarios(scenario_dir)) {
      const std::string stem = file.stem().string();
      SweepRow row;
      try {
        const std::string text = read_text_file(file.string());
        if (auto done = done_row(fs::path(output_dir) / stem, stem, text, std::nullopt)) {
          row = *done;
        } else {
          load_json_text(text, file.string(), [](const nlohmann::json& doc) { return parse_scenario(doc); });  // bad input has no plan: say why
          row = failure_row(stem, SweepStatus::missing, "no plan in " + (fs::path(output_dir) / stem).string());
        }
      } catch (const InputError& e) {
        row = failure_row(stem, SweepStatus::bad_input, e.with_file());
      }
      summary.rows.push_back(row);
    }
  } else {
    std::vector<fs::path> dirs;
    std::error_code ec;
    for (fs::directory_iterator it(output_dir, ec), end; !ec && it != end; it.increment(ec))
      if (std::error_code missing; fs::is_regular_file(it->path() / kReportFile, missing)) dirs.push_back(it->path());
    if (ec) throw InputError(output_dir, "cannot list the folder: " + ec.message());
    std::sort(dirs.begin(), dirs.end());
    for (const fs::path& dir : dirs) {
      const std::string stem = dir.filename().string();
      try {
        summary.rows.push_back(row_of(stem, load_report((dir / kReportFile).string()), read_seconds(dir)));
      } catch (const InputError& e) {
        summary.rows.push_back(failure_row(stem, SweepStatus::error, e.with_file()));
      }
    }
  }
  summary.counts.total = static_cast<int>(summary.rows.size());
  for (const SweepRow& row : summary.rows) summary.counts.add(row);
  return summary;
}

std::string summary_csv(const std::vector<SweepRow>& rows) {
  std::string out = "scenario,status,common_length,arrival_time,max_length_over_dubins,seconds,certificate_nodes,message\n";
  for (const SweepRow& r : rows) {
    char seconds[32] = "";
    if (r.seconds) std::snprintf(seconds, sizeof seconds, "%.3f", *r.seconds);
    out += csv_field(r.scenario) + ',' + to_string(r.status) + ',' + optional_number(r.common_length) + ',' +
           optional_number(r.arrival_time) + ',' + optional_number(r.max_length_over_dubins) + ',' + seconds + ',' + std::to_string(r.certificate_nodes) +
           ',' + csv_field(r.message) + '\n';
  }
  return out;
}

void write_summary(const std::string& output_dir, const SweepSummary& summary) {
  std::error_code ec;
  fs::create_directories(output_dir, ec);
  if (ec) throw OutputError(output_dir + ": cannot create the output directory: " + ec.message());
  write_text_file_atomically((fs::path(output_dir) / "summary.csv").string(), summary_csv(summary.rows));
}

std::string progress_bar(const SweepCounts& c, int width) {
  const int filled = c.total ? c.done * width / c.total : width;
  std::ostringstream bar;
  bar << '[' << std::string(filled, '#') << std::string(width - filled, '.') << "] " << c.done << '/' << c.total
      << " solved " << c.solved << " infeasible " << c.infeasible << " bad " << c.bad_input << " error " << c.error
      << " resumed " << c.resumed;
  return bar.str();
}

}  // namespace phplan
