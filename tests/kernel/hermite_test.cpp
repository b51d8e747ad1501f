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

// G2 Hermite: the end curvatures of a known quintic (exact, from 4 Im(conj(w0) w1) / |w0|^4 and
// -4 Im(conj(w2) w1) / |w2|^4 in rationals) are met, and from a start near its speeds Newton
// finds that quintic again, but for the few where it reaches another of the finitely many
// solutions.
TEST(G2Hermite, RecoversAQuinticFromItsPosesAndEndCurvatures) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(0, 1);
  int solved = 0, recovered = 0;
  for (int i = 0; i < 100; ++i) {
    const Pose from{0, 0, 2 * M_PI * u(rng)}, to{10 + 20 * u(rng), 20 * (u(rng) - 0.5), 2 * M_PI * u(rng)};
    const double c0 = 5 + 20 * u(rng), c5 = 5 + 20 * u(rng);
    const HermiteBranches b = hermite_branches(pose_hermite(from, to, c0, c5));
    const PHQuintic<double>& known = b.curves[b.chosen];
    const auto q = known.convert<Rational>();
    const auto& w = q.preimage();
    const Rational n0 = norm2(w[0]), n2 = norm2(w[2]);
    const double kappa0 = round_to_nearest(Rational(4 * cross(w[0], w[1]) / (n0 * n0)));
    const double kappa5 = round_to_nearest(Rational(-4 * cross(w[2], w[1]) / (n2 * n2)));
    const auto g2 = g2_hermite(from, kappa0, to, kappa5, c0 * 1.05, c5 * 0.95, b.chosen);
    if (!g2) continue;
    ++solved;
    const double distance = std::hypot(to.x, to.y);
    EXPECT_LE(std::abs(g2->curve.convert<Rational>().curvature(Rational(0)).get_d() - kappa0), 1e-12 / distance);
    EXPECT_LE(std::abs(g2->curve.convert<Rational>().curvature(Rational(1)).get_d() - kappa5), 1e-12 / distance);
    if (std::abs(g2->c0 - c0) <= 1e-9 * c0 && std::abs(g2->c5 - c5) <= 1e-9 * c5) ++recovered;
    EXPECT_LE(end_point_error(g2->curve, {to.x, to.y}), 1e-12 * distance);
  }
  EXPECT_GE(solved, 95);
  EXPECT_GE(recovered, 90);
}

TEST(G2Hermite, NoSolutionIsReportedNotInvented) {
  // Equal headings, a lateral offset, zero curvature at both ends: Newton runs off towards the
  // straight-line limit (speeds -> infinity) on every branch; nothing is returned.
  for (int k = 0; k < 4; ++k) EXPECT_FALSE(g2_hermite({0, 0, 0}, 0, {20, 6, 0}, 0, 10, 10, k)) << k;
}
