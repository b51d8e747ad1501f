// Certified 3D curvature, climb and clearance decisions against 1000-sample floating checks of
// the same curves, in one run (target: certified <= 1x sampled). BM_SpatialRatio and
// BM_SpatialClearanceRatio time both over the same curves and report their ratios as counters.
#include "spatial_certificates.h"
#include "spatial_clearance.h"
#include "spatial_hermite.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <time.h>

namespace {

using namespace phplan;

constexpr double kKappaMax = 1.0 / 3;
constexpr double kClimbDeg = 20, kDescentDeg = 20;

std::vector<SpatialPHQuintic<double>> random_paths(int n, unsigned seed = 7) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1, 1), pos(20, 40), height(-8, 8), speed(25, 50), angle(0, 6.283);
  const auto direction = [&] {
    const Vec3<double> d{unit(rng), unit(rng), 0.3 * unit(rng)};
    return d / std::sqrt(norm2(d));
  };
  std::vector<SpatialPHQuintic<double>> out;
  for (int i = 0; i < n; ++i) {
    const SpatialHermiteData d{{0, 0, 0}, {pos(rng), pos(rng), height(rng)}, speed(rng) * direction(), speed(rng) * direction()};
    out.push_back(spatial_hermite(d, angle(rng), angle(rng)));
  }
  return out;
}

const std::vector<SpatialPHQuintic<double>>& paths() {
  static const auto p = random_paths(256);
  return p;
}

// The cheapest pointwise forms: kappa^2 = 4 |(y, z) of A* A'|^2 / sigma^4, sin gamma = z' / sigma.
bool sampled_curvature_ok(const SpatialPHQuintic<double>& c, double kmax, int n) {
  for (int i = 0; i <= n; ++i) {
    const double t = double(i) / n;
    const Quaternion<double> a = c.preimage_at(t), b = conj(a) * c.preimage_derivative_at(t);
    const double s = norm2(a);
    if (4 * (b.y * b.y + b.z * b.z) > kmax * kmax * s * s * s * s) return false;
  }
  return true;
}

bool sampled_climb_ok(const SpatialPHQuintic<double>& c, double descent_deg, double climb_deg, int n) {
  const double up = std::sin(climb_deg * std::numbers::pi / 180), down = std::sin(descent_deg * std::numbers::pi / 180);
  for (int i = 0; i <= n; ++i) {
    const Quaternion<double> a = c.preimage_at(double(i) / n);
    const double s = norm2(a), zp = rotate_i(a).z;
    if (zp > up * s || -zp > down * s) return false;
  }
  return true;
}

void BM_SpatialCurvatureSampled1000(benchmark::State& state) {
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sampled_curvature_ok(paths()[i++ % 256], kKappaMax, 1000));
}
BENCHMARK(BM_SpatialCurvatureSampled1000);

void BM_SpatialCurvatureCertifiedDecision(benchmark::State& state) {
  std::size_t i = 0;
  long nodes = 0;
  for (auto _ : state) nodes += decide_spatial_curvature(paths()[i++ % 256], kKappaMax).nodes;
  state.counters["nodes"] = benchmark::Counter(double(nodes), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_SpatialCurvatureCertifiedDecision);

void BM_SpatialCurvatureCertifiedEnclosure1e9(benchmark::State& state) {
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(certify_spatial_curvature(paths()[i++ % 256], kKappaMax));
}
BENCHMARK(BM_SpatialCurvatureCertifiedEnclosure1e9);

void BM_ClimbSampled1000(benchmark::State& state) {
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sampled_climb_ok(paths()[i++ % 256], kDescentDeg, kClimbDeg, 1000));
}
BENCHMARK(BM_ClimbSampled1000);

