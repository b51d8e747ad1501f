// Oracle tests of phplan's measures: arc length, bending energy, curvature, the arc-length
// inverse, rotation index and Hermite interpolation, each against the independent MPFR oracle.
#include "hermite.h"
#include "measures.h"
#include "oracle_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

using namespace phplan;
using namespace phplan::oracle;
using namespace phplan::oracle::testing;

namespace {

std::string where(std::uint64_t seed, int i, const PHQuintic<double>& c) {
  std::ostringstream os;
  os << "seed=0x" << std::hex << seed << std::dec << " index=" << i << " curve " << describe(c);
  return os.str();
}

double max_w(const PHQuintic<double>& c) {
  double m = 0;
  for (const auto& w : c.preimage()) m = std::max(m, std::hypot(w.re, w.im));
  return m;
}

}  // namespace

// The oracle against itself: two independent forms of every quantity must agree to far below
// binary64, and dense brute-force sampling can never beat the refined extrema.
TEST(OracleSelfCheck, FormsAgreeAndRefinementBeatsBruteForce) {
  const std::uint64_t seed = base_seed(1);
  FailureLog log("OracleSelfCheck");
  for (int i = 0; i < 40; ++i) {
    Rng g(case_seed(seed, i));
    const PHQuintic<double> c = i % 2 ? random_curve(g) : near_degenerate_curve(g);
    const OracleCurve oc(c);
    // p5 from the control-point recurrence vs the integrated power basis at t = 1.
    const auto cp = oc.control_points();
    if (!(cabs(cp[5] - oc.point(Mp(1))) <= Mp(1e-45) * (Mp(1) + cabs(cp[5]))))
      log.add("SELF-p5", where(seed, i, c));
    for (int k = 0; k < 20; ++k) {
      const Mp t(g.uniform());
      const Mp k1 = oc.curvature(t), k2 = oc.curvature_preimage_form(t);
      if (!(abs(k1 - k2) <= Mp(1e-40) * (Mp(1) + abs(k1)))) log.add("SELF-kappa", where(seed, i, c));
      // |r'| = sigma (the PH identity) in the oracle's own expansions.
      if (!(abs(cabs(oc.derivative(t)) - oc.sigma(t)) <= Mp(1e-45) * (Mp(1) + oc.sigma(t))))
        log.add("SELF-PH", where(seed, i, c));
    }
    const Extremum m = oc.max_abs_curvature();
    double brute = 0;
    for (int k = 0; k <= 200000; ++k) brute = std::max(brute, std::abs(oc.curvature_d(k / 200000.0)));
    if (!(Mp(brute) <= m.value * Mp(1 + 1e-12)) || !(Mp(brute) >= m.value * Mp(1 - 1e-3)))
      log.add("SELF-maxkappa", where(seed, i, c) + " oracle=" + m.value.str(20) + " brute=" + fmt(brute));
    // Clearance to a disc and a polygon near the curve.
    const auto p = oc.point_d(0.4);
    std::vector<Zone> zones{DiscZone{{p.real() + 0.3, p.imag() + 0.2}, 0.1},
                            star_polygon(g, {p.real() - 0.2, p.imag() + 0.5}, 0.3)};
    for (const Zone& z : zones) {
      const Extremum e = clearance(oc, z);
      double bmin = std::numeric_limits<double>::infinity();
      for (int k = 0; k <= 200000; ++k) bmin = std::min(bmin, signed_distance_d(oc.point_d(k / 200000.0), z));
      // brute force resolves a kinked minimum only to ~ |r'| * 5e-6 / 2
      if (!(e.value <= Mp(bmin) + Mp(1e-15)) || !(e.value >= Mp(bmin) - Mp(1e-4)))
        log.add("SELF-clearance", where(seed, i, c) + " oracle=" + e.value.str(20) + " brute=" + fmt(bmin));
      if (!(abs(signed_distance(oc.point(e.where), z) - e.value) <= Mp(1e-25)))
        log.add("SELF-clearance-where", where(seed, i, c));
    }
    log.checked();
  }
  log.finish();
}

