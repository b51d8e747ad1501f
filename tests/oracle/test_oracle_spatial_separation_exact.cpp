// Spatial separation decided completely (the planar NearTangentExact family in 3D): pairs whose
// minimum 3D distance at equal time is within 1e-12 .. 1e-6 of the requirement on either side,
// or exactly on it (a touch, which counts as separated). For every pair
// certify_spatial_separation is never undecided (not certified and no witness), its decision
// equals the reference's, and a refutation's witness time shows the violation in MPFR. The
// references are independent of the kernel:
//   * mirrored pairs (b is a mirrored in a horizontal plane, one speed; az = 0, so the
//     mirror is the preimage (ax, a, 0, ay)): at equal times both are at the same parameter,
//     b - a is vertical, the distance is z_a(0) + z_b(0) - 2 z_a(t) and its minimum is at
//     t = 0, 1 or a root of a or ay (z' = -2 a ay): quadratics solved in MPFR;
//   * dyadic touches: a = c, ax = e, ay = q (2t - 1), az = 0 peaks at t = 1/2 at exactly
//     z(0) + c q / 2, so its mirror at z(0) + c q + d touches at exactly d;
//   * turned copies: the preimage A i or -A has the hodograph of A (A i A* is unchanged), so a
//     copy started elsewhere keeps the constant offset, at the exact distance |offset| at every
//     instant (the translation test sees other preimages and does not apply);
//   * touches at unequal speeds: a straight flight over the peak of a dyadic touch curve, at
//     the instant the curve is there (both heading +x): the minimum is the height difference;
//   * general pairs (random shapes and speeds): the MPFR oracle's minimum (mp_spatial_oracle.h).
#include "mp_spatial_oracle.h"
#include "oracle_test_util.h"
#include "spatial_separation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <vector>

using namespace phplan;
using namespace phplan::oracle;
using namespace phplan::oracle::testing;

namespace {

using Q = Quaternion<double>;
using Curve = SpatialPHQuintic<double>;

struct Tally {
  FailureLog& log;
  long exact = 0;
};

std::string describe_pair(const OracleSpatialCurve& oa, const OracleSpatialCurve& ob) {
  return "a " + oa.describe() + " b " + ob.describe();
}

// One decision against the reference minimum `truth` (holds iff truth >= required).
void check_decision(Tally& tally, const std::string& tag, const Curve& a, const Curve& b, const OracleSpatialCurve& oa,
                    const OracleSpatialCurve& ob, const Mp& truth, double required, SeparationSpeeds speeds) {
  const SeparationCertificate r = certify_spatial_separation(std::span(&a, 1), std::span(&b, 1), required, 1e-9, speeds);
  tally.log.checked();
  tally.exact += r.exact_fallback;
  const bool holds = truth >= Mp(required);
  std::ostringstream os;
  os << tag << " " << describe_pair(oa, ob) << " required=" << fmt(required) << " speeds=" << speeds.a << ","
     << speeds.b << " | reference minimum=" << truth.str(30) << " | got certified=" << r.certified
     << " lower=" << fmt(r.lower) << " upper=" << fmt(r.upper)
     << " witness_time=" << (r.witness_time ? fmt(*r.witness_time) : "none") << " exact_fallback=" << r.exact_fallback;
  if (!r.certified && !r.witness_time) {
    tally.log.add("UNDECIDED", os.str());
    return;
  }
  if (r.certified && !holds) tally.log.add("UNSOUND-CERTIFIED", os.str());
  if (!r.certified && holds) tally.log.add("INCOMPLETE-REFUTED", os.str());
  if (!(Mp(r.lower) <= truth + Mp(kValueTol) && Mp(r.upper) >= truth - Mp(kValueTol))) tally.log.add("UNSOUND-ENCLOSURE", os.str());
  if (r.witness_time) {
    const Mp horizon = min(oa.arc_length() / Mp(speeds.a), ob.arc_length() / Mp(speeds.b));
    const Mp at = spatial_separation_at(oa, ob, min(Mp(*r.witness_time), horizon), speeds.a, speeds.b);
    if (!(at < Mp(required))) tally.log.add("WITNESS-NOT-VIOLATING", os.str() + " separation there=" + at.str(30));
  }
}

// max over [0, 1] of z(t) for a curve with az = 0 (z' = -2 a ay).
Mp greatest_height(const Curve& c, const OracleSpatialCurve& oc) {
  const auto& A = c.preimage();
  Mp greatest = max(oc.point(Mp(0)).z, oc.point(Mp(1)).z);
  for (const auto& roots : {quadratic_roots_in_unit(A[0].a, A[1].a, A[2].a), quadratic_roots_in_unit(A[0].y, A[1].y, A[2].y)})
    for (const Mp& t : roots) greatest = max(greatest, oc.point(t).z);
  return greatest;
}

// The mirror image of c (az = 0) in a horizontal plane, started at height start_z.
Curve mirrored(const Curve& c, double start_z) {
  const auto swap = [](const Q& q) { return Q(q.x, q.a, q.z, q.y); };
  const auto& A = c.preimage();
  return Curve({c.start().x, c.start().y, start_z}, swap(A[0]), swap(A[1]), swap(A[2]));
}

// A curve with az = 0 that is not planar (a, ax, ay independent quadratics).
Curve random_flat_z_preimage(Rng& g) {
  const auto q = [&] { return Q(g.uniform(0.5, 2), g.uniform(-1, 1), g.uniform(-0.6, 0.6), 0); };
  return Curve({g.uniform(-3, 3), g.uniform(-3, 3), g.uniform(0, 3)}, q(), q(), q());
}

// The dyadic touch curve: a = c, ax = e, ay = q (2t - 1), az = 0 (peak at t = 1/2).
Curve peaked(const std::array<double, 3>& start, double c, double e, double q) {
  return Curve({start[0], start[1], start[2]}, Q(c, e, -q, 0), Q(c, e, 0, 0), Q(c, e, q, 0));
}

}  // namespace

