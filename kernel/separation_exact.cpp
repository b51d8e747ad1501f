// Exact separation on a window of time (docs/math.md, "Separation decided exactly").
//
// On segment k of a and j of b, flown at once, the instants are the points of the curve
// h(t_a, t_b) = v_b (s_a(t_a) + S_a) - v_a (s_b(t_b) + S_b) = 0 in [0, 1]^2, and separation is
// f = |r_a(t_a) - r_b(t_b)|^2 - d^2 >= 0 there (the sum over two coordinates, or three for
// spatial paths). s_b is strictly increasing on the whole real line (s_b' = sigma_b = |w_b|^2,
// or |A_b|^2 in 3D, >= 0 and zero only at isolated points), so for each t_a the
// polynomial h(t_a, .) has one real root t_b = phi(t_a), of odd multiplicity m, the others in
// conjugate pairs. Hence the norm
//   R(t_a) = prod over the roots beta of h(t_a, .) of f(t_a, beta) = G(t_a)^m K(t_a),
// with G(t_a) = f(t_a, phi(t_a)) the separation along the flight and K = prod |f(t_a, beta)|^2
// over one root of each conjugate pair, K >= 0. R is a polynomial (the resultant of h and f in
// t_b, divided by a positive constant), R < 0 exactly where G < 0 wherever R is not
// identically zero, and G >= 0 on an interval iff R >= 0 there (K vanishes only at isolated
// points). R(x) is det f(x, C(x)), C(x) the companion matrix of h(x, .), evaluated at
// deg R + 1 rational points and interpolated exactly; its sign on the window is decided by its
// exact Bernstein coefficients, else by exact root isolation (real_roots.h). The roles of a and
// b can be swapped: a window is parametrised by the segment whose parameter is rational at the
// window's ends.
#include "separation_exact.h"

#include <algorithm>
#include <stdexcept>
#include <tuple>

namespace phplan {
namespace {

using Poly = RationalPolynomial;

Poly power_basis(const Bernstein<Rational>& b) { return trimmed(b.to_power()); }

Poly add(Poly p, const Poly& q) {
  if (p.size() < q.size()) p.resize(q.size(), Rational(0));
  for (std::size_t i = 0; i < q.size(); ++i) p[i] += q[i];
  return trimmed(std::move(p));
}

Poly scaled(Poly p, const Rational& c) {
  for (Rational& v : p) v *= c;
  return trimmed(std::move(p));
}

// Integer matrices: rational arithmetic would pay a gcd per operation; the values are
// carried with an explicit positive denominator instead.
using Matrix = std::vector<std::vector<mpz_class>>;

Matrix scalar_matrix(std::size_t n, const mpz_class& diagonal) {
  Matrix m(n, std::vector<mpz_class>(n, mpz_class(0)));
  for (std::size_t i = 0; i < n; ++i) m[i][i] = diagonal;
  return m;
}

Matrix product(const Matrix& p, const Matrix& q) {
  const std::size_t n = p.size();
  Matrix r(n, std::vector<mpz_class>(n, mpz_class(0)));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < n; ++k)
      if (sgn(p[i][k]) != 0)
        for (std::size_t j = 0; j < n; ++j) r[i][j] += p[i][k] * q[k][j];
  return r;
}

// M C for the companion matrix C = (delta on the subdiagonal, `last` as its last column).
Matrix times_companion(const Matrix& m, const mpz_class& delta, const std::vector<mpz_class>& last) {
  const std::size_t n = m.size();
  Matrix r(n, std::vector<mpz_class>(n, mpz_class(0)));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j + 1 < n; ++j) r[i][j] = m[i][j + 1] * delta;
    for (std::size_t l = 0; l < n; ++l) r[i][n - 1] += m[i][l] * last[l];
  }
  return r;
}

// delta^deg p(C / delta) for integer coefficients p (lowest first, non-empty), by Horner.
Matrix scaled_polynomial_at(const std::vector<mpz_class>& p, const mpz_class& delta, const std::vector<mpz_class>& last) {
  const std::size_t n = last.size();
  Matrix r = scalar_matrix(n, p.back());
  mpz_class power(1);
  for (std::size_t k = p.size() - 1; k-- > 0;) {
    r = times_companion(r, delta, last);
    power *= delta;
    for (std::size_t i = 0; i < n; ++i) r[i][i] += p[k] * power;
  }
  return r;
}

