#include "real_roots.h"

#include <algorithm>
#include <stdexcept>

namespace phplan {
namespace {

using Poly = RationalPolynomial;

Poly derivative(const Poly& p) {
  Poly d;
  for (std::size_t i = 1; i < p.size(); ++i) d.push_back(Rational(static_cast<long>(i)) * p[i]);
  return trimmed(d);
}

// Quotient and remainder of p / q (q non-zero).
std::pair<Poly, Poly> divide(Poly p, const Poly& q) {
  if (q.empty()) throw std::domain_error("polynomial division by zero");
  if (p.size() < q.size()) return {Poly{}, p};
  Poly quotient(p.size() - q.size() + 1);
  for (std::size_t k = quotient.size(); k-- > 0;) {
    const Rational c = p[k + q.size() - 1] / q.back();
    quotient[k] = c;
    for (std::size_t j = 0; j < q.size(); ++j) p[k + j] -= c * q[j];
  }
  p.resize(q.size() - 1);
  return {trimmed(quotient), trimmed(p)};
}

Poly monic(Poly p) {
  const Rational lead = p.back();
  for (Rational& c : p) c /= lead;
  return p;
}

std::vector<Poly> sturm_sequence(const Poly& p) {
  std::vector<Poly> s{p, derivative(p)};
  while (!s.back().empty()) {
    Poly r = divide(s[s.size() - 2], s.back()).second;
    for (Rational& c : r) c = -c;
    s.push_back(std::move(r));
  }
  s.pop_back();
  return s;
}

int sign_changes(const std::vector<Poly>& seq, const Rational& t) {
  int changes = 0, last = 0;
  for (const Poly& q : seq) {
    const int s = sgn(evaluate(q, t));
    if (s == 0) continue;
    if (last != 0 && s != last) ++changes;
    last = s;
  }
  return changes;
}

}  // namespace

Poly multiply(const Poly& p, const Poly& q) {
  if (p.empty() || q.empty()) return {};
  Poly r(p.size() + q.size() - 1, Rational(0));
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < q.size(); ++j) r[i + j] += p[i] * q[j];
  return r;
}

Poly subtract(Poly p, const Poly& q) {
  if (p.size() < q.size()) p.resize(q.size(), Rational(0));
  for (std::size_t i = 0; i < q.size(); ++i) p[i] -= q[i];
  return trimmed(p);
}

Poly gcd(Poly a, Poly b) {
  a = trimmed(std::move(a));
  b = trimmed(std::move(b));
  while (!b.empty()) {
    Poly r = divide(a, b).second;
    a = std::move(b);
    b = std::move(r);
  }
  return a.empty() ? a : monic(a);
}

Poly trimmed(Poly p) {
  while (!p.empty() && p.back() == 0) p.pop_back();
  return p;
}

Rational evaluate(const Poly& p, const Rational& t) {
  Rational v(0);
  for (std::size_t i = p.size(); i-- > 0;) v = v * t + p[i];
  return v;
}

Poly odd_multiplicity_part(const Poly& p0) {
  const Poly p = trimmed(p0);
  if (p.size() <= 1) return p.empty() ? Poly{} : Poly{Rational(1)};
  // Yun's square-free factorisation: p = prod a_i^i.
  const Poly a0 = gcd(p, derivative(p));
  Poly b = divide(p, a0).first;
  Poly c = divide(derivative(p), a0).first;
  Poly d = subtract(c, derivative(b));
  Poly odd{Rational(1)};
  for (int i = 1; b.size() > 1; ++i) {
    const Poly a = gcd(b, d);
    if (i % 2 == 1) odd = multiply(odd, a);
    b = divide(b, a).first;
    c = divide(d, a).first;
    d = subtract(c, derivative(b));
  }
  return odd;
}

int count_distinct_roots(const Poly& p, const Rational& a, const Rational& b) {
  const Poly q = trimmed(p);
  if (q.size() <= 1) return 0;
  // Sturm counts distinct roots of any polynomial when the sequence starts from p and p'.
  const std::vector<Poly> seq = sturm_sequence(q);
  return sign_changes(seq, a) - sign_changes(seq, b);
}

