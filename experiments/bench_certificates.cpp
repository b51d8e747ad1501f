// Certified checks against N-sample floating checks of the same curves, in one run, and the
// false-safe rate of sampling on curves built to violate by a small amount.
#include "certificates.h"
#include "cpu_time.h"
#include "hermite.h"
#include "spatial_separation.h"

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

// Separation's exact fallback against the interval-only path, on the same pairs in one run:
// each pair is decided once with the requirement on its minimum (a touch: only the exact
// fallback can decide it) and once 1e-6 below it (intervals decide). Families (the argument):
// 0, mirrored copies touching (one parameter: f(t, t), degree 10); 1, a straight flight passing
// under a dip at unequal speeds, touching (the resultant route, degree 20); 2, random pairs
// asked the midpoint of their 1e-12 enclosure (the resultant route, degree <= 100; the
// fallback runs where intervals cannot decide, about a third of them).
// BM_SpatialSeparationExactFallback: the same families in 3D (spatial_cases).
template <class Curve>
struct SeparationCase {
  Curve a, b;
  double on_minimum, below;
  SeparationSpeeds speeds;
};

std::vector<SeparationCase<PHQuintic<double>>> separation_cases(int family) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  const auto dyadic = [&](double lo, double hi) { return std::ldexp(std::round(std::ldexp(lo + (hi - lo) * u(rng), 5)), -5); };
  std::vector<SeparationCase<PHQuintic<double>>> out;
  for (int i = 0; i < 16; ++i) {
    const double c = dyadic(0.5, 1.25), q = dyadic(0.1, 0.75), x0 = dyadic(-2, 2), y0 = dyadic(-2, 2);
    const PHQuintic<double> dip({x0, y0}, {c, -q}, {c, 0}, {c, q});  // least y = y0 - c q / 2 at t = 1/2
    const double lowest = y0 - c * q / 2, d = dyadic(0.25, 1);
    if (family == 0) {
      const PHQuintic<double> mirror({x0, 2 * lowest - y0 - d}, {c, q}, {c, 0}, {c, -q});
      out.push_back({dip, mirror, d, d - 1e-6, {1, 1}});
    } else if (family == 1) {
      // The line at speed 2 from x_b(1/2) - 2 s_b(1/2) = x0 - c^2 / 2 - q^2 / 2 meets x_b(1/2) at tau = s_b(1/2).
      const PHQuintic<double> line({x0 - c * c / 2 - q * q / 2, lowest - d}, {2, 0}, {2, 0}, {2, 0});
      out.push_back({line, dip, d, d - 1e-6, {2, 1}});
    } else {
      std::uniform_real_distribution<double> w(-2, 2);
      const PHQuintic<double> a({w(rng), w(rng)}, {w(rng), w(rng)}, {w(rng), w(rng)}, {w(rng), w(rng)});
      const PHQuintic<double> b({a.start().re + 0.75 * w(rng), a.start().im + 0.75 * w(rng)}, {w(rng), w(rng)},
                                {w(rng), w(rng)}, {w(rng), w(rng)});
      const SeparationCertificate e = certify_separation(a, b, 0, 1e-12);
      if (e.lower < 1e-3) continue;
      out.push_back({a, b, 0.5 * (e.lower + e.upper), e.lower - 1e-6, {1, 1}});
    }
  }
  return out;
}

