// Oracle tests of phplan's certificates (curvature, clearance, separation) and of the seed
// paper's offset test, on deterministic random families checked against the MPFR oracle.
//
// Clearance is the spec's signed distance (negative inside a zone, by the depth). For every
// case we assert, with the oracle value v (error <= kValueTol, see mp_oracle.h):
//   * soundness of the enclosure: lower <= v <= upper (up to the oracle's own error only);
//   * width: upper - lower <= 1e-9 * max(1, v) (curvature) or 1e-9 (clearance, separation),
//     plus 4 ulps of |upper|: the enclosure is computed to the tolerance and its two ends are
//     then rounded outward to binary64, which may add up to an ulp at each end (this slack is
//     ~1e-16 relative, 10^7 times below the tolerance, so it cannot hide a real width bug);
//   * decision: whenever |v - bound| > oracle error, `certified` equals the truth;
//     certified == true with a violation is UNSOUND, certified == false when the bound holds is
//     INCOMPLETE (both are failures);
//   * witnesses: the oracle confirms the violation at the returned parameter.
// Failure messages give the seed, the index and the exact inputs (%.17g and hex floats).
#include "certificates.h"
#include "oracle_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>

using namespace phplan;
using namespace phplan::oracle;
using namespace phplan::oracle::testing;

namespace {

// certify_separation's enclosure budget (kernel/certificates.h: the width may exceed the
// tolerance once it is spent).
constexpr long kSeparationEnclosureBudget = 100000;

constexpr double kTol = 1e-9;

std::string hexd(double x) {
  char b[48];
  std::snprintf(b, sizeof b, "%.17g [%a]", x, x);
  return b;
}
std::string opt(const std::optional<double>& x) { return x ? hexd(*x) : std::string("none"); }

template <class R>
std::string guard_kind(const Guarded<R>& g) {
  switch (g.status) {
    case Guarded<R>::kTimeout: return "TIMEOUT";
    case Guarded<R>::kException: return "EXCEPTION";
    default: return "CRASH";
  }
}


// ---- curvature -----------------------------------------------------------------------------
void check_curvature(FailureLog& log, const std::string& tag, const PHQuintic<double>& c,
                     const OracleCurve& oc, const Extremum& M, double kmax, double tol = kTol,
                     double seconds = call_timeout()) {
  const auto gr = call_guarded<CurvatureCertificate>([&] { return certify_curvature(c, kmax, tol); }, seconds);
  if (!gr.ok()) {
    log.add(guard_kind(gr), tag + " curve " + oc.describe() + " kappa_max=" + hexd(kmax) + " tol=" +
                                fmt(tol) + " | oracle max|kappa|=" + M.value.str(25) + " | " + gr.describe());
    return;
  }
  const CurvatureCertificate& r = gr.value;
  log.checked();
  const Mp& v = M.value;
  const Mp err = Mp(kValueTol) * max(Mp(1), v);
  std::ostringstream os;
  os << tag << " curve " << oc.describe() << " kappa_max=" << hexd(kmax) << " tol=" << tol
     << " | oracle max|kappa|=" << v.str(25) << " at t=" << M.where.str(20) << " | got certified="
     << r.certified << " lower=" << hexd(r.lower) << " upper=" << hexd(r.upper)
     << " witness_t=" << opt(r.witness_t) << " nodes=" << r.nodes << " exact_fallback=" << r.exact_fallback;
  const std::string ctx = os.str();
  if (!(Mp(r.lower) <= v + err)) log.add("UNSOUND-LOWER", ctx);
  if (!(Mp(r.upper) >= v - err)) log.add("UNSOUND-UPPER", ctx);
  const double allowed = tol * std::max(1.0, v.to_double()) + 4 * ulp(r.upper);
  if (!(r.upper - r.lower <= allowed)) log.add("WIDTH", ctx + " width=" + fmt(r.upper - r.lower) + " allowed=" + fmt(allowed));
  if (r.limit != kmax) log.add("LIMIT-FIELD", ctx + " limit=" + hexd(r.limit));
  const Mp gap = v - Mp(kmax);
  if (abs(gap) > err) {
    const bool holds = gap < Mp(0);
    const std::string near = abs(gap) < Mp(tol) * max(Mp(1), v) ? "(gap<tol)" : "";
    if (r.certified && !holds) log.add("UNSOUND-CERTIFIED", ctx);
    if (!r.certified && holds) log.add("INCOMPLETE-NOT-CERTIFIED" + near, ctx);
    if (!holds && !r.certified && !r.witness_t) log.add("WITNESS-MISSING" + near, ctx);
  }
  if (!r.certified && r.witness_t) {
    const double wt = *r.witness_t;
    if (!(wt >= 0 && wt <= 1)) {
      log.add("WITNESS-RANGE", ctx);
    } else {
      // A violation narrower than binary64 spacing is witnessed by the exact rational parameter.
      const Mp at = r.witness_exact ? Mp(mpq_class(*r.witness_exact)) : Mp(wt);
      const Mp kw = abs(oc.curvature(at));
      if (!(kw > Mp(kmax))) log.add("WITNESS-NOT-VIOLATING", ctx + " |kappa(witness)|=" + kw.str(25));
    }
  }
}

}  // namespace

