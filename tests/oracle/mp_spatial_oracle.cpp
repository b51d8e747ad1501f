#include "mp_spatial_oracle.h"

#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace phplan::oracle {
namespace {

Mp mp_asin(const Mp& v) {
  Mp r;
  mpfr_asin(r.get(), v.get(), MPFR_RNDN);
  return r;
}

MpQ combine(const MpQ& p, const MpQ& q, const MpQ& r, const Mp& cp, const Mp& cq, const Mp& cr) {
  return {cp * p.a + cq * q.a + cr * r.a, cp * p.x + cq * q.x + cr * r.x, cp * p.y + cq * q.y + cr * r.y,
          cp * p.z + cq * q.z + cr * r.z};
}

// Power-basis coefficients (degree 0..4) of the product of two quadratics given in power form.
std::array<Mp, 5> times(const std::array<Mp, 3>& p, const std::array<Mp, 3>& q) {
  std::array<Mp, 5> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i + j] += p[i] * q[j];
  return r;
}

}  // namespace

OracleSpatialCurve::OracleSpatialCurve(const SpatialPHQuintic<double>& c) {
  for (int i = 0; i < 3; ++i) {
    const auto& q = c.preimage()[i];
    A_[i] = {q.a, q.x, q.y, q.z};
  }
  p0_ = {c.start().x, c.start().y, c.start().z};
}

MpQ OracleSpatialCurve::preimage(const Mp& t) const {
  const Mp s = Mp(1) - t;
  const auto q = [&](int i) { return MpQ{Mp(A_[i][0]), Mp(A_[i][1]), Mp(A_[i][2]), Mp(A_[i][3])}; };
  return combine(q(0), q(1), q(2), s * s, Mp(2) * s * t, t * t);
}

MpQ OracleSpatialCurve::preimage_derivative(const Mp& t) const {
  // d/dt of (1-t)^2, 2(1-t)t, t^2.
  const auto q = [&](int i) { return MpQ{Mp(A_[i][0]), Mp(A_[i][1]), Mp(A_[i][2]), Mp(A_[i][3])}; };
  return combine(q(0), q(1), q(2), Mp(-2) * (Mp(1) - t), Mp(2) - Mp(4) * t, Mp(2) * t);
}

MpV OracleSpatialCurve::derivative(const Mp& t) const {
  const MpQ A = preimage(t);
  return {A.a * A.a + A.x * A.x - A.y * A.y - A.z * A.z, Mp(2) * (A.a * A.z + A.x * A.y),
          Mp(2) * (A.x * A.z - A.a * A.y)};
}

MpV OracleSpatialCurve::second_derivative(const Mp& t) const {
  const MpQ A = preimage(t), D = preimage_derivative(t);
  return {Mp(2) * (A.a * D.a + A.x * D.x - A.y * D.y - A.z * D.z),
          Mp(2) * (D.a * A.z + A.a * D.z + D.x * A.y + A.x * D.y),
          Mp(2) * (D.x * A.z + A.x * D.z - D.a * A.y - A.a * D.y)};
}

