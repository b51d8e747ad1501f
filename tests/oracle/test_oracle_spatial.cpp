// Oracle tests of the spatial kernel (curvature and climb certificates, arc length, end points,
// constructions) against the MPFR oracle of mp_spatial_oracle.h, on deterministic random
// families: random curves, bounds within 1e-12 (relative) or 1e-10 degrees of the extreme and
// the nearest binary64 to it, and lifted helices against the planar oracle. The assertions are
// those of test_oracle_certificates.cpp: sound enclosures, widths within the tolerance, decisions
// equal to the truth whenever the gap exceeds the oracle's error, witnesses that violate.
#include "mp_spatial_oracle.h"
#include "oracle_test_util.h"
#include "spatial_certificates.h"
#include "spatial_clearance.h"
#include "spatial_hermite.h"
#include "spatial_separation.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <sstream>

using namespace phplan;
using namespace phplan::oracle;
using namespace phplan::oracle::testing;

// ClimbCertificate across the guard's pipe: the fields every certificate shares, then its own
// (in the certificate's namespace, where the guard's call finds them by argument-dependent lookup).
namespace phplan {
struct ClimbExtra {
  double lowest, highest, max_descent_deg, max_climb_deg;
  bool cusp;
};
inline std::string encode(const ClimbCertificate& c) {
  const ClimbExtra e{c.lowest, c.highest, c.max_descent_deg, c.max_climb_deg, c.cusp};
  return std::string(reinterpret_cast<const char*>(&e), sizeof e) + oracle::testing::encode_with_exact_witness(c);
}
inline bool decode(const std::string& bytes, ClimbCertificate& c) {
  ClimbExtra e;
  if (bytes.size() < sizeof e) return false;
  std::memcpy(&e, bytes.data(), sizeof e);
  c.lowest = e.lowest;
  c.highest = e.highest;
  c.max_descent_deg = e.max_descent_deg;
  c.max_climb_deg = e.max_climb_deg;
  c.cusp = e.cusp;
  return oracle::testing::decode_with_exact_witness(bytes.substr(sizeof e), c);
}
}  // namespace phplan

