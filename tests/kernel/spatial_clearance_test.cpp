// Signed 3D clearance to prisms on curves whose minimum is known exactly: straight level lines
// (r' = (16, 0, 0)) over, under, beside, through and past the edges of boxes and cylinders, a
// curve in the x-z plane tangent to the margin above a ceiling, and level planar curves against
// unbounded prisms (the planar certificate as reference).
#include "hermite.h"
#include "spatial_clearance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

using namespace phplan;

namespace {

using Q = Quaternion<double>;
constexpr double kInf = std::numeric_limits<double>::infinity();

// r(t) = (16 t, y, z): A = 4.
SpatialPHQuintic<double> level_line(double y, double z) {
  return SpatialPHQuintic<double>({0, y, z}, Q(4, 0, 0, 0), Q(4, 0, 0, 0), Q(4, 0, 0, 0));
}

// The footprint [4, 12] x [-2, 2] between floor and ceiling.
Prism box(double floor, double ceiling) {
  return {PolygonZone{{{4, -2}, {12, -2}, {12, 2}, {4, 2}}}, {floor, ceiling}};
}

void expect_encloses(const ClearanceCertificate& c, double value) {
  EXPECT_LE(c.lower, value);
  EXPECT_GE(c.upper, value);
  EXPECT_LE(c.upper - c.lower, 1e-9);
}

// Certified at exactly `value`, refuted (with a witness) just above it.
void expect_clearance_exactly(const SpatialPHQuintic<double>& c, const std::vector<Prism>& zones, double value) {
  const ClearanceCertificate at = certify_spatial_clearance(c, zones, value);
  EXPECT_TRUE(at.certified) << "at " << value;
  expect_encloses(at, value);
  const ClearanceCertificate above = certify_spatial_clearance(c, zones, std::nextafter(value, kInf));
  EXPECT_FALSE(above.certified) << "above " << value;
  EXPECT_TRUE(above.witness_t);
  EXPECT_EQ(above.nearest_zone, 0);
}

}  // namespace

TEST(SpatialClearance, LevelFlightAtTheMarginOverACeilingIsExact) {
  // z = 70 over a zone up to 60: clearance 10 along the whole overflight.
  expect_clearance_exactly(level_line(0, 70), {box(-kInf, 60)}, 10);
  // Under a zone from 60 up, at z = 50.
  expect_clearance_exactly(level_line(0, 50), {box(60, kInf)}, 10);
  // A slab between 20 and 40, from below and above.
  expect_clearance_exactly(level_line(0, 12.5), {box(20, 40)}, 7.5);
  expect_clearance_exactly(level_line(0, 47.25), {box(20, 40)}, 7.25);
}

TEST(SpatialClearance, BesideAWallAndPastAnEdge) {
  // Beside the wall y = 2 at an altitude within the zone: the planar distance 3.
  expect_clearance_exactly(level_line(5, 30), {box(20, 40)}, 3);
  // Past the horizontal edge (y = 2, z = 60): 3 beside, 4 above, 5 away.
  expect_clearance_exactly(level_line(5, 64), {box(-kInf, 60)}, 5);
  // A cylinder of radius 3 about (8, 0) from 20 to 40: beside it (y = 7), under it, past its
  // lower rim (y = 6, z = 16: 3 out, 4 down).
  const Prism cylinder{DiscZone{{8, 0}, 3}, {20, 40}};
  expect_clearance_exactly(level_line(7, 30), {cylinder}, 4);
  expect_clearance_exactly(level_line(0, 18), {cylinder}, 2);
  expect_clearance_exactly(level_line(6, 16), {cylinder}, 5);
  // That touch of the rim's 5-offset (a torus) is decided exactly.
  EXPECT_TRUE(certify_spatial_clearance(level_line(6, 16), std::vector{cylinder}, 5).exact_fallback);
}

