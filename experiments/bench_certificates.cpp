// Certified checks against N-sample floating checks of the same curves, in one run, and the
// false-safe rate of sampling on curves built to violate by a small amount.
#include "certificates.h"
#include "hermite.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

using namespace phplan;

std::vector<PHQuintic<double>> random_paths(int n, unsigned seed = 7) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ang(-3.14159, 3.14159), pos(20, 40), speed(25, 50);
  std::vector<PHQuintic<double>> out;
  for (int i = 0; i < n; ++i)
    out.push_back(hermite_least_energy(pose_hermite({0, 0, ang(rng)}, {pos(rng), pos(rng), ang(rng)}, speed(rng), speed(rng))));
  return out;
}

const std::vector<PHQuintic<double>>& paths() {
  static const auto p = random_paths(256);
  return p;
}

bool sampled_curvature_ok(const PHQuintic<double>& c, double kmax, int n) {
  for (int i = 0; i <= n; ++i)
    if (std::abs(c.curvature(double(i) / n)) > kmax) return false;
  return true;
}

// Zones: M squares scattered over the paths' region.
std::vector<Zone> zones(int m) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> pos(-40, 60), size(0.5, 3);
  std::vector<Zone> z;
  for (int i = 0; i < m; ++i) {
    const double x = pos(rng), y = pos(rng), s = size(rng);
    z.push_back(PolygonZone{{{x, y}, {x + s, y}, {x + s, y + s}, {x, y + s}}});
  }
  return z;
}

double point_zone_distance(const Complex<double>& p, const PolygonZone& z) {
  bool inside = false;
  double best = INFINITY;
  const auto& v = z.vertices;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].im > p.im) != (v[j].im > p.im) &&
        p.re < (v[j].re - v[i].re) * (p.im - v[i].im) / (v[j].im - v[i].im) + v[i].re)
      inside = !inside;
    const Complex<double> e = v[i] - v[j], q = p - v[j];
    const double l = std::clamp(dot(q, e) / norm2(e), 0.0, 1.0);
    best = std::min(best, std::sqrt(norm2(q - l * e)));
  }
  return inside ? 0 : best;
}

double horner(const std::vector<double>& a, double t) {
  double v = 0;
  for (std::size_t i = a.size(); i-- > 0;) v = v * t + a[i];
  return v;
}

bool sampled_clearance_ok(const PHQuintic<double>& c, const std::vector<Zone>& zs, double d, int n) {
  const auto xy = c.coordinates();
  const std::vector<double> x = xy[0].to_power(), y = xy[1].to_power();
  for (int i = 0; i <= n; ++i) {
    const double t = double(i) / n;
    const Complex<double> p{horner(x, t), horner(y, t)};
    for (const Zone& z : zs)
      if (point_zone_distance(p, std::get<PolygonZone>(z)) < d) return false;
  }
  return true;
}

void BM_CurvatureSampled(benchmark::State& state) {
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sampled_curvature_ok(paths()[i++ % 256], 1.0 / 3, state.range(0)));
}
BENCHMARK(BM_CurvatureSampled)->Arg(100)->Arg(1000)->Arg(10000);

void BM_CurvatureCertifiedDecision(benchmark::State& state) {
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(decide_curvature(paths()[i++ % 256], 1.0 / 3));
}
BENCHMARK(BM_CurvatureCertifiedDecision);

void BM_CurvatureCertifiedEnclosure1e9(benchmark::State& state) {
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(certify_curvature(paths()[i++ % 256], 1.0 / 3));
}
BENCHMARK(BM_CurvatureCertifiedEnclosure1e9);

void BM_ClearanceSampled1000(benchmark::State& state) {
  const auto zs = zones(state.range(0));
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sampled_clearance_ok(paths()[i++ % 256], zs, 1.0, 1000));
}
BENCHMARK(BM_ClearanceSampled1000)->Arg(1)->Arg(10)->Arg(100);

void BM_ClearanceCertified(benchmark::State& state) {
  const auto zs = zones(state.range(0));
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(certify_clearance(paths()[i++ % 256], zs, 1.0));
}
BENCHMARK(BM_ClearanceCertified)->Arg(1)->Arg(10)->Arg(100);

// Curves whose bound is violated by a relative 10^-k: how often does an N-sample check pass them?
void BM_FalseSafeRate(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const double violation = std::pow(10.0, -double(state.range(1)));
  int violating = 0, passed = 0;
  for (auto _ : state) {
    violating = passed = 0;
    for (const auto& c : paths()) {
      const double kmax = certify_curvature(c, 0).lower * (1 - violation);
      ++violating;
      passed += sampled_curvature_ok(c, kmax, n);
    }
  }
  state.counters["false_safe_rate"] = double(passed) / violating;
}
BENCHMARK(BM_FalseSafeRate)->ArgsProduct({{100, 1000, 10000}, {4, 6}})->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