TEST(OracleMeasures, ArcLengthRandom) {
  const std::uint64_t seed = base_seed(2);
  FailureLog log("ArcLengthRandom");
  const int n = scaled_count(400);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const PHQuintic<double> c = i % 4 == 3 ? near_degenerate_curve(g) : random_curve(g);
    const OracleCurve oc(c);
    const double L = c.arc_length();
    if (!rel_close(Mp(L), oc.arc_length(), 1e-10))
      log.add("ARC-LENGTH", where(seed, i, c) + " expected " + oc.arc_length().str(25) + " got " + fmt(L));
    // The exact (Rational) path must be exact.
    const Rational Lq = c.convert<Rational>().arc_length();
    if (!rel_close(Mp(Lq), oc.arc_length(), 1e-45))
      log.add("ARC-LENGTH-RATIONAL", where(seed, i, c) + " expected " + oc.arc_length().str(25) +
                                         " got " + Mp(Lq).str(25));
    for (int k = 0; k < 4; ++k) {
      const double t = g.uniform();
      const double st = c.arc_length(t);
      if (!rel_close(Mp(st), oc.arc_length(Mp(t)), 1e-10, 1e-300))
        log.add("ARC-LENGTH(t)", where(seed, i, c) + " t=" + fmt(t) + " expected " +
                                     oc.arc_length(Mp(t)).str(25) + " got " + fmt(st));
    }
    log.checked();
  }
  log.finish();
}

TEST(OracleMeasures, ControlPointsAndPoints) {
  const std::uint64_t seed = base_seed(3);
  FailureLog log("ControlPointsAndPoints");
  const int n = scaled_count(200);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const PHQuintic<double> c = random_curve(g);
    const OracleCurve oc(c);
    const auto cp = c.control_points();
    const auto ocp = oc.control_points();
    double scale = 1;
    for (const auto& q : cp) scale = std::max(scale, std::hypot(q.re, q.im));
    for (int k = 0; k < 6; ++k)
      if (!(cabs(MpC(cp[k]) - ocp[k]) <= Mp(1e-14 * scale)))
        log.add("CONTROL-POINT", where(seed, i, c) + " k=" + std::to_string(k) + " expected (" +
                                     ocp[k].re.str(20) + "," + ocp[k].im.str(20) + ") got " + fmtc(cp[k]));
    for (int k = 0; k < 5; ++k) {
      const double t = g.uniform();
      const auto p = c.point(t);
      const MpC op = oc.point(Mp(t));
      if (!(cabs(MpC(p) - op) <= Mp(1e-13 * scale)))
        log.add("POINT", where(seed, i, c) + " t=" + fmt(t) + " expected (" + op.re.str(20) + "," +
                             op.im.str(20) + ") got " + fmtc(p));
      // Unit normal N = (y', -x') / sigma.
      const auto nn = c.unit_normal(t);
      const MpC on = oc.unit_normal(Mp(t));
      const double wm = max_w(c);
      const double cond = 1e-13 * std::max(1.0, wm * wm / oc.sigma(Mp(t)).to_double());
      if (!(cabs(MpC(nn) - on) <= Mp(cond)))
        log.add("UNIT-NORMAL", where(seed, i, c) + " t=" + fmt(t) + " expected (" + on.re.str(20) + "," +
                                   on.im.str(20) + ") got " + fmtc(nn));
    }
    log.checked();
  }
  log.finish();
}

// kappa(t) in binary64 against (x'y'' - y'x'') / sigma^3 evaluated by the oracle. Tolerance: the
// first-order rounding error of kappa = 2 cross(w, w') / |w|^4 in binary64 is a small multiple of
// eps * (|kappa| + 2 |w| |w'| / |w|^4) * max(1, max|w_i| / |w(t)|); we allow 1e-12 times that.
TEST(OracleMeasures, CurvatureMatchesOracle) {
  const std::uint64_t seed = base_seed(4);
  FailureLog log("CurvatureMatchesOracle");
  const int n = scaled_count(300);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const PHQuintic<double> c = i % 3 == 2 ? near_degenerate_curve(g) : random_curve(g);
    const OracleCurve oc(c);
    const double wm = max_w(c);
    for (int k = 0; k < 12; ++k) {
      const double t = k == 0 ? 0.0 : k == 1 ? 1.0 : g.uniform();
      const Mp T(t);
      const Mp want = oc.curvature(T);
      const double got = c.curvature(t);
      const MpC w = oc.preimage(T);
      const Mp sg = norm2(w);
      const Mp cond = abs(want) + Mp(2) * cabs(w) * cabs(oc.preimage_derivative(T)) / (sg * sg);
      const Mp amp = max(Mp(1), Mp(wm) / cabs(w));
      if (!(abs(Mp(got) - want) <= Mp(1e-12) * cond * amp))
        log.add("CURVATURE", where(seed, i, c) + " t=" + fmt(t) + " expected " + want.str(25) + " got " + fmt(got));
      if (k < 3) {
        const Rational kq = c.convert<Rational>().curvature(Rational(t));
        if (!rel_close(Mp(kq), want, 1e-40))
          log.add("CURVATURE-RATIONAL", where(seed, i, c) + " t=" + fmt(t) + " expected " + want.str(25) +
                                            " got " + Mp(kq).str(25));
      }
    }
    log.checked();
  }
  log.finish();
}

