// Bernstein operations against the power basis, in exact rationals.
#include "bernstein.h"

#include <gtest/gtest.h>

#include <random>

using namespace phplan;

namespace {

std::vector<Rational> random_power(std::mt19937& rng, int degree) {
  std::uniform_int_distribution<int> num(-50, 50), den(1, 9);
  std::vector<Rational> a;
  for (int i = 0; i <= degree; ++i) a.emplace_back(num(rng), den(rng));
  for (auto& c : a) c.canonicalize();
  return a;
}

Rational horner(const std::vector<Rational>& a, const Rational& t) {
  Rational v(0);
  for (std::size_t i = a.size(); i-- > 0;) v = v * t + a[i];
  return v;
}

const Rational kPoints[] = {Rational(0), Rational(1), Rational(1, 3), Rational(5, 7), Rational(-2, 5), Rational(9, 4)};

}  // namespace

TEST(Bernstein, PowerBasisRoundTripAndEvaluation) {
  std::mt19937 rng(1);
  for (int degree = 0; degree <= 10; ++degree) {
    const auto a = random_power(rng, degree);
    const auto b = Bernstein<Rational>::from_power(a);
    EXPECT_EQ(b.to_power(), a);
    for (const Rational& t : kPoints) EXPECT_EQ(b(t), horner(a, t)) << "degree " << degree;
  }
}

TEST(Bernstein, ProductDerivativeIntegralElevation) {
  std::mt19937 rng(2);
  for (int m = 0; m <= 6; ++m) {
    const auto a = random_power(rng, m), c = random_power(rng, 9 - m);
    const auto p = Bernstein<Rational>::from_power(a), q = Bernstein<Rational>::from_power(c);
    const auto pq = p * q;
    const auto dp = p.derivative();
    const auto ip = p.integral(Rational(3));
    const auto ep = p.elevate(3);
    EXPECT_EQ(ep.degree(), m + 3);
    for (const Rational& t : kPoints) {
      EXPECT_EQ(pq(t), horner(a, t) * horner(c, t));
      EXPECT_EQ(ep(t), p(t));
      // Power-basis derivative and antiderivative.
      Rational integral(3), tk(1);
      for (int i = 0; i <= m; ++i) {
        integral += a[i] * tk * t / (i + 1);
        tk *= t;
      }
      Rational dd(0);
      for (int i = 1; i <= m; ++i) {
        Rational pw(1);
        for (int k = 0; k < i - 1; ++k) pw *= t;
        dd += a[i] * i * pw;
      }
      EXPECT_EQ(dp(t), dd);
      EXPECT_EQ(ip(t), integral);
    }
  }
}

TEST(Bernstein, SplitAndRestrictReparametrise) {
  std::mt19937 rng(3);
  const auto a = random_power(rng, 7);
  const auto p = Bernstein<Rational>::from_power(a);
  const Rational s(2, 7), lo(1, 5), hi(3, 4);
  const auto [left, right] = p.split(s);
  const auto mid = p.restrict(lo, hi);
  for (const Rational& u : kPoints) {
    EXPECT_EQ(left(u), p(s * u));
    EXPECT_EQ(right(u), p(s + (1 - s) * u));
    EXPECT_EQ(mid(u), p(lo + (hi - lo) * u));
  }
}

TEST(Bernstein, RangeEnclosesValuesInIntervals) {
  std::mt19937 rng(4);
  const auto a = random_power(rng, 8);
  const auto p = Bernstein<Rational>::from_power(a);
  const auto pi = p.convert<Interval>();
  const auto [lo, hi] = pi.range();
  for (int k = 0; k <= 100; ++k) {
    const Rational v = p(Rational(k, 100));
    EXPECT_LE(lo.inf(), v.get_d());
    EXPECT_GE(hi.sup(), v.get_d());
  }
}
