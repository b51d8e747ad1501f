// The climb's pieces (planner/spatial/climb_path.h): a planar curve placed in a vertical plane,
// a path flown backwards, and the vertical climb itself, each checked against the planar curve
// or the definitions (exact lengths, points, G2 joints, certified climb and curvature).
#include "climb_path.h"
#include "hermite.h"
#include "spatial_certificates.h"
#include "spatial_chain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace phplan;

namespace {

PHQuintic<double> planar_curve() {
  return hermite_least_energy(pose_hermite(Pose{1, 2, 0.3}, Pose{90, 25, -0.2}, 80, 100));
}

}  // namespace

TEST(InVerticalPlane, HorizontalDistanceAndAltitudeAlongTheHeading) {
  const PHQuintic<double> c = planar_curve();
  const double heading = 2.2;
  const Vec3<double> origin(10, -5, 40);
  const SpatialPHQuintic<double> s = in_vertical_plane(c, origin, heading);
  EXPECT_EQ(to_double(s.convert<Rational>().arc_length()), to_double(c.convert<Rational>().arc_length()));
  for (double t : {0.0, 0.3, 0.7, 1.0}) {
    const Complex<double> p = c.point(t);
    const Vec3<double> q = s.point(t);
    EXPECT_NEAR(q.x, origin.x + p.re * std::cos(heading), 1e-9);
    EXPECT_NEAR(q.y, origin.y + p.re * std::sin(heading), 1e-9);
    EXPECT_NEAR(q.z, origin.z + p.im, 1e-9);
    EXPECT_NEAR(curvature(s, t), std::abs(c.curvature(t)), 1e-12);
  }
}

TEST(Reversed, SamePointsBackwardsSameLength) {
  const SpatialPath path{in_vertical_plane(planar_curve(), {0, 0, 0}, 0.4)};
  const SpatialPath back = reversed(path);
  EXPECT_EQ(spatial_chain_length(back), spatial_chain_length(path));
  for (double t : {0.0, 0.25, 0.6, 1.0}) {
    const Vec3<double> a = path[0].point(t), b = back[0].point(1 - t);
    EXPECT_NEAR(a.x, b.x, 1e-9);
    EXPECT_NEAR(a.y, b.y, 1e-9);
    EXPECT_NEAR(a.z, b.z, 1e-9);
    const Vec3<double> ta = path[0].unit_tangent(t), tb = back[0].unit_tangent(1 - t);
    EXPECT_NEAR(ta.x, -tb.x, 1e-12);
    EXPECT_NEAR(ta.z, -tb.z, 1e-12);
  }
}

TEST(VerticalClimb, LevelStraightEndsWithinItsBoundsG2) {
  const double kappa_max = 1.0 / 30, slope = std::tan(12 * std::numbers::pi / 180);
  for (double rise : {40.0, -25.0, 0.5}) {
    const auto climb = vertical_climb({5, 7, 100}, 0.8, rise, slope, kappa_max);
    ASSERT_TRUE(climb) << rise;
    ASSERT_EQ(climb->size(), 3u);
    for (const JointCheck& j : check_spatial_joints(*climb, kappa_max)) EXPECT_TRUE(j.ok()) << rise;
    // Level, straight ends and the rise, to rounding.
    EXPECT_NEAR(climb->front().sin_climb(0.0), 0, 1e-12);
    EXPECT_NEAR(climb->back().sin_climb(1.0), 0, 1e-12);
    EXPECT_NEAR(curvature(climb->front(), 0.0), 0, 1e-12);
    EXPECT_NEAR(curvature(climb->back(), 1.0), 0, 1e-12);
    EXPECT_NEAR(climb->back().end().z - 100, rise, 1e-9);
    // Certified: curvature within kappa_max, flight-path angle within the slope's angle (+ 2 deg).
    const double bound = std::atan(slope) * 180 / std::numbers::pi + 2;
    EXPECT_TRUE(certify_spatial_chain_curvature(*climb, kappa_max).path.certified) << rise;
    EXPECT_TRUE(certify_spatial_chain_climb(*climb, bound, bound).path.certified) << rise;
  }
}
