// Separation decided completely: 10^4 cases whose minimum distance is within 1e-12 .. 1e-6 of
// the requirement on either side, or exactly on it (a touch, which counts as separated). For
// every pair: certify_separation is never undecided (not certified and no witness), its
// decision equals the reference's, and a refutation's witness time shows the violation in
// MPFR. The references are independent of the kernel:
//   * mirrored pairs (b is a mirrored in a horizontal line, one speed): at equal times both are
//     at the same parameter, the distance is 2 y_a(t) - y_a(0) - y_b(0) and its minimum is at
//     t = 0, 1 or a root of u or v (y' = 2 u v, w = u + i v): quadratics solved in MPFR;
//   * general pairs (random shapes and speeds): the MPFR oracle's minimum (mp_oracle.h);
//   * touches at unequal speeds: a straight flight passing under a dip's lowest point at the
//     instant the dip is there, both heading +x: the minimum is the exact height difference
//     (the construction is in small dyadics, so every number is exact in binary64).
#include "certificates.h"
#include "oracle_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <vector>

using namespace phplan;
using namespace phplan::oracle;
using namespace phplan::oracle::testing;

namespace {

struct Tally {
  FailureLog& log;
  long exact = 0;
};

// One decision against the reference minimum `truth` (holds iff truth >= required).
void check_decision(Tally& tally, const std::string& tag, const PHQuintic<double>& a, const PHQuintic<double>& b,
                    const OracleCurve& oa, const OracleCurve& ob, const Mp& truth, double required,
                    SeparationSpeeds speeds) {
  const SeparationCertificate r = certify_separation(a, b, required, 1e-9, speeds);
  tally.log.checked();
  tally.exact += r.exact_fallback;
  const bool holds = truth >= Mp(required);
  std::ostringstream os;
  os << tag << " a " << oa.describe() << " b " << ob.describe() << " required=" << fmt(required) << " speeds=" << speeds.a
     << "," << speeds.b << " | reference minimum=" << truth.str(30) << " | got certified=" << r.certified
     << " witness_time=" << (r.witness_time ? fmt(*r.witness_time) : "none") << " exact_fallback=" << r.exact_fallback;
  if (!r.certified && !r.witness_time) {
    tally.log.add("UNDECIDED", os.str());
    return;
  }
  if (r.certified && !holds) tally.log.add("UNSOUND-CERTIFIED", os.str());
  if (!r.certified && holds) tally.log.add("INCOMPLETE-REFUTED", os.str());
  if (r.witness_time) {
    const Mp horizon = min(oa.arc_length() / Mp(speeds.a), ob.arc_length() / Mp(speeds.b));
    const Mp at = separation_at(oa, ob, min(Mp(*r.witness_time), horizon), speeds.a, speeds.b);
    if (!(at < Mp(required))) tally.log.add("WITNESS-NOT-VIOLATING", os.str() + " separation there=" + at.str(30));
  }
}

// min over [0, 1] of y(t) for the curve (y' = 2 u v).
Mp least_height(const PHQuintic<double>& a, const OracleCurve& oa) {
  const auto& w = a.preimage();
  Mp least = min(oa.point(Mp(0)).im, oa.point(Mp(1)).im);
  for (const auto& roots : {quadratic_roots_in_unit(w[0].re, w[1].re, w[2].re), quadratic_roots_in_unit(w[0].im, w[1].im, w[2].im)})
    for (const Mp& t : roots) least = min(least, oa.point(t).im);
  return least;
}

PHQuintic<double> mirrored(const PHQuintic<double>& a, double start_y) {
  const auto& w = a.preimage();
  return PHQuintic<double>({a.start().re, start_y}, {w[0].re, -w[0].im}, {w[1].re, -w[1].im}, {w[2].re, -w[2].im});
}

}  // namespace

