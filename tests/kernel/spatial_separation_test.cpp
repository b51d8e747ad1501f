// 3D separation at equal time on paths whose closest approach is known exactly: translated
// copies with a vertical offset (decided exactly), straight paths crossing at different
// altitudes (at equal and unequal speeds, and nearly meeting), exact touches (decided by the
// exact fallback), and level planar paths (the planar certificate as reference).
#include "certificates.h"
#include "spatial_separation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace phplan;

namespace {

using Q = Quaternion<double>;
using Path = std::vector<SpatialPHQuintic<double>>;

// A = 2 + 2i: r' = (8, 0, 0); A = 2 + 2k: r' = (0, 8, 0). Both 8 long.
SpatialPHQuintic<double> east(Vec3<double> p0) { return {p0, Q(2, 2, 0, 0), Q(2, 2, 0, 0), Q(2, 2, 0, 0)}; }
SpatialPHQuintic<double> north(Vec3<double> p0) { return {p0, Q(2, 0, 0, 2), Q(2, 0, 0, 2), Q(2, 0, 0, 2)}; }

void expect_encloses(const SeparationCertificate& c, double value, double tolerance = 1e-9) {
  EXPECT_LE(c.lower, value);
  EXPECT_GE(c.upper, value);
  EXPECT_LE(c.upper - c.lower, tolerance);
}

}  // namespace

TEST(SpatialSeparation, TranslatedCopiesWithAVerticalOffsetAreExact) {
  const SpatialPHQuintic<double> bend({0, 0, 10}, Q(1, 0.5, -0.25, 0.5), Q(0.25, 1, 0.5, 0), Q(-0.5, 1.25, 0, 0.25));
  const SpatialPHQuintic<double> above({0, 0, 15}, bend.preimage()[0], bend.preimage()[1], bend.preimage()[2]);
  const Path a{bend}, b{above};
  const SeparationCertificate at_five = certify_spatial_separation(a, b, 5.0);
  EXPECT_TRUE(at_five.certified);  // exactly 5 apart, vertically
  EXPECT_EQ(at_five.nodes, 0);
  expect_encloses(at_five, 5.0, 1e-14);
  const SeparationCertificate more = certify_spatial_separation(a, b, std::nextafter(5.0, 6.0));
  EXPECT_FALSE(more.certified);
  ASSERT_TRUE(more.witness_time);
  EXPECT_EQ(*more.witness_time, 0.0);
  // At unequal speeds they are not translates in time: the general search decides.
  const SeparationCertificate general = certify_spatial_separation(a, b, 4.0, 1e-9, {1, 2});
  EXPECT_GT(general.nodes, 0);
  EXPECT_LE(general.lower, general.upper);
  EXPECT_LE(general.upper, 5.0 + 1e-12);  // at time 0 they are 5 apart
}

TEST(SpatialSeparation, CrossingAtDifferentAltitudes) {
  // a flies east along z = 0, b north through (4, 0, 3): at tau = 4 both are over (4, 0), 3 apart.
  const Path a{east({0, 0, 0})}, b{north({4, -4, 3})};
  const SeparationCertificate c = certify_spatial_separation(a, b, 2.9);
  EXPECT_TRUE(c.certified);
  expect_encloses(c, 3.0);
  const SeparationCertificate refuted = certify_spatial_separation(a, b, 3.1);
  EXPECT_FALSE(refuted.certified);
  ASSERT_TRUE(refuted.witness_time);
  EXPECT_NEAR(*refuted.witness_time, 4.0, 0.1);
  // At speeds (2, 1): |(2 tau - 4, 4 - tau, -3)|^2 is least at tau = 12/5: sqrt(12.2).
  const SeparationCertificate fast = certify_spatial_separation(a, b, 3.0, 1e-9, {2, 1});
  EXPECT_TRUE(fast.certified);
  expect_encloses(fast, std::sqrt(12.2));
}

TEST(SpatialSeparation, NearlyMeetingAboveEachOther) {
  // b passes 2^-20 above a's position at tau = 4.
  const Path a{east({0, 0, 0})}, b{north({4, -4, 0x1p-20})};
  const SeparationCertificate c = certify_spatial_separation(a, b, 0x1p-21);
  EXPECT_TRUE(c.certified);
  expect_encloses(c, 0x1p-20);
  const SeparationCertificate refuted = certify_spatial_separation(a, b, 0x1p-19);
  EXPECT_FALSE(refuted.certified);
  EXPECT_TRUE(refuted.witness_time);
}