namespace {

constexpr double kTol = 1e-9;

std::string hexd(double x) {
  char b[48];
  std::snprintf(b, sizeof b, "%.17g [%a]", x, x);
  return b;
}

SpatialPHQuintic<double> random_spatial(Rng& g, double pbox = 3, double abox = 2) {
  const auto q = [&] {
    return Quaternion<double>(g.uniform(-abox, abox), g.uniform(-abox, abox), g.uniform(-abox, abox), g.uniform(-abox, abox));
  };
  return SpatialPHQuintic<double>({g.uniform(-pbox, pbox), g.uniform(-pbox, pbox), g.uniform(-pbox, pbox)}, q(), q(), q());
}

// A mostly horizontal curve (small j, k parts against a and i): angles well inside (-90, 90).
SpatialPHQuintic<double> gentle_spatial(Rng& g) {
  const auto q = [&] {
    return Quaternion<double>(g.uniform(0.5, 2), g.uniform(-1, 1), g.uniform(-0.3, 0.3), g.uniform(-0.3, 0.3));
  };
  return SpatialPHQuintic<double>({g.uniform(-3, 3), g.uniform(-3, 3), g.uniform(0, 3)}, q(), q(), q());
}

void check_curvature(FailureLog& log, const std::string& tag, const SpatialPHQuintic<double>& c,
                     const OracleSpatialCurve& oc, const Extremum& M, double kmax) {
  const auto gr = call_guarded<CurvatureCertificate>([&] { return certify_spatial_curvature(c, kmax, kTol); });
  const std::string head = tag + " curve " + oc.describe() + " kappa_max=" + hexd(kmax) + " | oracle max kappa=" +
                           M.value.str(25) + " at t=" + M.where.str(20);
  if (!gr.ok()) { log.add("GUARD", head + " | " + gr.describe()); return; }
  const CurvatureCertificate& r = gr.value;
  log.checked();
  const Mp& v = M.value;
  const Mp err = Mp(kValueTol) * max(Mp(1), v);
  const std::string ctx = head + " | got certified=" + std::to_string(r.certified) + " lower=" + hexd(r.lower) +
                          " upper=" + hexd(r.upper) + " nodes=" + std::to_string(r.nodes);
  if (!(Mp(r.lower) <= v + err)) log.add("UNSOUND-LOWER", ctx);
  if (!(Mp(r.upper) >= v - err)) log.add("UNSOUND-UPPER", ctx);
  const double allowed = kTol * std::max(1.0, v.to_double()) + 4 * ulp(r.upper);
  if (!(r.upper - r.lower <= allowed)) log.add("WIDTH", ctx);
  const Mp gap = v - Mp(kmax);
  if (abs(gap) > err) {
    const bool holds = gap < Mp(0);
    if (r.certified && !holds) log.add("UNSOUND-CERTIFIED", ctx);
    if (!r.certified && holds) log.add("INCOMPLETE-NOT-CERTIFIED", ctx);
    if (!holds && !r.certified && !r.witness_t) log.add("WITNESS-MISSING", ctx);
  }
  if (!r.certified && r.witness_t) {
    const Mp at = r.witness_exact ? Mp(mpq_class(*r.witness_exact)) : Mp(*r.witness_t);
    if (!(oc.curvature(at) > Mp(kmax))) log.add("WITNESS-NOT-VIOLATING", ctx);
  }
}

// The enclosure's allowed width at an extreme angle v: the tolerance, or near +-90 degrees what
// a few ulps of sin gamma spread to (the kernel's documented floor).
double climb_width_allowed(const Mp& v) {
  const double s = std::min(1.0, std::abs(std::sin(v.to_double() * M_PI / 180)));
  const double floor = (std::asin(std::min(1.0, s + 16 * DBL_EPSILON)) - std::asin(s)) * 180 / M_PI;
  return std::max(kTol, 2 * floor) + 4 * ulp(90);
}

void check_climb(FailureLog& log, const std::string& tag, const SpatialPHQuintic<double>& c,
                 const OracleSpatialCurve& oc, const Extremum& lo, const Extremum& hi, double descent, double climb) {
  const auto gr = call_guarded<ClimbCertificate>([&] { return certify_climb(c, descent, climb, kTol); });
  const std::string head = tag + " curve " + oc.describe() + " limits=[-" + hexd(descent) + ", " + hexd(climb) +
                           "] | oracle gamma in [" + lo.value.str(25) + ", " + hi.value.str(25) + "]";
  if (!gr.ok()) { log.add("GUARD", head + " | " + gr.describe()); return; }
  const ClimbCertificate& r = gr.value;
  log.checked();
  const Mp err(kValueTol * 100);
  const std::string ctx = head + " | got certified=" + std::to_string(r.certified) + " [" + hexd(r.lower) + ", " +
                          hexd(r.lowest) + "] .. [" + hexd(r.highest) + ", " + hexd(r.upper) + "] nodes=" +
                          std::to_string(r.nodes);
  if (!(Mp(r.lower) <= lo.value + err) || !(Mp(r.lowest) >= lo.value - err)) log.add("UNSOUND-MIN", ctx);
  if (!(Mp(r.upper) >= hi.value - err) || !(Mp(r.highest) <= hi.value + err)) log.add("UNSOUND-MAX", ctx);
  if (!(r.lowest - r.lower <= climb_width_allowed(lo.value))) log.add("WIDTH-MIN", ctx);
  if (!(r.upper - r.highest <= climb_width_allowed(hi.value))) log.add("WIDTH-MAX", ctx);
  const Mp gap_up = hi.value - Mp(climb), gap_down = Mp(-descent) - lo.value;
  if (abs(gap_up) > err && abs(gap_down) > err) {
    const bool holds = gap_up < Mp(0) && gap_down < Mp(0);
    if (r.certified && !holds) log.add("UNSOUND-CERTIFIED", ctx);
    if (!r.certified && holds) log.add("INCOMPLETE-NOT-CERTIFIED", ctx);
    if (!holds && !r.certified && !r.witness_t) log.add("WITNESS-MISSING", ctx);
  }
  if (!r.certified && r.witness_t) {
    const Mp at = r.witness_exact ? Mp(mpq_class(*r.witness_exact)) : Mp(*r.witness_t);
    const Mp g = oc.climb_degrees(at);
    if (!(g > Mp(climb) || g < Mp(-descent))) log.add("WITNESS-NOT-VIOLATING", ctx + " gamma=" + g.str(25));
  }
}

std::string opt(const std::optional<double>& x) { return x ? hexd(*x) : std::string("none"); }

std::string describe_prisms(std::span<const Prism> zones) {
  std::string s;
  for (std::size_t k = 0; k < zones.size(); ++k)
    s += "[" + std::to_string(k) + "] " + describe_zone(zones[k].footprint) + " z in [" + hexd(zones[k].altitude.floor) +
         ", " + hexd(zones[k].altitude.ceiling) + "] ";
  return s;
}

// The planar clearance checks (test_oracle_certificates.cpp) on the signed 3D distance.
void check_spatial_clearance(FailureLog& log, const std::string& tag, const SpatialPHQuintic<double>& c,
                             const OracleSpatialCurve& oc, const std::vector<Prism>& zones, const Extremum& E,
                             double required) {
  const auto gr = call_guarded<ClearanceCertificate>([&] { return certify_spatial_clearance(c, zones, required, kTol); });
  const std::string head = tag + " curve " + oc.describe() + " zones " + describe_prisms(zones) + " required=" +
                           hexd(required) + " | oracle clearance=" + E.value.str(25) + " at t=" + E.where.str(20) +
                           " zone " + std::to_string(E.index);
  if (!gr.ok()) { log.add("GUARD", head + " | " + gr.describe()); return; }
  const ClearanceCertificate& r = gr.value;
  log.checked();
  const Mp& v = E.value;
  const Mp err = Mp(kValueTol) * max(Mp(1), v);
  std::ostringstream os;
  os << head << " | got certified=" << r.certified << " lower=" << hexd(r.lower) << " upper=" << hexd(r.upper)
     << " nearest_zone=" << r.nearest_zone << " witness_t=" << opt(r.witness_t) << " nodes=" << r.nodes
     << " exact_fallback=" << r.exact_fallback;
  const std::string ctx = os.str();
  if (!(Mp(r.lower) <= v + err)) log.add("UNSOUND-LOWER", ctx);
  if (!(Mp(r.upper) >= v - err)) log.add("UNSOUND-UPPER", ctx);
  if (!(r.upper - r.lower <= kTol + 4 * ulp(r.upper))) log.add("WIDTH", ctx + " width=" + fmt(r.upper - r.lower));
  const Mp gap = v - Mp(required);
  if (abs(gap) > err) {
    const bool holds = gap > Mp(0);
    if (r.certified && !holds) log.add("UNSOUND-CERTIFIED", ctx);
    if (!r.certified && holds) log.add("INCOMPLETE-NOT-CERTIFIED", ctx);
    if (!holds && !r.certified && !r.witness_t) log.add("WITNESS-MISSING", ctx);
  }
  if (r.nearest_zone < 0 || r.nearest_zone >= static_cast<int>(zones.size())) {
    log.add("NEAREST-ZONE-RANGE", ctx);
  } else if (!(spatial_clearance(oc, zones[r.nearest_zone]).value <= Mp(r.upper) + err)) {
    log.add("NEAREST-ZONE", ctx);
  }
  if (!r.certified && r.witness_t) {
    const Mp at = r.witness_exact ? Mp(mpq_class(*r.witness_exact)) : Mp(*r.witness_t);
    const Mp dw = spatial_clearance_at(oc, at, zones);
    if (!(dw < Mp(required))) log.add("WITNESS-NOT-VIOLATING", ctx + " signed distance at witness=" + dw.str(25));
  }
}

// Prisms near the curve: a random footprint (disc, convex or star polygon) around a point near
// the projection of r(t0), and an altitude range that is unbounded, a ceiling, a floor or both,
// placed about z(t0) so that the curve passes over, under, beside or through.
std::vector<Prism> random_prisms_near(Rng& g, const OracleSpatialCurve& oc, int count) {
  std::vector<Prism> zones;
  const double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < count; ++k) {
    const auto p = oc.point_d(g.uniform());
    const auto off = g.in_box(1.2);
    const Zone footprint = random_zone(g, {p[0] + off.re, p[1] + off.im}, g.uniform(0.1, 0.8));
    const double lo = p[2] + g.uniform(-1.5, 1.0), hi = lo + g.uniform(0.2, 2.0);
    const AltitudeRange ranges[4] = {{-inf, inf}, {-inf, hi}, {lo, inf}, {lo, hi}};
    zones.push_back({footprint, ranges[g.integer(0, 3)]});
  }
  return zones;
}

}  // namespace

