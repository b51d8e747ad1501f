// Certificates on adversarial cases whose answers are known exactly.
#include "certificates.h"
#include "hermite.h"
#include "offset.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace phplan;

namespace {

// w(t) = 1 + (i/4)(2t - t^2): kappa = (1 - t) / (1 + v^2)^2 with v = (2t - t^2)/4, so
// max |kappa| = 1 exactly, at t = 0.
const PHQuintic<double> kEndMax({0, 0}, {1, 0}, {1, 0.25}, {1, 0.25});

// r(t) = (3/4, 1) t: a straight path along a 3-4-5 direction; its control points are not
// binary64, so intervals cannot decide a tangency and the exact phase must.
const PHQuintic<double> kDiagonal({0, 0}, {1, 0.5}, {1, 0.5}, {1, 0.5});
// A quadrilateral whose near edge runs parallel to the path at distance exactly 1.25.
const PolygonZone kParallel{{{0.25, -1.75}, {4.25, -4.75}, {5.75, -2.75}, {1.75, 0.25}}};

}  // namespace

TEST(CurvatureCertificate, BoundMetWithEqualityIsCertifiedExactly) {
  const CurvatureCertificate c = certify_curvature(kEndMax, 1.0);
  EXPECT_TRUE(c.certified);
  EXPECT_LE(c.lower, 1.0);
  EXPECT_GE(c.upper, 1.0);
  EXPECT_LE(c.upper - c.lower, 1e-9);
  const CurvatureCertificate below = certify_curvature(kEndMax, std::nextafter(1.0, 0.0));
  EXPECT_FALSE(below.certified);
  ASSERT_TRUE(below.witness_t);
  EXPECT_GT(Rational(abs(kEndMax.convert<Rational>().curvature(Rational(*below.witness_t)))), Rational(std::nextafter(1.0, 0.0)));
}

TEST(CurvatureCertificate, EnclosureOfAnHermiteCurve) {
  const auto c = hermite_least_energy(pose_hermite({0, 0, std::numbers::pi / 2}, {30, 24, 0}, 40, 40));
  const CurvatureCertificate k = certify_curvature(c, 1.0 / 3.0);
  EXPECT_LE(k.upper - k.lower, 1e-9 * std::max(1.0, k.upper));
  // Every sampled |kappa| is below the certified upper bound; the lower bound is attained.
  double sampled = 0;
  for (int i = 0; i <= 4000; ++i) sampled = std::max(sampled, std::abs(c.convert<Rational>().curvature(Rational(i, 4000)).get_d()));
  EXPECT_LE(sampled, k.upper);
  EXPECT_EQ(k.certified, k.upper <= 1.0 / 3.0);
}

TEST(ClearanceCertificate, TangentToTheOffsetEdgeIsCertifiedExactly) {
  const std::vector<Zone> zones{kParallel};
  const ClearanceCertificate c = certify_clearance(kDiagonal, zones, 1.25);
  EXPECT_TRUE(c.certified);
  EXPECT_TRUE(c.exact_fallback);
  EXPECT_LE(c.lower, 1.25);
  EXPECT_GE(c.upper, 1.25);
  const ClearanceCertificate more = certify_clearance(kDiagonal, zones, std::nextafter(1.25, 2.0));
  EXPECT_FALSE(more.certified);
  EXPECT_EQ(more.nearest_zone, 0);
}

TEST(ClearanceCertificate, PathThroughAVertexAndAlongAnEdge) {
  // The path r(t) = (3/4, 1) t passes through the vertex (3/8, 1/2) of a triangle...
  const std::vector<Zone> vertex{PolygonZone{{{0.375, 0.5}, {2, 0}, {2, 1}}}};
  const ClearanceCertificate v = certify_clearance(kDiagonal, vertex, 0.01);
  EXPECT_EQ(v.lower, 0);
  EXPECT_FALSE(v.certified);
  ASSERT_TRUE(v.witness_t);
  // ...and runs along the edge (0,0)-(3/4,1) of another.
  const std::vector<Zone> edge{PolygonZone{{{0, 0}, {2, 0}, {0.75, 1}}}};
  const ClearanceCertificate e = certify_clearance(kDiagonal, edge, 0.01);
  EXPECT_EQ(e.upper, 0);
  EXPECT_FALSE(e.certified);
}

TEST(ClearanceCertificate, ZoneInsideTheOffsetBandIsCaughtWhereThePaperTestIsNot) {
  // A small disc on the path: both offsets at distance 1 pass around it without touching.
  const std::vector<Zone> zones{DiscZone{{0.375, 0.5}, 0.1}};
  const OffsetCrossing paper = paper_offset_test(kDiagonal, zones, 1.0);
  EXPECT_FALSE(paper.crosses);  // the paper would call this path safe
  const ClearanceCertificate c = certify_clearance(kDiagonal, zones, 1.0);
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.upper, 0);
  // A disc that the right offset does cross is reported by both.
  const std::vector<Zone> crossing{DiscZone{{1.175, -0.1}, 0.2}};
  const OffsetCrossing hit = paper_offset_test(kDiagonal, crossing, 1.0);
  EXPECT_TRUE(hit.crosses);
  EXPECT_EQ(hit.side, +1);
  EXPECT_FALSE(certify_clearance(kDiagonal, crossing, 1.0).certified);
}

TEST(PaperOffsetTest, InnerOffsetHasCuspsWhenTheMarginExceedsTheTurnRadius) {
  // kEndMax turns left with radius of curvature 1 at t = 0; the left offset r - d N at d = 3
  // runs backwards there (its speed sigma (1 - d kappa) changes sign): a cusp.
  const auto o = offset_curve(kEndMax.convert<Rational>(), Rational(-3));
  const auto ox = o.x, ow = o.w;
  const auto speed_sign = [&](const Rational& t) {
    // d/dt (x / w) has the sign of x' w - x w'.
    return sgn(ox.derivative()(t) * ow(t) - ox(t) * ow.derivative()(t));
  };
  EXPECT_NE(speed_sign(Rational(0)), speed_sign(Rational(1)));
}

TEST(SeparationCertificate, ParallelPathsAtKnownDistance) {
  // Two copies of the diagonal path, one shifted by (4, -3) * 0.25 (distance 1.25).
  const PHQuintic<double> shifted({1, -0.75}, {1, 0.5}, {1, 0.5}, {1, 0.5});
  const SeparationCertificate s = certify_separation(kDiagonal, shifted, 1.0);
  EXPECT_TRUE(s.certified);
  EXPECT_LE(s.lower, 1.25);
  EXPECT_GE(s.upper, 1.25);
  EXPECT_LE(s.upper - s.lower, 1e-9);
  EXPECT_FALSE(certify_separation(kDiagonal, shifted, 1.3).certified);
}
