// The phplan command line: `phplan plan` (the main job), `phplan verify` (re-check a plan
// report), `phplan sweep` (plan a folder of scenarios), `phplan zones` (ED-269 zones as
// scenario zones), `phplan hermite` (inspect the kernel), `phplan --version`. Exit codes: 0
// success (solved, or every claim holds), 1 infeasible or a claim does not hold, 2 bad input
// (nothing written), 3 the outputs could not be written; a sweep's are in run_sweep_command.
#include "ed269_zones.h"
#include "hermite.h"
#include "measures.h"
#include "plan.h"
#include "plan_figures.h"
#include "plan_output.h"
#include "report.h"
#include "sweep.h"
#include "verify.h"

#include <phplan/version.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <numbers>
#include <sstream>

using namespace phplan;

namespace {

// "X,Y" or "X,Y,H" as finite numbers; the error names the option.
std::vector<double> numbers(const std::string& text, std::size_t count, const std::string& option) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double x;
    try { x = std::stod(item, &used); } catch (const std::exception&) { used = 0; }
    if (used == 0 || used != item.size() || !std::isfinite(x))
      throw InputError(option, "expected " + std::to_string(count) + " comma-separated finite numbers, got \"" + text + "\"");
    v.push_back(x);
  }
  if (v.size() != count)
    throw InputError(option, "expected " + std::to_string(count) + " comma-separated finite numbers, got \"" + text + "\"");
  return v;
}

nlohmann::ordered_json xy(const Complex<double>& z) { return nlohmann::ordered_json::array({z.re, z.im}); }

nlohmann::ordered_json hermite_json(const HermiteBranches& b, const Complex<double>& target) {
  nlohmann::ordered_json out;
  out["branches"] = nlohmann::ordered_json::array();
  for (int k = 0; k < 4; ++k) {
    const PHQuintic<double>& c = b.curves[k];
    nlohmann::ordered_json branch;
    branch["preimage"] = {{"w0", xy(c.preimage()[0])}, {"w1", xy(c.preimage()[1])}, {"w2", xy(c.preimage()[2])}};
    branch["bezier"] = nlohmann::ordered_json::array();
    for (const auto& p : c.convert<Rational>().control_points()) branch["bezier"].push_back(xy(convert<double>(p)));
    branch["length"] = c.convert<Rational>().arc_length().get_d();
    branch["end_error"] = end_point_error(c, target);
    branch["bending_energy"] = b.bending_energy[k];
    branch["rotation_index"] = rotation_index(c);
    branch["max_abs_curvature"] = max_abs_curvature_estimate(c);
    out["branches"].push_back(branch);
  }
  out["chosen"] = b.chosen;
  return out;
}