TEST(OracleSpatialClearance, RandomPrisms) {
  const std::uint64_t seed = base_seed(309);
  FailureLog log("SpatialClearanceRandom");
  const int n = scaled_count(60);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const auto c = gentle_spatial(g);
    const OracleSpatialCurve oc(c);
    const std::vector<Prism> zones = random_prisms_near(g, oc, g.integer(1, 3));
    const Extremum E = min_spatial_clearance(oc, zones);
    const double required = E.value > Mp(1e-6) ? scaled(E.value, g.uniform(0.3, 1.7)) : g.uniform(0, 0.5);
    check_spatial_clearance(log, case_tag(seed, i), c, oc, zones, E, required);
  }
  log.finish();
}

// Margins within 1e-12 (relative) of the clearance on either side, and the double nearest it:
// decided by the exact fallback where intervals cannot.
TEST(OracleSpatialClearance, NearMargin) {
  const std::uint64_t seed = base_seed(310);
  FailureLog log("SpatialClearanceNearMargin");
  const int n = scaled_count(30);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const auto c = gentle_spatial(g);
    const OracleSpatialCurve oc(c);
    const std::vector<Prism> zones = random_prisms_near(g, oc, g.integer(1, 2));
    const Extremum E = min_spatial_clearance(oc, zones);
    if (!(E.value > Mp(1e-3))) continue;
    const double margins[3] = {scaled(E.value, 1 + 1e-12), scaled(E.value, 1 - 1e-12), E.value.to_double()};
    check_spatial_clearance(log, case_tag(seed, i) + " margin#" + std::to_string(i % 3), c, oc, zones, E,
                            margins[i % 3]);
  }
  log.finish();
}