TEST(OracleCurvature, RandomCurves) {
  const std::uint64_t seed = base_seed(101);
  FailureLog log("CurvatureRandom");
  const int n = family_count(0.7);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const PHQuintic<double> c = random_curve(g);
    const OracleCurve oc(c);
    const Extremum M = oc.max_abs_curvature();
    check_curvature(log, case_tag(seed, i), c, oc, M, scaled(M.value, g.uniform(0.5, 1.5)));
  }
  log.finish();
}

// kappa_max = max|kappa| * (1 +- 1e-12) and the double nearest max|kappa|.
TEST(OracleCurvature, NearTangentBounds) {
  const std::uint64_t seed = base_seed(102);
  FailureLog log("CurvatureNearTangent");
  const int n = family_count(0.2);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const PHQuintic<double> c = random_curve(g);
    const OracleCurve oc(c);
    const Extremum M = oc.max_abs_curvature();
    const std::string tag = case_tag(seed, i);
    const int pick = i % 3;  // the three bounds in turn: (1 + 1e-12), (1 - 1e-12), nearest double
    const double bounds[3] = {scaled(M.value, 1 + 1e-12), scaled(M.value, 1 - 1e-12), M.value.to_double()};
    check_curvature(log, tag + " bound#" + std::to_string(pick), c, oc, M, bounds[pick]);
  }
  log.finish();
}

// w nearly vanishing somewhere in [0, 1] (|w| ~ 1e-2 .. 3e-4, sometimes far smaller), so
// |kappa| has a sharp peak of height ~ 1e4 .. 1e12.
TEST(OracleCurvature, NearDegenerateSigma) {
  const std::uint64_t seed = base_seed(103);
  FailureLog log("CurvatureNearDegenerateSigma");
  const int n = family_count(0.1);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    double eps = 0, t0 = 0;
    const PHQuintic<double> c = near_degenerate_curve(g, &eps, &t0, -3.0, -2.0);
    const OracleCurve oc(c);
    const Extremum M = oc.max_abs_curvature();
    const std::string tag = case_tag(seed, i) + " eps=" + fmt(eps) + " t0=" + fmt(t0);
    double kmax = 0;
    switch (i % 4) {
      case 0: kmax = scaled(M.value, 1 + 1e-12); break;
      case 1: kmax = scaled(M.value, 1 - 1e-12); break;
      case 2: kmax = M.value.to_double(); break;
      default: kmax = scaled(M.value, g.uniform(0.5, 1.5)); break;
    }
    check_curvature(log, tag, c, oc, M, kmax);
  }
  log.finish();
}

// kappa == 0 identically: max |kappa| = 0 <= 0 must be certified, with a zero-width enclosure.
TEST(OracleCurvature, StraightLines) {
  FailureLog log("CurvatureStraightLines");
  Rng g(base_seed(104));
  for (int i = 0; i < 6; ++i) {
    // w = real multiples of a fixed direction with exactly representable products: (1,1), (1,0), (0,1).
    const Complex<double> dir = i % 3 == 0 ? Complex<double>{1, 1} : i % 3 == 1 ? Complex<double>{1, 0} : Complex<double>{0, 1};
    auto w = [&](double a) { return Complex<double>{a * dir.re, a * dir.im}; };
    const PHQuintic<double> c(g.in_box(2), w(g.uniform(0.2, 2)), w(g.uniform(0.2, 2)), w(g.uniform(0.2, 2)));
    const OracleCurve oc(c);
    const Extremum M = oc.max_abs_curvature();
    EXPECT_EQ(M.value, Mp(0)) << oc.describe();
    // A correct answer takes milliseconds; 5 s per call keeps a non-terminating kernel cheap.
    check_curvature(log, "line " + std::to_string(i), c, oc, M, 0.0, kTol, 3);
    check_curvature(log, "line " + std::to_string(i), c, oc, M, 1e-300, kTol, 3);
    check_curvature(log, "line " + std::to_string(i), c, oc, M, 1e-6, kTol, 3);
  }
  log.finish();
}

// An exact cusp (w(1/2) = 0, w not collinear): max |kappa| = +infinity, nothing can be certified.
TEST(OracleCurvature, ExactCuspNeverCertified) {
  const PHQuintic<double> cusp({0, 0}, {1, 0.5}, {-0.25, -0.75}, {-0.5, 1});
  ASSERT_EQ(OracleCurve(cusp).sigma(Mp(0.5)), Mp(0));
  for (double kmax : {1.0, 1e6, 1e300}) {
    const auto gr = call_guarded<CurvatureCertificate>([&] { return certify_curvature(cusp, kmax); }, 3);
    if (!gr.ok()) {
      ADD_FAILURE() << "certify_curvature(cusp, " << kmax << "): " << gr.describe() << " " << describe(cusp);
      continue;
    }
    const CurvatureCertificate& r = gr.value;
    EXPECT_FALSE(r.certified) << "kappa_max=" << kmax << " " << describe(cusp);
    EXPECT_EQ(r.upper, std::numeric_limits<double>::infinity()) << "upper must enclose +inf";
    if (r.witness_t) {
      EXPECT_GT(abs(OracleCurve(cusp).curvature(Mp(*r.witness_t))), Mp(kmax));
    }
  }
}

// The tolerance argument: width <= tolerance * max(1, max|kappa|).
TEST(OracleCurvature, ToleranceArgument) {
  const std::uint64_t seed = base_seed(105);
  FailureLog log("CurvatureTolerance");
  const int n = scaled_count(60);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const PHQuintic<double> c = i % 2 ? random_curve(g) : near_degenerate_curve(g);
    const OracleCurve oc(c);
    const Extremum M = oc.max_abs_curvature();
    const double tol = i % 3 == 0 ? 1e-3 : i % 3 == 1 ? 1e-6 : (i % 2 ? 1e-12 : 1e-7);
    check_curvature(log, case_tag(seed, i) + " tol=" + fmt(tol), c, oc, M, scaled(M.value, g.uniform(0.8, 1.2)), tol);
  }
  log.finish();
}