TEST(OracleSpatialSeparation, NearTangentExact) {
  const std::uint64_t seed = base_seed(317);
  FailureLog log("SpatialSeparationNearTangentExact");
  Tally tally{log};
  const auto dyadic = [](Rng& g, double lo, double hi) { return std::ldexp(std::round(std::ldexp(g.uniform(lo, hi), 5)), -5); };
  // Mirrored pairs (every 4th an exact dyadic touch, asked at d and just above it).
  const int mirrored_count = scaled_count(800);
  for (int i = 0; i < mirrored_count; ++i) {
    Rng g(case_seed(seed, i));
    const double speed = std::exp2(g.uniform(-1, 1));
    if (i % 4 == 3) {
      const double c = dyadic(g, 0.5, 1.5), e = dyadic(g, -1, 1), q = dyadic(g, 0.1, 1);
      const Curve a = peaked({dyadic(g, -2, 2), dyadic(g, -2, 2), dyadic(g, 0, 2)}, c, e, q);
      const double required = dyadic(g, 0.1, 2);
      const Curve b = mirrored(a, a.start().z + c * q + required);  // all dyadic: exact
      const OracleSpatialCurve oa(a), ob(b);
      const Mp truth = Mp(a.start().z) + Mp(b.start().z) - Mp(2) * oa.point(Mp(0.5)).z;
      ASSERT_TRUE(truth == Mp(required)) << "the construction is exact";
      const double asked = (i / 4) % 2 == 0 ? required : std::nextafter(required, 3.0);
      check_decision(tally, case_tag(seed, i) + " touch", a, b, oa, ob, truth, asked, {speed, speed});
      continue;
    }
    const Curve a = random_flat_z_preimage(g);
    const OracleSpatialCurve oa(a);
    const double required = g.uniform(0.2, 2);
    const Mp peak = greatest_height(a, oa);
    const double start_z = (Mp(2) * peak - Mp(a.start().z) + Mp(required) + Mp(random_gap(g, i))).to_double();
    const Curve b = mirrored(a, start_z);
    const OracleSpatialCurve ob(b);
    const Mp truth = Mp(a.start().z) + Mp(start_z) - Mp(2) * peak;
    check_decision(tally, case_tag(seed, i) + " mirrored", a, b, oa, ob, truth, required, {speed, speed});
  }
  // Turned copies at a constant offset of exactly 13 m 2^-5 (the offset (3, 4, 12) m 2^-5 in
  // some order and signs, from a dyadic start), asked at that distance, just above, or
  // 1e-12 .. 1e-6 off. The distance is the same at every instant, so the intervals refine the
  // whole flight (about 3e4 nodes, a second per pair): few are asked.
  for (int i = 0; i < scaled_count(6); ++i) {
    Rng g(case_seed(seed, 1000 + i));
    const Curve c = random_flat_z_preimage(g);
    const Curve a({dyadic(g, -2, 2), dyadic(g, -2, 2), dyadic(g, 0, 2)}, c.preimage()[0], c.preimage()[1], c.preimage()[2]);
    const std::array<Q, 3> A = a.preimage();
    std::array<Q, 3> B;
    for (int k = 0; k < 3; ++k) B[k] = i % 2 == 0 ? Q(-A[k].x, A[k].a, A[k].z, -A[k].y) : Q(-A[k].a, -A[k].x, -A[k].y, -A[k].z);
    const double m = std::ldexp(static_cast<double>(g.integer(2, 12)), -5);
    std::array<double, 3> off{3 * m, 4 * m, 12 * m};
    std::swap(off[g.integer(0, 2)], off[2]);
    for (double& v : off) v *= g.integer(0, 1) == 0 ? 1 : -1;
    const Curve b({a.start().x + off[0], a.start().y + off[1], a.start().z + off[2]}, B[0], B[1], B[2]);
    const OracleSpatialCurve oa(a), ob(b);
    const Mp truth = Mp(13) * Mp(m);
    const MpV d{Mp(b.start().x) - Mp(a.start().x), Mp(b.start().y) - Mp(a.start().y), Mp(b.start().z) - Mp(a.start().z)};
    ASSERT_TRUE(d.x * d.x + d.y * d.y + d.z * d.z == truth * truth) << "the construction is exact";
    const double distance = 13 * m;
    const double asked = i % 3 == 0 ? distance : i % 3 == 1 ? std::nextafter(distance, 9.0) : distance - random_gap(g, i / 3);
    const double speed = std::exp2(g.uniform(-1, 1));
    check_decision(tally, case_tag(seed, 1000 + i) + " turned", a, b, oa, ob, truth, asked, {speed, speed});
  }
  // Touches at unequal speeds: the peaked curve at speed vb, heading +x at its peak; the straight
  // flight (A = 2: r' = (4, 0, 0), length 4) at speed k vb at height peak + d along y = y(1/2),
  // from x(1/2) - k s(1/2), so that both are at x(1/2) at tau = s(1/2) / vb.
  for (int i = 0; i < scaled_count(200); ++i) {
    Rng g(case_seed(seed, 2000 + i));
    const double c = dyadic(g, 0.5, 1.25), e = dyadic(g, -0.5, 0.5), q = dyadic(g, 0.1, 0.75);
    const double vb = std::exp2(g.integer(-1, 1));
    const int k = g.integer(0, 1) == 0 ? 2 : 5;
    const Curve peak_curve = peaked({dyadic(g, -2, 2), dyadic(g, -2, 2), dyadic(g, 0, 2)}, c, e, q);
    const OracleSpatialCurve ob(peak_curve);
    const MpV top = ob.point(Mp(0.5));
    const Mp s_half = ob.arc_length(Mp(0.5));
    if (!(Mp(4) / Mp(k) > s_half)) continue;  // the line must still fly then
    const double required = dyadic(g, 0.1, 1);
    const Curve line({(top.x - Mp(k) * s_half).to_double(), top.y.to_double(), (top.z + Mp(required)).to_double()},
                     Q(2, 0, 0, 0), Q(2, 0, 0, 0), Q(2, 0, 0, 0));
    const OracleSpatialCurve oa(line);
    // y(1/2) and the peak are dyadic; the start's x is exact up to the oracle's rounding (1/6).
    ASSERT_TRUE(Mp(line.start().y) == top.y && Mp(line.start().z) == top.z + Mp(required) &&
                abs(Mp(line.start().x) - (top.x - Mp(k) * s_half)) < Mp(kValueTol))
        << "the construction is exact";
    const double asked = i % 2 == 0 ? required : std::nextafter(required, 2.0);
    check_decision(tally, case_tag(seed, 2000 + i) + " touch-speeds", line, peak_curve, oa, ob, Mp(required), asked,
                   {k * vb, vb});
  }
  // General pairs: 8 pairs, 3 requirements each around the oracle's minimum (the exact
  // fallback on these costs up to about a second).
  for (int i = 0; i < 8; ++i) {
    Rng g(case_seed(seed, 3000 + i));
    const Curve a = random_flat_z_preimage(g);
    const Curve b0 = random_flat_z_preimage(g);
    const Curve b({a.start().x + g.uniform(-1.5, 1.5), a.start().y + g.uniform(-1.5, 1.5), a.start().z + g.uniform(-1, 1)},
                  b0.preimage()[0], b0.preimage()[1], b0.preimage()[2]);
    const SeparationSpeeds speeds{i % 2 == 0 ? 1.0 : std::exp2(g.uniform(-1, 1)), std::exp2(g.uniform(-1, 1))};
    const OracleSpatialCurve oa(a), ob(b);
    const Extremum E = min_spatial_separation(oa, ob, speeds.a, speeds.b);
    if (E.value < Mp(1e-3)) continue;  // they meet: no near-tangent requirement
    for (int j = 0; j < 3; ++j) {
      const double required = (E.value - Mp(random_gap(g, j))).to_double();
      check_decision(tally, case_tag(seed, 3000 + i) + " general#" + std::to_string(j), a, b, oa, ob, E.value, required,
                     speeds);
    }
  }
  std::printf("[SpatialSeparationNearTangentExact] exact fallback in %ld cases\n", tally.exact);
  log.finish();
}
