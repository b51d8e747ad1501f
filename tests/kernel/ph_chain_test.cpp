// Chains of PH quintics: joint checks against exact rational references written here from the
// end formulas (r'(0) = w0^2, r'(1) = w2^2, kappa(0) = 4 Im(conj(w0) w1) / |w0|^4,
// kappa(1) = -4 Im(conj(w2) w1) / |w2|^4, control points of report.md), exact lengths, arc
// length along the chain, combined certificates.
#include "ph_chain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace phplan;

namespace {

using Q = Rational;
using CQ = Complex<Rational>;

CQ exact(const Complex<double>& z) { return {Q(z.re), Q(z.im)}; }
Q im_conj_times(const CQ& a, const CQ& b) { return a.re * b.im - a.im * b.re; }  // Im(conj(a) b)
CQ square(const CQ& a) { return a * a; }

struct Reference {
  Q position_gap2, curvature_gap, tangent_cross, tangent_dot;
};

// The joint between a and b from the formulas alone (not through PHQuintic).
Reference reference_joint(const PHQuintic<double>& a, const PHQuintic<double>& b) {
  const CQ p0 = exact(a.start()), w0 = exact(a.preimage()[0]), w1 = exact(a.preimage()[1]), w2 = exact(a.preimage()[2]);
  const CQ end = p0 + (square(w0) + w0 * w1 + (Q(2) * square(w1) + w0 * w2) / Q(3) + w1 * w2 + square(w2)) / Q(5);
  const CQ v0 = exact(b.preimage()[0]), v1 = exact(b.preimage()[1]);
  const Q n2 = w2.re * w2.re + w2.im * w2.im, m2 = v0.re * v0.re + v0.im * v0.im;
  const Q kappa_end = Q(-4) * im_conj_times(w2, w1) / (n2 * n2);
  const Q kappa_start = Q(4) * im_conj_times(v0, v1) / (m2 * m2);
  const CQ gap = exact(b.start()) - end;
  const CQ ta = square(w2), tb = square(v0);
  return {gap.re * gap.re + gap.im * gap.im, abs(Q(kappa_start - kappa_end)), im_conj_times(ta, tb),
          ta.re * tb.re + ta.im * tb.im};
}

std::vector<PHQuintic<double>> random_chain(std::mt19937& rng, int segments) {
  std::uniform_real_distribution<double> u(-2, 2), lam(0.5, 2);
  std::vector<PHQuintic<double>> chain{PHQuintic<double>({u(rng), u(rng)}, {1 + 0.3 * u(rng), 0.3 * u(rng)},
                                                         {1 + 0.3 * u(rng), 0.3 * u(rng)}, {1 + 0.3 * u(rng), 0.3 * u(rng)})};
  while (static_cast<int>(chain.size()) < segments)
    chain.push_back(g2_successor(chain.back(), lam(rng), 1 + 0.2 * u(rng), {1 + 0.3 * u(rng), 0.3 * u(rng)}));
  return chain;
}

}  // namespace

TEST(PHChain, JointGapsMatchTheExactReference) {
  std::mt19937 rng(81);
  const double kappa_max = 1;
  for (int i = 0; i < 100; ++i) {
    const auto chain = random_chain(rng, 4);
    const auto joints = check_joints(chain, kappa_max);
    ASSERT_EQ(joints.size(), 3u);
    for (const JointCheck& j : joints) {
      const Reference r = reference_joint(chain[j.joint], chain[j.joint + 1]);
      EXPECT_EQ(j.position_gap, std::sqrt(round_to_nearest(r.position_gap2)));
      EXPECT_EQ(j.curvature_gap, round_to_nearest(r.curvature_gap));
      EXPECT_NEAR(j.tangent_angle, std::atan2(std::abs(r.tangent_cross.get_d()), r.tangent_dot.get_d()), 1e-15);
      // Built G2 in binary64: every joint is within the report.md tolerances, and the decisions
      // agree with the exact comparisons.
      EXPECT_TRUE(j.ok()) << "joint " << j.joint << ": gaps " << j.position_gap << ", " << j.tangent_angle << ", "
                          << j.curvature_gap;
      EXPECT_EQ(j.curvature_ok, r.curvature_gap <= Q(1e-6) * Q(kappa_max));
      EXPECT_EQ(j.tangent_ok, r.tangent_dot > 0 && r.tangent_cross * r.tangent_cross <= Q(1e-9) * Q(1e-9) * r.tangent_dot * r.tangent_dot);
    }
  }
}

