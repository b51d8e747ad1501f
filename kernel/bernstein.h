// A polynomial on [0, 1] in Bernstein form, generic over the number type T (double, Interval,
// Rational). Binomial ratios are formed in T from exact integers, never through a rounded
// double, so with T = Rational every operation is exact.
#pragma once

#include "number.h"

#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

namespace phplan {

// C(n, k) as an exact integer (n stays far below the 62 where int64 would overflow).
inline std::int64_t binomial(int n, int k) {
  if (k < 0 || k > n) return 0;
  std::int64_t b = 1;
  for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;
  return b;
}

template <class T>
class Bernstein {
 public:
  Bernstein() : c_{T(0)} {}
  explicit Bernstein(std::vector<T> coeffs) : c_(std::move(coeffs)) {
    if (c_.empty()) throw std::invalid_argument("Bernstein: needs at least one coefficient");
  }
  static Bernstein constant(const T& v, int degree = 0) { return Bernstein(std::vector<T>(degree + 1, v)); }

  int degree() const { return static_cast<int>(c_.size()) - 1; }
  const std::vector<T>& coeffs() const { return c_; }
  const T& operator[](int i) const { return c_[i]; }

  // de Casteljau evaluation.
  T operator()(const T& t) const {
    std::vector<T> b = c_;
    const T s = T(1) - t;
    for (int r = 1; r <= degree(); ++r)
      for (int i = 0; i + r <= degree(); ++i) b[i] = T(s * b[i] + t * b[i + 1]);
    return b[0];
  }

  // The pieces on [0, t] and [t, 1], each reparametrised to [0, 1].
  std::pair<Bernstein, Bernstein> split(const T& t) const {
    const int n = degree();
    std::vector<T> b = c_, left(n + 1), right(n + 1);
    const T s = T(1) - t;
    left[0] = b[0];
    right[n] = b[n];
    for (int r = 1; r <= n; ++r) {
      for (int i = 0; i + r <= n; ++i) b[i] = T(s * b[i] + t * b[i + 1]);
      left[r] = b[0];
      right[n - r] = b[n - r];
    }
    return {Bernstein(std::move(left)), Bernstein(std::move(right))};
  }

  // The piece on [a, b] reparametrised to [0, 1] (a < b in [0, 1]).
  Bernstein restrict(const T& a, const T& b) const {
    if (a == T(0)) return split(b).first;
    Bernstein right = split(a).second;  // on [a, 1]
    return right.split(T((b - a) / (T(1) - a))).first;
  }

  // The same polynomial in degree degree() + r.
  Bernstein elevate(int r) const {
    Bernstein e = *this;
    for (int k = 0; k < r; ++k) {
      const int n = e.degree();
      std::vector<T> d(n + 2);
      d[0] = e.c_[0];
      d[n + 1] = e.c_[n];
      for (int i = 1; i <= n; ++i)
        d[i] = T((from_int<T>(i) * e.c_[i - 1] + from_int<T>(n + 1 - i) * e.c_[i]) / from_int<T>(n + 1));
      e.c_ = std::move(d);
    }
    return e;
  }

  Bernstein derivative() const {
    const int n = degree();
    if (n == 0) return Bernstein();
    std::vector<T> d(n);
    for (int i = 0; i < n; ++i) d[i] = T(from_int<T>(n) * (c_[i + 1] - c_[i]));
    return Bernstein(std::move(d));
  }

  // The antiderivative F with F(0) = value_at_0.
  Bernstein integral(const T& value_at_0 = T(0)) const {
    const int n = degree();
    std::vector<T> d(n + 2);
    d[0] = value_at_0;
    for (int i = 0; i <= n; ++i) d[i + 1] = T(d[i] + c_[i] / from_int<T>(n + 1));
    return Bernstein(std::move(d));
  }