// Spatial pairs, families as above: 0, a curve peaking at t = 1/2 (a = c, ax = e,
// ay = q (2t - 1), az = 0: z(1/2) = z0 + c q / 2) and its mirror (ax, a, 0, ay) in a horizontal
// plane touching it from above; 1, a straight flight over the peak at twice its speed, from
// x(1/2) - 2 s(1/2) = x0 - (c^2 + e^2) / 2 - q^2 / 2; 2, random pairs.
std::vector<SeparationCase<SpatialPHQuintic<double>>> spatial_cases(int family) {
  using Q = Quaternion<double>;
  using Curve = SpatialPHQuintic<double>;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  const auto dyadic = [&](double lo, double hi) { return std::ldexp(std::round(std::ldexp(lo + (hi - lo) * u(rng), 5)), -5); };
  std::vector<SeparationCase<Curve>> out;
  for (int i = 0; i < 16; ++i) {
    const double c = dyadic(0.5, 1.25), e = dyadic(-0.5, 0.5), q = dyadic(0.1, 0.75), x0 = dyadic(-2, 2), y0 = dyadic(-2, 2),
                 z0 = dyadic(0, 2), d = dyadic(0.25, 1);
    const Curve peak({x0, y0, z0}, Q(c, e, -q, 0), Q(c, e, 0, 0), Q(c, e, q, 0));
    if (family == 0) {
      const Curve mirror({x0, y0, z0 + c * q + d}, Q(e, c, 0, -q), Q(e, c, 0, 0), Q(e, c, 0, q));
      out.push_back({peak, mirror, d, d - 1e-6, {1, 1}});
    } else if (family == 1) {
      const Curve line({x0 - (c * c + e * e) / 2 - q * q / 2, y0 - e * q / 2, z0 + c * q / 2 + d}, Q(2, 0, 0, 0), Q(2, 0, 0, 0),
                       Q(2, 0, 0, 0));
      out.push_back({line, peak, d, d - 1e-6, {2, 1}});
    } else {
      std::uniform_real_distribution<double> w(-2, 2);
      const auto quaternion = [&] { return Q(w(rng), w(rng), w(rng), w(rng)); };
      const Curve a({w(rng), w(rng), w(rng)}, quaternion(), quaternion(), quaternion());
      const Curve b({a.start().x + 0.75 * w(rng), a.start().y + 0.75 * w(rng), a.start().z + 0.75 * w(rng)}, quaternion(),
                    quaternion(), quaternion());
      const SeparationCertificate r = certify_spatial_separation(std::span(&a, 1), std::span(&b, 1), 0, 1e-12);
      if (r.lower < 1e-3) continue;
      out.push_back({a, b, 0.5 * (r.lower + r.upper), r.lower - 1e-6, {1, 1}});
    }
  }
  return out;
}

// Each case decided near its minimum (timed as the fallback) and below it (intervals alone).
template <class Curve, class Certify>
void measure_exact_fallback(benchmark::State& state, const std::vector<SeparationCase<Curve>>& cases, const Certify& certify) {
  double fallback = 0, intervals = 0;
  long exact = 0, pairs = 0;
  for (auto _ : state) {
    for (const SeparationCase<Curve>& c : cases) {
      const double t0 = bench::cpu_seconds();
      const SeparationCertificate near = certify(c.a, c.b, c.on_minimum, c.speeds);
      const double t1 = bench::cpu_seconds();
      const SeparationCertificate clear = certify(c.a, c.b, c.below, c.speeds);
      const double t2 = bench::cpu_seconds();
      if (!(near.certified || near.witness_time) || !clear.certified) state.SkipWithError("a case is undecided or not separated");
      fallback += t1 - t0;
      intervals += t2 - t1;
      exact += near.exact_fallback;
      ++pairs;
    }
  }
  state.counters["near_ms_per_pair"] = 1e3 * fallback / pairs;
  state.counters["interval_ms_per_pair"] = 1e3 * intervals / pairs;
  state.counters["ratio"] = fallback / intervals;
  state.counters["exact_share"] = double(exact) / pairs;
}

void BM_SeparationExactFallback(benchmark::State& state) {
  measure_exact_fallback(state, separation_cases(static_cast<int>(state.range(0))),
                         [](const PHQuintic<double>& a, const PHQuintic<double>& b, double required, SeparationSpeeds speeds) {
                           return certify_separation(a, b, required, 1e-9, speeds);
                         });
}
BENCHMARK(BM_SeparationExactFallback)->DenseRange(0, 2)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_SpatialSeparationExactFallback(benchmark::State& state) {
  using Curve = SpatialPHQuintic<double>;
  measure_exact_fallback(state, spatial_cases(static_cast<int>(state.range(0))),
                         [](const Curve& a, const Curve& b, double required, SeparationSpeeds speeds) {
                           return certify_spatial_separation(std::span(&a, 1), std::span(&b, 1), required, 1e-9, speeds);
                         });
}
BENCHMARK(BM_SpatialSeparationExactFallback)->DenseRange(0, 2)->Iterations(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
