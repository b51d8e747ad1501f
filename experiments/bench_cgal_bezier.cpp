// phplan's certified clearance decision against CGAL's own Bézier machinery, on the same
// curves and zones, in one run.
//
// The question both answer exactly: does the path meet a polygon zone? Every path starts and
// ends outside every zone, so "meets the closed polygon" is "meets one of its edges", which
// CGAL answers with Arr_Bezier_curve_traits_2 (CORE algebraic numbers): the quintic's exact
// rational control points and each edge (a degree-1 Bézier curve) are split into x-monotone
// pieces and intersected pairwise. phplan answers it with certify_clearance at d_s = 0 on the
// signed distance ("never inside a zone"). The two differ only for a path touching an edge from
// outside without entering (CGAL: meets, phplan: clear), which these cases never do.
//
// Only d_s = 0 is comparable. For d_s > 0 CGAL would need the offsets r ± d_s N, which are
// rational (weighted) degree-9 curves, or the polygons inflated by d_s, whose boundaries have
// circular arcs; Arr_Bezier_curve_traits_2 represents neither (it takes polynomial Bézier
// curves only), and no other CGAL traits class holds both a quintic and a circular arc as
// Bézier pieces.
#include "certificates.h"
#include "hermite.h"

#include <CGAL/Arr_Bezier_curve_traits_2.h>
#include <CGAL/CORE_algebraic_number_traits.h>
#include <CGAL/Cartesian.h>
#include <benchmark/benchmark.h>
#include <boost/iterator/function_output_iterator.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace phplan;

using Nt_traits = CGAL::CORE_algebraic_number_traits;
using CoreRational = Nt_traits::Rational;
using Rat_kernel = CGAL::Cartesian<CoreRational>;
using Alg_kernel = CGAL::Cartesian<Nt_traits::Algebraic>;
using Rat_point = Rat_kernel::Point_2;
using Traits = CGAL::Arr_Bezier_curve_traits_2<Rat_kernel, Alg_kernel, Nt_traits>;
using Bezier = Traits::Curve_2;
using XBezier = Traits::X_monotone_curve_2;

constexpr double kPi = 3.14159265358979323846;
constexpr int kCurves = 32;

struct Case {
  PHQuintic<double> curve;
  std::vector<Zone> zones;
  std::vector<Rat_point> control;  // the exact control points of `curve`, CGAL's input
  std::array<double, 4> control_box;
};

CoreRational core(const Rational& q) { return CoreRational(q.get_mpq_t()); }

// A convex polygon inscribed in the circle (c, radius): 4 or 5 vertices at jittered angles.
PolygonZone polygon(std::mt19937_64& rng, Complex<double> c, double radius) {
  std::uniform_real_distribution<double> unit(0, 1);
  const int n = unit(rng) < 0.5 ? 4 : 5;
  const double start = 2 * kPi * unit(rng);
  PolygonZone z;
  for (int k = 0; k < n; ++k) {
    const double a = start + 2 * kPi * (k + 0.4 * (unit(rng) - 0.5)) / n;
    z.vertices.push_back({c.re + radius * std::cos(a), c.im + radius * std::sin(a)});
  }
  return z;
}

// A square of side `side` whose edge nearest the path runs along its tangent at t, `offset`
// from r(t) (negative: the edge cuts into the path), on the side the path bends away from,
// so the path only just misses it or only just dips into it.
PolygonZone contact_square(const PHQuintic<double>& curve, double t, double offset, double side) {
  const Complex<double> p = curve.point(t), tangent = curve.unit_tangent(t);
  // N is the right-hand normal and a left turn (kappa > 0) bends away from it.
  const Complex<double> away = (curve.curvature(t) > 0 ? 1.0 : -1.0) * curve.unit_normal(t);
  const Complex<double> a = p + offset * away - (side / 2) * tangent, b = a + side * tangent;
  return PolygonZone{{a, b, b + side * away, a + side * away}};
}

// One configuration: m zones per path, random convex polygons near it or (near_contact) one
// square 1e-6 from it.
struct Config {
  const char* name;
  int m;
  bool near_contact;
};
constexpr Config kConfigs[] = {{"M=1", 1, false}, {"M=10", 10, false}, {"M=1,1e-6", 1, true}};