// Bareiss' fraction-free elimination: every division is exact.
mpz_class determinant(Matrix m) {
  const std::size_t n = m.size();
  int sign = 1;
  mpz_class previous(1);
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t pivot = k;
    while (pivot < n && sgn(m[pivot][k]) == 0) ++pivot;
    if (pivot == n) return mpz_class(0);
    if (pivot != k) { std::swap(m[pivot], m[k]); sign = -sign; }
    for (std::size_t i = k + 1; i < n; ++i) {
      for (std::size_t j = k + 1; j < n; ++j) {
        m[i][j] = m[i][j] * m[k][k] - m[i][k] * m[k][j];
        mpz_divexact(m[i][j].get_mpz_t(), m[i][j].get_mpz_t(), previous.get_mpz_t());
      }
    }
    previous = m[k][k];
  }
  return sign * m[n - 1][n - 1];
}

// A rational polynomial as lcm(denominators) times itself: integer coefficients.
std::vector<mpz_class> integer_multiple(const Poly& p, mpz_class& scale) {
  scale = 1;
  for (const Rational& c : p) mpz_lcm(scale.get_mpz_t(), scale.get_mpz_t(), c.get_den_mpz_t());
  std::vector<mpz_class> out;
  for (const Rational& c : p) out.push_back(c.get_num() * (scale / c.get_den()));
  return out;
}

// A positive multiple of the polynomial of degree <= D through (i / D, values[i]), in the power basis of u: Newton's forward
// differences in v = D u (falling factorials), all in integers.
Poly interpolate_on_unit_grid(std::vector<mpz_class> diff) {
  const std::size_t degree = diff.size() - 1;
  for (std::size_t k = 1; k <= degree; ++k)
    for (std::size_t i = degree; i >= k; --i) diff[i] -= diff[i - 1];
  // D! sum_k diff_k / k! * v (v - 1) ... (v - k + 1), by Horner's rule in v.
  std::vector<mpz_class> weight(degree + 1);  // D! / k!
  weight[degree] = 1;
  for (std::size_t k = degree; k-- > 0;) weight[k] = weight[k + 1] * static_cast<unsigned long>(k + 1);
  std::vector<mpz_class> in_v;
  for (std::size_t k = degree + 1; k-- > 0;) {
    std::vector<mpz_class> next(in_v.size() + 1, mpz_class(0));
    for (std::size_t i = 0; i < in_v.size(); ++i) {
      next[i + 1] += in_v[i];
      next[i] -= in_v[i] * static_cast<unsigned long>(k);
    }
    next[0] += diff[k] * weight[k];
    in_v = std::move(next);
  }
  Poly out;
  mpz_class power(1);
  for (const mpz_class& c : in_v) {
    out.push_back(Rational(c * power));
    power *= static_cast<unsigned long>(degree);
  }
  return trimmed(std::move(out));
}

