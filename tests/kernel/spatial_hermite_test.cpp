// Spatial constructions: the returned binary64 curves meet their data to rounding (errors
// computed exactly), the closed-form lengths agree with the exact lengths, and the lifted helix
// has the planar curve's shape at a constant flight-path angle.
#include "hermite.h"
#include "measures.h"
#include "spatial_certificates.h"
#include "spatial_hermite.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace phplan;

namespace {

using V = Vec3<double>;

double relative_gap(const Rational& exact, double approx) {
  return std::abs(Rational(exact - Rational(approx)).get_d()) / std::max(1.0, std::abs(approx));
}

// |r'(t) - d| computed exactly.
double derivative_error(const SpatialPHQuintic<double>& c, double t, const V& d) {
  const auto h = c.convert<Rational>().hodograph_at(Rational(t));
  return std::sqrt(Rational(norm2(h - Vec3<Rational>(Rational(d.x), Rational(d.y), Rational(d.z)))).get_d());
}

SpatialHermiteData random_hermite_data(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1), far(5, 10);
  return {{u(rng), u(rng), u(rng)}, {far(rng), far(rng), u(rng)}, {3 * u(rng), 3 * u(rng), 3 * u(rng)},
          {3 * u(rng), 3 * u(rng), 3 * u(rng)}};
}

}  // namespace

TEST(SpatialHermite, RootsSolveTheHodographEquationOnEitherBranch) {
  for (const V d : {V{3, 0, 4}, V{-3, 1, 2}, V{-1, 0, 0}, V{0.2, -5, 1}, V{-2, 1e-3, -1e-3}}) {
    for (double phi : {0.0, 1.0, -2.5}) {
      const Quaternion<double> a = hodograph_root(d, phi);
      const V r = rotate_i(a);
      EXPECT_NEAR(r.x, d.x, 1e-14 * 8);
      EXPECT_NEAR(r.y, d.y, 1e-14 * 8);
      EXPECT_NEAR(r.z, d.z, 1e-14 * 8);
    }
  }
  EXPECT_THROW(hodograph_root({0, 0, 0}, 0), std::invalid_argument);
}

TEST(SpatialHermite, InterpolatesTheDataAndHasTheClosedFormLength) {
  std::mt19937 rng(31);
  for (int i = 0; i < 40; ++i) {
    const SpatialHermiteData d = random_hermite_data(rng);
    const double phi0 = i * 0.37, phi2 = -i * 0.11;
    const auto c = spatial_hermite(d, phi0, phi2);
    EXPECT_LE(spatial_end_point_error(c, d.p5), 1e-12);
    EXPECT_LE(derivative_error(c, 0, d.d0), 1e-13);
    EXPECT_LE(derivative_error(c, 1, d.d5), 1e-13);
    const Rational exact = c.convert<Rational>().arc_length();
    EXPECT_LE(relative_gap(exact, spatial_hermite_length(d, phi0, phi2)), 1e-13);
    // A common shift of the two angles gives the same length; only their difference counts.
    EXPECT_LE(relative_gap(exact, spatial_hermite_length(d, phi0 + 0.8, phi2 + 0.8)), 1e-13);
  }
  SpatialHermiteData zero_end{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 0, 0}};
  try {
    spatial_hermite(zero_end, 0, 0);
    ADD_FAILURE() << "a vanishing end derivative must be rejected";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("d5:", 0), 0u) << e.what();
  }
}

TEST(SpatialHermite, LengthVariesWithTheAngleDifferenceOnlyModerately) {
  std::mt19937 rng(32);
  const SpatialHermiteData d = random_hermite_data(rng);
  double lo = INFINITY, hi = 0;
  for (int k = 0; k < 64; ++k) {
    const double l = spatial_hermite_length(d, 0, 2 * std::numbers::pi * k / 64);
    lo = std::min(lo, l);
    hi = std::max(hi, l);
  }
  EXPECT_GT(hi - lo, 1e-6 * hi);  // the difference matters ...
  EXPECT_LT(hi / lo, 1.25);       // ... but cannot set the length at will
}

TEST(SpatialHermite, PrescribedLengthIsMetForAnyLengthAboveTheChord) {
  std::mt19937 rng(33);
  for (int i = 0; i < 20; ++i) {
    const SpatialHermiteData d = random_hermite_data(rng);
    const double chord = std::sqrt(norm2(d.p5 - d.p0));
    for (double factor : {1.0001, 1.1, 2.0, 7.0})
      for (double ratio : {1.0, 0.4, 2.5}) {
        const double L = factor * chord;
        const auto r = spatial_hermite_with_length(d.p0, d.p5, d.d0, d.d5, L, 0.3 * i, 0.5, ratio);
        const Rational exact = r.curve.convert<Rational>().arc_length();
        EXPECT_LE(relative_gap(exact, L), 1e-12) << "factor " << factor << ", ratio " << ratio;
        EXPECT_LE(spatial_end_point_error(r.curve, d.p5), 1e-11 * std::max(1.0, L));
        // The end tangents point along the data's, at speeds s and ratio x s.
        const V t0 = d.d0 / std::sqrt(norm2(d.d0)), t5 = d.d5 / std::sqrt(norm2(d.d5));
        EXPECT_LE(derivative_error(r.curve, 0, r.end_speed * t0), 1e-12 * std::max(1.0, r.end_speed));
        EXPECT_LE(derivative_error(r.curve, 1, (ratio * r.end_speed) * t5), 1e-12 * std::max(1.0, ratio * r.end_speed));
      }
  }
  const SpatialHermiteData d = random_hermite_data(rng);
  EXPECT_THROW(spatial_hermite_with_length(d.p0, d.p5, d.d0, d.d5, 0.5 * std::sqrt(norm2(d.p5 - d.p0)), 0, 0),
               std::invalid_argument);
}

TEST(SpatialHermite, LiftedHelixClimbsAtItsAngleWithThePlanarShape) {
  const auto planar = hermite_least_energy(pose_hermite({0, 0, 0.3}, {30, 24, 2.0}, 40, 40));
  for (double gamma_deg : {-12.0, 5.0, 30.0}) {
    const double g = gamma_deg * std::numbers::pi / 180;
    const auto c = lifted_helix(planar, 50, g);
    const Rational L = c.convert<Rational>().arc_length();
    EXPECT_LE(relative_gap(L, exact_arc_length(planar) / std::cos(g)), 1e-13);
    for (double t : {0.0, 0.25, 0.6, 1.0}) {
      EXPECT_NEAR(curvature(c, t), std::abs(planar.curvature(t)) * std::cos(g) * std::cos(g), 1e-13);
      EXPECT_NEAR(climb_angle(c, t), g, 1e-13);
      const V p = c.point(t);
      const auto q = planar.point(t);
      EXPECT_NEAR(p.x, q.re, 1e-11);
      EXPECT_NEAR(p.y, q.im, 1e-11);
      EXPECT_NEAR(p.z, 50 + std::tan(g) * planar.arc_length(t), 1e-11);
    }
    // The certificate is about the binary64 preimage: its angle is gamma to rounding.
    const ClimbCertificate k = certify_climb(c, 45, 45);
    EXPECT_TRUE(k.certified);
    EXPECT_NEAR(k.lower, gamma_deg, 1e-9);
    EXPECT_NEAR(k.upper, gamma_deg, 1e-9);
  }
}
