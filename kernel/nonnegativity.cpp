#include "nonnegativity.h"

#include "real_roots.h"

#include <cmath>
#include <memory>
#include <vector>

namespace phplan {
namespace {

// Interval subdivision gives up on a piece at this depth, or on every piece once this many
// nodes were visited (a polynomial that vanishes identically, or nearly, on a long stretch).
constexpr int kMaxDepth = 24;
constexpr long kNodeBudget = 4000;
// How many halvings between re-derivations of a piece's enclosures (when that is offered).
constexpr int kRederiveEvery = 5;

enum class Verdict { holds, fails, undecided };

// What the coefficients say about one piece: all >= 0 proves it; an end value < 0 disproves it.
Verdict judge(const Bernstein<Interval>& f, double a, double b, std::optional<double>& witness) {
  const int n = f.degree();
  if (f[0].sup() < 0) { witness = a; return Verdict::fails; }
  if (f[n].sup() < 0) { witness = b; return Verdict::fails; }
  for (int i = 0; i <= n; ++i)
    if (!(f[i].inf() >= 0)) return Verdict::undecided;
  return Verdict::holds;
}

// A binary64 parameter in [a, b] near tau where f is still negative, if one of the nearest
// few is; otherwise the nearest binary64.
std::pair<double, bool> binary64_witness(const RationalPolynomial& f, double a, double b, const Rational& tau) {
  const double nearest = tau.get_d();
  double below = nearest, above = nearest;
  for (int k = 0; k < 4; ++k) {
    for (double x : {below, above})
      if (x >= a && x <= b && evaluate(f, Rational(x)) < 0) return {x, true};
    below = std::nextafter(below, -1.0);
    above = std::nextafter(above, 2.0);
  }
  return {std::min(b, std::max(a, nearest)), false};
}

}  // namespace

NonnegativityResult prove_nonnegative(const Bernstein<Interval>& f_interval,
                                      const std::function<Bernstein<Rational>()>& exact_whole, double a,
                                      double b, const IntervalOn& interval_on) {
  NonnegativityResult result;
  std::unique_ptr<RationalPolynomial> exact_power;
  std::unique_ptr<ExactSignDecider> decider;
  struct Piece { Bernstein<Interval> f; double a, b; int depth; };
  // Halving splits the coefficients at the exact midpoint and labels the halves by the binary64
  // one: they agree only on dyadic intervals [k 2^-j, (k + 1) 2^-j]. Any other interval is
  // decided exactly at once, so that no gap between the two midpoints goes unchecked.
  int mantissa_exponent = 0;
  const double width = b - a;
  const bool dyadic = a >= 0 && b > a && std::frexp(width, &mantissa_exponent) == 0.5 && std::fmod(a, width) == 0 &&
                      a + width == b;
  std::vector<Piece> stack{{f_interval, a, b, dyadic ? 0 : kMaxDepth}};
  while (!stack.empty()) {
    Piece p = std::move(stack.back());
    stack.pop_back();
    ++result.nodes;
    std::optional<double> witness;
    const Verdict v = judge(p.f, p.a, p.b, witness);
    if (v == Verdict::fails) {
      result.witness_t = witness;
      result.witness_exact = Rational(*witness);
      result.witness_is_exact = true;
      return result;
    }
    if (v == Verdict::holds) continue;
    const double mid = 0.5 * (p.a + p.b);
    if (p.depth < kMaxDepth && result.nodes < kNodeBudget && mid > p.a && mid < p.b) {
      const int depth = p.depth + 1;
      if (interval_on && depth % kRederiveEvery == 0) {
        stack.push_back({interval_on(mid, p.b), mid, p.b, depth});
        stack.push_back({interval_on(p.a, mid), p.a, mid, depth});
      } else {
        auto [left, right] = p.f.split(Interval(0.5));
        stack.push_back({std::move(right), mid, p.b, depth});
        stack.push_back({std::move(left), p.a, mid, depth});
      }
      continue;
    }
    // Intervals cannot decide this piece: decide it exactly.
    result.exact_fallback = true;
    if (!decider) {
      exact_power = std::make_unique<RationalPolynomial>(trimmed(exact_whole().to_power()));
      decider = std::make_unique<ExactSignDecider>(*exact_power);
    }
    if (const auto t = decider->negative_point(Rational(p.a), Rational(p.b))) {
      const auto [x, is_exact] = binary64_witness(*exact_power, p.a, p.b, *t);
      result.witness_t = x;
      result.witness_exact = *t;
      result.witness_is_exact = is_exact;
      return result;
    }
  }
  result.holds = true;
  return result;
}

}  // namespace phplan
