// G2 joints of spatial chains, decided exactly, and the combined chain certificates.
#include "spatial_chain.h"

#include <gtest/gtest.h>

using namespace phplan;

namespace {

using Q = Quaternion<double>;

// Planar pieces joined G2 in the plane (g2_successor), turned rigidly out of it by the dyadic
// unit quaternion (1 + i + j + k) / 2: G2 in 3D exactly where the planar chain is.
SpatialPHQuintic<double> turned(const PHQuintic<double>& c) {
  const auto s = SpatialPHQuintic<double>::from_planar(c, 0);
  const Q U(0.5, 0.5, 0.5, 0.5);
  const auto& A = s.preimage();
  const auto p = s.start();
  // U p U* turns the start point with the hodograph (exact for these dyadics).
  const Vec3<double> start = (U * Q(0, p.x, p.y, p.z) * conj(U)).vector_part();
  return SpatialPHQuintic<double>(start, U * A[0], U * A[1], U * A[2]);
}

}  // namespace

TEST(SpatialChain, TurnedPlanarG2ChainIsG2InSpace) {
  const PHQuintic<double> first({0, 0}, {1, 0}, {1, 0.25}, {1, 0.25});
  const PHQuintic<double> second = g2_successor(first, 1.0, 0.75, {1.0, -0.5});
  std::vector<PHQuintic<double>> planar{first, second};
  ASSERT_TRUE(check_joints(planar, 1.0)[0].ok());
  std::vector<SpatialPHQuintic<double>> chain{turned(first), turned(second)};
  const auto joints = check_spatial_joints(chain, 1.0);
  ASSERT_EQ(joints.size(), 1u);
  EXPECT_TRUE(joints[0].ok());
  EXPECT_EQ(joints[0].curvature_gap, check_joints(planar, 1.0)[0].curvature_gap);
  EXPECT_EQ(spatial_chain_length(chain), chain_length(planar));
}

TEST(SpatialChain, KinksAndCurvatureJumpsAreCaught) {
  // A climbing straight line after a level curve: same position, different direction.
  const auto level = SpatialPHQuintic<double>::from_planar(PHQuintic<double>({0, 0}, {1, 0}, {1, 0}, {1, 0}), 0);
  const SpatialPHQuintic<double> climb(level.end(), Q(2, 0, -1, 0), Q(2, 0, -1, 0), Q(2, 0, -1, 0));
  std::vector<SpatialPHQuintic<double>> kinked{level, climb};
  const auto j = check_spatial_joints(kinked, 1.0);
  EXPECT_TRUE(j[0].position_ok);
  EXPECT_FALSE(j[0].tangent_ok);
  EXPECT_NEAR(j[0].tangent_angle, std::atan2(4.0, 3.0), 1e-15);
  // A line then a curve starting tangent to it but with curvature 1: a curvature-vector jump.
  const PHQuintic<double> bend({0, 0}, {1, 0}, {1, 0.25}, {1, 0.25});
  const auto line = SpatialPHQuintic<double>::from_planar(PHQuintic<double>({-1, 0}, {1, 0}, {1, 0}, {1, 0}), 0);
  std::vector<SpatialPHQuintic<double>> jump{line, SpatialPHQuintic<double>::from_planar(bend, 0)};
  const auto k = check_spatial_joints(jump, 1.0);
  EXPECT_TRUE(k[0].position_ok);
  EXPECT_TRUE(k[0].tangent_ok);
  EXPECT_FALSE(k[0].curvature_ok);
  EXPECT_GT(k[0].curvature_gap, 0.1);
}

TEST(SpatialChain, CombinedCertificatesNameTheFailingSegment) {
  const auto level = SpatialPHQuintic<double>::from_planar(PHQuintic<double>({0, 0}, {1, 0}, {1, 0}, {1, 0}), 0);
  const SpatialPHQuintic<double> climb(level.end(), Q(2, 0, -1, 0), Q(2, 0, -1, 0), Q(2, 0, -1, 0));
  std::vector<SpatialPHQuintic<double>> chain{level, climb};
  const SpatialChainClimb c = certify_spatial_chain_climb(chain, 10, 45);
  EXPECT_FALSE(c.path.certified);
  ASSERT_TRUE(c.path.segment);
  EXPECT_EQ(*c.path.segment, 1);
  EXPECT_TRUE(c.path.witness_t);
  EXPECT_LE(c.path.lower, 0.0);
  EXPECT_GE(c.path.upper, 53.13);
  EXPECT_TRUE(certify_spatial_chain_climb(chain, 10, 54).path.certified);
  const ChainCurvature k = certify_spatial_chain_curvature(chain, 0.0);
  EXPECT_TRUE(k.path.certified);
}