TEST(SpatialClearance, ThroughAZoneTheDepthIsEnclosed) {
  // At z = 55 through a zone up to 60: depth min(planar 2, ceiling 5) = 2.
  const ClearanceCertificate deep = certify_spatial_clearance(level_line(0, 55), std::vector{box(-kInf, 60)}, 0);
  EXPECT_FALSE(deep.certified);
  expect_encloses(deep, -2);
  ASSERT_TRUE(deep.witness_t);
  EXPECT_GT(16 * *deep.witness_t, 4);
  EXPECT_LT(16 * *deep.witness_t, 12);
  // Just under the ceiling the vertical depth wins: 0.5.
  expect_encloses(certify_spatial_clearance(level_line(0, 59.5), std::vector{box(-kInf, 60)}, 0), -0.5);
  // Through a cylinder between floor and ceiling: depth min(3, 30 - 20, 40 - 30) = 3.
  const Prism cylinder{DiscZone{{8, 0}, 3}, {20, 40}};
  expect_encloses(certify_spatial_clearance(level_line(0, 30), std::vector{cylinder}, 0), -3);
}

TEST(SpatialClearance, TouchingTheTopFaceAtZeroMargin) {
  // Along the top face: sd = 0 throughout, which a zero margin allows...
  const std::vector zones{box(-kInf, 60)};
  const ClearanceCertificate on = certify_spatial_clearance(level_line(0, 60), zones, 0);
  EXPECT_TRUE(on.certified);
  expect_encloses(on, 0);
  // ...but 2^-40 lower the path is inside.
  const ClearanceCertificate in = certify_spatial_clearance(level_line(0, 60 - 0x1p-40), zones, 0);
  EXPECT_FALSE(in.certified);
  ASSERT_TRUE(in.witness_t);
  expect_encloses(in, -0x1p-40);
  // Along a side wall (y = 2) at an altitude within the zone.
  EXPECT_TRUE(certify_spatial_clearance(level_line(2, 30), std::vector{box(20, 40)}, 0).certified);
  EXPECT_FALSE(certify_spatial_clearance(level_line(2 - 0x1p-40, 30), std::vector{box(20, 40)}, 0).certified);
}

TEST(SpatialClearance, TangentToTheMarginAboveACeilingIsDecidedExactly) {
  // A = 1 + (1 - 2t)/4 j: r' = (1 - (1 - 2t)^2 / 16, 0, -(1 - 2t)/2), a dip whose lowest point
  // z(1/2) = z0 - 1/8 = 70 is exactly 10 above the ceiling.
  const SpatialPHQuintic<double> dip({0, 0, 70.125}, Q(1, 0, 0.25, 0), Q(1, 0, 0, 0), Q(1, 0, -0.25, 0));
  const std::vector zones{Prism{PolygonZone{{{-10, -5}, {10, -5}, {10, 5}, {-10, 5}}}, {-kInf, 60}}};
  const ClearanceCertificate at = certify_spatial_clearance(dip, zones, 10);
  EXPECT_TRUE(at.certified);  // (at a dyadic parameter the control hull meets the bound exactly)
  expect_encloses(at, 10);
  const ClearanceCertificate above = certify_spatial_clearance(dip, zones, std::nextafter(10.0, kInf));
  EXPECT_FALSE(above.certified);
  ASSERT_TRUE(above.witness_t);
  EXPECT_NEAR(*above.witness_t, 0.5, 1e-3);
  // A ceiling 2^-30 higher: the dip comes within 10 - 2^-30.
  const std::vector higher{Prism{zones[0].footprint, {-kInf, 60 + 0x1p-30}}};
  const ClearanceCertificate near = certify_spatial_clearance(dip, higher, 10);
  EXPECT_FALSE(near.certified);
  ASSERT_TRUE(near.witness_t);
  expect_encloses(near, 10 - 0x1p-30);
}