namespace {

std::vector<std::pair<Rational, Rational>> isolate_with(const Poly& p, const std::vector<Poly>& seq, const Rational& a,
                                                        const Rational& b, const Rational& max_width) {
  std::vector<std::pair<Rational, Rational>> out;
  if (p.size() <= 1) return out;
  if (evaluate(p, a) == 0) out.push_back({a, a});
  // Bisect (lo, hi] while it holds roots; (lo, hi] with one root and small width is isolated.
  struct Piece { Rational lo, hi; int roots; };
  std::vector<Piece> stack{{a, b, sign_changes(seq, a) - sign_changes(seq, b)}};
  std::vector<std::pair<Rational, Rational>> found;
  while (!stack.empty()) {
    Piece piece = stack.back();
    stack.pop_back();
    if (piece.roots == 0) continue;
    if (evaluate(p, piece.hi) == 0 && piece.roots == 1) { found.push_back({piece.hi, piece.hi}); continue; }
    if (piece.roots == 1 && piece.hi - piece.lo <= max_width) { found.push_back({piece.lo, piece.hi}); continue; }
    const Rational mid = (piece.lo + piece.hi) / 2;
    const int left = sign_changes(seq, piece.lo) - sign_changes(seq, mid);
    stack.push_back({mid, piece.hi, piece.roots - left});
    stack.push_back({piece.lo, mid, left});
  }
  std::sort(found.begin(), found.end());
  out.insert(out.end(), found.begin(), found.end());
  return out;
}

}  // namespace

std::vector<std::pair<Rational, Rational>> isolate_roots(const Poly& p0, const Rational& a, const Rational& b,
                                                         const Rational& max_width) {
  const Poly p = trimmed(p0);
  if (p.size() <= 1) return {};
  return isolate_with(p, sturm_sequence(p), a, b, max_width);
}

ExactSignDecider::ExactSignDecider(Poly f) : f_(trimmed(std::move(f))) {
  if (f_.empty()) return;
  odd_ = odd_multiplicity_part(f_);
  if (odd_.size() > 1) sturm_ = sturm_sequence(odd_);
}

std::optional<Rational> ExactSignDecider::negative_point(const Rational& a, const Rational& b) const {
  if (f_.empty()) return std::nullopt;
  for (const Rational& t : {a, b, Rational((a + b) / 2)})
    if (evaluate(f_, t) < 0) return t;
  // f changes sign only at the roots of `odd`; between them its sign is constant apart from
  // zeros of even multiplicity.
  if (sturm_.empty() || sign_changes(sturm_, a) == sign_changes(sturm_, b)) {
    // One sign on [a, b] up to isolated zeros, and f(a), f(b), f(mid) >= 0: it is >= 0 unless
    // it vanishes at every sample, which a non-zero polynomial cannot do at 64 points.
    for (int k = 1; k < 64; ++k) {
      const Rational t = a + (b - a) * Rational(k, 64);
      const Rational v = evaluate(f_, t);
      if (v < 0) return t;
      if (v > 0) return std::nullopt;
    }
    return std::nullopt;
  }
  // Sample each cell between isolating intervals at points that are no roots of f.
  std::vector<Rational> cuts{a};
  for (const auto& [lo, hi] : isolate_with(odd_, sturm_, a, b, (b - a) / 1024)) {
    cuts.push_back(lo);
    cuts.push_back(hi);
  }
  cuts.push_back(b);
  for (const Rational& t : cuts)  // a cut shared by two isolating intervals lies between roots
    if (evaluate(f_, t) < 0) return t;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (cuts[i] == cuts[i + 1]) continue;
    const Rational lo = cuts[i], hi = cuts[i + 1];
    for (int k = 0; k < 64; ++k) {
      const Rational t = lo + (hi - lo) * Rational(k + 1, k + 2);
      const Rational v = evaluate(f_, t);
      if (v < 0) return t;
      if (v > 0) break;
    }
  }
  return std::nullopt;
}

std::optional<Rational> find_negative_point(const Poly& f, const Rational& a, const Rational& b) {
  return ExactSignDecider(f).negative_point(a, b);
}

}  // namespace phplan