// Two gentle curves near each other in 3D, at unit or unequal speeds, at random bounds.
TEST(OracleSpatialSeparation, RandomPairs) {
  const std::uint64_t seed = base_seed(311);
  FailureLog log("SpatialSeparationRandom");
  const int n = scaled_count(30);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const auto a = gentle_spatial(g);
    const auto b0 = gentle_spatial(g);
    const auto off = g.in_box(1.5);
    const SpatialPHQuintic<double> b({a.start().x + off.re, a.start().y + off.im, a.start().z + g.uniform(-1, 1)},
                                     b0.preimage()[0], b0.preimage()[1], b0.preimage()[2]);
    const SeparationSpeeds speeds = i % 3 == 2 ? SeparationSpeeds{1, g.uniform(0.5, 2)} : SeparationSpeeds{};
    const OracleSpatialCurve oa(a), ob(b);
    const Extremum E = min_spatial_separation(oa, ob, speeds.a, speeds.b);
    const double required = E.value > Mp(1e-6) ? scaled(E.value, g.uniform(0.3, 1.7)) : g.uniform(0, 0.5);
    const auto gr = call_guarded<SeparationCertificate>([&] {
      return certify_spatial_separation(std::span(&a, 1), std::span(&b, 1), required, kTol, speeds);
    });
    const std::string ctx = case_tag(seed, i) + " a " + oa.describe() + " b " + ob.describe() + " speeds " +
                            hexd(speeds.a) + "," + hexd(speeds.b) + " required=" + hexd(required) +
                            " | oracle min separation=" + E.value.str(25) + " at time " + E.where.str(20);
    if (!gr.ok()) { log.add("GUARD", ctx + " | " + gr.describe()); continue; }
    const SeparationCertificate& r = gr.value;
    log.checked();
    const Mp err = Mp(kValueTol) * max(Mp(1), E.value);
    const std::string got = ctx + " | got certified=" + std::to_string(r.certified) + " lower=" + hexd(r.lower) +
                            " upper=" + hexd(r.upper) + " witness_time=" + opt(r.witness_time) + " nodes=" +
                            std::to_string(r.nodes);
    if (!(Mp(r.lower) <= E.value + err)) log.add("UNSOUND-LOWER", got);
    if (!(Mp(r.upper) >= E.value - err)) log.add("UNSOUND-UPPER", got);
    if (!(r.upper - r.lower <= kTol + 4 * ulp(r.upper))) log.add("WIDTH", got);
    const Mp gap = E.value - Mp(required);
    if (abs(gap) > Mp(1e-10) * max(Mp(1), E.value)) {
      const bool holds = gap > Mp(0);
      if (r.certified != holds) log.add(holds ? "INCOMPLETE-NOT-CERTIFIED" : "UNSOUND-CERTIFIED", got);
      if (!holds && !r.witness_time) log.add("WITNESS-MISSING", got);
    }
    if (!r.certified && r.witness_time) {
      const Mp horizon = min(oa.arc_length() / Mp(speeds.a), ob.arc_length() / Mp(speeds.b));
      const Mp dw = spatial_separation_at(oa, ob, min(Mp(*r.witness_time), horizon), speeds.a, speeds.b);
      if (!(dw < Mp(required))) log.add("WITNESS-NOT-VIOLATING", got + " separation at witness=" + dw.str(25));
    }
  }
  log.finish();
}