  // Integral over [0, 1]: the mean of the coefficients.
  T definite_integral() const {
    T s(0);
    for (const T& c : c_) s += c;
    return T(s / from_int<T>(degree() + 1));
  }

  // Power basis a_0 + a_1 t + ... <-> Bernstein basis, exact for exact T:
  // b_i = sum_{j<=i} C(i,j)/C(n,j) a_j and a_j = C(n,j) sum_{i<=j} (-1)^{j-i} C(j,i) b_i.
  static Bernstein from_power(const std::vector<T>& a) {
    const int n = static_cast<int>(a.size()) - 1;
    std::vector<T> b(n + 1, T(0));
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= i; ++j) b[i] += T(from_int<T>(binomial(i, j)) * a[j] / from_int<T>(binomial(n, j)));
    return Bernstein(std::move(b));
  }
  std::vector<T> to_power() const {
    const int n = degree();
    std::vector<T> a(n + 1, T(0));
    for (int j = 0; j <= n; ++j) {
      T s(0);
      for (int i = 0; i <= j; ++i) {
        const T term = T(from_int<T>(binomial(j, i)) * c_[i]);
        if ((j - i) % 2) s -= term; else s += term;
      }
      a[j] = T(from_int<T>(binomial(n, j)) * s);
    }
    return a;
  }

  // [min, max] of the coefficients: by the convex-hull property it encloses the range on [0, 1].
  std::pair<T, T> range() const {
    T lo = c_[0], hi = c_[0];
    for (const T& c : c_) { lo = min_of(lo, c); hi = max_of(hi, c); }
    return {lo, hi};
  }

  friend Bernstein operator+(const Bernstein& p, const Bernstein& q) {
    if (p.degree() < q.degree()) return p.elevate(q.degree() - p.degree()) + q;
    if (q.degree() < p.degree()) return p + q.elevate(p.degree() - q.degree());
    std::vector<T> s(p.c_.size());
    for (std::size_t i = 0; i < s.size(); ++i) s[i] = T(p.c_[i] + q.c_[i]);
    return Bernstein(std::move(s));
  }
  friend Bernstein operator-(const Bernstein& p) {
    std::vector<T> s(p.c_.size());
    for (std::size_t i = 0; i < s.size(); ++i) s[i] = T(-p.c_[i]);
    return Bernstein(std::move(s));
  }
  friend Bernstein operator-(const Bernstein& p, const Bernstein& q) { return p + (-q); }
  friend Bernstein operator*(const T& k, const Bernstein& p) {
    std::vector<T> s(p.c_.size());
    for (std::size_t i = 0; i < s.size(); ++i) s[i] = T(k * p.c_[i]);
    return Bernstein(std::move(s));
  }
  // Product: (p q)_k = sum_{i+j=k} C(m,i) C(n,j) / C(m+n,k) p_i q_j.
  friend Bernstein operator*(const Bernstein& p, const Bernstein& q) {
    const int m = p.degree(), n = q.degree();
    std::vector<T> r(m + n + 1, T(0));
    for (int i = 0; i <= m; ++i)
      for (int j = 0; j <= n; ++j)
        r[i + j] += T(T(from_int<T>(binomial(m, i)) * from_int<T>(binomial(n, j))) * p.c_[i] * q.c_[j]);
    for (int k = 0; k <= m + n; ++k) r[k] = T(r[k] / from_int<T>(binomial(m + n, k)));
    return Bernstein(std::move(r));
  }

  template <class To>
  Bernstein<To> convert() const {
    std::vector<To> d;
    d.reserve(c_.size());
    for (const T& c : c_) d.push_back(convert_number<To>(c));
    return Bernstein<To>(std::move(d));
  }

 private:
  template <class To>
  static To convert_number(const T& x) {
    if constexpr (std::is_same_v<To, Interval>) return to_interval(x);
    else if constexpr (std::is_same_v<To, double>) return to_double(x);
    else return To(x);
  }
  std::vector<T> c_;
};

}  // namespace phplan
