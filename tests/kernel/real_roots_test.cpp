// Exact root reasoning on polynomials with known roots.
#include "real_roots.h"

#include <gtest/gtest.h>

using namespace phplan;

namespace {

// prod (t - r_i) in the power basis.
RationalPolynomial from_roots(const std::vector<Rational>& roots) {
  RationalPolynomial p{Rational(1)};
  for (const Rational& r : roots) {
    RationalPolynomial q(p.size() + 1, Rational(0));
    for (std::size_t i = 0; i < p.size(); ++i) { q[i + 1] += p[i]; q[i] -= r * p[i]; }
    p = q;
  }
  return p;
}

}  // namespace

TEST(RealRoots, CountsAndIsolatesDistinctRoots) {
  const auto p = from_roots({Rational(1, 3), Rational(1, 3), Rational(1, 2), Rational(2), Rational(-1)});
  EXPECT_EQ(count_distinct_roots(p, Rational(0), Rational(1)), 2);
  const auto iso = isolate_roots(p, Rational(0), Rational(1), Rational(1, 1000));
  ASSERT_EQ(iso.size(), 2u);
  EXPECT_LE(iso[0].first, Rational(1, 3));
  EXPECT_GE(iso[0].second, Rational(1, 3));
  EXPECT_LE(iso[1].first, Rational(1, 2));
  EXPECT_GE(iso[1].second, Rational(1, 2));
}

TEST(RealRoots, OddMultiplicityPartKeepsOnlySignChanges) {
  // (t - 1/3)^2 (t - 1/2)^3 (t - 1/5): sign changes at 1/2 and 1/5 only.
  const auto p = from_roots({Rational(1, 3), Rational(1, 3), Rational(1, 2), Rational(1, 2), Rational(1, 2), Rational(1, 5)});
  const auto odd = odd_multiplicity_part(p);
  EXPECT_EQ(odd.size(), 3u);  // quadratic
  EXPECT_EQ(evaluate(odd, Rational(1, 2)), 0);
  EXPECT_EQ(evaluate(odd, Rational(1, 5)), 0);
  EXPECT_NE(evaluate(odd, Rational(1, 3)), 0);
}

TEST(RealRoots, NonnegativityAtADoubleRootIsDecidedExactly) {
  // (t - 1/3)^2 (t + 1) >= 0 on [0, 1] with equality at 1/3: holds.
  EXPECT_FALSE(find_negative_point(from_roots({Rational(1, 3), Rational(1, 3), Rational(-1)}), Rational(0), Rational(1)));
  // (t - 1/3)(t - 1/3 - 1e-30)(t + 1) dips below zero on a tiny interval: found.
  const Rational tiny = Rational(1, 3) + Rational(mpz_class(1), mpz_class("1000000000000000000000000000000"));
  const auto p = from_roots({Rational(1, 3), tiny, Rational(-1)});
  const auto t = find_negative_point(p, Rational(0), Rational(1));
  ASSERT_TRUE(t);
  EXPECT_LT(evaluate(p, *t), 0);
}
