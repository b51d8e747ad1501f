#include "nonnegativity.h"

#include "real_roots.h"

#include <cmath>
#include <vector>

namespace phplan {
namespace {

enum class Verdict { holds, fails, undecided };

// How many halvings between re-derivations of a piece's enclosures (when that is offered).
constexpr int kRederiveEvery = 5;

// Signs of exact values in the form judge() reads from intervals.
double lower(const Rational& x) { return x >= 0 ? 0.0 : -1.0; }
double upper(const Rational& x) { return x < 0 ? -1.0 : 0.0; }

// What the coefficients say about one piece: all >= 0 proves it; an end value < 0 disproves it.
template <class T>
Verdict judge(const Bernstein<T>& f, double a, double b, std::optional<double>& witness) {
  const int n = f.degree();
  if (upper(f[0]) < 0) { witness = a; return Verdict::fails; }
  if (upper(f[n]) < 0) { witness = b; return Verdict::fails; }
  for (int i = 0; i <= n; ++i)
    if (!(lower(f[i]) >= 0)) return Verdict::undecided;
  return Verdict::holds;
}

// A binary64 parameter near the piece parameter t in [0, 1] of [a, b] where f is still
// negative, if the negative region holds one; otherwise the nearest binary64.
double binary64_witness(const Bernstein<Rational>& f_piece, double a, double b, const Rational& t) {
  const Rational tau = Rational(a) + t * (Rational(b) - Rational(a));
  const double nearest = tau.get_d();
  double below = nearest, above = nearest;
  for (int k = 0; k < 4; ++k) {
    for (double x : {below, above}) {
      if (x < a || x > b) continue;
      if (f_piece(Rational((Rational(x) - Rational(a)) / (Rational(b) - Rational(a)))) < 0) return x;
    }
    below = std::nextafter(below, -1.0);
    above = std::nextafter(above, 2.0);
  }
  return tau.get_d();
}

}  // namespace

NonnegativityResult prove_nonnegative(const Bernstein<Interval>& f_interval,
                                      const std::function<Bernstein<Rational>(double, double)>& exact_on,
                                      double a, double b, int max_depth, const IntervalOn& interval_on) {
  NonnegativityResult result;
  struct Piece { Bernstein<Interval> f; double a, b; int depth; };
  std::vector<Piece> stack{{f_interval, a, b, 0}};
  while (!stack.empty()) {
    Piece p = std::move(stack.back());
    stack.pop_back();
    ++result.nodes;
    std::optional<double> witness;
    const Verdict v = judge(p.f, p.a, p.b, witness);
    if (v == Verdict::fails) { result.witness_t = witness; return result; }
    if (v == Verdict::holds) continue;
    const double mid = 0.5 * (p.a + p.b);
    if (p.depth < max_depth && mid > p.a && mid < p.b) {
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
    const Bernstein<Rational> exact = exact_on(p.a, p.b);
    const Verdict e = judge(exact, p.a, p.b, witness);
    if (e == Verdict::fails) { result.witness_t = witness; return result; }
    if (e == Verdict::holds) continue;
    if (const auto t = find_negative_point(exact.to_power(), Rational(0), Rational(1))) {
      result.witness_t = binary64_witness(exact, p.a, p.b, *t);
      return result;
    }
  }
  result.holds = true;
  return result;
}

}  // namespace phplan