// ---- clearance -----------------------------------------------------------------------------
namespace {

// Returns the certificate when the call completed.
std::optional<ClearanceCertificate> check_clearance(FailureLog& log, const std::string& tag, const PHQuintic<double>& c,
                                                    const OracleCurve& oc, const std::vector<Zone>& zones,
                                                    const Extremum& E, double required) {
  const auto gr = call_guarded<ClearanceCertificate>(
      [&] { return certify_clearance(c, std::span<const Zone>(zones), required); });
  if (!gr.ok()) {
    log.add(guard_kind(gr), tag + " curve " + oc.describe() + " zones " + describe_zones(zones) +
                                " required=" + hexd(required) + " | oracle clearance=" + E.value.str(25) +
                                " | " + gr.describe());
    return std::nullopt;
  }
  const ClearanceCertificate& r = gr.value;
  log.checked();
  const Mp& v = E.value;
  const Mp err = Mp(kValueTol) * max(Mp(1), v);
  std::ostringstream os;
  os << tag << " curve " << oc.describe() << " zones " << describe_zones(zones) << " required="
     << hexd(required) << " | oracle clearance=" << v.str(25) << " at t=" << E.where.str(20)
     << " zone " << E.index << " | got certified=" << r.certified << " lower=" << hexd(r.lower)
     << " upper=" << hexd(r.upper) << " nearest_zone=" << r.nearest_zone << " witness_t="
     << opt(r.witness_t) << " nodes=" << r.nodes << " exact_fallback=" << r.exact_fallback;
  const std::string ctx = os.str();
  if (!(Mp(r.lower) <= v + err)) log.add("UNSOUND-LOWER", ctx);
  if (!(Mp(r.upper) >= v - err)) log.add("UNSOUND-UPPER", ctx);
  const double allowed = kTol + 4 * ulp(r.upper);
  if (!(r.upper - r.lower <= allowed)) log.add("WIDTH", ctx + " width=" + fmt(r.upper - r.lower));
  if (r.required != required) log.add("REQUIRED-FIELD", ctx);
  // Also at required = 0: a path that enters a zone (v < 0) must not be certified.
  const Mp gap = v - Mp(required);
  if (abs(gap) > err) {
    const bool holds = gap > Mp(0);
    const std::string near = abs(gap) < Mp(kTol) ? "(gap<tol)" : "";
    if (r.certified && !holds) log.add("UNSOUND-CERTIFIED", ctx);
    if (!r.certified && holds) log.add("INCOMPLETE-NOT-CERTIFIED" + near, ctx);
    if (!holds && !r.certified && !r.witness_t) log.add("WITNESS-MISSING" + near, ctx);
  }
  if (r.nearest_zone < 0 || r.nearest_zone >= static_cast<int>(zones.size())) {
    log.add("NEAREST-ZONE-RANGE", ctx);
  } else {
    const Extremum ez = clearance(oc, zones[r.nearest_zone]);
    if (!(ez.value <= Mp(r.upper) + err))
      log.add("NEAREST-ZONE", ctx + " clearance to zone[nearest]=" + ez.value.str(20) + " > upper");
  }
  if (!r.certified && r.witness_t) {
    const double wt = *r.witness_t;
    if (!(wt >= 0 && wt <= 1)) {
      log.add("WITNESS-RANGE", ctx);
    } else {
      const Mp at = r.witness_exact ? Mp(mpq_class(*r.witness_exact)) : Mp(wt);
      const Mp dw = clearance_at(oc, at, zones);
      if (!(dw < Mp(required))) log.add("WITNESS-NOT-VIOLATING", ctx + " signed distance at witness=" + dw.str(25));
    }
  }
  return r;
}

// A zone placed against the curve at parameter t0, on the convex side, with its nearest
// feature (disc, edge, vertex, arrowhead tip, notch-polygon edge) at distance gap (gap < 0: across
// the curve, which then enters the zone); kind 5 puts a nearly flat reflex vertex at offset gap
// (its edges come nearer the curve). Coordinates in the local frame (u along the tangent, v
// along the outward normal).
Zone zone_against(Rng& g, const OracleCurve& oc, double t0, double gap, int kind) {
  const auto P = oc.point_d(t0);
  const auto N = oc.unit_normal_d(t0);
  const double side = oc.curvature_d(t0) > 0 ? 1.0 : -1.0;  // kappa > 0 turns left, i.e. away from +N
  const std::complex<double> V = side * N, U = std::complex<double>(-V.imag(), V.real());
  auto at = [&](double u, double v) {
    const auto q = P + u * U + v * V;
    return Complex<double>{q.real(), q.imag()};
  };
  const double a = g.uniform(0.05, 0.5), b = g.uniform(0.1, 1.0);
  PolygonZone p;
  switch (kind) {
    case 0: {  // disc
      const double R = g.uniform(0.05, 1.0);
      return DiscZone{at(0, gap + R), R};
    }
    case 1:  // rectangle, an edge facing the curve
      p.vertices = {at(-a, gap), at(a, gap), at(a, gap + b), at(-a, gap + b)};
      break;
    case 2:  // triangle, a vertex pointing at the curve
      p.vertices = {at(0, gap), at(a, gap + b), at(-a, gap + b)};
      break;
    case 3:  // non-convex arrowhead, its reflex-free tip at the curve
      p.vertices = {at(0, gap), at(a, gap + b), at(0, gap + b / 2), at(-a, gap + b)};
      break;
    case 4:  // non-convex notched rectangle, an edge facing the curve
      p.vertices = {at(-a, gap), at(a, gap), at(a, gap + b), at(0, gap + b / 3), at(-a, gap + b)};
      break;
    default: {  // a reflex vertex facing the curve, its edges sloping towards it at 1e-6 .. 0.1
      const double fall = a * std::pow(10.0, g.uniform(-6, -1));
      p.vertices = {at(-a, gap - fall), at(0, gap), at(a, gap - fall), at(a, gap + b), at(-a, gap + b)};
      break;
    }
  }
  return maybe_reverse(g, p);
}

std::vector<Zone> random_zones_near(Rng& g, const OracleCurve& oc, int count) {
  std::vector<Zone> zones;
  for (int k = 0; k < count; ++k) {
    const auto p = oc.point_d(g.uniform());
    const auto off = g.in_box(1.5);
    zones.push_back(random_zone(g, {p.real() + off.re, p.imag() + off.im}, g.uniform(0.1, 0.8)));
  }
  return zones;
}

}  // namespace