// Decides p >= 0 on [0, 1] exactly; nullopt if it holds, else a point where p < 0. First by
// Bernstein subdivision in integers (the coefficients scaled by a positive integer, halving by
// additions only: rational arithmetic would pay a gcd per operation), which decides every
// case but a zero of even multiplicity (a touch); that one by exact root isolation.
std::optional<Rational> negative_point_on_unit_interval(const Poly& p) {
  if (p.empty()) return std::nullopt;
  const unsigned long n = p.size() - 1;
  mpz_class denominators(1), binomials(1);
  for (const Rational& c : p) mpz_lcm(denominators.get_mpz_t(), denominators.get_mpz_t(), c.get_den_mpz_t());
  std::vector<mpz_class> power(n + 1), binomial_n(n + 1);
  for (unsigned long k = 0; k <= n; ++k) {
    power[k] = p[k].get_num() * (denominators / p[k].get_den());
    mpz_bin_uiui(binomial_n[k].get_mpz_t(), n, k);
    mpz_lcm(binomials.get_mpz_t(), binomials.get_mpz_t(), binomial_n[k].get_mpz_t());
  }
  // b_i = sum_k C(i, k) / C(n, k) a_k, times lcm_k C(n, k).
  std::vector<mpz_class> bernstein(n + 1, mpz_class(0));
  for (unsigned long i = 0; i <= n; ++i) {
    mpz_class c(1);  // C(i, k)
    for (unsigned long k = 0; k <= i; ++k) {
      bernstein[i] += c * (binomials / binomial_n[k]) * power[k];
      c = c * mpz_class(i - k) / mpz_class(k + 1);
    }
  }
  struct Piece { std::vector<mpz_class> b; mpz_class index; unsigned depth; };  // [index, index + 1] / 2^depth
  std::vector<Piece> stack{{std::move(bernstein), mpz_class(0), 0}};
  constexpr unsigned kMaxDepth = 48;
  constexpr int kMaxPieces = 4096;
  const auto at = [](const mpz_class& index, unsigned depth) {
    Rational u(index);
    mpq_div_2exp(u.get_mpq_t(), u.get_mpq_t(), depth);
    return u;
  };
  bool exhausted = false;
  for (int pieces = 0; !stack.empty();) {
    Piece piece = std::move(stack.back());
    stack.pop_back();
    if (sgn(piece.b.front()) < 0) return at(piece.index, piece.depth);
    if (sgn(piece.b.back()) < 0) return at(piece.index + 1, piece.depth);
    if (std::all_of(piece.b.begin(), piece.b.end(), [](const mpz_class& c) { return sgn(c) >= 0; })) continue;
    if (piece.depth >= kMaxDepth || ++pieces > kMaxPieces) { exhausted = true; break; }
    // de Casteljau at 1/2: the r-th row's sums are 2^r times its values; both halves are scaled
    // by 2^n.
    std::vector<mpz_class> row = piece.b, left(n + 1), right(n + 1);
    left[0] = row[0] << n;
    right[n] = row[n] << n;
    for (unsigned long r = 1; r <= n; ++r) {
      for (unsigned long i = 0; i + r <= n; ++i) row[i] += row[i + 1];
      left[r] = row[0] << (n - r);
      right[n - r] = row[n - r] << (n - r);
    }
    stack.push_back({std::move(right), 2 * piece.index + 1, piece.depth + 1});
    stack.push_back({std::move(left), 2 * piece.index, piece.depth + 1});
  }
  if (!exhausted) return std::nullopt;
  return find_negative_point(p, Rational(0), Rational(1));
}

// A parameter t in [0, 1] of the segment whose arc length lies in [lo, hi] (lo < hi, both in
// [s(0), s(1)]): bisection on dyadic rationals, so the result stays short.
Rational parameter_with_length_in(const Poly& s, const Rational& lo, const Rational& hi) {
  Rational t0(0), t1(1);
  for (;;) {
    const Rational mid = (t0 + t1) / 2;
    const Rational v = evaluate(s, mid);
    if (v < lo) t0 = mid;
    else if (v > hi) t1 = mid;
    else return mid;
  }
}

}  // namespace

ExactSeparation::ExactSeparation(const std::vector<ExactSegment>& a, const std::vector<ExactSegment>& b,
                                 double required, double va, double vb)
    : required2_(Rational(required) * Rational(required)) {
  for (auto [path, speed, flight] : {std::tuple{&a, va, &a_}, std::tuple{&b, vb, &b_}}) {
    flight->speed = Rational(speed);
    Rational offset(0);
    for (const ExactSegment& exact : *path) {
      Segment seg{{}, power_basis(exact.arc_length), offset / flight->speed, Rational(0), offset};
      for (const auto& coordinate : exact.position) seg.position.push_back(power_basis(coordinate));
      offset += exact.arc_length[exact.arc_length.degree()];
      seg.end = offset / flight->speed;
      flight->segments.push_back(std::move(seg));
    }
  }
}

ExactSeparationVerdict ExactSeparation::violation(double tau0, double tau1) {
  const Rational horizon = std::min(a_.segments.back().end, b_.segments.back().end);
  const Rational w0 = std::max(Rational(tau0), Rational(0)), w1 = std::min(Rational(tau1), horizon);
  ExactSeparationVerdict verdict;
  for (std::size_t ka = 0; ka < a_.segments.size(); ++ka)
    for (std::size_t kb = 0; kb < b_.segments.size(); ++kb) {
      const Segment& sa = a_.segments[ka];
      const Segment& sb = b_.segments[kb];
      const Rational p0 = std::max({w0, sa.start, sb.start}), p1 = std::min({w1, sa.end, sb.end});
      if (!(p0 < p1)) continue;  // an instant shared with a neighbouring pair is decided there
      const ExactSeparationVerdict v = pair_violation(ka, kb, p0, p1);
      if (v.violation) return v;
      verdict.decided = verdict.decided && v.decided;
    }
  return verdict;
}