TEST(SpatialSeparation, TouchesAreDecidedExactly) {
  // The crossing above, asked exactly its minimum 3 (at tau = 4), then just above it.
  const Path a{east({0, 0, 0})}, b{north({4, -4, 3})};
  const SeparationCertificate touch = certify_spatial_separation(a, b, 3.0);
  EXPECT_TRUE(touch.certified);
  expect_encloses(touch, 3.0);
  const SeparationCertificate above = certify_spatial_separation(a, b, std::nextafter(3.0, 4.0));
  EXPECT_FALSE(above.certified);
  ASSERT_TRUE(above.witness_time);
  EXPECT_NEAR(*above.witness_time, 4.0, 1e-6);
  // A curve peaking at t = 1/2 (A = 1 + i/2 + (t - 1/2) j: z' = -(2t - 1), z(1/2) = 1/4) and
  // its mirror image in a horizontal plane (the preimage (ax, a, az, ay)) started 1/2 + 3/4
  // higher: b - a is vertical, z_b - z_a = 3/4 + 2 (1/4 - z_a(t)), exactly 3/4 at the peak. A
  // touch of a curved flight: only the exact fallback decides it.
  const SpatialPHQuintic<double> peak({0, 0, 0}, Q(1, 0.5, -0.5, 0), Q(1, 0.5, 0, 0), Q(1, 0.5, 0.5, 0));
  const SpatialPHQuintic<double> mirror({0, 0, 1.25}, Q(0.5, 1, 0, -0.5), Q(0.5, 1, 0, 0), Q(0.5, 1, 0, 0.5));
  const Path low{peak}, high{mirror};
  const SeparationCertificate curved = certify_spatial_separation(low, high, 0.75);
  EXPECT_TRUE(curved.certified);
  EXPECT_TRUE(curved.exact_fallback);
  expect_encloses(curved, 0.75);
  const SeparationCertificate closer = certify_spatial_separation(low, high, std::nextafter(0.75, 1.0));
  EXPECT_FALSE(closer.certified);
  EXPECT_TRUE(closer.exact_fallback);
  ASSERT_TRUE(closer.witness_time);
  // At unit speed the peak is passed at tau = s(1/2) = (1 + 1/4) / 2 + 1/4 / 6 = 2/3.
  EXPECT_NEAR(*closer.witness_time, 2.0 / 3.0, 1e-6);
}

TEST(SpatialSeparation, LevelPathsAgreeWithThePlanarCertificate) {
  // Two planar paths lifted to altitudes dz apart: the 3D distance is sqrt(planar^2 + dz^2) at
  // every instant, so its minimum is sqrt(planar minimum^2 + dz^2).
  const PHQuintic<double> bend({0, 0}, {1, 0.5}, {0.25, 1}, {-0.5, 1.25});
  const PHQuintic<double> other({0.5, -0.25}, {1, 0}, {0.75, 0.75}, {0, 1});
  const SeparationCertificate planar = certify_separation(bend, other, 0.0);
  for (const double dz : {0.0, 0.75, 2.0}) {
    const Path a{SpatialPHQuintic<double>::from_planar(bend, 10)};
    const Path b{SpatialPHQuintic<double>::from_planar(other, 10 + dz)};
    const SeparationCertificate s = certify_spatial_separation(a, b, 0.0);
    EXPECT_LE(s.lower, std::hypot(planar.upper, dz) + 1e-12) << dz;
    EXPECT_GE(s.upper, std::hypot(planar.lower, dz) - 1e-12) << dz;
    EXPECT_LE(s.upper - s.lower, 1e-9);
    const double least = std::hypot(0.5 * (planar.lower + planar.upper), dz);
    EXPECT_TRUE(certify_spatial_separation(a, b, least * (1 - 1e-6)).certified) << dz;
    EXPECT_FALSE(certify_spatial_separation(a, b, least * (1 + 1e-6)).certified) << dz;
  }
}

TEST(SpatialSeparation, ChainsAndInputErrors) {
  // a: east then north from (8, 0, 0) (a chain); b: 4 above a's corner, hovering along east.
  const Path a{east({0, 0, 0}), north({8, 0, 0})};
  const Path b{east({0, 0, 4}), east({8, 0, 4})};
  // Until tau = 8 they are 4 apart; then a goes north and b east: farther.
  const SeparationCertificate c = certify_spatial_separation(a, b, 3.5);
  EXPECT_TRUE(c.certified);
  expect_encloses(c, 4.0);
  EXPECT_THROW(certify_spatial_separation(Path{}, b, 1.0), std::invalid_argument);
  EXPECT_THROW(certify_spatial_separation(a, b, 1.0, 1e-9, {0, 1}), std::invalid_argument);
}
