// Planner scaling: plan time for fleets of N = 2 ... 256 UAVs and M = 0 ... 200 zones on random
// planted-feasible scenarios (experiments/planted_fleet.h), and per UAV how many certified
// clearance checks of its final path a plan costs. After the runs a table gives the log-log
// slopes (goals: <= 1.1 in N, <= 0.5 in M). A formation family (N copies of one pose pair in
// lanes 3x the separation apart, all translated or every other one mirrored, with and without
// zones along the formation's edges) gives the per-UAV cost against a lone UAV's (goal <= 2x)
// and its log-log slope in N (goal <= 1.1), in CPU time (planning is single-threaded; the
// shared machine's load moves wall time by 3x).
#include "planted_fleet.h"
#include "plan.h"
#include "zone_index.h"

#include <benchmark/benchmark.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

namespace {

using namespace phplan;

struct Timing {
  double plan_seconds = 0, clearance_seconds = 0;
  int uavs = 0;
  bool solved = false;
};
std::map<std::pair<int, int>, Timing> g_timings;

void BM_Plan(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  const bench::PlantedFleet planted = bench::planted_fleet(n, m, 1234u + static_cast<unsigned>(m));
  const Scenario& s = planted.scenario;
  PlanReport report;
  for (auto _ : state) report = plan_scenario(s, {PlanMode::optimal, {}});
  Timing t;
  t.uavs = n;
  t.solved = report.status == "solved";
  // One certified clearance check per final path, timed the same way.
  const ZoneIndex index(s.zones);
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < report.uavs.size(); ++i)
    benchmark::DoNotOptimize(certify_clearance_indexed(report.uavs[i].segments.front(), index, s.uavs[i].safety_margin));
  t.clearance_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / n;
  state.counters["solved"] = t.solved;
  state.counters["over_planted"] = report.common_length ? *report.common_length / planted.planted_length : 0;
  state.counters["zones"] = static_cast<double>(s.zones.size());
  g_timings[{n, m}] = t;
}

// The formation: UAV i flies from (0, 3i) to (40, 3i +- 0.5) (mirrored about its lane in odd
// lanes when `mirrored`), headings -+0.02 rad; with `zones`, discs of radius 0.5 every 10 along
// both edges, 2 beyond the outer lanes. Separation 1, rho 3, d_s 0.5.
Scenario formation(int n, bool zones, bool mirrored) {
  constexpr double kSeparation = 1, kLane = 3 * kSeparation;
  Scenario s;
  s.name = "formation";
  s.separation = kSeparation;
  for (int i = 0; i < n; ++i) {
    const double flip = mirrored && i % 2 ? -1 : 1, y = kLane * i;
    UavSpec spec;
    spec.id = "U" + std::to_string(i);
    spec.start = {0, y, -0.02 * flip};
    spec.goal = {40, y + 0.5 * flip, -0.02 * flip};
    spec.min_turn_radius = 3;
    spec.safety_margin = 0.5;
    s.uavs.push_back(spec);
  }
  if (zones)
    for (double x = 5; x < 40; x += 10)
      for (double y : {-2.0, kLane * (n - 1) + 2}) {
        s.zones.push_back(DiscZone{{x, y}, 0.5});
        s.zone_ids.push_back("Z" + std::to_string(s.zones.size()));
      }
  return s;
}

struct FormationTiming {
  double plan_seconds = 0;
  bool solved = false;
  double separation_lower = 0;
};
std::map<std::array<int, 3>, FormationTiming> g_formation;