TEST(OracleClearance, RandomZones) {
  const std::uint64_t seed = base_seed(201);
  FailureLog log("ClearanceRandom");
  const int n = family_count(0.4);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const PHQuintic<double> c = i % 5 == 4 ? near_degenerate_curve(g) : random_curve(g);
    const OracleCurve oc(c);
    const std::vector<Zone> zones = random_zones_near(g, oc, g.integer(1, 4));
    const Extremum E = min_clearance(oc, zones);
    const double required = E.value > Mp(1e-6) ? scaled(E.value, g.uniform(0.3, 1.7)) : g.uniform(0, 0.5);
    check_clearance(log, case_tag(seed, i), c, oc, zones, E, required);
  }
  log.finish();
}

// Zones whose nearest feature is placed against the path; `required` within 1e-9 .. 1e-12 of
// the clearance (or the double nearest it), and zones within 1e-8 .. 1e-12 of the path.
TEST(OracleClearance, NearTangentZones) {
  const std::uint64_t seed = base_seed(202);
  FailureLog log("ClearanceNearTangent");
  const int n = family_count(0.2);
  const double deltas[] = {3e-9, 1e-9, 3e-10, 1e-11, 1e-12};
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const PHQuintic<double> c = i % 5 == 4 ? near_degenerate_curve(g) : random_curve(g);
    const OracleCurve oc(c);
    const double t0 = g.uniform(0.02, 0.98);
    const bool tiny = g.coin(0.4);
    const double gap = tiny ? std::pow(10.0, g.uniform(-12, -8)) : g.uniform(0.02, 0.5);
    const int kind = i % 5;
    std::vector<Zone> zones = random_zones_near(g, oc, g.integer(0, 2));
    const int pos = g.integer(0, static_cast<int>(zones.size()));
    zones.insert(zones.begin() + pos, zone_against(g, oc, t0, gap, kind));
    const Extremum E = min_clearance(oc, zones);
    const std::string tag = case_tag(seed, i) + " kind=" + std::to_string(kind) + " gap=" + fmt(gap) + " t0=" + fmt(t0);
    for (int rep = 0; rep < 1; ++rep) {
      const int which = i % 4;  // above, below, nearest double, 0 (touching allowed)
      const double delta = deltas[g.integer(0, 4)];
      double required;
      if (which == 0) required = (E.value + Mp(delta)).to_double();
      else if (which == 1) required = (E.value - min(Mp(delta), E.value / Mp(2))).to_double();
      else if (which == 2) required = E.value.to_double();
      else required = 0;
      // An extra random zone that the path enters makes the clearance negative; margins are >= 0.
      required = std::max(required, 0.0);
      check_clearance(log, tag + " req#" + std::to_string(which) + " delta=" + fmt(delta), c, oc, zones, E, required);
    }
  }
  log.finish();
}

// The path enters a zone (clearance negative, minus the depth): discs and polygons over a point
// of the path, zones containing the start, and a disc containing the whole path.
TEST(OracleClearance, PathEntersZone) {
  const std::uint64_t seed = base_seed(203);
  FailureLog log("ClearanceEntering");
  const int n = family_count(0.2);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const PHQuintic<double> c = i % 5 == 4 ? near_degenerate_curve(g) : random_curve(g);
    const OracleCurve oc(c);
    std::vector<Zone> zones = random_zones_near(g, oc, g.integer(0, 2));
    const int mode = i % 10;
    const double t0 = mode == 0 ? 0.0 : mode == 1 ? 1.0 : g.uniform();
    const auto P = oc.point_d(t0);
    Zone z;
    if (mode == 2) {
      z = DiscZone{{P.real(), P.imag()}, 1000.0};  // contains the whole path
    } else {
      const double R = g.uniform(0.05, 0.5);
      const auto off = g.polar(g.uniform(0, 0.4 * R));
      const Complex<double> ctr{P.real() + off.re, P.imag() + off.im};
      switch (g.integer(0, 2)) {
        case 0: z = DiscZone{ctr, R}; break;
        case 1: z = convex_polygon(g, ctr, R); break;
        default: z = star_polygon(g, {P.real(), P.imag()}, R); break;  // star-shaped about P
      }
    }
    const int at = g.integer(0, static_cast<int>(zones.size()));
    zones.insert(zones.begin() + at, z);
    Extremum E = min_clearance(oc, zones);
    if (!(E.value < Mp(0))) {
      // A random convex polygon near P need not contain P; a disc about P always does.
      zones[at] = DiscZone{{P.real(), P.imag()}, g.uniform(0.05, 0.5)};
      E = min_clearance(oc, zones);
    }
    if (!(E.value < Mp(0))) {
      log.add("GENERATOR", case_tag(seed, i) + " expected an entering case, oracle clearance " + E.value.str(10));
      continue;
    }
    double required;
    switch (g.integer(0, 3)) {
      case 0: required = 0.0; break;
      case 1: required = 1e-12; break;
      case 2: required = g.uniform(0.1, 2) * 1e-9; break;
      default: required = g.uniform(0, 0.5); break;
    }
    check_clearance(log, case_tag(seed, i) + " mode=" + std::to_string(mode), c, oc, zones, E, required);
  }
  log.finish();
}