ExactSeparationVerdict ExactSeparation::pair_violation(std::size_t ka, std::size_t kb, const Rational& w0,
                                                       const Rational& w1) {
  const Segment& sa = a_.segments[ka];
  const Segment& sb = b_.segments[kb];
  // v_b (s_a(t) + S_a) == v_a (s_b(t) + S_b) identically: both at the same parameter always.
  Poly along_a = sa.s, along_b = sb.s;
  if (along_a.empty()) along_a.push_back(Rational(0));
  if (along_b.empty()) along_b.push_back(Rational(0));
  along_a[0] += sa.offset;
  along_b[0] += sb.offset;
  if (scaled(along_a, b_.speed) == scaled(along_b, a_.speed)) {
    const auto key = std::pair{ka, kb};
    auto it = same_parameter_.find(key);
    if (it == same_parameter_.end()) it = same_parameter_.emplace(key, same_parameter_violation(ka, kb)).first;
    return {true, it->second};
  }
  // A window end is rational in a segment's parameter if it is inside the pair's common time
  // (any nearby rational parameter will do) or that segment's own end.
  const Rational e0 = std::max(sa.start, sb.start), e1 = std::min(sa.end, sb.end);
  const auto fits = [&](const Segment& s) {
    return (w0 > e0 || e0 == s.start) && (w1 < e1 || e1 == s.end);
  };
  if (fits(sa)) return eliminated_violation(true, ka, kb, w0, w1);
  if (fits(sb)) return eliminated_violation(false, ka, kb, w0, w1);
  const Rational mid = (w0 + w1) / 2;
  const ExactSeparationVerdict first = pair_violation(ka, kb, w0, mid);
  if (first.violation) return first;
  const ExactSeparationVerdict second = pair_violation(ka, kb, mid, w1);
  if (second.violation) return second;
  return {first.decided && second.decided, std::nullopt};
}

std::optional<Rational> ExactSeparation::same_parameter_violation(std::size_t ka, std::size_t kb) {
  const Segment& sa = a_.segments[ka];
  const Segment& sb = b_.segments[kb];
  Poly f{-required2_};
  for (std::size_t c = 0; c < sa.position.size(); ++c) {
    const Poly d = subtract(sa.position[c], sb.position[c]);
    f = add(f, multiply(d, d));
  }
  const auto t = negative_point_on_unit_interval(f);
  if (!t) return std::nullopt;
  return (evaluate(sa.s, *t) + sa.offset) / a_.speed;
}