// Bending energy (closed form in the kernel) against adaptive Gauss-Legendre quadrature of
// kappa^2 sigma in MPFR: <= 1e-10 relative.
TEST(OracleMeasures, BendingEnergyRandom) {
  const std::uint64_t seed = base_seed(5);
  FailureLog log("BendingEnergyRandom");
  const int n = scaled_count(300);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const PHQuintic<double> c = random_curve(g);
    const OracleCurve oc(c);
    const Mp want = oc.bending_energy();
    double got = std::numeric_limits<double>::quiet_NaN();
    try { got = bending_energy(c); } catch (const std::exception& e) { log.add("EXCEPTION", where(seed, i, c) + e.what()); continue; }
    if (!rel_close(Mp(got), want, 1e-10))
      log.add("ENERGY", where(seed, i, c) + " expected " + want.str(25) + " got " + fmt(got));
    log.checked();
  }
  log.finish();
}

// Near-degenerate sigma (|w| ~ 1e-2 .. 1e-3.5 somewhere, possibly at an end): the partial
// fractions have nearly coincident poles close to [0, 1].
TEST(OracleMeasures, BendingEnergyNearDegenerateSigma) {
  const std::uint64_t seed = base_seed(6);
  FailureLog log("BendingEnergyNearDegenerateSigma");
  const int n = scaled_count(150);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    double eps = 0, t0 = 0;
    const PHQuintic<double> c = near_degenerate_curve(g, &eps, &t0);
    const OracleCurve oc(c);
    const Mp want = oc.bending_energy();
    double got = std::numeric_limits<double>::quiet_NaN();
    try { got = bending_energy(c); } catch (const std::exception& e) { log.add("EXCEPTION", where(seed, i, c) + e.what()); continue; }
    if (!rel_close(Mp(got), want, 1e-10))
      log.add("ENERGY", where(seed, i, c) + " eps=" + fmt(eps) + " t0=" + fmt(t0) + " min sigma=" +
                            oc.min_sigma().value.str(6) + " expected " + want.str(25) + " got " + fmt(got));
    log.checked();
  }
  log.finish();
}

TEST(OracleMeasures, BendingEnergySpecialCases) {
  // Straight line (w real multiples of 1+i, so x' = 0 exactly and kappa = 0 identically).
  const PHQuintic<double> line({0.5, -1}, {1, 1}, {0.75, 0.75}, {1.5, 1.5});
  const OracleCurve ol(line);
  EXPECT_EQ(ol.bending_energy(), Mp(0));
  EXPECT_LE(std::abs(bending_energy(line)), 1e-12) << describe(line);
  // Exact cusp: w(1/2) = 0 with a non-collinear w, so kappa^2 sigma is not integrable.
  const PHQuintic<double> cusp({0, 0}, {1, 0.5}, {-0.25, -0.75}, {-0.5, 1});
  EXPECT_EQ(OracleCurve(cusp).sigma(Mp(0.5)), Mp(0));
  EXPECT_EQ(bending_energy(cusp), std::numeric_limits<double>::infinity()) << describe(cusp);
  // A circle-like arc: w(t) = e^{i a t}-ish quadratic; just compare with the oracle.
  const PHQuintic<double> arc({1, 0}, {1, 0}, {1, 0.5}, {0.6, 0.8});
  const Mp want = OracleCurve(arc).bending_energy();
  EXPECT_TRUE(rel_close(Mp(bending_energy(arc)), want, 1e-10)) << want.str(25) << " vs " << bending_energy(arc);
}

