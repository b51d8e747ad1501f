// The safeguarded secant (Illinois) both length solvers use: single quintics along a ray in log
// (c0, c5) (path_search.h) and chains along one knot variable (chain_path.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

namespace phplan {

// From a bracket [lo, hi] (either order) whose residuals f_lo, f_hi have opposite signs: the
// value at(x) whose residual(value) is within `tolerance` of 0. Every 8th step, and any step that
// leaves the bracket, bisects; the end that stays twice has its residual halved (Illinois).
// nullopt when at(x) has no value or the bracket shrinks to rounding first.
template <class At, class Residual>
auto solve_by_secant(double lo, double f_lo, double hi, double f_hi, double tolerance, const At& at,
                     const Residual& residual) -> decltype(at(lo)) {
  int kept = 0;  // -1 / +1 when the last step replaced the low / high end
  for (int it = 0; it < 100; ++it) {
    const double a = std::min(lo, hi), b = std::max(lo, hi);
    double x = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    if (!(x > a && x < b) || it % 8 == 7) x = 0.5 * (lo + hi);
    if (!(x > a && x < b)) break;  // the bracket is down to rounding
    auto value = at(x);
    if (!value) return std::nullopt;
    const double f = residual(*value);
    if (std::abs(f) <= tolerance) return value;
    if ((f < 0) == (f_lo < 0)) {
      lo = x, f_lo = f;
      if (kept == -1) f_hi /= 2;  // the high end stayed twice: pull the secant towards it
      kept = -1;
    } else {
      hi = x, f_hi = f;
      if (kept == 1) f_lo /= 2;
      kept = 1;
    }
  }
  return std::nullopt;
}

}  // namespace phplan