TEST(OracleSpatialCurvature, RandomCurves) {
  const std::uint64_t seed = base_seed(301);
  FailureLog log("SpatialCurvatureRandom");
  const int n = scaled_count(100);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const auto c = random_spatial(g);
    const OracleSpatialCurve oc(c);
    const Extremum M = oc.max_curvature();
    check_curvature(log, case_tag(seed, i), c, oc, M, scaled(M.value, g.uniform(0.5, 1.5)));
  }
  log.finish();
}

// kappa_max = max kappa (1 +- 1e-12) and the double nearest max kappa. Bounds that hold by so
// little are decided exactly on a degree-16 polynomial (~0.3 s each): few cases by default.
TEST(OracleSpatialCurvature, NearLimitBounds) {
  const std::uint64_t seed = base_seed(302);
  FailureLog log("SpatialCurvatureNearLimit");
  const int n = scaled_count(24);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const auto c = random_spatial(g);
    const OracleSpatialCurve oc(c);
    const Extremum M = oc.max_curvature();
    const double bounds[3] = {scaled(M.value, 1 + 1e-12), scaled(M.value, 1 - 1e-12), M.value.to_double()};
    check_curvature(log, case_tag(seed, i) + " bound#" + std::to_string(i % 3), c, oc, M, bounds[i % 3]);
  }
  log.finish();
}

