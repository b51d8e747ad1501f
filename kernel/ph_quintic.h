// A planar Pythagorean-hodograph quintic, defined exactly by its start point p0 and the
// complex preimage w(t) = w0 (1-t)^2 + 2 w1 (1-t) t + w2 t^2, with r'(t) = w(t)^2.
// Everything else (hodograph, speed sigma = |w|^2, control points, length) is derived, so with
// T = Rational the PH identity x'^2 + y'^2 = sigma^2 and the arc length are exact.
#pragma once

#include "bernstein.h"

#include <array>

namespace phplan {

template <class T>
class PHQuintic {
 public:
  using C = Complex<T>;

  PHQuintic() = default;
  PHQuintic(C p0, C w0, C w1, C w2) : p0_(std::move(p0)), w_{std::move(w0), std::move(w1), std::move(w2)} {}

  const C& start() const { return p0_; }
  const std::array<C, 3>& preimage() const { return w_; }

  // w(t) and w'(t).
  C preimage_at(const T& t) const {
    const T s = T(1) - t;
    return T(s * s) * w_[0] + T(T(2) * s * t) * w_[1] + T(t * t) * w_[2];
  }
  C preimage_derivative_at(const T& t) const {
    return T(T(2) * (T(1) - t)) * (w_[1] - w_[0]) + T(T(2) * t) * (w_[2] - w_[1]);
  }

  // Bézier control points p0..p5 (report.md):
  // p1 = p0 + w0^2/5, p2 = p1 + w0 w1/5, p3 = p2 + (2 w1^2 + w0 w2)/15, p4 = p3 + w1 w2/5,
  // p5 = p4 + w2^2/5.
  std::array<C, 6> control_points() const {
    const T five(5), fifteen(15);
    std::array<C, 6> p;
    p[0] = p0_;
    p[1] = p[0] + (w_[0] * w_[0]) / five;
    p[2] = p[1] + (w_[0] * w_[1]) / five;
    p[3] = p[2] + (T(2) * (w_[1] * w_[1]) + w_[0] * w_[2]) / fifteen;
    p[4] = p[3] + (w_[1] * w_[2]) / five;
    p[5] = p[4] + (w_[2] * w_[2]) / five;
    return p;
  }
  C end() const { return control_points()[5]; }

  // Coordinates as degree-5 Bernstein polynomials.
  std::array<Bernstein<T>, 2> coordinates() const {
    const auto p = control_points();
    std::vector<T> x, y;
    for (const C& q : p) { x.push_back(q.re); y.push_back(q.im); }
    return {Bernstein<T>(std::move(x)), Bernstein<T>(std::move(y))};
  }

  // Hodograph r' = w^2 as degree-4 Bernstein polynomials (x', y').
  std::array<Bernstein<T>, 2> hodograph() const {
    const Bernstein<T> u = u_poly(), v = v_poly();
    return {u * u - v * v, T(2) * (u * v)};
  }

  // sigma = u^2 + v^2 in Bernstein form (degree 4): sigma0 = |w0|^2, sigma1 = Re(w0 conj w1),
  // sigma2 = (2|w1|^2 + Re(w0 conj w2))/3, sigma3 = Re(w1 conj w2), sigma4 = |w2|^2.
  Bernstein<T> sigma() const {
    return Bernstein<T>({norm2(w_[0]), dot(w_[0], w_[1]),
                         T((T(2) * norm2(w_[1]) + dot(w_[0], w_[2])) / T(3)), dot(w_[1], w_[2]),
                         norm2(w_[2])});
  }

  // 2 (u v' - u' v) = 2 Im(conj(w) w'), the numerator of the curvature (degree 3 in Bernstein
  // form; its leading power coefficient vanishes, so it is quadratic).
  Bernstein<T> curvature_numerator() const {
    const Bernstein<T> u = u_poly(), v = v_poly();
    return T(2) * (u * v.derivative() - u.derivative() * v);
  }

  // de Casteljau on the control points (the coordinates' own arithmetic, without their vectors).
  C point(const T& t) const {
    std::array<C, 6> b = control_points();
    const T s = T(1) - t;
    for (int r = 1; r <= 5; ++r)
      for (int i = 0; i + r <= 5; ++i) b[i] = s * b[i] + t * b[i + 1];
    return b[0];
  }
  C hodograph_at(const T& t) const {
    const C w = preimage_at(t);
    return w * w;
  }
  T speed(const T& t) const { return norm2(preimage_at(t)); }

  C unit_tangent(const T& t) const { return hodograph_at(t) / speed(t); }
  // Right-hand unit normal N = (y', -x') / sigma (the seed paper's eq. 7).
  C unit_normal(const T& t) const {
    const C h = hodograph_at(t);
    return C(h.im, T(-h.re)) / speed(t);
  }
  // kappa = 2 Im(conj(w) w') / |w|^4 (signed, positive turning left).
  T curvature(const T& t) const {
    const C w = preimage_at(t), dw = preimage_derivative_at(t);
    const T s = norm2(w);
    return T(T(2) * cross(w, dw) / (s * s));
  }

  // Arc length s(t) = integral of sigma: a degree-5 Bernstein polynomial; exact for exact T.
  Bernstein<T> arc_length_polynomial() const { return sigma().integral(); }
  T arc_length() const { return sigma().definite_integral(); }
  T arc_length(const T& t) const { return arc_length_polynomial()(t); }

  template <class To>
  PHQuintic<To> convert() const {
    return PHQuintic<To>(phplan::convert<To>(p0_), phplan::convert<To>(w_[0]),
                         phplan::convert<To>(w_[1]), phplan::convert<To>(w_[2]));
  }

 private:
  Bernstein<T> u_poly() const { return Bernstein<T>({w_[0].re, w_[1].re, w_[2].re}); }
  Bernstein<T> v_poly() const { return Bernstein<T>({w_[0].im, w_[1].im, w_[2].im}); }

  C p0_;
  std::array<C, 3> w_;
};

}  // namespace phplan