void BM_Formation(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool zones = state.range(1) != 0, mirrored = state.range(2) != 0;
  const Scenario s = formation(n, zones, mirrored);
  PlanReport report;
  for (auto _ : state) report = plan_scenario(s, {PlanMode::optimal, {}});
  FormationTiming& t = g_formation[{n, static_cast<int>(zones), static_cast<int>(mirrored)}];
  t.solved = report.status == "solved" && (n == 1 || (report.separation && report.separation->certified));
  t.separation_lower = report.separation ? report.separation->lower : 0;
  state.counters["solved"] = t.solved;
}
void formation_sizes(benchmark::internal::Benchmark* b) {
  for (int zones : {0, 1})
    for (int mirrored : {0, 1})
      for (int n = 1; n <= 256; n *= 2) b->Args({n, zones, mirrored});
}
BENCHMARK(BM_Formation)->Apply(formation_sizes)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void sizes(benchmark::internal::Benchmark* b) {
  for (int n = 2; n <= 256; n *= 2) b->Args({n, 0});
  for (int m : {10, 20, 50, 100, 200}) b->Args({8, m});
}
BENCHMARK(BM_Plan)->Apply(sizes)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Captures each run's real time for the table.
class TableReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      const auto args = r.benchmark_name();
      int n = 0, m = 0;
      int zones = 0, mirrored = 0;
      if (std::sscanf(args.c_str(), "BM_Plan/%d/%d", &n, &m) == 2) g_timings[{n, m}].plan_seconds = r.GetAdjustedRealTime() / 1e3;
      if (std::sscanf(args.c_str(), "BM_Formation/%d/%d/%d", &n, &zones, &mirrored) == 3)
        g_formation[{n, zones, mirrored}].plan_seconds = r.GetAdjustedCPUTime() / 1e3;
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

void print_formation_table() {
  if (g_formation.empty()) return;
  std::printf("\n%6s %6s %9s %12s %14s %14s %14s %8s\n", "N", "zones", "mirrored", "CPU [s]", "per UAV [ms]",
              "x lone UAV", "sep. lower", "solved");
  for (const auto& [key, t] : g_formation) {
    const auto lone = g_formation.find({1, key[1], key[2]});
    const double ratio = lone == g_formation.end() ? NAN : t.plan_seconds / key[0] / lone->second.plan_seconds;
    std::printf("%6d %6s %9s %12.3f %14.2f %14.2f %14.6g %8s\n", key[0], key[1] ? "yes" : "no", key[2] ? "yes" : "no",
                t.plan_seconds, 1e3 * t.plan_seconds / key[0], ratio, t.separation_lower, t.solved ? "yes" : "NO");
  }
  for (int zones : {0, 1})
    for (int mirrored : {0, 1}) {
      const auto n2 = g_formation.find({2, zones, mirrored}), n256 = g_formation.find({256, zones, mirrored});
      if (n2 == g_formation.end() || n256 == g_formation.end()) continue;
      std::printf("formation (zones %s, mirrored %s): log-log slope in N (2 -> 256): %.3f (goal <= 1.1)\n",
                  zones ? "yes" : "no", mirrored ? "yes" : "no",
                  std::log(n256->second.plan_seconds / n2->second.plan_seconds) / std::log(128.0));
    }
}

void print_table() {
  print_formation_table();
  if (g_timings.empty()) return;
  std::printf("\n%6s %6s %12s %14s %22s %8s\n", "N", "M", "plan [s]", "per UAV [ms]", "clearance checks/UAV", "solved");
  for (const auto& [key, t] : g_timings) {
    // With no zones a clearance check is trivial: no ratio to show.
    const std::string checks = key.second == 0 ? "-" : std::to_string(std::lround(t.plan_seconds / key.first / t.clearance_seconds));
    std::printf("%6d %6d %12.3f %14.2f %22s %8s\n", key.first, key.second, t.plan_seconds, 1e3 * t.plan_seconds / key.first,
                checks.c_str(), t.solved ? "yes" : "NO");
  }
  const auto slope = [](double x0, double y0, double x1, double y1) { return std::log(y1 / y0) / std::log(x1 / x0); };
  const Timing& n2 = g_timings[{2, 0}];
  const Timing& n256 = g_timings[{256, 0}];
  const Timing& m10 = g_timings[{8, 10}];
  const Timing& m200 = g_timings[{8, 200}];
  std::printf("log-log slope in N (2 -> 256, M = 0): %.3f (goal <= 1.1)\n", slope(2, n2.plan_seconds, 256, n256.plan_seconds));
  std::printf("log-log slope in M (10 -> 200, N = 8): %.3f (goal <= 0.5)\n", slope(10, m10.plan_seconds, 200, m200.plan_seconds));
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  TableReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  print_table();
  benchmark::Shutdown();
}
