// Exact properties of spatial PH quintics on random dyadic data, against references built from
// the definitions (Farouki's control-point recurrence, the generic curvature formula) and
// against the planar kernel for planar preimages.
#include "spatial_ph_quintic.h"

#include <gtest/gtest.h>

#include <random>

using namespace phplan;

namespace {

using QR = Quaternion<Rational>;
using VR = Vec3<Rational>;

SpatialPHQuintic<double> random_spatial(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-3, 3);
  const auto q = [&] { return Quaternion<double>(u(rng), u(rng), u(rng), u(rng)); };
  return SpatialPHQuintic<double>({u(rng), u(rng), u(rng)}, q(), q(), q());
}

PHQuintic<double> random_planar(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-3, 3);
  return PHQuintic<double>({u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)});
}

const std::vector<Rational> kParameters{Rational(0), Rational(1, 3), Rational(5, 7), Rational(1)};

// A i B* + B i A*: the symmetric products of Farouki's control-point recurrence.
VR sym(const QR& a, const QR& b) {
  const QR ii(Rational(0), Rational(1), Rational(0), Rational(0));
  return (a * ii * conj(b) + b * ii * conj(a)).vector_part();
}

}  // namespace

TEST(SpatialPHQuintic, PythagoreanIdentityIsExact) {
  std::mt19937 rng(21);
  for (int i = 0; i < 100; ++i) {
    const auto c = random_spatial(rng).convert<Rational>();
    const auto [dx, dy, dz] = c.hodograph();
    const auto s = c.sigma();
    const auto lhs = dx * dx + dy * dy + dz * dz, rhs = s * s;
    for (int k = 0; k <= 8; ++k) ASSERT_EQ(lhs[k], rhs[k]);
  }
}

TEST(SpatialPHQuintic, ControlPointsFollowFaroukisRecurrence) {
  std::mt19937 rng(22);
  for (int i = 0; i < 50; ++i) {
    const auto c = random_spatial(rng).convert<Rational>();
    const auto& A = c.preimage();
    const auto p = c.control_points();
    ASSERT_EQ(p[0], c.start());
    ASSERT_EQ(p[1], p[0] + Rational(1, 10) * sym(A[0], A[0]));
    ASSERT_EQ(p[2], p[1] + Rational(1, 10) * sym(A[0], A[1]));
    ASSERT_EQ(p[3], p[2] + Rational(1, 30) * (sym(A[0], A[2]) + Rational(4) * rotate_i(A[1])));
    ASSERT_EQ(p[4], p[3] + Rational(1, 10) * sym(A[1], A[2]));
    ASSERT_EQ(p[5], p[4] + Rational(1, 5) * rotate_i(A[2]));
    const auto s = c.sigma();
    ASSERT_EQ(c.arc_length(), (s[0] + s[1] + s[2] + s[3] + s[4]) / 5);
    for (const Rational& t : kParameters) ASSERT_EQ(c.hodograph_at(t), (VR{c.hodograph()[0](t), c.hodograph()[1](t), c.hodograph()[2](t)}));
  }
}

TEST(SpatialPHQuintic, CurvatureMatchesTheGenericFormulaExactly) {
  std::mt19937 rng(23);
  for (int i = 0; i < 50; ++i) {
    const auto c = random_spatial(rng).convert<Rational>();
    const auto xyz = c.coordinates();
    const auto rho = c.rho();
    ASSERT_EQ(rho.degree(), 4);
    for (const Rational& t : kParameters) {
      const VR d1{xyz[0].derivative()(t), xyz[1].derivative()(t), xyz[2].derivative()(t)};
      const VR d2{xyz[0].derivative().derivative()(t), xyz[1].derivative().derivative()(t),
                  xyz[2].derivative().derivative()(t)};
      ASSERT_EQ(c.second_derivative_at(t), d2);
      const Rational sigma = c.speed(t);
      // |r' x r''|^2 = sigma^2 rho, so kappa^2 = |r' x r''|^2 / |r'|^6 = rho / sigma^4.
      ASSERT_EQ(norm2(cross(d1, d2)), sigma * sigma * rho(t));
      ASSERT_EQ(c.curvature_squared(t), norm2(cross(d1, d2)) / (sigma * sigma * sigma * sigma * sigma * sigma));
      // The curvature vector is normal to the tangent, of length kappa.
      const VR k = c.curvature_vector(t);
      ASSERT_EQ(dot(k, d1), 0);
      ASSERT_EQ(norm2(k), c.curvature_squared(t));
      ASSERT_EQ(c.sin_climb(t), d1.z / sigma);
    }
  }
}

TEST(SpatialPHQuintic, PlanarPreimageGivesThePlanarCurveExactly) {
  std::mt19937 rng(24);
  for (int i = 0; i < 50; ++i) {
    const auto planar = random_planar(rng).convert<Rational>();
    const Rational z0(3, 4);
    const auto c = SpatialPHQuintic<Rational>::from_planar(planar, z0);
    const auto p = c.control_points();
    const auto q = planar.control_points();
    for (int k = 0; k < 6; ++k) ASSERT_EQ(p[k], (VR{q[k].re, q[k].im, z0}));
    const auto s = c.sigma(), sp = planar.sigma();
    for (int k = 0; k <= 4; ++k) ASSERT_EQ(s[k], sp[k]);
    ASSERT_EQ(c.arc_length(), planar.arc_length());
    for (const Rational& t : kParameters) {
      const Rational kappa = planar.curvature(t);
      ASSERT_EQ(c.curvature_squared(t), kappa * kappa);
      ASSERT_EQ(c.sin_climb(t), 0);
      const auto n = planar.unit_normal(t);  // right-hand normal: kappa N points to -kappa n
      ASSERT_EQ(c.curvature_vector(t), (VR{-kappa * n.re, -kappa * n.im, Rational(0)}));
      const auto tan = planar.unit_tangent(t);
      ASSERT_EQ(c.unit_tangent(t), (VR{tan.re, tan.im, Rational(0)}));
    }
  }
}

TEST(SpatialPHQuintic, ConstantUnitFactorsRotateOrKeepTheHodograph) {
  std::mt19937 rng(25);
  // U A: r' turns rigidly by U (|U| = 1), so sigma and kappa are unchanged; A e^{i phi} keeps r'.
  const QR U(Rational(1, 2), Rational(1, 2), Rational(1, 2), Rational(1, 2));
  const QR E(Rational(3, 5), Rational(4, 5), Rational(0), Rational(0));
  for (int i = 0; i < 20; ++i) {
    const auto c = random_spatial(rng).convert<Rational>();
    const auto& A = c.preimage();
    const SpatialPHQuintic<Rational> turned(c.start(), U * A[0], U * A[1], U * A[2]);
    const SpatialPHQuintic<Rational> phased(c.start(), A[0] * E, A[1] * E, A[2] * E);
    for (const Rational& t : kParameters) {
      ASSERT_EQ(turned.speed(t), c.speed(t));
      ASSERT_EQ(turned.curvature_squared(t), c.curvature_squared(t));
      ASSERT_EQ(phased.hodograph_at(t), c.hodograph_at(t));
      ASSERT_EQ(phased.curvature_squared(t), c.curvature_squared(t));
    }
  }
}