Mp OracleSpatialCurve::speed(const Mp& t) const {
  const MpV d = derivative(t);
  return sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

Mp OracleSpatialCurve::curvature(const Mp& t) const {
  const MpV d = derivative(t), e = second_derivative(t);
  const Mp cx = d.y * e.z - d.z * e.y, cy = d.z * e.x - d.x * e.z, cz = d.x * e.y - d.y * e.x;
  const Mp v = speed(t);
  return sqrt(cx * cx + cy * cy + cz * cz) / (v * v * v);
}

Mp OracleSpatialCurve::climb_degrees(const Mp& t) const {
  return mp_asin(derivative(t).z / speed(t)) * Mp(180) / pi();
}

Mp OracleSpatialCurve::arc_length() const {
  // A(t) in the power basis: A0 + 2 (A1 - A0) t + (A0 - 2 A1 + A2) t^2, per component.
  Mp length;
  for (int k = 0; k < 4; ++k) {
    const std::array<Mp, 3> p{Mp(A_[0][k]), Mp(2) * (Mp(A_[1][k]) - Mp(A_[0][k])),
                              Mp(A_[0][k]) - Mp(2) * Mp(A_[1][k]) + Mp(A_[2][k])};
    const auto sq = times(p, p);
    for (int j = 0; j < 5; ++j) length += sq[j] / Mp(j + 1);
  }
  return length;
}

MpV OracleSpatialCurve::end_point() const {
  std::array<std::array<Mp, 3>, 4> p;
  for (int k = 0; k < 4; ++k)
    p[k] = {Mp(A_[0][k]), Mp(2) * (Mp(A_[1][k]) - Mp(A_[0][k])), Mp(A_[0][k]) - Mp(2) * Mp(A_[1][k]) + Mp(A_[2][k])};
  const auto integral = [](const std::array<Mp, 5>& c) {
    Mp s;
    for (int j = 0; j < 5; ++j) s += c[j] / Mp(j + 1);
    return s;
  };
  const auto aa = times(p[0], p[0]), xx = times(p[1], p[1]), yy = times(p[2], p[2]), zz = times(p[3], p[3]);
  const auto az = times(p[0], p[3]), xy = times(p[1], p[2]), xz = times(p[1], p[3]), ay = times(p[0], p[2]);
  return {Mp(p0_[0]) + integral(aa) + integral(xx) - integral(yy) - integral(zz),
          Mp(p0_[1]) + Mp(2) * (integral(az) + integral(xy)), Mp(p0_[2]) + Mp(2) * (integral(xz) - integral(ay))};
}

// Binary64 versions of the same formulas (grid scans only: they place the MPFR refinement).
namespace {
struct Hodograph {
  double d[3], e[3];
};
Hodograph hodograph_d(const std::array<std::array<double, 4>, 3>& A, double t) {
  const double s = 1 - t;
  double a[4], b[4];
  for (int k = 0; k < 4; ++k) {
    a[k] = s * s * A[0][k] + 2 * s * t * A[1][k] + t * t * A[2][k];
    b[k] = -2 * s * A[0][k] + (2 - 4 * t) * A[1][k] + 2 * t * A[2][k];
  }
  return {{a[0] * a[0] + a[1] * a[1] - a[2] * a[2] - a[3] * a[3], 2 * (a[0] * a[3] + a[1] * a[2]),
           2 * (a[1] * a[3] - a[0] * a[2])},
          {2 * (a[0] * b[0] + a[1] * b[1] - a[2] * b[2] - a[3] * b[3]), 2 * (b[0] * a[3] + a[0] * b[3] + b[1] * a[2] + a[1] * b[2]),
           2 * (b[1] * a[3] + a[1] * b[3] - b[0] * a[2] - a[0] * b[2])}};
}
}  // namespace

double OracleSpatialCurve::curvature_d(double t) const {
  const Hodograph h = hodograph_d(A_, t);
  const double cx = h.d[1] * h.e[2] - h.d[2] * h.e[1], cy = h.d[2] * h.e[0] - h.d[0] * h.e[2],
               cz = h.d[0] * h.e[1] - h.d[1] * h.e[0];
  const double v = std::sqrt(h.d[0] * h.d[0] + h.d[1] * h.d[1] + h.d[2] * h.d[2]);
  return std::sqrt(cx * cx + cy * cy + cz * cz) / (v * v * v);
}
double OracleSpatialCurve::climb_d(double t) const {
  const Hodograph h = hodograph_d(A_, t);
  const double v = std::sqrt(h.d[0] * h.d[0] + h.d[1] * h.d[1] + h.d[2] * h.d[2]);
  return std::asin(std::clamp(h.d[2] / v, -1.0, 1.0)) * 180 / M_PI;
}

std::vector<double> OracleSpatialCurve::grid(int n, int local) const {
  std::vector<double> g, sp(n + 1);
  for (int i = 0; i <= n; ++i) {
    g.push_back(static_cast<double>(i) / n);
    const double t = g.back(), s = 1 - t;
    double q[4];
    for (int k = 0; k < 4; ++k) q[k] = s * s * A_[0][k] + 2 * s * t * A_[1][k] + t * t * A_[2][k];
    sp[i] = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  }
  for (int i = 0; i <= n; ++i) {
    const bool lmin = (i == 0 || sp[i] <= sp[i - 1]) && (i == n || sp[i] <= sp[i + 1]);
    if (!lmin) continue;
    const double a = static_cast<double>(std::max(i - 1, 0)) / n, b = static_cast<double>(std::min(i + 1, n)) / n;
    for (int k = 1; k < local; ++k) g.push_back(a + (b - a) * k / local);
  }
  std::sort(g.begin(), g.end());
  g.erase(std::unique(g.begin(), g.end()), g.end());
  return g;
}

Extremum OracleSpatialCurve::max_curvature() const {
  Extremum e = minimize_on_grid(grid(), [this](double t) { return -curvature_d(t); },
                                [this](const Mp& t) { return -curvature(t); });
  e.value = -e.value;
  return e;
}
Extremum OracleSpatialCurve::max_climb() const {
  Extremum e = minimize_on_grid(grid(), [this](double t) { return -climb_d(t); },
                                [this](const Mp& t) { return -climb_degrees(t); });
  e.value = -e.value;
  return e;
}
Extremum OracleSpatialCurve::min_climb() const {
  return minimize_on_grid(grid(), [this](double t) { return climb_d(t); },
                          [this](const Mp& t) { return climb_degrees(t); });
}

std::string OracleSpatialCurve::describe() const {
  std::ostringstream os;
  char b[64];
  const auto put = [&](double v) {
    std::snprintf(b, sizeof b, "%.17g [%a]", v, v);
    os << b;
  };
  os << "p0=(";
  for (int k = 0; k < 3; ++k) { put(p0_[k]); os << (k < 2 ? ", " : ")"); }
  for (int i = 0; i < 3; ++i) {
    os << " A" << i << "=[";
    for (int k = 0; k < 4; ++k) { put(A_[i][k]); os << (k < 3 ? ", " : "]"); }
  }
  return os.str();
}

}  // namespace phplan::oracle
