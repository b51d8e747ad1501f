// Hermite construction per path (four branches, their closed-form bending energies and the
// choice), binary64, on random pose pairs.
#include "hermite.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

std::vector<phplan::HermiteData> random_data(int n) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> pos(-50, 50), ang(-3.14159, 3.14159), speed(5, 60);
  std::vector<phplan::HermiteData> out;
  for (int i = 0; i < n; ++i)
    out.push_back(phplan::pose_hermite({pos(rng), pos(rng), ang(rng)}, {pos(rng), pos(rng), ang(rng)}, speed(rng), speed(rng)));
  return out;
}

void BM_HermiteLeastEnergy(benchmark::State& state) {
  const auto data = random_data(1024);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(phplan::hermite_branches(data[i++ % data.size()]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_HermiteLeastEnergy);

}  // namespace

BENCHMARK_MAIN();
