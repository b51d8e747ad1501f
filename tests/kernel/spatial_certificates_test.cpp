// Spatial curvature and climb certificates on curves whose extremes are known exactly: rigidly
// turned planar curves (same curvature), straight lines along rational directions (constant
// flight-path angle) and planar preimages (the planar certificate as reference).
#include "hermite.h"
#include "spatial_certificates.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace phplan;

namespace {

using Q = Quaternion<double>;

// kappa(1) = 1 is the maximum of this planar curve (tests/kernel/certificates_test.cpp).
const PHQuintic<double> kEndMax({0, 0}, {1, 0}, {1, 0.25}, {1, 0.25});

// U A with the dyadic unit quaternion U = (1 + i + j + k) / 2 turns the hodograph rigidly out
// of the plane: a genuinely spatial curve whose curvature is the planar one exactly.
SpatialPHQuintic<double> turned(const PHQuintic<double>& c) {
  const auto s = SpatialPHQuintic<double>::from_planar(c, 0);
  const Q U(0.5, 0.5, 0.5, 0.5);
  const auto& A = s.preimage();
  return SpatialPHQuintic<double>(s.start(), U * A[0], U * A[1], U * A[2]);
}

// A = 2 - j: r' = (3, 0, 4), a line climbing at asin(4/5).
const SpatialPHQuintic<double> kClimbingLine({0, 0, 0}, Q(2, 0, -1, 0), Q(2, 0, -1, 0), Q(2, 0, -1, 0));
const double kLineClimbDeg = std::asin(0.8) * 180 / std::numbers::pi;

}  // namespace

TEST(SpatialCurvatureCertificate, TurnedCurveMeetsItsBoundWithEqualityExactly) {
  const auto c = turned(kEndMax);
  const auto h = c.hodograph();
  const auto& zp = h[2].coeffs();
  ASSERT_TRUE(std::any_of(zp.begin(), zp.end(), [](double v) { return v != 0; }));  // leaves the plane
  const CurvatureCertificate k = certify_spatial_curvature(c, 1.0);
  EXPECT_TRUE(k.certified);
  EXPECT_LE(k.lower, 1.0);
  EXPECT_GE(k.upper, 1.0);
  EXPECT_LE(k.upper - k.lower, 1e-9);
  const double below = std::nextafter(1.0, 0.0);
  const CurvatureCertificate b = certify_spatial_curvature(c, below);
  EXPECT_FALSE(b.certified);
  ASSERT_TRUE(b.witness_t);
  EXPECT_GT(c.convert<Rational>().curvature_squared(Rational(*b.witness_t)), Rational(below) * Rational(below));
  EXPECT_TRUE(decide_spatial_curvature(c, 1.0).holds);
  EXPECT_FALSE(decide_spatial_curvature(c, below).holds);
}

TEST(SpatialCurvatureCertificate, PlanarPreimageAgreesWithThePlanarCertificate) {
  const auto planar = hermite_least_energy(pose_hermite({0, 0, std::numbers::pi / 2}, {30, 24, 0}, 40, 40));
  const CurvatureCertificate p = certify_curvature(planar, 1.0 / 3.0);
  const CurvatureCertificate s = certify_spatial_curvature(SpatialPHQuintic<double>::from_planar(planar, 5), 1.0 / 3.0);
  EXPECT_LE(s.upper - s.lower, 1e-9 * std::max(1.0, s.upper));
  EXPECT_LE(s.lower, p.upper);
  EXPECT_LE(p.lower, s.upper);
  EXPECT_EQ(s.certified, p.certified);
}

TEST(SpatialCurvatureCertificate, StraightLineHasZeroCurvatureProvenExactly) {
  const CurvatureCertificate k = certify_spatial_curvature(kClimbingLine, 0.0);
  EXPECT_TRUE(k.certified);
  EXPECT_EQ(k.upper, 0.0);
}