// d_s = 0 allows touching a boundary, never crossing it: paths that enter a zone, by as little
// as 1e-12 (zones placed across the path, among them a nearly flat reflex vertex), deeply (zones
// about a point of the path), or wholly (a huge zone, or a disc touching the path from within
// at a point of it), must never be certified; the enclosure holds the oracle's negative minimum
// and the oracle confirms the witness inside.
TEST(OracleClearance, EntersAtZeroMargin) {
  const std::uint64_t seed = base_seed(204);
  FailureLog log("ClearanceEntersAtZeroMargin");
  const int n = family_count(0.2);
  int shallow = 0, exact = 0, exact_witness = 0;
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const PHQuintic<double> c = i % 5 == 4 ? near_degenerate_curve(g) : random_curve(g);
    const OracleCurve oc(c);
    std::vector<Zone> zones = random_zones_near(g, oc, g.integer(0, 2));
    const int mode = i % 4;
    const double t0 = g.uniform(0.02, 0.98);
    const auto P = oc.point_d(t0);
    Zone z;
    std::string what;
    if (mode <= 1) {
      const double depth = std::pow(10.0, g.uniform(-12, -2));
      const int kind = (i / 4) % 6;
      z = zone_against(g, oc, t0, -depth, kind);
      what = "across kind=" + std::to_string(kind) + " depth=" + fmt(depth);
    } else if (mode == 2) {
      const double R = g.uniform(0.05, 0.5);
      const auto off = g.polar(g.uniform(0, 0.4 * R));
      z = random_zone(g, {P.real() + off.re, P.imag() + off.im}, R);
      what = "over";
      if (!(signed_distance(oc.point(Mp(t0)), z) < Mp(0))) z = DiscZone{{P.real(), P.imag()}, R};
    } else if (constexpr double R = 1000; g.coin() || std::abs(oc.curvature_d(t0)) * R < 2) {
      z = star_polygon(g, {P.real(), P.imag()}, R);
      what = "within";
    } else {
      // Tangent at P on the concave side with a radius beyond the radius of curvature there:
      // the path is inside near P, touching the boundary at P.
      const auto N = oc.unit_normal_d(t0);
      const double inward = oc.curvature_d(t0) > 0 ? -1.0 : 1.0;  // kappa > 0 turns towards -N
      const auto ctr = P + (inward * R) * N;
      z = DiscZone{{ctr.real(), ctr.imag()}, R};
      what = "touching-within";
    }
    const int at = g.integer(0, static_cast<int>(zones.size()));
    zones.insert(zones.begin() + at, z);
    const Extremum E = min_clearance(oc, zones);
    const std::string tag = case_tag(seed, i) + " " + what + " t0=" + fmt(t0);
    if (!(E.value < Mp(0))) {
      log.add("GENERATOR", tag + " expected an entering case, oracle clearance " + E.value.str(10));
      continue;
    }
    shallow += E.value > Mp(-kTol);
    if (const auto r = check_clearance(log, tag, c, oc, zones, E, 0.0)) {
      exact += r->exact_fallback;
      exact_witness += r->witness_exact.has_value();
    }
  }
  std::printf("[ClearanceEntersAtZeroMargin] %d of %d cases less than 1e-9 deep; exact phase in %d, rational witness in %d\n",
              shallow, n, exact, exact_witness);
  log.finish();
}

TEST(OracleClearance, NoZones) {
  const PHQuintic<double> c({0, 0}, {1, 0.5}, {-0.3, 1.2}, {0.7, -0.4});
  const std::vector<Zone> none;
  const ClearanceCertificate r = certify_clearance(c, std::span<const Zone>(none), 5.0);
  EXPECT_TRUE(r.certified);
  EXPECT_EQ(r.upper, std::numeric_limits<double>::infinity());
  EXPECT_EQ(r.nearest_zone, -1);
}

