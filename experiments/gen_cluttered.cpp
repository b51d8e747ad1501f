// Writes cluttered fleets (cluttered_fleet.h) for `phplan sweep`: DIR/cluttered-<seed>.json, the
// scenario, and DIR/known/cluttered-<seed>.json, its known solution (a report that
// `phplan verify DIR/cluttered-<seed>.json DIR/known/cluttered-<seed>.json` accepts). Case k
// has seed SEED + k, so a case is the same whatever COUNT is.
//
//   gen_cluttered DIR [--count N] [--seed SEED] [--min-uavs A] [--max-uavs B]
#include "cluttered_fleet.h"
#include "plan_output.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>

using namespace phplan;

int main(int argc, char** argv) {
  CLI::App app{"cluttered fleets around a known equal-length solution, as scenario files"};
  std::string dir;
  int count = 10;
  unsigned seed = 1;
  bench::ClutteredOptions options;
  app.add_option("dir", dir, "output directory (created when missing)")->required();
  app.add_option("--count", count, "number of cases")->check(CLI::Range(1, 100000));
  app.add_option("--seed", seed, "seed of the first case");
  app.add_option("--min-uavs", options.min_uavs, "fewest UAVs in a fleet")->check(CLI::Range(1, 64));
  app.add_option("--max-uavs", options.max_uavs, "most UAVs in a fleet")->check(CLI::Range(1, 64));
  CLI11_PARSE(app, argc, argv);
  if (options.min_uavs > options.max_uavs) {
    std::cerr << "gen_cluttered: --min-uavs " << options.min_uavs << " exceeds --max-uavs " << options.max_uavs << "\n";
    return 2;
  }
  try {
    PlanOutputs scenarios, solutions;
    for (int k = 0; k < count; ++k) {
      const bench::ClutteredCase c = bench::cluttered_fleet(seed + static_cast<unsigned>(k), options);
      const std::string file = c.scenario.name + ".json";
      scenarios.files.emplace_back(file, bench::scenario_json(c.scenario).dump(2) + "\n");
      solutions.files.emplace_back(file, to_ordered_json(c.solution).dump(2) + "\n");
      std::printf("%s: %zu UAVs, %zu zones, common length %.6f\n", file.c_str(), c.scenario.uavs.size(),
                  c.scenario.zones.size(), c.common_length);
    }
    write_outputs(dir + "/known", solutions);
    write_outputs(dir, scenarios);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "gen_cluttered: " << e.what() << "\n";
    return 3;
  }
}