TEST(OracleSpatialClimb, RandomCurves) {
  const std::uint64_t seed = base_seed(303);
  FailureLog log("SpatialClimbRandom");
  const int n = scaled_count(100);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const auto c = i % 2 ? random_spatial(g) : gentle_spatial(g);
    const OracleSpatialCurve oc(c);
    check_climb(log, case_tag(seed, i), c, oc, oc.min_climb(), oc.max_climb(), g.uniform(1, 89), g.uniform(1, 89));
  }
  log.finish();
}

// One limit within 1e-10 degrees of its extreme (either side) or the double nearest it.
TEST(OracleSpatialClimb, NearLimitBounds) {
  const std::uint64_t seed = base_seed(304);
  FailureLog log("SpatialClimbNearLimit");
  const int n = scaled_count(60);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const auto c = gentle_spatial(g);
    const OracleSpatialCurve oc(c);
    const Extremum lo = oc.min_climb(), hi = oc.max_climb();
    const bool up = i % 2 == 0;
    const Mp extreme = up ? hi.value : -lo.value;
    if (!(extreme > Mp(0.5) && extreme < Mp(89.5))) continue;
    const double offsets[3] = {1e-10, -1e-10, 0};
    const double limit = (extreme + Mp(offsets[(i / 2) % 3])).to_double();
    check_climb(log, case_tag(seed, i) + (up ? " climb" : " descent") + " offset#" + std::to_string((i / 2) % 3), c,
                oc, lo, hi, up ? 89.9 : limit, up ? limit : 89.9);
  }
  log.finish();
}

// Exact rational arc length and end point against the oracle's integrals.
TEST(OracleSpatialMeasures, ArcLengthAndEndPoint) {
  const std::uint64_t seed = base_seed(305);
  for (int i = 0; i < scaled_count(100); ++i) {
    Rng g(case_seed(seed, i));
    const auto c = random_spatial(g);
    const OracleSpatialCurve oc(c);
    const auto exact = c.convert<Rational>();
    const Mp L(exact.arc_length());
    EXPECT_TRUE(abs(L - oc.arc_length()) <= Mp(kValueTol) * max(Mp(1), L)) << oc.describe();
    const auto e = exact.end();
    const MpV o = oc.end_point();
    for (const auto& [k, m] : {std::pair{Mp(e.x), o.x}, std::pair{Mp(e.y), o.y}, std::pair{Mp(e.z), o.z}})
      EXPECT_TRUE(abs(k - m) <= Mp(kValueTol) * max(Mp(1), abs(m))) << oc.describe();
    for (double t : {0.0, 0.3, 0.77, 1.0}) {
      const Mp k = oc.curvature(Mp(t));
      EXPECT_TRUE(abs(Mp(curvature(c, t)) - k) <= Mp(1e-10) * max(Mp(1), k)) << oc.describe() << " t=" << t;
    }
  }
}

// The lifted helix against the planar oracle: kappa = kappa_planar cos^2 gamma, gamma constant,
// the horizontal projection the planar curve (the binary64 preimage only approximates the lift).
TEST(OracleSpatialConstructions, LiftedHelix) {
  const std::uint64_t seed = base_seed(306);
  for (int i = 0; i < scaled_count(40); ++i) {
    Rng g(case_seed(seed, i));
    const PHQuintic<double> planar = random_curve(g);
    const double gamma = g.uniform(-1.2, 1.2);
    const auto c = lifted_helix(planar, g.uniform(0, 100), gamma);
    const OracleSpatialCurve oc(c);
    const OracleCurve op(planar);
    const Mp cos2 = Mp(std::cos(gamma)) * Mp(std::cos(gamma));
    for (double t : {0.0, 0.2, 0.5, 0.9, 1.0}) {
      const Mp k3 = oc.curvature(Mp(t)), k2 = abs(op.curvature(Mp(t))) * cos2;
      EXPECT_TRUE(abs(k3 - k2) <= Mp(1e-12) * max(Mp(1), k2)) << oc.describe() << " t=" << t;
      EXPECT_TRUE(abs(oc.climb_degrees(Mp(t)) - Mp(gamma * 180 / M_PI)) <= Mp(1e-11)) << oc.describe() << " t=" << t;
    }
    EXPECT_TRUE(abs(oc.arc_length() - op.arc_length() / Mp(std::cos(gamma))) <= Mp(1e-12) * oc.arc_length())
        << oc.describe();
  }
}

