// Exact properties of PH quintics on random rational (dyadic) data.
#include "measures.h"
#include "ph_quintic.h"

#include <gtest/gtest.h>

#include <random>

using namespace phplan;

namespace {

PHQuintic<double> random_curve(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-3, 3);
  return PHQuintic<double>({u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)});
}

}  // namespace

TEST(PHQuintic, PythagoreanIdentityIsExact) {
  std::mt19937 rng(11);
  for (int i = 0; i < 200; ++i) {
    const auto c = random_curve(rng).convert<Rational>();
    const auto [dx, dy] = c.hodograph();
    const auto s = c.sigma();
    const auto lhs = dx * dx + dy * dy, rhs = s * s;
    for (int k = 0; k <= 8; ++k) ASSERT_EQ(lhs[k], rhs[k]);
  }
}

TEST(PHQuintic, ControlPointsIntegrateTheHodograph) {
  std::mt19937 rng(12);
  for (int i = 0; i < 50; ++i) {
    const auto c = random_curve(rng).convert<Rational>();
    const auto [x, y] = c.coordinates();
    const auto [dx, dy] = c.hodograph();
    const auto xd = x.derivative(), yd = y.derivative();
    for (int k = 0; k <= 4; ++k) {
      ASSERT_EQ(xd[k], dx[k]);
      ASSERT_EQ(yd[k], dy[k]);
    }
    // Arc length is the integral of sigma, and equals (sigma0 + ... + sigma4) / 5.
    const auto s = c.sigma();
    ASSERT_EQ(c.arc_length(), (s[0] + s[1] + s[2] + s[3] + s[4]) / 5);
    ASSERT_EQ(c.arc_length(Rational(1)), c.arc_length());
  }
}

TEST(PHQuintic, CurvatureMatchesTheGenericFormulaExactly) {
  std::mt19937 rng(13);
  for (int i = 0; i < 50; ++i) {
    const auto c = random_curve(rng).convert<Rational>();
    const auto [x, y] = c.coordinates();
    const auto x1 = x.derivative(), y1 = y.derivative(), x2 = x1.derivative(), y2 = y1.derivative();
    for (const Rational& t : {Rational(0), Rational(1, 3), Rational(7, 8), Rational(1)}) {
      const Rational sigma = c.speed(t);
      const Rational generic = (x1(t) * y2(t) - y1(t) * x2(t)) / (sigma * sigma * sigma);
      ASSERT_EQ(c.curvature(t), generic);
      // The normal is the tangent turned clockwise, of unit length.
      const auto n = c.unit_normal(t), tan = c.unit_tangent(t);
      ASSERT_EQ(norm2(n), Rational(1));
      ASSERT_EQ(dot(n, tan), Rational(0));
      ASSERT_EQ(cross(tan, n), Rational(-1));
    }
  }
}

TEST(PHQuintic, ArcLengthInverse) {
  std::mt19937 rng(14);
  for (int i = 0; i < 200; ++i) {
    const auto c = random_curve(rng);
    const double L = c.arc_length();
    for (double f : {0.0, 0.1, 0.5, 0.9, 1.0}) {
      const double t = parameter_at_arc_length(c, f * L);
      ASSERT_NEAR(c.arc_length(t), f * L, 1e-13 * L);
    }
  }
  EXPECT_THROW(parameter_at_arc_length(random_curve(rng), -1.0), std::invalid_argument);
}

TEST(PHQuintic, RotationIndexOfAStraightLineAndAQuarterTurn) {
  // w constant: a straight line, no turning.
  EXPECT_DOUBLE_EQ(rotation_index(PHQuintic<double>({0, 0}, {1, 1}, {1, 1}, {1, 1})), 0.0);
  // w from 1 to e^{i pi/4} (by a symmetric arc): the tangent turns by pi/2, a quarter.
  const double h = std::sqrt(0.5);
  EXPECT_NEAR(rotation_index(PHQuintic<double>({0, 0}, {1, 0}, {1, 0.4}, {h, h})), 0.25, 1e-15);
}