// ---- separation ----------------------------------------------------------------------------
namespace {

void check_separation(FailureLog& log, const std::string& tag, const PHQuintic<double>& a,
                      const PHQuintic<double>& b, const OracleCurve& oa, const OracleCurve& ob,
                      const Extremum& E, double required, SeparationSpeeds speeds = {}) {
  const auto gr = call_guarded<SeparationCertificate>([&] { return certify_separation(a, b, required, kTol, speeds); });
  if (!gr.ok()) {
    log.add(guard_kind(gr), tag + " a " + oa.describe() + " b " + ob.describe() + " required=" +
                                hexd(required) + " | oracle separation=" + E.value.str(25) + " | " + gr.describe());
    return;
  }
  const SeparationCertificate& r = gr.value;
  log.checked();
  const Mp& v = E.value;
  const Mp err = Mp(kValueTol) * max(Mp(1), v);
  std::ostringstream os;
  os << tag << " a " << oa.describe() << " b " << ob.describe() << " required=" << hexd(required)
     << " speeds=" << hexd(speeds.a) << "," << hexd(speeds.b)
     << " | oracle min separation=" << v.str(25) << " at time=" << E.where.str(20) << " (La="
     << oa.arc_length().str(17) << " Lb=" << ob.arc_length().str(17) << ") | got certified="
     << r.certified << " lower=" << hexd(r.lower) << " upper=" << hexd(r.upper)
     << " witness_time=" << opt(r.witness_time) << " witness_s=" << opt(r.witness_s) << " nodes=" << r.nodes;
  const std::string ctx = os.str();
  if (!(Mp(r.lower) <= v + err)) log.add("UNSOUND-LOWER", ctx);
  if (!(Mp(r.upper) >= v - err)) log.add("UNSOUND-UPPER", ctx);
  const double allowed = kTol + 4 * ulp(r.upper);
  // The header documents one exception: a spent node budget (near-cusp relative motion).
  if (!(r.upper - r.lower <= allowed) && r.nodes < kSeparationEnclosureBudget)
    log.add("WIDTH", ctx + " width=" + fmt(r.upper - r.lower));
  if (r.required != required) log.add("REQUIRED-FIELD", ctx);
  if (required <= 0) {
    if (!r.certified) log.add("INCOMPLETE-NONPOSITIVE-REQUIRED", ctx);
  } else {
    const Mp gap = v - Mp(required);
    if (abs(gap) > err) {
      const bool holds = gap > Mp(0);
      const std::string near = abs(gap) < Mp(kTol) ? "(gap<tol)" : "";
      if (r.certified && !holds) log.add("UNSOUND-CERTIFIED", ctx);
      // The decision is complete (the exact fallback, docs/math.md): never undecided.
      if (!r.certified && holds) log.add("INCOMPLETE-NOT-CERTIFIED" + near, ctx);
      if (!holds && !r.certified && !r.witness_s) log.add("WITNESS-MISSING" + near, ctx);
    }
  }
  if (r.witness_s.has_value() != r.witness_time.has_value()) log.add("WITNESS-FIELDS", ctx);
  if (r.witness_s && *r.witness_s != speeds.a * *r.witness_time) log.add("WITNESS-S", ctx);
  if (r.witness_time) {
    // The closest approach: its distance lies within the enclosure (the double time can move
    // the distance by at most (v_a + v_b) |d tau|).
    const Mp horizon = min(oa.arc_length() / Mp(speeds.a), ob.arc_length() / Mp(speeds.b));
    const double wt = *r.witness_time;
    if (!(Mp(wt) >= Mp(0) && Mp(wt) <= horizon * Mp(1 + 1e-15))) {
      log.add("WITNESS-RANGE", ctx);
    } else {
      const Mp dw = separation_at(oa, ob, min(Mp(wt), horizon), speeds.a, speeds.b);
      if (!(dw <= Mp(r.upper) + Mp(2 * (speeds.a + speeds.b) * ulp(horizon.to_double())) + err))
        log.add("WITNESS-NOT-CLOSEST", ctx + " separation at witness=" + dw.str(25));
      if (!r.certified && required > 0 && v < Mp(required) - Mp(2 * kTol) && !(dw < Mp(required)))
        log.add("WITNESS-NOT-VIOLATING", ctx + " separation at witness=" + dw.str(25));
    }
  }
}

std::pair<PHQuintic<double>, PHQuintic<double>> random_pair(Rng& g, int i) {
  const PHQuintic<double> a = i % 5 == 4 ? near_degenerate_curve(g) : random_curve(g);
  const PHQuintic<double> b0 = i % 7 == 6 ? near_degenerate_curve(g) : random_curve(g);
  const auto off = g.in_box(1.5);
  const PHQuintic<double> b({a.start().re + off.re, a.start().im + off.im}, b0.preimage()[0], b0.preimage()[1], b0.preimage()[2]);
  return {a, b};
}

}  // namespace

TEST(OracleSeparation, RandomPairs) {
  const std::uint64_t seed = base_seed(301);
  FailureLog log("SeparationRandom");
  const int n = family_count(0.3);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const auto [a, b] = random_pair(g, i);
    const OracleCurve oa(a), ob(b);
    const Extremum E = min_separation(oa, ob);
    const double required = E.value > Mp(1e-6) ? scaled(E.value, g.uniform(0.3, 1.7)) : g.uniform(0, 0.5);
    check_separation(log, case_tag(seed, i), a, b, oa, ob, E, required);
  }
  log.finish();
}