// FGMS Hermite interpolants meet their end data (oracle end point and r'(0), r'(1)).
TEST(OracleSpatialConstructions, HermiteEndData) {
  const std::uint64_t seed = base_seed(307);
  for (int i = 0; i < scaled_count(40); ++i) {
    Rng g(case_seed(seed, i));
    const auto v = [&](double h) { return Vec3<double>{g.uniform(-h, h), g.uniform(-h, h), g.uniform(-h, h)}; };
    const SpatialHermiteData d{v(1), v(8), v(4), v(4)};
    const auto c = spatial_hermite(d, g.uniform(-3, 3), g.uniform(-3, 3));
    const OracleSpatialCurve oc(c);
    const MpV e = oc.end_point(), d0 = oc.derivative(Mp(0)), d5 = oc.derivative(Mp(1));
    const auto near = [](const Mp& a, double b) { return abs(a - Mp(b)) <= Mp(1e-11) * max(Mp(1), abs(Mp(b))); };
    EXPECT_TRUE(near(e.x, d.p5.x) && near(e.y, d.p5.y) && near(e.z, d.p5.z)) << oc.describe();
    EXPECT_TRUE(near(d0.x, d.d0.x) && near(d0.y, d.d0.y) && near(d0.z, d.d0.z)) << oc.describe();
    EXPECT_TRUE(near(d5.x, d.d5.x) && near(d5.y, d.d5.y) && near(d5.z, d.d5.z)) << oc.describe();
  }
}

// The decisions alone (no enclosure, no peak hint: the bound polynomials themselves decide) at
// bounds max (1 +- 10^-u), u in [2, 9], against the oracle's truth.
TEST(OracleSpatialDecisions, CurvatureAndClimb) {
  const std::uint64_t seed = base_seed(308);
  FailureLog log("SpatialDecisions");
  for (int i = 0; i < scaled_count(120); ++i) {
    Rng g(case_seed(seed, i));
    const auto c = gentle_spatial(g);
    const OracleSpatialCurve oc(c);
    const double factor = 1 + (i % 2 ? 1 : -1) * std::pow(10.0, -g.uniform(2, 9));
    const std::string tag = case_tag(seed, i) + " factor=" + hexd(factor) + " " + oc.describe();
    const Extremum K = oc.max_curvature();
    const double kmax = scaled(K.value, factor);
    const auto k = call_guarded<CurvatureDecision>([&] { return decide_spatial_curvature(c, kmax); });
    if (!k.ok()) log.add("GUARD", tag + " " + k.describe());
    else if (log.checked(), k.value.holds != (K.value <= Mp(kmax))) log.add("CURVATURE-VERDICT", tag + " oracle " + K.value.str(25));
    const Extremum up = oc.max_climb(), down = oc.min_climb();
    if (!(up.value > Mp(1) && up.value < Mp(89) && down.value > Mp(-89))) continue;
    const double climb = scaled(up.value, factor);
    const auto d = call_guarded<bool>([&] { return decide_climb(c, 89.5, climb).holds; });
    if (!d.ok()) log.add("GUARD", tag + " " + d.describe());
    else if (log.checked(), d.value != (up.value <= Mp(climb))) log.add("CLIMB-VERDICT", tag + " oracle " + up.value.str(25));
  }
  log.finish();
}