TEST(OracleSeparation, NearTangentExact) {
  const std::uint64_t seed = base_seed(305);
  FailureLog log("SeparationNearTangentExact");
  Tally tally{log};
  // Mirrored pairs (8820; every 8th an exact touch, from above and just below).
  for (int i = 0; i < 8820; ++i) {
    Rng g(case_seed(seed, i));
    const double speed = std::exp2(g.uniform(-1, 1));
    if (i % 8 == 7) {
      // u = c, v = q (2t - 1): y' = 2 c q (2t - 1), least at t = 1/2, y(1/2) = y(0) - c q / 2.
      // Small dyadics: every number below is exact in binary64.
      const auto dyadic = [&](double lo, double hi) { return std::ldexp(std::round(std::ldexp(g.uniform(lo, hi), 6)), -6); };
      const double c = dyadic(0.2, 2), q = dyadic(0.1, 1.5);
      const PHQuintic<double> a({dyadic(-2, 2), dyadic(-2, 2)}, {c, -q}, {c, 0}, {c, q});
      const OracleCurve oa(a);
      const Mp lowest = oa.point(Mp(0.5)).im;
      const double required = dyadic(0.1, 2);
      const double start_y = (Mp(2) * lowest - Mp(a.start().im) - Mp(required)).to_double();
      const PHQuintic<double> b = mirrored(a, start_y);
      const OracleCurve ob(b);
      const Mp truth = Mp(2) * lowest - Mp(a.start().im) - Mp(start_y);
      ASSERT_TRUE(truth == Mp(required)) << "the construction is exact";
      const double asked = (i / 8) % 2 == 0 ? required : std::nextafter(required, 3.0);
      check_decision(tally, case_tag(seed, i) + " touch", a, b, oa, ob, truth, asked, {speed, speed});
      continue;
    }
    const PHQuintic<double> a = random_curve(g);
    const OracleCurve oa(a);
    const double required = g.uniform(0.2, 2);
    const double start_y = (Mp(2) * least_height(a, oa) - Mp(a.start().im) - Mp(required) - Mp(random_gap(g, i))).to_double();
    const PHQuintic<double> b = mirrored(a, start_y);
    const OracleCurve ob(b);
    const Mp truth = Mp(2) * least_height(a, oa) - Mp(a.start().im) - Mp(start_y);
    check_decision(tally, case_tag(seed, i) + " mirrored", a, b, oa, ob, truth, required, {speed, speed});
  }
  // General pairs: 20 pairs, 10 requirements each around the oracle's minimum (the exact
  // fallback on these costs up to about a second: few are asked).
  for (int i = 0; i < 20; ++i) {
    Rng g(case_seed(seed, 10000 + i));
    const PHQuintic<double> a = random_curve(g);
    const PHQuintic<double> b0 = random_curve(g);
    const auto off = g.in_box(1.5);
    const PHQuintic<double> b({a.start().re + off.re, a.start().im + off.im}, b0.preimage()[0], b0.preimage()[1],
                              b0.preimage()[2]);
    const SeparationSpeeds speeds{i % 2 == 0 ? 1.0 : std::exp2(g.uniform(-1, 1)), std::exp2(g.uniform(-1, 1))};
    const OracleCurve oa(a), ob(b);
    const Extremum E = min_separation(oa, ob, speeds.a, speeds.b);
    if (E.value < Mp(1e-3)) continue;  // they meet: no near-tangent requirement
    for (int k = 0; k < 10; ++k) {
      const double required = (E.value - Mp(random_gap(g, k))).to_double();
      check_decision(tally, case_tag(seed, 10000 + i) + " general#" + std::to_string(k), a, b, oa, ob, E.value, required,
                     speeds);
    }
  }
  // Touches at unequal speeds (1000): the dip (u = c, v(t) = v2 (2t - 1): lowest at t = 1/2,
  // heading +x there) at speed vb; the straight flight at speed k vb along y = y_line, from
  // x_b(1/2) - k s_b(1/2) = x_b(0) + (1 - k) c^2 / 2 - (1 + k) v2^2 / 6 (dyadic for k = 2, 5), so
  // that both are at x_b(1/2) at tau = s_b(1/2) / vb.
  for (int i = 0; i < 1000; ++i) {
    Rng g(case_seed(seed, 20000 + i));
    const auto dyadic = [&](double lo, double hi) { return std::ldexp(std::round(std::ldexp(g.uniform(lo, hi), 5)), -5); };
    const double c = dyadic(0.5, 1.25), v2 = dyadic(0.1, 0.75), vb = std::exp2(g.integer(-1, 1));
    const int k = g.integer(0, 1) == 0 ? 2 : 5;
    const PHQuintic<double> dip({dyadic(-2, 2), dyadic(-2, 2)}, {c, -v2}, {c, 0}, {c, v2});
    const OracleCurve ob(dip);
    const MpC lowest = ob.point(Mp(0.5));
    const Mp s_half = ob.arc_length(Mp(0.5));
    const double required = dyadic(0.1, 1);
    const double y_line = (lowest.im - Mp(required)).to_double();
    const double x_line = (lowest.re - Mp(k) * s_half).to_double();
    const PHQuintic<double> line({x_line, y_line}, {2, 0}, {2, 0}, {2, 0});  // length 4, flown +x
    const OracleCurve oa(line);
    // Exact up to the oracle's own rounding (1/6 is not dyadic).
    ASSERT_TRUE(abs(Mp(x_line) - (lowest.re - Mp(k) * s_half)) < Mp(kValueTol) && Mp(y_line) == lowest.im - Mp(required))
        << "the construction is exact";
    if (!(Mp(4) / Mp(k * vb) > s_half / Mp(vb))) continue;  // the line must still fly then
    const double asked = i % 2 == 0 ? required : std::nextafter(required, 2.0);
    check_decision(tally, case_tag(seed, 20000 + i) + " touch-speeds", line, dip, oa, ob, Mp(required), asked, {k * vb, vb});
  }
  std::printf("[SeparationNearTangentExact] exact fallback in %ld cases\n", tally.exact);
  log.finish();
}