TEST(OracleSeparation, NearTangentRequired) {
  const std::uint64_t seed = base_seed(302);
  FailureLog log("SeparationNearTangent");
  const int n = family_count(0.2);
  const double deltas[] = {3e-9, 1e-9, 3e-10, 1e-11, 1e-12};
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const auto [a, b] = random_pair(g, i);
    const OracleCurve oa(a), ob(b);
    const Extremum E = min_separation(oa, ob);
    for (int rep = 0; rep < 1; ++rep) {
      const int which = i % 3;  // above, below, nearest double
      const double delta = deltas[g.integer(0, 4)];
      double required;
      if (which == 0) required = (E.value + Mp(delta)).to_double();
      else if (which == 1) required = (E.value - min(Mp(delta), E.value / Mp(2))).to_double();
      else required = E.value.to_double();
      check_separation(log, case_tag(seed, i) + " req#" + std::to_string(which) + " delta=" + fmt(delta), a, b, oa, ob, E, required);
    }
  }
  log.finish();
}

// b is translated so that both UAVs are (to rounding) at the same point at time s0.
TEST(OracleSeparation, MeetingPaths) {
  const std::uint64_t seed = base_seed(303);
  FailureLog log("SeparationMeeting");
  const int n = family_count(0.3);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    auto [a, b0] = random_pair(g, i);
    const OracleCurve oa(a), ob0(b0);
    const Mp lmin = min(oa.arc_length(), ob0.arc_length());
    const Mp s0 = lmin * Mp(i % 8 == 0 ? 0.0 : g.uniform());
    const MpC pa = oa.point(oa.parameter_at_arc_length(s0)), pb = ob0.point(ob0.parameter_at_arc_length(s0));
    const MpC start = MpC(b0.start()) + (pa - pb);
    const PHQuintic<double> b(start.to_double(), b0.preimage()[0], b0.preimage()[1], b0.preimage()[2]);
    const OracleCurve ob(b);
    const Extremum E = min_separation(oa, ob);
    const double required = i % 3 == 0 ? 1e-3 : i % 3 == 1 ? 1e-9 : 0.5;
    check_separation(log, case_tag(seed, i) + " s0=" + s0.str(17), a, b, oa, ob, E, required);
  }
  // Identical paths: separation 0 throughout.
  Rng g(seed);
  const PHQuintic<double> a = random_curve(g);
  const OracleCurve oa(a);
  check_separation(log, "identical", a, a, oa, oa, {Mp(0), Mp(0), -1}, 0.1);
  log.finish();
}

// Unequal constant speeds (0.25 .. 4 apart): the minimum over the time both fly, required
// spread around it and within 1e-9 .. 1e-12 of it.
TEST(OracleSeparation, UnequalSpeeds) {
  const std::uint64_t seed = base_seed(304);
  FailureLog log("SeparationSpeeds");
  const int n = family_count(0.2);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const auto [a, b] = random_pair(g, i);
    const SeparationSpeeds speeds{std::exp2(g.uniform(-1, 1)), i % 4 == 0 ? 1.0 : std::exp2(g.uniform(-1, 1))};
    const OracleCurve oa(a), ob(b);
    const Extremum E = min_separation(oa, ob, speeds.a, speeds.b);
    double required;
    if (i % 2 == 0) required = E.value > Mp(1e-6) ? scaled(E.value, g.uniform(0.3, 1.7)) : g.uniform(0, 0.5);
    else required = (E.value + Mp((i % 4 == 1 ? 1 : -1) * std::pow(10.0, -g.integer(9, 12)))).to_double();
    check_separation(log, case_tag(seed, i), a, b, oa, ob, E, std::max(required, 0.0), speeds);
  }
  log.finish();
}

// ---- the seed paper's offset test -------------------------------------------------------------
namespace {

// The oracle's decision whether r + side d N meets the boundary of zone z: +1 yes, 0 no, -1
// undecided (closest approach between 1e-18 and 1e-9: we do not ask).
int oracle_offset_meets(const OracleCurve& oc, const Zone& z, double d, int side, Mp* dist = nullptr) {
  const Extremum e = offset_boundary_distance(oc, z, d, side);
  if (dist) *dist = e.value;
  if (e.value <= Mp(1e-18)) return 1;
  if (e.value >= Mp(1e-9)) return 0;
  return -1;
}

// Compares paper_offset_test with the oracle; returns false if the case was undecidable.
bool check_paper(FailureLog& log, const std::string& tag, const PHQuintic<double>& c, const OracleCurve& oc,
                 const std::vector<Zone>& zones, double d, OffsetCrossing* out = nullptr) {
  int first = -1;
  std::vector<std::array<int, 2>> meets(zones.size());
  std::ostringstream od;
  for (std::size_t k = 0; k < zones.size(); ++k) {
    for (int s = 0; s < 2; ++s) {
      Mp dist;
      meets[k][s] = oracle_offset_meets(oc, zones[k], d, s == 0 ? 1 : -1, &dist);
      od << " zone" << k << (s == 0 ? "+" : "-") << ":" << dist.str(6);
      if (meets[k][s] < 0) return false;
    }
    if (first < 0 && (meets[k][0] || meets[k][1])) first = static_cast<int>(k);
  }
  const auto gr = call_guarded<OffsetCrossing>([&] { return paper_offset_test(c, std::span<const Zone>(zones), d); });
  if (!gr.ok()) {
    log.add(guard_kind(gr), tag + " curve " + oc.describe() + " zones " + describe_zones(zones) + " d=" + hexd(d) + " | " + gr.describe());
    return true;
  }
  const OffsetCrossing r = gr.value;
  log.checked();
  if (out) *out = r;
  std::ostringstream os;
  os << tag << " curve " << oc.describe() << " zones " << describe_zones(zones) << " d=" << hexd(d)
     << " | oracle first meeting zone " << first << " (min offset-boundary distances" << od.str()
     << ") | got crosses=" << r.crosses << " zone=" << r.zone << " side=" << r.side << " t=" << opt(r.t);
  const std::string ctx = os.str();
  if (r.crosses != (first >= 0)) {
    log.add(r.crosses ? "PAPER-FALSE-CROSSING" : "PAPER-MISSED-CROSSING", ctx);
    return true;
  }
  if (!r.crosses) return true;
  if (r.zone != first) log.add("PAPER-ZONE", ctx);
  if (r.zone >= 0 && r.zone < static_cast<int>(zones.size())) {
    if (r.side != 1 && r.side != -1) log.add("PAPER-SIDE", ctx);
    else if (!meets[r.zone][r.side == 1 ? 0 : 1]) log.add("PAPER-SIDE", ctx);
    else if (r.t) {
      const Mp dt = offset_boundary_distance_at(oc, zones[r.zone], d, r.side, Mp(*r.t));
      if (!(*r.t >= 0 && *r.t <= 1) || !(dt <= Mp(1e-6)))
        log.add("PAPER-T", ctx + " offset-boundary distance at t=" + dt.str(10));
    }
  }
  return true;
}

}  // namespace