TEST(SpatialCurvatureCertificate, CuspIsNeverCertified) {
  // A(1/2) = 0: the components all vanish there.
  const SpatialPHQuintic<double> c({0, 0, 0}, Q(1, 1, 0, -1), Q(0, 0, 0, 0), Q(-1, -1, 0, 1));
  const CurvatureCertificate k = certify_spatial_curvature(c, 1e6);
  EXPECT_FALSE(k.certified);
  EXPECT_TRUE(k.cusp);
  ASSERT_TRUE(k.witness_t);
  EXPECT_EQ(*k.witness_t, 0.5);
  const ClimbCertificate climb = certify_climb(c, 45, 45);
  EXPECT_FALSE(climb.certified);
  EXPECT_TRUE(climb.cusp);
  EXPECT_EQ(climb.lower, -90);
  EXPECT_EQ(climb.upper, 90);
  EXPECT_FALSE(decide_climb(c, 45, 45).holds);
}

TEST(ClimbCertificate, StraightLineEnclosesItsConstantAngle) {
  const ClimbCertificate c = certify_climb(kClimbingLine, 10, 60);
  EXPECT_TRUE(c.certified);
  EXPECT_LE(c.lower, c.lowest);
  EXPECT_LE(c.highest, c.upper);
  EXPECT_NEAR(c.lower, kLineClimbDeg, 1e-9);
  EXPECT_NEAR(c.upper, kLineClimbDeg, 1e-9);
  EXPECT_LE(c.upper - c.lower, 2e-9);
  // asin(4/5) in degrees is irrational: limits 1e-10 degrees either side are decided.
  EXPECT_TRUE(decide_climb(kClimbingLine, 10, kLineClimbDeg + 1e-10).holds);
  const ClimbDecision below = decide_climb(kClimbingLine, 10, kLineClimbDeg - 1e-10);
  EXPECT_FALSE(below.holds);
  EXPECT_TRUE(below.witness_t);
  const ClimbCertificate fails = certify_climb(kClimbingLine, 10, 53);
  EXPECT_FALSE(fails.certified);
  EXPECT_TRUE(fails.witness_t);
  EXPECT_GE(fails.highest, 53);
}

TEST(ClimbCertificate, LevelCurveIsLevelExactly) {
  const ClimbCertificate c = certify_climb(SpatialPHQuintic<double>::from_planar(kEndMax, 7), 1, 1);
  EXPECT_TRUE(c.certified);
  EXPECT_GE(c.lower, -1e-9);
  EXPECT_LE(c.upper, 1e-9);
  EXPECT_LE(c.lower, 0.0);
  EXPECT_GE(c.upper, 0.0);
}

TEST(ClimbCertificate, TurnedCurveDescendsAndClimbs) {
  const auto c = turned(kEndMax);
  const ClimbCertificate k = certify_climb(c, 89, 89);
  EXPECT_TRUE(k.certified);
  // Every sampled angle lies in the enclosure; its ends are attained to the tolerance.
  double lo = 90, hi = -90;
  for (int i = 0; i <= 2000; ++i) {
    const double g = climb_angle(c, i / 2000.0) * 180 / std::numbers::pi;
    lo = std::min(lo, g);
    hi = std::max(hi, g);
  }
  EXPECT_LE(k.lower, lo);
  EXPECT_GE(k.upper, hi);
  EXPECT_NEAR(k.lower, lo, 1e-6);
  EXPECT_NEAR(k.upper, hi, 1e-6);
  EXPECT_LE(k.lowest - k.lower, 1e-9);
  EXPECT_LE(k.upper - k.highest, 1e-9);
  EXPECT_FALSE(certify_climb(c, 89, std::max(1.0, hi - 1e-3)).certified);
}

TEST(ClimbCertificate, LimitsOutsideTheOpenRangeAreInputErrors) {
  EXPECT_THROW(certify_climb(kClimbingLine, 0, 10), std::invalid_argument);
  EXPECT_THROW(certify_climb(kClimbingLine, 10, 90), std::invalid_argument);
}