TEST(SpatialClearance, AlongAWallAndPastAHorizontalEdgeAtTheMarginNeedsTheExactDecision) {
  // r(t) = (3t/4, t, 30) runs parallel to the wall (1.75, 0.25)-(0.25, -1.75), 1.25 away; the
  // wall's normal (4, -3)/5 is not binary64, so no interval bound meets the margin exactly.
  const auto diagonal = SpatialPHQuintic<double>::from_planar(PHQuintic<double>({0, 0}, {1, 0.5}, {1, 0.5}, {1, 0.5}), 30);
  const PolygonZone parallel{{{0.25, -1.75}, {4.25, -4.75}, {5.75, -2.75}, {1.75, 0.25}}};
  expect_clearance_exactly(diagonal, {Prism{parallel, {20, 40}}}, 1.25);
  EXPECT_TRUE(certify_spatial_clearance(diagonal, std::vector{Prism{parallel, {20, 40}}}, 1.25).exact_fallback);
  // 3 above its ceiling or below its floor: 3.25 from the horizontal edge (1.25^2 + 3^2).
  for (const AltitudeRange range : {AltitudeRange{-kInf, 27}, AltitudeRange{33, 50}}) {
    expect_clearance_exactly(diagonal, {Prism{parallel, range}}, 3.25);
    EXPECT_TRUE(certify_spatial_clearance(diagonal, std::vector{Prism{parallel, range}}, 3.25).exact_fallback);
  }
}

TEST(SpatialClearance, LevelCurveAgainstUnboundedPrismsIsPlanar) {
  const auto planar = hermite_least_energy(pose_hermite({0, 0, std::numbers::pi / 2}, {30, 24, 0}, 40, 40));
  const auto level = SpatialPHQuintic<double>::from_planar(planar, 5);
  const std::vector<Zone> footprints{PolygonZone{{{10, 6}, {16, 6}, {16, 13}, {10, 13}}}, DiscZone{{22, 8}, 2.0}};
  std::vector<Prism> prisms;
  for (const Zone& z : footprints) prisms.push_back({z, {}});
  for (const double required : {0.0, 1.0, 3.01, 6.0}) {
    const ClearanceCertificate p = certify_clearance(planar, footprints, required);
    const ClearanceCertificate s = certify_spatial_clearance(level, prisms, required);
    EXPECT_EQ(p.certified, s.certified) << required;
    EXPECT_EQ(p.nearest_zone, s.nearest_zone);
    EXPECT_LE(s.lower, p.upper);
    EXPECT_GE(s.upper, p.lower);
    EXPECT_LE(s.upper - s.lower, 1e-9);
  }
  // A ceiling far above and a floor far below change nothing.
  for (Prism& z : prisms) z.altitude = {-1000, 1000};
  const ClearanceCertificate p = certify_clearance(planar, footprints, 1.0);
  const ClearanceCertificate s = certify_spatial_clearance(level, prisms, 1.0);
  EXPECT_EQ(p.certified, s.certified);
  EXPECT_LE(s.lower, p.upper);
  EXPECT_GE(s.upper, p.lower);
}

TEST(SpatialClearance, ChainsAndInputErrors) {
  const std::vector chain{level_line(0, 80), level_line(0, 70)};
  const std::vector zones{box(-kInf, 60)};
  const ClearanceCertificate c = certify_spatial_chain_clearance(chain, zones, 10);
  EXPECT_TRUE(c.certified);
  EXPECT_EQ(c.segment, 1);  // the lower segment attains the minimum
  expect_encloses(c, 10);
  const ClearanceCertificate f = certify_spatial_chain_clearance(chain, zones, 15);
  EXPECT_FALSE(f.certified);
  EXPECT_EQ(f.segment, 1);
  EXPECT_TRUE(f.witness_t);
  EXPECT_TRUE(certify_spatial_clearance(level_line(0, 0), std::vector<Prism>{}, 5).certified);
  EXPECT_THROW(certify_spatial_clearance(level_line(0, 0), zones, -1), std::invalid_argument);
}