// A small disc / square wholly between the offsets r +- d N: the offsets cross nothing (the
// paper says safe) although the zone is at distance < d from the path.
TEST(OraclePaperOffset, ZoneBetweenOffsetsIsMissed) {
  FailureLog log("PaperBetweenOffsets");
  const PHQuintic<double> c({0, 0}, {1, 0}, {1.05, 0.03}, {1, -0.02});
  const OracleCurve oc(c);
  const double d = 0.3;
  const auto P = oc.point_d(0.5);
  const auto N = oc.unit_normal_d(0.5);
  for (int side : {1, -1}) {
    const auto ctr = P + (side * 0.1) * N;
    const Complex<double> cc{ctr.real(), ctr.imag()};
    const double h = 0.03;
    const std::vector<std::vector<Zone>> cases{
        {DiscZone{cc, h}},
        {PolygonZone{{{cc.re - h, cc.im - h}, {cc.re + h, cc.im - h}, {cc.re + h, cc.im + h}, {cc.re - h, cc.im + h}}}}};
    for (const auto& zones : cases) {
      const std::string tag = "side " + std::to_string(side) + " " + describe_zones(zones);
      const Extremum E = min_clearance(oc, zones);
      ASSERT_LT(E.value, Mp(0.1)) << tag;
      OffsetCrossing r;
      ASSERT_TRUE(check_paper(log, tag, c, oc, zones, d, &r)) << tag;
      EXPECT_FALSE(r.crosses) << "the paper's test is expected to (wrongly) call this safe: " << tag;
      check_clearance(log, tag, c, oc, zones, E, d);  // must be: not certified
      const ClearanceCertificate cc2 = certify_clearance(c, std::span<const Zone>(zones), d);
      EXPECT_FALSE(cc2.certified) << tag;
    }
  }
  log.finish();
}

// d greater than the minimum radius of curvature: the inner offset folds (cusps / swallowtail).
// A small disc at the centre of curvature of the sharpest point sits at distance ~rho < d.
TEST(OraclePaperOffset, OffsetBeyondRadiusOfCurvature) {
  const std::uint64_t seed = base_seed(401);
  FailureLog log("PaperTightTurn");
  int decided = 0, paper_safe_but_unsafe = 0;
  for (int i = 0; i < 60; ++i) {
    Rng g(case_seed(seed, i));
    const PHQuintic<double> c = random_curve(g);
    const OracleCurve oc(c);
    const Extremum M = oc.max_abs_curvature();
    const double rho = 1 / M.value.to_double();
    if (!(rho > 0.02 && rho < 1)) continue;
    const double d = rho * g.uniform(1.3, 3.0);
    const double tm = M.where.to_double();
    const auto P = oc.point_d(tm);
    const auto N = oc.unit_normal_d(tm);
    const double k = oc.curvature_d(tm);
    const auto C = P - (1 / k) * N;  // centre of curvature (kappa > 0: to the left, i.e. -N)
    const std::vector<Zone> zones{DiscZone{{C.real(), C.imag()}, rho * g.uniform(0.05, 0.2)}};
    const std::string tag = case_tag(seed, i) + " rho=" + fmt(rho);
    OffsetCrossing r;
    if (!check_paper(log, tag, c, oc, zones, d, &r)) continue;
    ++decided;
    const Extremum E = min_clearance(oc, zones);
    check_clearance(log, tag, c, oc, zones, E, d);
    if (!r.crosses && E.value < Mp(d)) ++paper_safe_but_unsafe;
  }
  std::printf("[PaperTightTurn] decided %d cases; paper 'safe' while clearance < d in %d\n", decided, paper_safe_but_unsafe);
  EXPECT_GT(decided, 5);
  log.finish();
}

TEST(OraclePaperOffset, RandomCases) {
  const std::uint64_t seed = base_seed(402);
  FailureLog log("PaperRandom");
  const int n = scaled_count(20);
  int skipped = 0;
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const PHQuintic<double> c = random_curve(g);
    const OracleCurve oc(c);
    const std::vector<Zone> zones = random_zones_near(g, oc, g.integer(1, 3));
    const double d = g.uniform(0.05, 1.0);
    if (!check_paper(log, case_tag(seed, i), c, oc, zones, d)) ++skipped;
  }
  std::printf("[PaperRandom] %d undecided cases skipped\n", skipped);
  log.finish();
}