// t(s) against MPFR inversion of s(t): <= 1e-14 relative (measures.h).
static void check_parameter_at_arc_length(FailureLog& log, std::uint64_t seed, int i, const PHQuintic<double>& c, Rng& g) {
  const OracleCurve oc(c);
  const double L = oc.length_d();
  std::vector<double> ss{0.0, L, L * 1e-10, L * (1 - 1e-12), std::nextafter(L, 0.0)};
  for (int k = 0; k < 10; ++k) ss.push_back(g.uniform(0, L));
  for (double s : ss) {
    double got = std::numeric_limits<double>::quiet_NaN();
    try { got = parameter_at_arc_length(c, s); } catch (const std::exception& e) {
      log.add("EXCEPTION", where(seed, i, c) + " s=" + fmt(s) + " " + e.what());
      continue;
    }
    const Mp want = oc.parameter_at_arc_length(Mp(s));
    if (!(abs(Mp(got) - want) <= Mp(1e-14) * want))
      log.add("T(S)", where(seed, i, c) + " s=" + fmt(s) + " [" + [&] { char b[40]; std::snprintf(b, 40, "%a", s); return std::string(b); }() +
                          "] expected t=" + want.str(25) + " got " + fmt(got) + " (rel err " +
                          (want > Mp(0) ? (abs(Mp(got) - want) / want).str(3) : std::string("inf")) + ")");
  }
  log.checked();
}

TEST(OracleMeasures, ParameterAtArcLengthRandom) {
  const std::uint64_t seed = base_seed(7);
  FailureLog log("ParameterAtArcLengthRandom");
  const int n = scaled_count(300);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    check_parameter_at_arc_length(log, seed, i, random_curve(g), g);
  }
  log.finish();
}

TEST(OracleMeasures, ParameterAtArcLengthNearDegenerateSigma) {
  const std::uint64_t seed = base_seed(8);
  FailureLog log("ParameterAtArcLengthNearDegenerateSigma");
  const int n = scaled_count(150);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    check_parameter_at_arc_length(log, seed, i, near_degenerate_curve(g), g);
  }
  log.finish();
}

TEST(OracleMeasures, RotationIndex) {
  const std::uint64_t seed = base_seed(9);
  FailureLog log("RotationIndex");
  const int n = scaled_count(150);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const PHQuintic<double> c = i % 3 == 2 ? near_degenerate_curve(g) : random_curve(g);
    const OracleCurve oc(c);
    const Mp want = oc.total_turning() / (Mp(2) * pi());
    const double got = rotation_index(c);
    if (!(abs(Mp(got) - want) <= Mp(1e-10)))
      log.add("ROTATION-INDEX", where(seed, i, c) + " expected " + want.str(25) + " got " + fmt(got));
    log.checked();
  }
  log.finish();
}

// The estimate is not a certificate, but a dense-sampling-plus-refinement estimate should be
// essentially exact on these curves; we require 1e-8 relative and never above the true max by
// more than rounding.
TEST(OracleMeasures, MaxAbsCurvatureEstimate) {
  const std::uint64_t seed = base_seed(10);
  FailureLog log("MaxAbsCurvatureEstimate");
  const int n = scaled_count(150);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const PHQuintic<double> c = random_curve(g);
    const OracleCurve oc(c);
    const Extremum m = oc.max_abs_curvature();
    const double got = max_abs_curvature_estimate(c);
    if (!rel_close(Mp(got), m.value, 1e-8))
      log.add("MAX-KAPPA-ESTIMATE", where(seed, i, c) + " expected " + m.value.str(25) + " at t=" +
                                        m.where.str(17) + " got " + fmt(got));
    log.checked();
  }
  log.finish();
}