ExactSeparationVerdict ExactSeparation::eliminated_violation(bool along_a, std::size_t ka, std::size_t kb,
                                                             const Rational& w0, const Rational& w1) {
  const Segment& p = along_a ? a_.segments[ka] : b_.segments[kb];
  const Segment& q = along_a ? b_.segments[kb] : a_.segments[ka];
  const Rational& vp = along_a ? a_.speed : b_.speed;
  const Rational& vq = along_a ? b_.speed : a_.speed;
  const Rational e0 = std::max(p.start, q.start), e1 = std::min(p.end, q.end);
  // The window's parameter range [x0, x1] on p: it covers the window and stays in the common
  // time [e0, e1] (a slack of a quarter of the window's length on each side).
  const Rational slack = (w1 - w0) * vp / 4;
  const auto length_at = [&](const Rational& tau) { return Rational(tau * vp - p.offset); };
  const Rational x0 = w0 == e0 && e0 == p.start
                          ? Rational(0)
                          : parameter_with_length_in(p.s, std::max(length_at(e0), Rational(length_at(w0) - slack)), length_at(w0));
  const Rational x1 = w1 == e1 && e1 == p.end
                          ? Rational(1)
                          : parameter_with_length_in(p.s, length_at(w1), std::min(length_at(e1), Rational(length_at(w1) + slack)));
  const std::size_t np = p.s.size() - 1, nq = q.s.size() - 1;
  const std::size_t degree = 4 * np * nq;
  // The companion matrix of the monic s_q(beta) - c(x), c(x) = (v_q / v_p)(s_p(x) + S_p) - S_q,
  // as an integer matrix over a common denominator delta; q's coordinates as integer multiples.
  const std::size_t dimensions = q.position.size();
  std::vector<mpz_class> scales(dimensions);
  std::vector<std::vector<mpz_class>> q_int;
  for (std::size_t c = 0; c < dimensions; ++c)
    q_int.push_back(integer_multiple(q.position[c].empty() ? Poly{Rational(0)} : q.position[c], scales[c]));
  // One denominator for every node (delta for the companion matrices, lambda for the
  // differences), so the values are integers over one positive constant.
  struct Node { std::vector<Rational> last, at_p; };
  std::vector<Node> nodes;
  mpz_class delta(1), den_a(1);
  for (std::size_t i = 0; i <= degree; ++i) {
    const Rational x = x0 + (x1 - x0) * Rational(static_cast<long>(i), static_cast<long>(degree));
    const Rational c = vq / vp * (evaluate(p.s, x) + p.offset) - q.offset;
    Node node{std::vector<Rational>(nq), {}};
    for (const Poly& coordinate : p.position) node.at_p.push_back(evaluate(coordinate, x));
    node.last[0] = -(q.s[0] - c) / q.s[nq];
    for (std::size_t j = 1; j < nq; ++j) node.last[j] = -q.s[j] / q.s[nq];
    for (const Rational& e : node.last) mpz_lcm(delta.get_mpz_t(), delta.get_mpz_t(), e.get_den_mpz_t());
    for (const Rational& e : node.at_p) mpz_lcm(den_a.get_mpz_t(), den_a.get_mpz_t(), e.get_den_mpz_t());
    nodes.push_back(std::move(node));
  }
  // Coordinate c of q at C is Xs_c / den_c with Xs_c = scale_c delta^deg q_c(C' / delta),
  // C' = delta C.
  std::vector<mpz_class> den(dimensions), factor(dimensions);
  mpz_class lambda(1);
  for (std::size_t c = 0; c < dimensions; ++c) {
    mpz_pow_ui(den[c].get_mpz_t(), delta.get_mpz_t(), q_int[c].size() - 1);
    den[c] *= scales[c];
    mpz_lcm(lambda.get_mpz_t(), lambda.get_mpz_t(), den[c].get_mpz_t());
  }
  lambda *= den_a;
  for (std::size_t c = 0; c < dimensions; ++c) factor[c] = lambda / den[c];
  const mpz_class circle = required2_.get_num() * lambda * lambda;
  std::vector<mpz_class> values;
  values.reserve(degree + 1);
  for (const Node& node : nodes) {
    std::vector<mpz_class> last_int;
    for (const Rational& e : node.last) last_int.push_back(e.get_num() * (delta / e.get_den()));
    // den(d^2) Lambda^2 f(x, C) = den(d^2) sum_c (Lambda (a_c I - X_c))^2 - num(d^2) Lambda^2 I:
    // its determinant is R(x) times (den(d^2) Lambda^2)^nq, the same positive factor at every
    // node.
    Matrix f(nq, std::vector<mpz_class>(nq, mpz_class(0)));
    for (std::size_t c = 0; c < dimensions; ++c) {
      const Matrix xs = scaled_polynomial_at(q_int[c], delta, last_int);
      Matrix diff = scalar_matrix(nq, node.at_p[c].get_num() * (lambda / node.at_p[c].get_den()));
      for (std::size_t r = 0; r < nq; ++r)
        for (std::size_t t = 0; t < nq; ++t) diff[r][t] -= xs[r][t] * factor[c];
      const Matrix square = product(diff, diff);
      for (std::size_t r = 0; r < nq; ++r)
        for (std::size_t t = 0; t < nq; ++t) f[r][t] += square[r][t];
    }
    for (std::size_t r = 0; r < nq; ++r) {
      for (std::size_t t = 0; t < nq; ++t) f[r][t] *= required2_.get_den();
      f[r][r] -= circle;
    }
    values.push_back(determinant(std::move(f)));
  }
  const Poly norm = interpolate_on_unit_grid(std::move(values));  // a positive multiple of R(x0 + (x1 - x0) u)
  // R vanishing identically: h and f share a component (not equal parameters, tested above).
  if (norm.empty()) return {false, std::nullopt};
  const auto u = negative_point_on_unit_interval(norm);
  if (!u) return {true, std::nullopt};
  const Rational x = x0 + (x1 - x0) * *u;
  return {true, (evaluate(p.s, x) + p.offset) / vp};
}

}  // namespace phplan
