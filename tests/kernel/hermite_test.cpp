// Hermite interpolation: every branch meets the end data; choice, ties and input errors.
#include "hermite.h"
#include "measures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace phplan;

namespace {

double rel(const Complex<double>& got, const Complex<double>& want) {
  return std::hypot(got.re - want.re, got.im - want.im) / std::max(1.0, std::hypot(want.re, want.im));
}

}  // namespace

TEST(Hermite, AllFourBranchesInterpolateTheEndData) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-20, 20);
  for (int i = 0; i < 500; ++i) {
    const HermiteData d{{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}};
    const HermiteBranches b = hermite_branches(d);
    for (const auto& c : b.curves) {
      const auto exact = c.convert<Rational>();
      const auto p = exact.control_points();
      const double scale = std::max({1.0, std::hypot(d.p0.re, d.p0.im), std::hypot(d.p5.re, d.p5.im)});
      ASSERT_EQ(c.start(), d.p0);
      ASSERT_LE(rel(convert<double>(p[5]), d.p5), 1e-12 * scale);
      ASSERT_LE(rel(c.hodograph_at(0), d.d0), 1e-12);
      ASSERT_LE(rel(c.hodograph_at(1), d.d5), 1e-12);
      ASSERT_LE(end_point_error(c, d.p5), 1e-12 * scale);
    }
  }
}

TEST(Hermite, PublishedReferenceLength) {
  // Farouki & Dong, TOMS Algorithm 952, demo data: the kept branch has length 4.82416401898624.
  const Complex<double> p0{0.8, 1.4}, p1{2.4, 0.8}, p4{2.6, 4.2}, p5{4.2, 3.6};
  const auto c = hermite_least_energy({p0, p5, 5.0 * (p1 - p0), 5.0 * (p5 - p4)});
  EXPECT_NEAR(c.arc_length(), 4.82416401898624, 1e-14);
}

TEST(Hermite, ChoosesLeastEnergyAndBreaksExactTiesByLowestIndex) {
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> u(-5, 5);
  for (int i = 0; i < 100; ++i) {
    const HermiteBranches b = hermite_branches({{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}});
    for (double e : b.bending_energy) EXPECT_LE(b.bending_energy[b.chosen], e * (1 + kEnergyTieTolerance));
  }
  // A closed loop p0 = p5 with d5 = -d0 is symmetric: branches 1 and 3 are mirror images with
  // equal least energy, and the rule keeps the lower index.
  const HermiteBranches loop = hermite_branches({{0, 0}, {0, 0}, {1, 0}, {-1, 0}});
  EXPECT_NEAR(loop.bending_energy[1], loop.bending_energy[3], 1e-12 * loop.bending_energy[1]);
  EXPECT_LT(loop.bending_energy[1], loop.bending_energy[0]);
  EXPECT_EQ(loop.chosen, 1);
}

TEST(Hermite, PoseFormUsesParametricEndSpeeds) {
  const HermiteData d = pose_hermite({0, 0, std::acos(-1.0) / 2}, {30, 24, 0}, 12.5, 20);
  const auto c = hermite_least_energy(d);
  EXPECT_NEAR(c.speed(0), 12.5, 1e-12);
  EXPECT_NEAR(c.speed(1), 20, 1e-12);
  const auto t0 = c.unit_tangent(0);
  EXPECT_NEAR(t0.re, 0, 1e-15);
  EXPECT_NEAR(t0.im, 1, 1e-15);
}

TEST(Hermite, DegenerateInputIsAClearError) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const auto message = [](const HermiteData& d) {
    try { hermite_branches(d); } catch (const std::invalid_argument& e) { return std::string(e.what()); }
    return std::string("no error");
  };
  EXPECT_NE(message({{1, 2}, {1, 2}, {1, 0}, {1, 0}}).find("p5"), std::string::npos);
  EXPECT_NE(message({{nan, 0}, {1, 2}, {1, 0}, {1, 0}}).find("p0"), std::string::npos);
  EXPECT_NE(message({{0, 0}, {1, inf}, {1, 0}, {1, 0}}).find("p5"), std::string::npos);
  EXPECT_NE(message({{0, 0}, {1, 2}, {0, 0}, {1, 0}}).find("d0"), std::string::npos);
  EXPECT_NE(message({{0, 0}, {1, 2}, {1, 0}, {0, 0}}).find("d5"), std::string::npos);
  EXPECT_THROW(pose_hermite({0, 0, 0}, {1, 1, 0}, 0, 1), std::invalid_argument);
  EXPECT_THROW(pose_hermite({0, 0, 0}, {1, 1, 0}, 1, -2), std::invalid_argument);
  EXPECT_THROW(pose_hermite({0, 0, 0}, {1, 1, nan}, 1, 1), std::invalid_argument);
}
