// A spatial Pythagorean-hodograph quintic (../shared/spec/report.md, "Spatial paths"), defined
// exactly by its start point p0 and the quaternion preimage
// A(t) = A0 (1-t)^2 + 2 A1 (1-t) t + A2 t^2, with r'(t) = A(t) i A*(t). Everything else is
// derived, so with T = Rational the PH identity |r'| = sigma = |A|^2, the arc length and the
// curvature polynomial are exact. A planar preimage w = u + i v is the quaternion u + v k.
#pragma once

#include "bernstein.h"
#include "ph_quintic.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace phplan {

template <class T>
struct Vec3 {
  T x{0}, y{0}, z{0};

  Vec3() = default;
  Vec3(T a, T b, T c) : x(std::move(a)), y(std::move(b)), z(std::move(c)) {}

  friend Vec3 operator+(const Vec3& a, const Vec3& b) { return {T(a.x + b.x), T(a.y + b.y), T(a.z + b.z)}; }
  friend Vec3 operator-(const Vec3& a, const Vec3& b) { return {T(a.x - b.x), T(a.y - b.y), T(a.z - b.z)}; }
  friend Vec3 operator*(const T& s, const Vec3& a) { return {T(s * a.x), T(s * a.y), T(s * a.z)}; }
  friend Vec3 operator/(const Vec3& a, const T& s) { return {T(a.x / s), T(a.y / s), T(a.z / s)}; }
  friend bool operator==(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
};

template <class T> T dot(const Vec3<T>& a, const Vec3<T>& b) { return T(a.x * b.x + a.y * b.y + a.z * b.z); }
template <class T> T norm2(const Vec3<T>& a) { return dot(a, a); }
template <class T> Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {T(a.y * b.z - a.z * b.y), T(a.z * b.x - a.x * b.z), T(a.x * b.y - a.y * b.x)};
}

// q = a + x i + y j + z k (report.md's [a, ax, ay, az]).
template <class T>
struct Quaternion {
  T a{0}, x{0}, y{0}, z{0};

  Quaternion() = default;
  Quaternion(T a_, T x_, T y_, T z_) : a(std::move(a_)), x(std::move(x_)), y(std::move(y_)), z(std::move(z_)) {}

  friend Quaternion operator+(const Quaternion& p, const Quaternion& q) {
    return {T(p.a + q.a), T(p.x + q.x), T(p.y + q.y), T(p.z + q.z)};
  }
  friend Quaternion operator-(const Quaternion& p, const Quaternion& q) {
    return {T(p.a - q.a), T(p.x - q.x), T(p.y - q.y), T(p.z - q.z)};
  }
  friend Quaternion operator*(const T& s, const Quaternion& q) { return {T(s * q.a), T(s * q.x), T(s * q.y), T(s * q.z)}; }
  // Hamilton's product (i^2 = j^2 = k^2 = ijk = -1).
  friend Quaternion operator*(const Quaternion& p, const Quaternion& q) {
    return {T(p.a * q.a - p.x * q.x - p.y * q.y - p.z * q.z), T(p.a * q.x + p.x * q.a + p.y * q.z - p.z * q.y),
            T(p.a * q.y - p.x * q.z + p.y * q.a + p.z * q.x), T(p.a * q.z + p.x * q.y - p.y * q.x + p.z * q.a)};
  }
  friend bool operator==(const Quaternion& p, const Quaternion& q) {
    return p.a == q.a && p.x == q.x && p.y == q.y && p.z == q.z;
  }
  Vec3<T> vector_part() const { return {x, y, z}; }
};

template <class T> Quaternion<T> conj(const Quaternion<T>& q) { return {q.a, T(-q.x), T(-q.y), T(-q.z)}; }
template <class T> T norm2(const Quaternion<T>& q) { return T(q.a * q.a + q.x * q.x + q.y * q.y + q.z * q.z); }
// q i q*: the vector (a^2 + x^2 - y^2 - z^2, 2(a z + x y), 2(x z - a y)) of report.md.
template <class T> Vec3<T> rotate_i(const Quaternion<T>& q) {
  return {T(q.a * q.a + q.x * q.x - q.y * q.y - q.z * q.z), T(T(2) * (q.a * q.z + q.x * q.y)),
          T(T(2) * (q.x * q.z - q.a * q.y))};
}

