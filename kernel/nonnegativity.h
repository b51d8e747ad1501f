// The filtered-exact sign decision every certificate reduces to: is a polynomial f >= 0 on a
// parameter interval? Bernstein coefficients in interval arithmetic decide most pieces (all
// coefficients >= 0 proves a piece, a negative end value disproves it); pieces they cannot
// decide are subdivided, and past a depth cap or a node budget a piece is decided exactly by
// root isolation on f's exact rational form, which also settles tangency (a double root).
#pragma once

#include "bernstein.h"

#include <functional>
#include <optional>

namespace phplan {

struct NonnegativityResult {
  bool holds = false;
  std::optional<double> witness_t;      // when !holds: a binary64 parameter near a negative value
  std::optional<Rational> witness_exact;  // when !holds: f(witness_exact) < 0, proven
  bool witness_is_exact = false;        // f(witness_t) < 0 itself (witness_t == witness_exact)
  long nodes = 0;
  bool exact_fallback = false;
};

// f_interval encloses the coefficients of f on [a, b] (reparametrised to [0, 1]).
// exact_whole() returns f's exact coefficients on the global parameter interval [0, 1]; it is
// called only when intervals cannot decide.
// interval_on(a, b), when given, re-derives enclosures of f's coefficients on a small piece
// from the underlying data: subdividing f's own coefficients keeps their absolute error, which
// swamps f where it is small (near a tangency or where sigma nearly vanishes).
// a and b are binary64 (dyadic) parameters.
using IntervalOn = std::function<Bernstein<Interval>(double, double)>;
NonnegativityResult prove_nonnegative(const Bernstein<Interval>& f_interval,
                                      const std::function<Bernstein<Rational>()>& exact_whole,
                                      double a = 0, double b = 1, const IntervalOn& interval_on = {});

}  // namespace phplan