TEST(PHChain, DyadicG2JointIsExact) {
  // |w2|^2 = 2 and lambda = 2 make every quantity of the successor dyadic: the stored joint is
  // G2 exactly (only the start point is rounded).
  const PHQuintic<double> a({0, 0}, {1, 0}, {1.5, 0.25}, {1, 1});
  const PHQuintic<double> b = g2_successor(a, 2, 0.75, {1.5, -0.5});
  const auto j = check_joints(std::vector{a, b}, 1).front();
  EXPECT_EQ(j.curvature_gap, 0);
  EXPECT_EQ(j.tangent_angle, 0);
  EXPECT_TRUE(j.ok());
  EXPECT_EQ(b.convert<Rational>().curvature(Q(0)), a.convert<Rational>().curvature(Q(1)));
}

TEST(PHChain, BrokenJointsAreFlaggedAtTheTolerances) {
  const PHQuintic<double> a({0, 0}, {1, 0}, {1.5, 0.25}, {1, 1});
  const PHQuintic<double> b = g2_successor(a, 2, 0.75, {1.5, -0.5});
  const double kappa_max = 0.5;
  // Curvature: moving w1' across w0' moves kappa(0) of b; the decision must match the exact
  // comparison on either side of 1e-6 kappa_max.
  for (const double delta : {1e-9, 1e-7, 1e-5, 1e-3}) {
    const auto w = b.preimage();
    const PHQuintic<double> bent(b.start(), w[0], w[1] + Complex<double>(-delta, delta), w[2]);
    const auto j = check_joints(std::vector{a, bent}, kappa_max).front();
    const Reference r = reference_joint(a, bent);
    EXPECT_EQ(j.curvature_ok, r.curvature_gap <= Q(1e-6) * Q(kappa_max)) << delta;
    EXPECT_TRUE(j.position_ok && j.tangent_ok);
  }
  // Position: a start moved by more than 1e-9 relative fails, by less passes.
  for (const double shift : {1e-10, 1e-8}) {
    const PHQuintic<double> moved({b.start().re + shift, b.start().im}, b.preimage()[0], b.preimage()[1], b.preimage()[2]);
    const auto j = check_joints(std::vector{a, moved}, kappa_max).front();
    EXPECT_EQ(j.position_ok, shift < 1e-9) << shift;
  }
  // Tangent: w0' turned by 1e-8 rad fails; reversed (w0' = -lambda w2) is the same tangent.
  {
    const auto w = b.preimage();
    const double c = std::cos(0.5e-8), s = std::sin(0.5e-8);  // w turns by half the angle of w^2
    const PHQuintic<double> turned(b.start(), w[0] * Complex<double>(c, s), w[1], w[2]);
    EXPECT_FALSE(check_joints(std::vector{a, turned}, kappa_max).front().tangent_ok);
    const PHQuintic<double> reversed(b.start(), -w[0], -w[1], -w[2]);
    const auto j = check_joints(std::vector{a, reversed}, kappa_max).front();
    EXPECT_TRUE(j.ok());
  }
  // A cusp at the joint has no tangent.
  const PHQuintic<double> stopped(b.start(), {0, 0}, b.preimage()[1], b.preimage()[2]);
  const auto j = check_joints(std::vector{a, stopped}, kappa_max).front();
  EXPECT_FALSE(j.tangent_ok);
  EXPECT_FALSE(j.curvature_ok);
}