std::string fixed(double v, int digits = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

struct PlanCommand {
  std::string scenario_path;  // empty: the embedded default scenario
  std::string mode = "optimal";
  std::string output = "out";
  double speed = 1, dt = 0.1;
  bool speed_given = false;  // --speed on the command line
  bool no_figures = false, quiet = false, timing = false;
};

// The scenario's text exactly as given (it is copied to the output directory) and its parse.
std::pair<std::string, Scenario> scenario_of(const PlanCommand& cmd) {
  if (cmd.scenario_path.empty()) {
    const std::string text(default_scenario_json());
    return {text, parse_scenario(parse_json_text(text, "(embedded default scenario)"))};
  }
  std::string text = read_text_file(cmd.scenario_path);
  return {text, load_json_text(text, cmd.scenario_path, [](const nlohmann::json& doc) { return parse_scenario(doc); })};
}

int run_plan(const PlanCommand& cmd) {
  auto [text, scenario] = scenario_of(cmd);
  for (const std::string& w : scenario.warnings) std::cerr << "phplan: warning: " << w << "\n";
  PlanOptions options;
  options.mode = parse_plan_mode(cmd.mode, "--mode");
  if (!cmd.quiet) options.progress = [](const std::string& line) { std::cerr << "phplan: " << line << "\n"; };
  // Checked before planning too, so that a bad option costs no planning time.
  if (!(std::isfinite(cmd.speed) && cmd.speed > 0)) throw InputError("--speed", "expected a finite number > 0");
  if (!(std::isfinite(cmd.dt) && cmd.dt > 0)) throw InputError("--dt", "expected a finite number > 0");
  if (!apply_speed_option(scenario, cmd.speed) && cmd.speed_given)
    std::cerr << "phplan: warning: --speed ignored: the scenario gives speeds (it plans and steps by them)\n";
  const auto begin = std::chrono::steady_clock::now();
  const PlanReport report = plan_scenario(scenario, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  PlanOutputs outputs = compose_outputs(report, text, cmd.speed, cmd.dt);
  if (!cmd.no_figures)
    for (auto& [name, png] : figures::compose_figures(scenario, report)) add_output(outputs, name, std::move(png));
  if (cmd.timing) add_timing(outputs, seconds);
  write_outputs(cmd.output, outputs);
  if (!cmd.quiet) {
    std::cerr << "phplan: " << report.status;
    if (report.common_length) std::cerr << ", common length " << fixed(*report.common_length, 10);
    if (report.arrival_time) std::cerr << ", arrival time " << fixed(*report.arrival_time, 10);
    if (report.reason) std::cerr << ": " << *report.reason;
    std::cerr << "\nphplan: wrote into " << cmd.output << "/:";
    std::size_t trajectories = 0;
    for (const auto& [name, bytes] : outputs.files)
      if (name.ends_with(".csv")) ++trajectories; else std::cerr << " " << name;
    if (trajectories > 0) std::cerr << " and " << trajectories << " trajectories (<id>.csv)";
    std::cerr << "\n";
  }
  return report.status == "solved" ? 0 : 1;
}

int run_verify(const std::string& scenario_path, const std::string& report_path, bool json) {
  const Scenario scenario = load_scenario(scenario_path, UnsafeEnds::accept);  // judged, not refused
  const PlanReport report = load_report(report_path);
  const Verification v = verify_report(scenario, report);
  if (json) {
    std::cout << to_ordered_json(v, scenario.name).dump(2) << "\n";
  } else {
    // A spatial scenario's table adds the flight-path angle's range against its bounds.
    const char* climb_header = scenario.spatial ? "gamma deg (bounds)            " : "";
    std::printf("%-10s %-14s %-9s %-24s %-24s %s%s\n", "uav", "length", "segments", "max |kappa| (limit)", "min clearance (req.)",
                climb_header, "pose, joints");
    for (const VerifiedUav& u : v.uavs) {
      const auto& k = *u.uav.curvature;
      const auto& c = *u.uav.clearance;
      const bool joints_ok = std::all_of(u.joints.begin(), u.joints.end(), [](const JointCheck& j) { return j.ok(); });
      std::string climb;
      if (const auto& g = u.uav.climb)
        climb = fixed(g->lower, 3) + ".." + fixed(g->upper, 3) + " (" + fixed(-g->max_descent_deg, 3) + ".." +
                fixed(g->max_climb_deg, 3) + ") " + (g->certified ? "ok" : "FAIL");
      if (!climb.empty()) climb.resize(std::max<std::size_t>(climb.size() + 1, 30), ' ');
      std::printf("%-10s %-14s %-9zu %-24s %-24s %s%s, %s\n", u.uav.id.c_str(), fixed(u.length, 10).c_str(),
                  std::max(u.uav.segments.size(), u.uav.spatial_segments.size()),
                  (fixed(k.upper) + " (" + fixed(k.limit) + ") " + (k.certified ? "ok" : "FAIL")).c_str(),
                  (fixed(c.lower) + " (" + fixed(c.required) + ") " + (c.certified ? "ok" : "FAIL")).c_str(), climb.c_str(),
                  u.pose_ok ? "ok" : "FAIL", u.joints.empty() ? "-" : joints_ok ? "ok" : "FAIL");
    }
    for (std::size_t i = 0; i < v.separations.size(); ++i)
      std::printf("separation %s/%s: min %s (required %s) %s\n", v.pairs[i].first.c_str(), v.pairs[i].second.c_str(),
                  fixed(v.separations[i].lower).c_str(), fixed(v.separations[i].required).c_str(),
                  v.separations[i].certified ? "ok" : "FAIL");
    if (v.arrival_time)
      std::printf("arrival schedule: %s (arrival time %s; length = speed x (T + offset))\n", v.schedule_ok ? "ok" : "FAIL",
                  fixed(*v.arrival_time, 10).c_str());
    else
      std::printf("equal lengths: %s (spread %s)\n", v.equal_lengths ? "ok" : "FAIL", fixed(v.length_spread).c_str());
    for (const std::string& f : v.failures) std::printf("FAILED: %s\n", f.c_str());
    std::printf("%s\n", v.ok() ? "all claims hold" : "some claims do not hold");
  }
  return v.ok() ? 0 : 1;
}

struct SweepCommand {
  std::string scenario_dir, output, merge;  // merge: summarise the plans in this folder
  std::string mode = "optimal";
  double speed = 1, dt = 0.1;
  unsigned jobs = 0;
  bool quiet = false, figures = false;
};

// Exit codes: 0 every scenario planned (solved or infeasible: both are results), 1 a merge found
// scenarios not planned yet, 2 bad input (a scenario, or the command: then nothing is written),
// 3 outputs that could not be written; the largest that applies. The summary is written in
// every case but a bad command.
int run_sweep_command(const SweepCommand& cmd) {
  SweepSummary summary;
  std::string output = cmd.output;
  if (!cmd.merge.empty()) {
    if (!cmd.output.empty()) throw InputError("--output", "not with --merge (the summary goes to MERGE_DIR/summary.csv)");
    output = cmd.merge;
    summary = merge_sweep(cmd.merge, cmd.scenario_dir);
  } else {
    if (cmd.scenario_dir.empty()) throw InputError("DIR", "the folder of scenarios to plan is required (or --merge)");
    if (cmd.output.empty()) throw InputError("--output", "required: the folder the plans go to");
    SweepOptions options;
    options.mode = parse_plan_mode(cmd.mode, "--mode");
    options.speed = cmd.speed;
    options.dt = cmd.dt;
    options.jobs = cmd.jobs;
    if (cmd.figures)
      options.more_outputs = [](const Scenario& scenario, const PlanReport& report, PlanOutputs& outputs) {
        // One render at a time: llvmpipe already draws one on every core.
        static std::mutex rendering;
        std::lock_guard lock(rendering);
        for (auto& [name, png] : figures::compose_figures(scenario, report)) add_output(outputs, name, std::move(png));
      };
    const bool tty = isatty(STDERR_FILENO);
    if (!cmd.quiet)
      options.progress = [tty](const SweepCounts& counts, const SweepRow& row) {
        if (tty) {  // one bar, redrawn in place
          std::cerr << "\r" << progress_bar(counts) << std::flush;
        } else {  // a log: one line per scenario
          std::cerr << "phplan: " << counts.done << "/" << counts.total << " " << row.scenario << ": "
                    << to_string(row.status) << (row.resumed ? " (resumed)" : "") << "\n";
        }
      };
    summary = run_sweep(cmd.scenario_dir, cmd.output, options);
    if (!cmd.quiet && tty) std::cerr << "\n";
  }
  write_summary(output, summary);
  const SweepCounts& c = summary.counts;
  if (!cmd.quiet)
    std::cerr << "phplan: sweep: " << c.total << " scenarios: " << c.solved << " solved, " << c.infeasible
              << " infeasible, " << c.bad_input << " bad input, " << c.error << " errors, " << c.missing << " missing"
              << (cmd.merge.empty() ? "; " + std::to_string(c.resumed) + " resumed" : "") << "\nphplan: wrote "
              << output << "/summary.csv\n";
  return c.error ? 3 : c.bad_input ? 2 : c.missing ? 1 : 0;
}

struct ZonesCommand {
  std::string path, origin, output;  // output empty: stdout
  double origin_altitude = 0;
};

int run_zones(const ZonesCommand& cmd) {
  const auto lat_lon = numbers(cmd.origin, 2, "--origin");
  try {
    const LocalFrame frame(lat_lon[0], lat_lon[1]);
  } catch (const std::invalid_argument& e) {
    throw InputError("--origin", e.what());
  }
  if (!std::isfinite(cmd.origin_altitude)) throw InputError("--origin-altitude", "expected a finite number");
  const ZoneImportOrigin origin{lat_lon[0], lat_lon[1], cmd.origin_altitude};
  const ZoneImport import = load_json_file(cmd.path, [&](const nlohmann::json& doc) { return import_ed269_zones(doc, origin); });
  for (const std::string& w : import.warnings) std::cerr << "phplan: warning: " << cmd.path << ": " << w << "\n";
  const std::string text = scenario_zones_text(import.zones);
  if (cmd.output.empty()) {
    std::cout << text;
  } else {
    write_text_file_atomically(cmd.output, text);
    std::cerr << "phplan: wrote " << import.zones.size() << " zones into " << cmd.output << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"phplan: certified PH-quintic path planning for UAV fleets"};
  app.set_version_flag("--version", std::string("phplan ") + PHPLAN_VERSION);
  app.require_subcommand(1);

  CLI::App* hermite = app.add_subcommand("hermite", "the four PH quintics for Hermite data, as JSON");
  std::string p0, p5, d0, d5, from, to;
  double c0 = 0, c5 = 0;
  hermite->add_option("--p0", p0, "start point X,Y");
  hermite->add_option("--p5", p5, "end point X,Y");
  hermite->add_option("--d0", d0, "start derivative X,Y");
  hermite->add_option("--d5", d5, "end derivative X,Y");
  hermite->add_option("--from", from, "start pose X,Y,HEADING_DEG");
  hermite->add_option("--to", to, "goal pose X,Y,HEADING_DEG");
  hermite->add_option("--c0", c0, "parametric speed at the start (pose form)");
  hermite->add_option("--c5", c5, "parametric speed at the end (pose form)");

  CLI::App* plan = app.add_subcommand("plan", "plan a scenario: certified simultaneous-arrival paths, trajectories");
  PlanCommand plan_cmd;
  plan->add_option("SCENARIO", plan_cmd.scenario_path, "scenario JSON (default: the embedded paper scenario)");
  plan->add_option("--mode", plan_cmd.mode, "paper (the seed paper's stages) or optimal (least common length)")
      ->check(CLI::IsMember({"paper", "optimal"}));
  plan->add_option("--output", plan_cmd.output, "output directory (created when missing)");
  plan->add_option("--speed", plan_cmd.speed, "constant speed of every UAV, units per second (a scenario without speeds)")
      ->each([&plan_cmd](const std::string&) { plan_cmd.speed_given = true; });
  plan->add_option("--dt", plan_cmd.dt, "trajectory time step, seconds");
  plan->add_flag("--no-figures", plan_cmd.no_figures, "write no figures (plan.png, profiles.png; plan3d.png for a spatial plan)");
  plan->add_flag("--quiet", plan_cmd.quiet, "no progress on stderr");
  plan->add_flag("--timing", plan_cmd.timing, "also write timing.json: the planning wall time (for sweep --merge)");

  CLI::App* sweep = app.add_subcommand("sweep", "plan every *.json scenario of a folder; summary.csv");
  SweepCommand sweep_cmd;
  sweep->add_option("DIR", sweep_cmd.scenario_dir, "folder of scenario files (with --merge: the rows follow it)");
  sweep->add_option("--output", sweep_cmd.output, "folder of the plans (OUT/<scenario stem>/) and summary.csv");
  sweep->add_option("--merge", sweep_cmd.merge, "plan nothing: summarise the `phplan plan` outputs in MERGE_DIR/*/");
  sweep->add_option("--jobs", sweep_cmd.jobs, "threads (default: the hardware's)")->check(CLI::PositiveNumber);
  sweep->add_option("--mode", sweep_cmd.mode, "paper or optimal (as plan)")->check(CLI::IsMember({"paper", "optimal"}));
  sweep->add_option("--speed", sweep_cmd.speed, "constant speed of every UAV (as plan)");
  sweep->add_option("--dt", sweep_cmd.dt, "trajectory time step (as plan)");
  sweep->add_flag("--quiet", sweep_cmd.quiet, "no progress on stderr");
  sweep->add_flag("--figures", sweep_cmd.figures, "also draw each plan's plan.png and profiles.png (and plan3d.png when spatial)");

  CLI::App* verify = app.add_subcommand("verify", "re-check every claim of a plan report against a scenario");
  std::string scenario_path, report_path;
  bool json = false;
  verify->add_option("SCENARIO", scenario_path, "scenario JSON")->required();
  verify->add_option("REPORT", report_path, "plan report JSON")->required();
  verify->add_flag("--json", json, "print the per-UAV certificate objects as JSON");

  CLI::App* zones = app.add_subcommand("zones", "ED-269 UAS zones (WGS 84) as scenario zones in a local frame, metres");
  ZonesCommand zones_cmd;
  zones->add_option("FILE", zones_cmd.path, "ED-269 JSON (an object with UASZoneList)")->required();
  zones->add_option("--origin", zones_cmd.origin, "the local frame's origin LAT,LON (degrees, WGS 84)")->required();
  zones->add_option("--origin-altitude", zones_cmd.origin_altitude,
                    "altitude of the ground at the origin, metres above mean sea level (z = 0 there)");
  zones->add_option("--output", zones_cmd.output, "write {\"zones\": [...]} to this file (default: stdout)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*plan) return run_plan(plan_cmd);
    if (*verify) return run_verify(scenario_path, report_path, json);
    if (*sweep) return run_sweep_command(sweep_cmd);
    if (*zones) return run_zones(zones_cmd);
    HermiteData data;
    const bool vector_form = !p0.empty() || !p5.empty() || !d0.empty() || !d5.empty();
    const bool pose_form = !from.empty() || !to.empty() || c0 != 0 || c5 != 0;
    if (vector_form && pose_form) throw InputError("hermite", "give either --p0/--p5/--d0/--d5 or --from/--to/--c0/--c5");
    if (vector_form) {
      for (auto [text, name] : {std::pair{&p0, "--p0"}, {&p5, "--p5"}, {&d0, "--d0"}, {&d5, "--d5"}})
        if (text->empty()) throw InputError(name, "required with the vector form");
      const auto a = numbers(p0, 2, "--p0"), b = numbers(p5, 2, "--p5"), c = numbers(d0, 2, "--d0"), d = numbers(d5, 2, "--d5");
      data = {{a[0], a[1]}, {b[0], b[1]}, {c[0], c[1]}, {d[0], d[1]}};
    } else {
      // Built-in pose pair (UAV1 of the seed paper's example) unless given.
      const auto f = from.empty() ? std::vector<double>{0, 0, 90} : numbers(from, 3, "--from");
      const auto t = to.empty() ? std::vector<double>{30, 24, 0} : numbers(to, 3, "--to");
      const double distance = std::hypot(t[0] - f[0], t[1] - f[1]);
      const double deg = std::numbers::pi / 180;
      data = pose_hermite({f[0], f[1], f[2] * deg}, {t[0], t[1], t[2] * deg}, c0 != 0 ? c0 : distance,
                          c5 != 0 ? c5 : distance);
    }
    std::cout << hermite_json(hermite_branches(data), data.p5).dump(2) << "\n";
    return 0;
  } catch (const InputError& e) {
    std::cerr << "phplan: " << e.with_file() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "phplan: " << e.what() << "\n";
    return 2;
  } catch (const OutputError& e) {
    std::cerr << "phplan: " << e.what() << "\n";
    return 3;
  }
}
