// Number-type support shared by the kernel: a small complex type that works for any field T
// (std::complex<T> is unspecified for non-floating T), and the few operations that differ
// between double, an interval type and an exact rational.
#pragma once

#include <CGAL/Interval_nt.h>
#include <CGAL/mpq_class.h>
#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <string>

namespace phplan {

using Interval = CGAL::Interval_nt<false>;
using Rational = mpq_class;

template <class T>
struct Complex {
  T re{0}, im{0};

  Complex() = default;
  Complex(T r, T i) : re(std::move(r)), im(std::move(i)) {}

  friend Complex operator+(const Complex& a, const Complex& b) { return {T(a.re + b.re), T(a.im + b.im)}; }
  friend Complex operator-(const Complex& a, const Complex& b) { return {T(a.re - b.re), T(a.im - b.im)}; }
  friend Complex operator-(const Complex& a) { return {T(-a.re), T(-a.im)}; }
  friend Complex operator*(const Complex& a, const Complex& b) {
    return {T(a.re * b.re - a.im * b.im), T(a.re * b.im + a.im * b.re)};
  }
  friend Complex operator*(const T& s, const Complex& a) { return {T(s * a.re), T(s * a.im)}; }
  friend Complex operator/(const Complex& a, const T& s) { return {T(a.re / s), T(a.im / s)}; }
  Complex& operator+=(const Complex& b) { re += b.re; im += b.im; return *this; }
  Complex& operator-=(const Complex& b) { re -= b.re; im -= b.im; return *this; }
  friend bool operator==(const Complex& a, const Complex& b) { return a.re == b.re && a.im == b.im; }
};

template <class T> Complex<T> conj(const Complex<T>& a) { return {a.re, T(-a.im)}; }
template <class T> T norm2(const Complex<T>& a) { return T(a.re * a.re + a.im * a.im); }
// Re(a·conj(b)) and Im(conj(a)·b): the dot and cross products of a and b as plane vectors.
template <class T> T dot(const Complex<T>& a, const Complex<T>& b) { return T(a.re * b.re + a.im * b.im); }
template <class T> T cross(const Complex<T>& a, const Complex<T>& b) { return T(a.re * b.im - a.im * b.re); }

// An exact integer in T (|v| < 2^53, so exact in double and in intervals too).
template <class T> T from_int(std::int64_t v) {
  if constexpr (std::is_same_v<T, Rational>) return Rational(static_cast<long>(v));
  else return T(static_cast<double>(v));
}

// Conversions. Every binary64 value is an exact dyadic rational; converting up never rounds.
inline double to_double(double x) { return x; }
inline double to_double(const Interval& x) { return CGAL::to_double(x); }
inline double to_double(const Rational& x) { return x.get_d(); }

// x rounded to the nearest binary64 (GMP's get_d truncates towards zero); ties go to the
// truncated value. Assumes |x| is in the binary64 range.
inline double round_to_nearest(const Rational& x) {
  const double toward_zero = x.get_d();
  const double away = std::nextafter(toward_zero, sgn(x) >= 0 ? HUGE_VAL : -HUGE_VAL);
  if (!std::isfinite(away)) return toward_zero;
  return abs(Rational(x - Rational(away))) < abs(Rational(x - Rational(toward_zero))) ? away : toward_zero;
}

template <class To> To exact_from_double(double x);
template <> inline double exact_from_double<double>(double x) { return x; }
template <> inline Interval exact_from_double<Interval>(double x) { return Interval(x); }
template <> inline Rational exact_from_double<Rational>(double x) { return Rational(x); }

// An interval certainly containing x (exact types give a point enclosure, rounded outward).
inline Interval to_interval(double x) { return Interval(x); }
inline Interval to_interval(const Interval& x) { return x; }
inline Interval to_interval(const Rational& x) { return Interval(CGAL::to_interval(x)); }

// Lower and upper ends of the value a number stands for.
inline double lower(double x) { return x; }
inline double upper(double x) { return x; }
inline double lower(const Interval& x) { return x.inf(); }
inline double upper(const Interval& x) { return x.sup(); }

// Pointwise min/max that is an enclosure for intervals (comparisons of intervals may be
// undecidable, so std::min cannot be used on them).
inline double min_of(double a, double b) { return std::min(a, b); }
inline double max_of(double a, double b) { return std::max(a, b); }
inline Interval min_of(const Interval& a, const Interval& b) {
  return Interval(std::min(a.inf(), b.inf()), std::min(a.sup(), b.sup()));
}
inline Interval max_of(const Interval& a, const Interval& b) {
  return Interval(std::max(a.inf(), b.inf()), std::max(a.sup(), b.sup()));
}
inline Rational min_of(const Rational& a, const Rational& b) { return a < b ? a : b; }
inline Rational max_of(const Rational& a, const Rational& b) { return a < b ? b : a; }

template <class To, class From>
Complex<To> convert(const Complex<From>& z) {
  return {To(z.re), To(z.im)};
}
template <> inline Complex<Rational> convert<Rational, double>(const Complex<double>& z) {
  return {Rational(z.re), Rational(z.im)};
}
template <> inline Complex<Interval> convert<Interval, Rational>(const Complex<Rational>& z) {
  return {to_interval(z.re), to_interval(z.im)};
}
template <> inline Complex<double> convert<double, Rational>(const Complex<Rational>& z) {
  return {z.re.get_d(), z.im.get_d()};
}

}  // namespace phplan