TEST(PHChain, LengthIsTheExactSumAndArcLengthRunsAlongTheChain) {
  std::mt19937 rng(82);
  for (int i = 0; i < 20; ++i) {
    const auto chain = random_chain(rng, 3);
    Q sum(0);
    for (const auto& c : chain) {
      const CQ w0 = exact(c.preimage()[0]), w1 = exact(c.preimage()[1]), w2 = exact(c.preimage()[2]);
      const auto n = [](const CQ& z) -> Q { return z.re * z.re + z.im * z.im; };
      const auto d = [](const CQ& a, const CQ& b) -> Q { return a.re * b.re + a.im * b.im; };
      sum += (n(w0) + d(w0, w1) + (Q(2) * n(w1) + d(w0, w2)) / Q(3) + d(w1, w2) + n(w2)) / Q(5);
    }
    EXPECT_EQ(chain_length(chain), sum);
    const ChainArcLength along(chain);
    EXPECT_EQ(along.length(), round_to_nearest(sum));
    // At each joint the location is the next segment's start; just before it, the previous end.
    for (std::size_t k = 1; k < chain.size(); ++k) {
      const double s = along.segment_start(k);
      const auto at = along.locate(s);
      EXPECT_EQ(at.segment, k);
      EXPECT_LE(at.t, 1e-12);
      const auto before = along.locate(std::nextafter(s, 0.0));
      EXPECT_EQ(before.segment, k - 1);
      EXPECT_GE(before.t, 1 - 1e-12);
    }
    const auto end = along.locate(along.length());
    EXPECT_EQ(end.segment, chain.size() - 1);
    EXPECT_EQ(end.t, 1.0);
    EXPECT_THROW(along.locate(along.length() * (1 + 1e-9)), std::invalid_argument);
  }
}

TEST(PHChain, CombinedCertificatesNameTheSegment) {
  // The arch (y = t - t^2, max |kappa| below 4) and a bend sharper than that (not G2 joints:
  // only the combination is under test).
  const PHQuintic<double> arch({0, 0}, {1, 0.5}, {1, 0}, {1, -0.5});
  const auto arch_end = arch.convert<Rational>().end();
  const PHQuintic<double> bend({round_to_nearest(arch_end.re), round_to_nearest(arch_end.im)}, {1, 0}, {1, 2}, {1, 0});
  const std::vector<PHQuintic<double>> chain{arch, bend, arch};
  const CurvatureCertificate k_arch = certify_curvature(arch, 4), k_bend = certify_curvature(bend, 4);
  ASSERT_TRUE(k_arch.certified);
  ASSERT_FALSE(k_bend.certified);
  const ChainCurvature c = certify_chain_curvature(chain, 4);
  ASSERT_EQ(c.segments.size(), 3u);
  EXPECT_FALSE(c.path.certified);
  EXPECT_EQ(c.path.segment, 1);
  EXPECT_EQ(c.path.witness_t, k_bend.witness_t);
  EXPECT_EQ(c.path.lower, std::max(k_arch.lower, k_bend.lower));
  EXPECT_EQ(c.path.upper, std::max(k_arch.upper, k_bend.upper));
  // Within the bend's bound all segments hold; the extreme is the bend.
  const ChainCurvature loose = certify_chain_curvature(chain, 1e3);
  EXPECT_TRUE(loose.path.certified);
  EXPECT_EQ(loose.path.segment, 1);
  EXPECT_FALSE(loose.path.witness_t);
  // A single segment's combined certificate is its own (no segment index).
  const ChainCurvature one = certify_chain_curvature(std::span(&arch, 1), 4);
  EXPECT_FALSE(one.path.segment);
  EXPECT_EQ(one.path.upper, k_arch.upper);

  const std::vector<Zone> zones{DiscZone{{2.5, -3}, 1}};
  const ChainClearance cl = certify_chain_clearance(chain, zones, 0.5);
  double least_upper = INFINITY;
  for (const auto& s : cl.segments) {
    least_upper = std::min(least_upper, s.upper);
    EXPECT_LE(cl.path.lower, s.lower);
  }
  EXPECT_EQ(cl.path.upper, least_upper);
  EXPECT_EQ(cl.path.certified, cl.segments[0].certified && cl.segments[1].certified && cl.segments[2].certified);
}
