// Every point of the rational offset lies at distance exactly d from its curve point, along N.
#include "offset.h"

#include <gtest/gtest.h>

#include <random>

using namespace phplan;

TEST(Offset, ExactDistanceAlongTheNormal) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 50; ++i) {
    const PHQuintic<Rational> c =
        PHQuintic<double>({u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}).convert<Rational>();
    const Rational d(u(rng));
    const RationalBezier<Rational> o = offset_curve(c, d);
    ASSERT_EQ(o.x.degree(), 9);
    ASSERT_EQ(o.w.degree(), 9);
    for (const Rational& t : {Rational(0), Rational(1, 7), Rational(1, 2), Rational(5, 6), Rational(1)}) {
      const Complex<Rational> off = o.point(t) - c.point(t);
      ASSERT_EQ(norm2(off), d * d);
      ASSERT_EQ(cross(off, c.unit_normal(t)), Rational(0));
      ASSERT_EQ(dot(off, c.unit_normal(t)), d);
    }
  }
}