// ---- Hermite -----------------------------------------------------------------------------
namespace {

void check_hermite(FailureLog& log, const std::string& tag, const HermiteData& data) {
  HermiteBranches hb;
  try { hb = hermite_branches(data); } catch (const std::exception& e) { log.add("EXCEPTION", tag + e.what()); return; }
  const double scale = std::max({std::hypot(data.p5.re - data.p0.re, data.p5.im - data.p0.im),
                                 std::hypot(data.d0.re, data.d0.im), std::hypot(data.d5.re, data.d5.im)});
  const MpC P0(data.p0), P5(data.p5), D0(data.d0), D5(data.d5);
  const std::vector<OracleCurve> ob = oracle::hermite_branches(data.p0, data.p5, data.d0, data.d5);
  std::array<Mp, 4> energy;
  for (int k = 0; k < 4; ++k) {
    const PHQuintic<double>& c = hb.curves[k];
    const OracleCurve oc(c);
    const std::string id = tag + " branch " + std::to_string(k) + " curve " + oc.describe();
    // Interpolation, on the exact curve named by the returned doubles.
    if (!(cabs(oc.p0() - P0) <= Mp(1e-12 * scale))) log.add("HERMITE-P0", id);
    const MpC end = oc.point(Mp(1));
    if (!(cabs(end - P5) <= Mp(1e-12 * scale)))
      log.add("HERMITE-P5", id + " end=(" + end.re.str(20) + "," + end.im.str(20) + ") target " + fmtc(data.p5));
    const MpC r0 = oc.derivative(Mp(0)), r1 = oc.derivative(Mp(1));
    if (!(cabs(r0 - D0) <= Mp(1e-12) * cabs(D0)))
      log.add("HERMITE-D0", id + " r'(0)=(" + r0.re.str(20) + "," + r0.im.str(20) + ") target " + fmtc(data.d0));
    if (!(cabs(r1 - D5) <= Mp(1e-12) * cabs(D5)))
      log.add("HERMITE-D5", id + " r'(1)=(" + r1.re.str(20) + "," + r1.im.str(20) + ") target " + fmtc(data.d5));
    // end_point_error: |p5(curve) - target| computed exactly, so correctly rounded up to a few ulps.
    const Mp epe_want = cabs(end - P5);
    const double epe = end_point_error(c, data.p5);
    if (!(abs(Mp(epe) - epe_want) <= Mp(4e-16) * epe_want + Mp(1e-300)))
      log.add("END-POINT-ERROR", id + " expected " + epe_want.str(20) + " got " + fmt(epe));
    // Branch convention of hermite.h, against the oracle's branch k (loose: convention check).
    for (int j = 0; j < 3; ++j) {
      const Mp wscale = max(Mp(1), cabs(ob[k].w()[j]));
      if (!(cabs(oc.w()[j] - ob[k].w()[j]) <= Mp(1e-10) * wscale))
        log.add("HERMITE-BRANCH-CONVENTION", id + " w" + std::to_string(j) + " expected (" +
                                                 ob[k].w()[j].re.str(17) + "," + ob[k].w()[j].im.str(17) + ")");
    }
    energy[k] = oc.bending_energy();
    if (!rel_close(Mp(hb.bending_energy[k]), energy[k], 1e-10))
      log.add("HERMITE-ENERGY", id + " expected " + energy[k].str(20) + " got " + fmt(hb.bending_energy[k]));
  }
  // chosen: least energy, exact ties (within kEnergyTieTolerance) to the lowest index.
  Mp emin = energy[0];
  for (const Mp& e : energy) emin = min(emin, e);
  const Mp ec = energy[hb.chosen];
  if (!(ec <= emin * Mp(1 + 2e-9)))
    log.add("HERMITE-CHOSEN", tag + " chosen " + std::to_string(hb.chosen) + " energy " + ec.str(17) + " but min " + emin.str(17));
  for (int k = 0; k < hb.chosen; ++k)
    if (abs(energy[k] - ec) <= Mp(0.5e-9) * ec)
      log.add("HERMITE-TIE", tag + " branch " + std::to_string(k) + " ties chosen " + std::to_string(hb.chosen));
  const PHQuintic<double> least = hermite_least_energy(data);
  if (!(least.preimage() == hb.curves[hb.chosen].preimage() && least.start() == hb.curves[hb.chosen].start()))
    log.add("HERMITE-LEAST", tag + " hermite_least_energy differs from curves[chosen]");
  log.checked();
}

}  // namespace