void BM_ClimbCertifiedDecision(benchmark::State& state) {
  std::size_t i = 0;
  long nodes = 0;
  for (auto _ : state) nodes += decide_climb(paths()[i++ % 256], kDescentDeg, kClimbDeg).nodes;
  state.counters["nodes"] = benchmark::Counter(double(nodes), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ClimbCertifiedDecision);

void BM_ClimbCertifiedEnclosure1e9(benchmark::State& state) {
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(certify_climb(paths()[i++ % 256], kDescentDeg, kClimbDeg));
}
BENCHMARK(BM_ClimbCertifiedEnclosure1e9);

// certified decision time / 1000-sample time over all 256 curves, both measured here.
// This thread's CPU time (the machine is shared; wall time would count the others' work).
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
template <class F>
double seconds(const F& f, const std::vector<SpatialPHQuintic<double>>& curves = paths()) {
  const double start = cpu_seconds();
  for (int r = 0; r < 20; ++r)
    for (const auto& c : curves) f(c);
  return cpu_seconds() - start;
}
void BM_SpatialRatio(benchmark::State& state) {
  double curvature = 0, climb = 0;
  int agree = 0;
  for (auto _ : state) {
    curvature = seconds([](const auto& c) { benchmark::DoNotOptimize(decide_spatial_curvature(c, kKappaMax)); }) /
                seconds([](const auto& c) { benchmark::DoNotOptimize(sampled_curvature_ok(c, kKappaMax, 1000)); });
    climb = seconds([](const auto& c) { benchmark::DoNotOptimize(decide_climb(c, kDescentDeg, kClimbDeg)); }) /
            seconds([](const auto& c) { benchmark::DoNotOptimize(sampled_climb_ok(c, kDescentDeg, kClimbDeg, 1000)); });
    agree = 0;
    for (const auto& c : paths())
      agree += decide_spatial_curvature(c, kKappaMax).holds == sampled_curvature_ok(c, kKappaMax, 1000);
  }
  state.counters["curvature_certified_over_sampled"] = curvature;
  state.counters["climb_certified_over_sampled"] = climb;
  state.counters["curvature_verdicts_agreeing"] = agree;
}
BENCHMARK(BM_SpatialRatio)->Iterations(5)->Unit(benchmark::kMillisecond);

// ---- clearance ---------------------------------------------------------------------------

constexpr double kMargin = 3;

// Twelve prisms over the paths' region: boxes and cylinders, unbounded, with a ceiling below
// the paths' start (flown over), a floor above (flown under), or both (a slab).
const std::vector<Prism>& prisms() {
  static const std::vector<Prism> z = [] {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> at(0, 40), size(1.5, 4), level(-12, 12), thick(3, 10);
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<Prism> out;
    for (int k = 0; k < 12; ++k) {
      const double x = at(rng), y = at(rng), h = size(rng), lo = level(rng), hi = lo + thick(rng);
      const Zone footprint = k % 2 ? Zone(DiscZone{{x, y}, h})
                                   : Zone(PolygonZone{{{x - h, y - h}, {x + h, y - h}, {x + h, y + h}, {x - h, y + h}}});
      const AltitudeRange ranges[4] = {{-inf, inf}, {-inf, hi}, {lo, inf}, {lo, hi}};
      out.push_back({footprint, ranges[k % 4]});
    }
    return out;
  }();
  return z;
}

// The sampled check's signed distance in binary64: the planar one (crossing test, nearest
// edge) composed with the vertical one.
double planar_signed_distance(double x, double y, const Zone& zone) {
  if (const auto* d = std::get_if<DiscZone>(&zone)) return std::hypot(x - d->center.re, y - d->center.im) - d->radius;
  const auto& v = std::get<PolygonZone>(zone).vertices;
  double best = std::numeric_limits<double>::infinity();
  bool inside = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    const double ex = v[i].re - v[j].re, ey = v[i].im - v[j].im, qx = x - v[j].re, qy = y - v[j].im;
    const double l = std::clamp((qx * ex + qy * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    best = std::min(best, std::hypot(qx - l * ex, qy - l * ey));
    if ((v[i].im > y) != (v[j].im > y) && x < v[j].re + (y - v[j].im) * ex / ey) inside = !inside;
  }
  return inside ? -best : best;
}
double prism_signed_distance(const Vec3<double>& q, const Prism& p) {
  const double h = planar_signed_distance(q.x, q.y, p.footprint);
  const double v = std::max(p.altitude.floor - q.z, q.z - p.altitude.ceiling);
  return h > 0 || v > 0 ? std::hypot(std::max(h, 0.0), std::max(v, 0.0)) : std::max(h, v);
}
bool sampled_clearance_ok(const SpatialPHQuintic<double>& c, int n) {
  const auto xyz = c.coordinates();
  for (int i = 0; i <= n; ++i) {
    const double t = double(i) / n;
    const Vec3<double> q{xyz[0](t), xyz[1](t), xyz[2](t)};
    for (const Prism& p : prisms())
      if (prism_signed_distance(q, p) < kMargin) return false;
  }
  return true;
}
// The decision: an infinite tolerance skips the enclosure phase.
bool certified_clearance_ok(const SpatialPHQuintic<double>& c) {
  return certify_spatial_clearance(c, prisms(), kMargin, std::numeric_limits<double>::infinity()).certified;
}

void BM_SpatialClearanceSampled1000(benchmark::State& state) {
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sampled_clearance_ok(paths()[i++ % 256], 1000));
}
BENCHMARK(BM_SpatialClearanceSampled1000);

void BM_SpatialClearanceCertifiedDecision(benchmark::State& state) {
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(certified_clearance_ok(paths()[i++ % 256]));
}
BENCHMARK(BM_SpatialClearanceCertifiedDecision);

void BM_SpatialClearanceCertifiedEnclosure1e9(benchmark::State& state) {
  std::size_t i = 0;
  long nodes = 0;
  for (auto _ : state) nodes += certify_spatial_clearance(paths()[i++ % 256], prisms(), kMargin).nodes;
  state.counters["nodes"] = benchmark::Counter(double(nodes), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_SpatialClearanceCertifiedEnclosure1e9);

void BM_SpatialClearanceRatio(benchmark::State& state) {
  double decision = 0, enclosure = 0, safe_decision = 0;
  int agree = 0, safe = 0;
  for (auto _ : state) {
    const double sampled = seconds([](const auto& c) { benchmark::DoNotOptimize(sampled_clearance_ok(c, 1000)); });
    decision = seconds([](const auto& c) { benchmark::DoNotOptimize(certified_clearance_ok(c)); }) / sampled;
    enclosure = seconds([](const auto& c) { benchmark::DoNotOptimize(certify_spatial_clearance(c, prisms(), kMargin)); }) /
                sampled;
    agree = safe = 0;
    std::vector<SpatialPHQuintic<double>> safe_curves;
    for (const auto& c : paths()) {
      const bool certified = certified_clearance_ok(c);
      agree += certified == sampled_clearance_ok(c, 1000);
      safe += certified;
      if (certified) safe_curves.push_back(c);
    }
    // On the safe curves alone the sampled check cannot stop early.
    safe_decision = seconds([](const auto& c) { benchmark::DoNotOptimize(certified_clearance_ok(c)); }, safe_curves) /
                    seconds([](const auto& c) { benchmark::DoNotOptimize(sampled_clearance_ok(c, 1000)); }, safe_curves);
  }
  state.counters["safe_decision_certified_over_sampled"] = safe_decision;
  state.counters["decision_certified_over_sampled"] = decision;
  state.counters["enclosure_certified_over_sampled"] = enclosure;
  state.counters["verdicts_agreeing"] = agree;
  state.counters["certified_safe"] = safe;
}
BENCHMARK(BM_SpatialClearanceRatio)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
