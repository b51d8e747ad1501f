// Swarms (experiments/swarm_families.h): the Dubins fleet planner's families (random disc,
// formation manoeuvres, formation transitions; N = 5 and 10) and crossing flows (2 x 8 crossing
// at right angles, grid to grid, converging on a point), planned in optimal mode. Per family:
// cases solved (each solved plan re-verified by `verify_report`, so "solved" is certified),
// median plan CPU time (over all cases), median common length over the fleet's Dubins lower
// bound (the longest UAV's Dubins length: no UAV can fly less), and the pairs that needed
// deconfliction.
// Usage: bench_swarms [CASES_PER_FAMILY] (default 10) [--family NAME]... [--n N]... [--first K]
// [--write DIR] [--progress] [--markdown]; with --family, only the named families (random,
// manoeuvre, transition, cross, grid, converge); with --n, only the Dubins fleet families' of
// that N; with --first, cases K, K + 1, ... of each family; with --write, each case's scenario
// file is written to DIR/<name>.json too (to replay one with `phplan plan`); with --progress,
// the planner's progress lines. Each case's outcome and CPU time go to stderr.
#include "cpu_time.h"
#include "dubins.h"
#include "plan.h"
#include "report.h"
#include "swarm_families.h"
#include "verify.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace phplan;

struct Tally {
  int cases = 0, solved = 0, unsound = 0;
  long deconflicted = 0;
  std::vector<double> seconds, over_bound;
};

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double fleet_dubins_bound(const Scenario& s) {
  double bound = 0;
  for (const UavSpec& u : s.uavs) bound = std::max(bound, dubins_shortest_path(u.start, u.goal, u.min_turn_radius).length());
  return bound;
}

struct RunOptions {
  std::string write_dir;
  bool progress = false;
};

void run(const bench::SwarmCase& c, Tally& t, const RunOptions& how) {
  if (!how.write_dir.empty()) write_json_file_atomically(how.write_dir + "/" + c.scenario.name + ".json", c.json);
  ++t.cases;
  PlanOptions options;
  if (how.progress) options.progress = [](const std::string& line) { std::fprintf(stderr, "  %s\n", line.c_str()); };
  const double start = bench::cpu_seconds();
  const PlanReport report = plan_scenario(c.scenario, options);
  const double seconds = bench::cpu_seconds() - start;
  t.seconds.push_back(seconds);
  if (report.status != "solved") {
    std::fprintf(stderr, "%s: %.2f s: %s\n", c.scenario.name.c_str(), seconds, report.reason.value_or("").c_str());
    return;
  }
  if (!verify_report(c.scenario, report).ok()) {
    ++t.unsound;
    std::fprintf(stderr, "%s: %.2f s: solved but does not verify\n", c.scenario.name.c_str(), seconds);
    return;
  }
  ++t.solved;
  t.deconflicted += report.deconflicted_pairs.value_or(0);
  t.over_bound.push_back(*report.common_length / fleet_dubins_bound(c.scenario));
  std::fprintf(stderr, "%s: %.2f s: solved, L / bound %.3f, %d pairs deconflicted\n", c.scenario.name.c_str(), seconds,
               t.over_bound.back(), report.deconflicted_pairs.value_or(0));
}

}  // namespace

int main(int argc, char** argv) {
  const int per_family = argc > 1 && argv[1][0] != '-' ? std::atoi(argv[1]) : 10;
  bool markdown = false;
  int first = 0;
  std::set<std::string> only;
  std::set<int> sizes;
  RunOptions how;
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--markdown")) markdown = true;
    if (!std::strcmp(argv[a], "--progress")) how.progress = true;
    if (!std::strcmp(argv[a], "--family") && a + 1 < argc) only.insert(argv[++a]);
    if (!std::strcmp(argv[a], "--n") && a + 1 < argc) sizes.insert(std::atoi(argv[++a]));
    if (!std::strcmp(argv[a], "--first") && a + 1 < argc) first = std::atoi(argv[++a]);
    if (!std::strcmp(argv[a], "--write") && a + 1 < argc) how.write_dir = argv[++a];
  }
  const auto wanted = [&](const char* family) { return only.empty() || only.count(family); };
  std::map<std::string, Tally> tallies;
  for (int n : {5, 10})
    for (const char* family : {"random", "manoeuvre", "transition"})
      for (int k = first; k < first + per_family && wanted(family) && (sizes.empty() || sizes.count(n)); ++k)
        run(bench::dubins_fleet_case(family, n, k, 2026), tallies[std::string(family) + " N=" + std::to_string(n)], how);
  for (const auto& [family, n] : {std::pair{"cross", 16}, {"grid", 16}, {"converge", 8}})
    for (int k = first; k < first + per_family && wanted(family); ++k)
      run(bench::crossing_case(family, n, k), tallies[std::string(family) + " N=" + std::to_string(n)], how);

  const char* row = markdown ? "| %-16s | %5d | %7.0f %% | %9.2f | %10.3f | %12.1f | %7d |\n"
                             : "%-18s %5d %8.0f %% %10.2f %11.3f %13.1f %8d\n";
  if (markdown)
    std::printf("| family | cases | solved | median s | L / bound | pairs deconf. | unsound |\n|---|---|---|---|---|---|---|\n");
  else
    std::printf("%-18s %5s %10s %10s %11s %13s %8s\n", "family", "cases", "solved", "median s", "L/bound", "deconf/case", "unsound");
  int cases = 0, solved = 0, unsound = 0;
  for (const auto& [family, t] : tallies) {
    std::printf(row, family.c_str(), t.cases, 100.0 * t.solved / t.cases, median(t.seconds), median(t.over_bound),
                t.solved ? static_cast<double>(t.deconflicted) / t.solved : 0.0, t.unsound);
    cases += t.cases;
    solved += t.solved;
    unsound += t.unsound;
  }
  std::printf("\n%d of %d cases solved (%.1f %%), %d unsound\n", solved, cases, 100.0 * solved / cases, unsound);
  return unsound ? 1 : 0;
}