// Random least-energy Hermite quintics (chord 10-60) with zones placed beside points of the
// path (t in [0.15, 0.85]). Random polygons: even-numbered curves get one zone centred close
// to the path (they mostly cross it), the others only zones 0.05-3 clear of it by their
// circumcircles (they mostly do not; the curve may still bend into one). Near contact:
// even-numbered curves dip 1e-6 into their square, the others miss it by 1e-6. The exact
// deciders give the labels.
std::vector<Case> make_cases(const Config& config, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Case> cases;
  for (int i = 0; i < kCurves; ++i) {
    const double chord = 10 + 50 * unit(rng), phi = 2 * kPi * unit(rng);
    const Pose from{0, 0, phi + 2.4 * (unit(rng) - 0.5)};
    const Pose to{chord * std::cos(phi), chord * std::sin(phi), phi + 2.4 * (unit(rng) - 0.5)};
    Case c;
    c.curve = hermite_least_energy(
        pose_hermite(from, to, chord * (0.7 + 0.6 * unit(rng)), chord * (0.7 + 0.6 * unit(rng))));
    const Complex<double> ends[2] = {c.curve.point(0), c.curve.point(1)};
    while (static_cast<int>(c.zones.size()) < config.m) {
      const double t = 0.15 + 0.7 * unit(rng), radius = 0.5 + 2.5 * unit(rng);
      const bool crossing = i % 2 == 0 && c.zones.empty();
      Complex<double> centre;
      PolygonZone zone;
      if (config.near_contact) {
        zone = contact_square(c.curve, t, crossing ? -1e-6 : 1e-6, radius);
        centre = 0.5 * (zone.vertices[0] + zone.vertices[2]);
      } else {
        const double side = unit(rng) < 0.5 ? -1 : 1;
        const double offset = crossing ? radius * (unit(rng) - 0.5) : side * (radius + 0.05 + 2.95 * unit(rng));
        centre = c.curve.point(t) + offset * c.curve.unit_normal(t);
        zone = polygon(rng, centre, radius);
      }
      // Both ends outside the circumcircle (radius at most `radius`), so outside the zone.
      if (std::none_of(std::begin(ends), std::end(ends),
                       [&](const Complex<double>& e) { return std::sqrt(norm2(e - centre)) <= radius + 0.01; }))
        c.zones.push_back(std::move(zone));
    }
    c.control_box = {INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (const Complex<Rational>& p : c.curve.convert<Rational>().control_points()) {
      c.control.emplace_back(core(p.re), core(p.im));
      // Rounded outward, so the box contains the exact control polygon.
      c.control_box[0] = std::min(c.control_box[0], std::nextafter(p.re.get_d(), -INFINITY));
      c.control_box[1] = std::min(c.control_box[1], std::nextafter(p.im.get_d(), -INFINITY));
      c.control_box[2] = std::max(c.control_box[2], std::nextafter(p.re.get_d(), INFINITY));
      c.control_box[3] = std::max(c.control_box[3], std::nextafter(p.im.get_d(), INFINITY));
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

std::vector<XBezier> x_monotone(const Traits& traits, const Bezier& b) {
  std::vector<XBezier> out;
  traits.make_x_monotone_2_object()(b, boost::make_function_output_iterator([&](const auto& piece) {
    if (const XBezier* x = boost::get<XBezier>(&piece)) out.push_back(*x);
  }));
  return out;
}

// CGAL: does the quintic meet a zone edge? A fresh traits object per decision, since its
// caches (vertical tangencies, intersections per curve pair) would otherwise answer repeats.
// The caches key a curve by its address, so every curve is kept alive until the traits go: a
// freed edge's address reused by the next edge would return the freed one's intersections.
// An edge whose box misses the control polygon's box cannot meet the curve and is skipped
// (this only spares CGAL work); the first intersection found decides.
bool cgal_meets(const Case& c) {
  std::vector<Bezier> edges;
  for (const Zone& z : c.zones) {
    const auto& v = std::get<PolygonZone>(z).vertices;
    for (std::size_t k = 0; k < v.size(); ++k) {
      const Complex<double> a = v[k], b = v[(k + 1) % v.size()];
      if (std::max(a.re, b.re) < c.control_box[0] || std::min(a.re, b.re) > c.control_box[2] ||
          std::max(a.im, b.im) < c.control_box[1] || std::min(a.im, b.im) > c.control_box[3])
        continue;
      const Rat_point ends[2] = {Rat_point(CoreRational(a.re), CoreRational(a.im)),
                                 Rat_point(CoreRational(b.re), CoreRational(b.im))};
      edges.emplace_back(std::begin(ends), std::end(ends));
    }
  }
  const Bezier quintic(c.control.begin(), c.control.end());
  const Traits traits;
  const auto intersect = traits.intersect_2_object();
  const std::vector<XBezier> path = x_monotone(traits, quintic);
  for (const Bezier& edge : edges)
    for (const XBezier& e : x_monotone(traits, edge))
      for (const XBezier& p : path) {
        bool hit = false;
        intersect(p, e, boost::make_function_output_iterator([&](const auto&) { hit = true; }));
        if (hit) return true;
      }
  return false;
}

// phplan: the clearance certificate at d_s = 0 on the signed distance: certified proves the
// path never inside a zone, a witness proves a point of it inside one; neither is undecided
// (only at exact contact with an edge's end point).
std::optional<bool> phplan_meets(const Case& c, double tolerance) {
  const ClearanceCertificate cert = certify_clearance(c.curve, c.zones, 0.0, tolerance);
  if (cert.certified) return false;
  if (cert.witness_t) return true;
  return std::nullopt;
}

// The default tolerance also encloses the minimum signed distance to 1e-9; an infinite one
// asks for no enclosure, so the branch and bound refines only until the sign is decided.
constexpr double kEnclosure = 1e-9, kDecisionOnly = INFINITY;

enum Method { kCgal, kPhplanEnclosure, kPhplanDecision };
constexpr const char* kMethodNames[] = {"cgal", "phplan_1e-9", "phplan_decision"};
constexpr const char* kSubsetNames[] = {"meets", "clear"};

std::optional<bool> decide(int method, const Case& c) {
  if (method == kCgal) return cgal_meets(c);
  return phplan_meets(c, method == kPhplanEnclosure ? kEnclosure : kDecisionOnly);
}

std::string benchmark_name(int method, const Config& config, int subset) {
  return std::string(kMethodNames[method]) + "/" + config.name + "/" + kSubsetNames[subset];
}

void run_decisions(benchmark::State& state, int method, const std::vector<const Case*>& subset) {
  for (auto _ : state)
    for (const Case* c : subset) benchmark::DoNotOptimize(decide(method, *c));
  // Seconds of CPU time per decision.
  state.counters["per_decision"] = benchmark::Counter(
      static_cast<double>(subset.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Console output as usual, plus the per-decision times kept for the summary table (the median
// when repetitions are asked for).
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Iteration || r.aggregate_name == "median")
        per_decision_[r.run_name.str()] = r.counters.at("per_decision").value;
  }
  double get(const std::string& name) const {
    const auto it = per_decision_.find(name);
    return it == per_decision_.end() ? NAN : it->second;
  }

 private:
  std::map<std::string, double> per_decision_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  // Every decider on every case before timing, which also labels the cases by CGAL's answer;
  // a disagreement (or an undecided phplan answer) is a bug in one of them.
  const auto show = [](const std::optional<bool>& r) { return r ? (*r ? "meets" : "clear") : "undecided"; };
  std::vector<std::vector<Case>> cases;
  std::vector<std::array<std::vector<const Case*>, 2>> labelled;  // [config][0: meets, 1: clear]
  int bad = 0;
  for (const Config& config : kConfigs) {
    cases.push_back(make_cases(config, 20240u + static_cast<unsigned>(cases.size())));
    auto& split = labelled.emplace_back();
    for (std::size_t i = 0; i < cases.back().size(); ++i) {
      const Case& c = cases.back()[i];
      const std::optional<bool> cgal = decide(kCgal, c), enclosure = decide(kPhplanEnclosure, c),
                                decision = decide(kPhplanDecision, c);
      if (enclosure != cgal || decision != cgal) {
        ++bad;
        std::printf("DISAGREEMENT %s case %zu: CGAL %s, phplan 1e-9 %s, phplan decision %s\n", config.name, i,
                    show(cgal), show(enclosure), show(decision));
      }
      split[*cgal ? 0 : 1].push_back(&c);
    }
  }
  std::printf("agreement check: %d disagreement(s) over %zu cases\n", bad, std::size(kConfigs) * kCurves);

  for (std::size_t k = 0; k < std::size(kConfigs); ++k)
    for (int s = 0; s < 2; ++s)
      for (int method : {kCgal, kPhplanEnclosure, kPhplanDecision})
        if (!labelled[k][s].empty())
          benchmark::RegisterBenchmark(benchmark_name(method, kConfigs[k], s).c_str(), run_decisions, method,
                                       labelled[k][s])
              ->Unit(method == kCgal ? benchmark::kMillisecond : benchmark::kMicrosecond);
  SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  // CPU time per decision; "all" weighs the two subsets by their sizes.
  std::printf("\n%-9s %-6s %5s %12s %14s %16s %11s %11s\n", "config", "subset", "cases", "CGAL", "phplan 1e-9",
              "phplan decision", "ratio 1e-9", "ratio dec.");
  const auto row = [](const char* config, const char* subset, std::size_t n, const double* t) {
    std::printf("%-9s %-6s %5zu %9.3f ms %11.2f us %13.2f us %10.0fx %10.0fx\n", config, subset, n, t[0] * 1e3,
                t[1] * 1e6, t[2] * 1e6, t[0] / t[1], t[0] / t[2]);
  };
  for (std::size_t k = 0; k < std::size(kConfigs); ++k) {
    double all[3] = {0, 0, 0};
    for (int s = 0; s < 2; ++s) {
      const std::size_t n = labelled[k][s].size();
      if (n == 0) continue;
      double t[3];
      for (int method : {kCgal, kPhplanEnclosure, kPhplanDecision}) {
        t[method] = reporter.get(benchmark_name(method, kConfigs[k], s));
        all[method] += t[method] * static_cast<double>(n) / kCurves;
      }
      row(kConfigs[k].name, kSubsetNames[s], n, t);
    }
    row(kConfigs[k].name, "all", kCurves, all);
  }
  return bad == 0 ? 0 : 2;
}
