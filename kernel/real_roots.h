// Exact real-root reasoning for univariate polynomials with rational coefficients: square-free
// decomposition, Sturm sequences and root isolation. This is what decides the cases interval
// arithmetic cannot, such as a curvature bound or clearance met with equality (a double root).
#pragma once

#include "bernstein.h"

#include <optional>
#include <utility>
#include <vector>

namespace phplan {

// Power basis, lowest degree first, no trailing zeros (the zero polynomial is empty).
using RationalPolynomial = std::vector<Rational>;

RationalPolynomial trimmed(RationalPolynomial p);
Rational evaluate(const RationalPolynomial& p, const Rational& t);
RationalPolynomial multiply(const RationalPolynomial& p, const RationalPolynomial& q);
RationalPolynomial subtract(RationalPolynomial p, const RationalPolynomial& q);

// Product of the square-free factors of odd multiplicity: its real roots are exactly the
// points where p changes sign.
RationalPolynomial odd_multiplicity_part(const RationalPolynomial& p);

// Number of distinct real roots of p in the half-open interval (a, b] (Sturm's theorem).
int count_distinct_roots(const RationalPolynomial& p, const Rational& a, const Rational& b);

// Disjoint isolating intervals [lo, hi] within [a, b], one per distinct real root of p in
// [a, b]; lo == hi marks an exact rational root. Width at most max_width.
std::vector<std::pair<Rational, Rational>> isolate_roots(const RationalPolynomial& p, const Rational& a,
                                                         const Rational& b, const Rational& max_width);

RationalPolynomial gcd(RationalPolynomial a, RationalPolynomial b);  // monic (empty if both are zero)

// Decides f >= 0 on sub-intervals of the real line exactly. The square-free part of odd
// multiplicity (where f changes sign) and its Sturm sequence are built once, so each query
// costs only sign counts at the interval's ends.
class ExactSignDecider {
 public:
  explicit ExactSignDecider(RationalPolynomial f);
  // nullopt if f >= 0 on all of [a, b], otherwise a rational point of [a, b] where f < 0.
  std::optional<Rational> negative_point(const Rational& a, const Rational& b) const;

 private:
  RationalPolynomial f_, odd_;
  std::vector<RationalPolynomial> sturm_;
};

std::optional<Rational> find_negative_point(const RationalPolynomial& f, const Rational& a, const Rational& b);

}  // namespace phplan