// Farouki & Dong, TOMS Algorithm 952 demo data: least-energy branch length 4.82416401898624.
TEST(OracleHermite, Toms952Reference) {
  const Complex<double> p0{0.8, 1.4}, p1{2.4, 0.8}, p4{2.6, 4.2}, p5{4.2, 3.6};
  // d0 = 5 (p1 - p0), d5 = 5 (p5 - p4): computed in MPFR and rounded (the values are 8-3i, 8-3i).
  const MpC D0 = Mp(5) * (MpC(p1) - MpC(p0)), D5 = Mp(5) * (MpC(p5) - MpC(p4));
  const HermiteData data{p0, p5, D0.to_double(), D5.to_double()};
  const double ref = 4.82416401898624;
  // The oracle's own least-energy branch reproduces the published length.
  const std::vector<OracleCurve> ob = oracle::hermite_branches(data.p0, data.p5, data.d0, data.d5);
  int best = 0;
  std::vector<Mp> e;
  for (const auto& c : ob) e.push_back(c.bending_energy());
  for (int k = 1; k < 4; ++k) if (e[k] < e[best]) best = k;
  EXPECT_LT(std::abs(ob[best].arc_length().to_double() - ref), 1e-13) << ob[best].arc_length().str(20);
  // The kernel.
  const PHQuintic<double> c = hermite_least_energy(data);
  EXPECT_NEAR(c.arc_length(), ref, 1e-13) << describe(c);
  EXPECT_TRUE(rel_close(OracleCurve(c).arc_length(), Mp(ref), 1e-13)) << OracleCurve(c).arc_length().str(20);
  const HermiteBranches hb = hermite_branches(data);
  EXPECT_NEAR(hb.bending_energy[hb.chosen], e[best].to_double(), 1e-10 * e[best].to_double());
  FailureLog log("Toms952Reference");
  check_hermite(log, "TOMS952", data);
  log.finish();
}

TEST(OracleHermite, RandomDataInterpolates) {
  const std::uint64_t seed = base_seed(11);
  FailureLog log("HermiteRandom");
  const int n = scaled_count(250);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    HermiteData d{g.in_box(3), g.in_box(3), g.polar(g.uniform(0.5, 8)), g.polar(g.uniform(0.5, 8))};
    if (i % 5 == 0) {  // pose form, typical planner input
      const Pose a{d.p0.re, d.p0.im, g.uniform(-M_PI, M_PI)}, b{d.p5.re, d.p5.im, g.uniform(-M_PI, M_PI)};
      const double c0 = g.uniform(0.5, 6), c5 = g.uniform(0.5, 6);
      d = pose_hermite(a, b, c0, c5);
      if (!(std::abs(d.d0.re - c0 * std::cos(a.heading)) <= 1e-15 * c0 && std::abs(d.d0.im - c0 * std::sin(a.heading)) <= 1e-15 * c0 &&
            std::abs(d.d5.re - c5 * std::cos(b.heading)) <= 1e-15 * c5 && std::abs(d.d5.im - c5 * std::sin(b.heading)) <= 1e-15 * c5 &&
            d.p0.re == a.x && d.p0.im == a.y && d.p5.re == b.x && d.p5.im == b.y))
        log.add("POSE-HERMITE", "index " + std::to_string(i) + " d0=" + fmtc(d.d0) + " d5=" + fmtc(d.d5));
    }
    std::ostringstream tag;
    tag << "seed=0x" << std::hex << seed << std::dec << " index=" << i << " data p0=" << fmtc(d.p0)
        << " p5=" << fmtc(d.p5) << " d0=" << fmtc(d.d0) << " d5=" << fmtc(d.d5);
    check_hermite(log, tag.str(), d);
  }
  log.finish();
}

TEST(OracleHermite, InvalidInputThrows) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(hermite_branches({{nan, 0}, {1, 0}, {1, 0}, {1, 0}}), std::invalid_argument);
  EXPECT_THROW(hermite_branches({{0, 0}, {1, inf}, {1, 0}, {1, 0}}), std::invalid_argument);
  EXPECT_THROW(hermite_branches({{0, 0}, {1, 0}, {0, 0}, {1, 0}}), std::invalid_argument);
  EXPECT_THROW(hermite_branches({{0, 0}, {1, 0}, {1, 0}, {0, 0}}), std::invalid_argument);
  EXPECT_THROW(hermite_branches({{2, 3}, {2, 3}, {1, 1}, {1, 1}}), std::invalid_argument);
  EXPECT_THROW(hermite_least_energy({{2, 3}, {2, 3}, {1, 1}, {1, 1}}), std::invalid_argument);
  // p0 = p5 with d0 != d5 is legal (a loop).
  EXPECT_NO_THROW(hermite_branches({{2, 3}, {2, 3}, {1, 1}, {-1, 1}}));
}