template <class T>
class SpatialPHQuintic {
 public:
  using V = Vec3<T>;
  using Q = Quaternion<T>;

  SpatialPHQuintic() = default;
  SpatialPHQuintic(V p0, Q a0, Q a1, Q a2) : p0_(std::move(p0)), a_{std::move(a0), std::move(a1), std::move(a2)} {}

  // The planar curve as a spatial one at height z0: w = u + i v becomes u + v k.
  static SpatialPHQuintic from_planar(const PHQuintic<T>& c, const T& z0) {
    const auto& w = c.preimage();
    const auto lift = [](const Complex<T>& z) { return Q(z.re, T(0), T(0), z.im); };
    return SpatialPHQuintic(V(c.start().re, c.start().im, z0), lift(w[0]), lift(w[1]), lift(w[2]));
  }

  const V& start() const { return p0_; }
  const std::array<Q, 3>& preimage() const { return a_; }

  Q preimage_at(const T& t) const {
    const T s = T(1) - t;
    return T(s * s) * a_[0] + T(T(2) * s * t) * a_[1] + T(t * t) * a_[2];
  }
  Q preimage_derivative_at(const T& t) const {
    return T(T(2) * (T(1) - t)) * (a_[1] - a_[0]) + T(T(2) * t) * (a_[2] - a_[1]);
  }

  // The four components a, ax, ay, az of A(t) as degree-2 Bernstein polynomials.
  std::array<Bernstein<T>, 4> components() const {
    return {Bernstein<T>({a_[0].a, a_[1].a, a_[2].a}), Bernstein<T>({a_[0].x, a_[1].x, a_[2].x}),
            Bernstein<T>({a_[0].y, a_[1].y, a_[2].y}), Bernstein<T>({a_[0].z, a_[1].z, a_[2].z})};
  }

  // F(A(t), A(t)) for a symmetric bilinear form F, in Bernstein form: the coefficients of the
  // product of two quadratics, F(A0, A0), F(A0, A1), (F(A0, A2) + 2 F(A1, A1)) / 3, F(A1, A2),
  // F(A2, A2) (each component of r' is such a form, with F(P, Q) = the polarisation).
  template <class F>
  Bernstein<T> quadratic_form(const F& f) const {
    return Bernstein<T>({f(a_[0], a_[0]), f(a_[0], a_[1]), T((f(a_[0], a_[2]) + T(2) * f(a_[1], a_[1])) / T(3)),
                         f(a_[1], a_[2]), f(a_[2], a_[2])});
  }

  // r' = A i A* as degree-4 Bernstein polynomials (x', y', z').
  std::array<Bernstein<T>, 3> hodograph() const {
    return {quadratic_form([](const Q& p, const Q& q) { return T(p.a * q.a + p.x * q.x - p.y * q.y - p.z * q.z); }),
            quadratic_form([](const Q& p, const Q& q) { return T(p.a * q.z + p.z * q.a + p.x * q.y + p.y * q.x); }),
            quadratic_form([](const Q& p, const Q& q) { return T(p.x * q.z + p.z * q.x - p.a * q.y - p.y * q.a); })};
  }
  Bernstein<T> sigma() const {
    return quadratic_form([](const Q& p, const Q& q) { return T(p.a * q.a + p.x * q.x + p.y * q.y + p.z * q.z); });
  }

  // Bezier control points: p_{k+1} = p_k + h_k / 5 with h_k the hodograph's coefficients.
  std::array<V, 6> control_points() const {
    const auto c = coordinates();
    std::array<V, 6> p;
    for (int k = 0; k < 6; ++k) p[k] = V(c[0][k], c[1][k], c[2][k]);
    return p;
  }
  std::array<Bernstein<T>, 3> coordinates() const {
    const auto h = hodograph();
    return {h[0].integral(p0_.x), h[1].integral(p0_.y), h[2].integral(p0_.z)};
  }
  V end() const { return control_points()[5]; }

  // With A' = A q, r'' = A (q i + i q*) A*, so |r' x r''| = 2 sigma |(y, z) of A* A'| and
  // |r' x r''|^2 = sigma^2 rho with rho = 4 (By^2 + Bz^2), B = A* A'. The t^3 coefficient of
  // A* A' is the real 2|A0 - 2A1 + A2|^2, so the vector part of B is a quadratic; its Bernstein
  // coefficients are 2 vec(A0* A1), vec(A0* A2), 2 vec(A1* A2) (docs/math.md).
  std::array<Bernstein<T>, 2> curvature_components() const {
    const Q b0 = conj(a_[0]) * a_[1], b1 = conj(a_[0]) * a_[2], b2 = conj(a_[1]) * a_[2];
    return {Bernstein<T>({T(T(2) * b0.y), b1.y, T(T(2) * b2.y)}), Bernstein<T>({T(T(2) * b0.z), b1.z, T(T(2) * b2.z)})};
  }
  Bernstein<T> rho() const {
    const auto [by, bz] = curvature_components();
    return T(4) * (by * by + bz * bz);
  }

  V point(const T& t) const {
    const auto c = coordinates();
    return {c[0](t), c[1](t), c[2](t)};
  }
  V hodograph_at(const T& t) const { return rotate_i(preimage_at(t)); }
  V second_derivative_at(const T& t) const {
    const Q A = preimage_at(t), dA = preimage_derivative_at(t);
    const Q ii(T(0), T(1), T(0), T(0));
    return (dA * ii * conj(A) + A * ii * conj(dA)).vector_part();
  }
  T speed(const T& t) const { return norm2(preimage_at(t)); }
  V unit_tangent(const T& t) const { return hodograph_at(t) / speed(t); }

  // kappa^2 = rho / sigma^4 (exact for exact T).
  T curvature_squared(const T& t) const {
    const T s = speed(t);
    const auto [by, bz] = curvature_components();
    const T y = by(t), z = bz(t);
    return T(T(4) * (y * y + z * z) / (s * s * s * s));
  }
  // The curvature vector kappa N = (|r'|^2 r'' - (r'.r'') r') / |r'|^4: the joint condition of
  // G2 chains in 3D.
  V curvature_vector(const T& t) const {
    const V d1 = hodograph_at(t), d2 = second_derivative_at(t);
    const T s2 = norm2(d1);
    return (s2 * d2 - dot(d1, d2) * d1) / T(s2 * s2);
  }
  // sin gamma = z' / sigma, gamma the flight-path angle.
  T sin_climb(const T& t) const { return T(hodograph_at(t).z / speed(t)); }

  Bernstein<T> arc_length_polynomial() const { return sigma().integral(); }
  T arc_length() const { return sigma().definite_integral(); }
  T arc_length(const T& t) const { return arc_length_polynomial()(t); }

  template <class To>
  SpatialPHQuintic<To> convert() const {
    const auto num = [](const T& x) {
      if constexpr (std::is_same_v<To, Interval>) return to_interval(x);
      else if constexpr (std::is_same_v<To, double>) return to_double(x);
      else return To(x);
    };
    const auto q = [&](const Q& p) { return Quaternion<To>(num(p.a), num(p.x), num(p.y), num(p.z)); };
    return SpatialPHQuintic<To>(Vec3<To>(num(p0_.x), num(p0_.y), num(p0_.z)), q(a_[0]), q(a_[1]), q(a_[2]));
  }

 private:
  V p0_;
  std::array<Q, 3> a_;
};

// Binary64 conveniences: |kappa| and the flight-path angle in radians.
inline double curvature(const SpatialPHQuintic<double>& c, double t) { return std::sqrt(c.curvature_squared(t)); }
inline double climb_angle(const SpatialPHQuintic<double>& c, double t) {
  return std::asin(std::clamp(c.sin_climb(t), -1.0, 1.0));
}

}  // namespace phplan
