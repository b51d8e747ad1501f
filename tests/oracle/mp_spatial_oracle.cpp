#include "mp_spatial_oracle.h"

#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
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
  // A(t) per component in the power basis; r' and sigma from products of those quadratics,
  // integrated term by term.
  std::array<std::array<Mp, 3>, 4> p;
  for (int k = 0; k < 4; ++k)
    p[k] = {Mp(A_[0][k]), Mp(2) * (Mp(A_[1][k]) - Mp(A_[0][k])), Mp(A_[0][k]) - Mp(2) * Mp(A_[1][k]) + Mp(A_[2][k])};
  const auto aa = times(p[0], p[0]), xx = times(p[1], p[1]), yy = times(p[2], p[2]), zz = times(p[3], p[3]);
  const auto az = times(p[0], p[3]), xy = times(p[1], p[2]), xz = times(p[1], p[3]), ay = times(p[0], p[2]);
  for (int c3 = 0; c3 < 3; ++c3) r_[c3][0] = Mp(p0_[c3]);
  s_[0] = Mp(0);
  for (int j = 0; j < 5; ++j) {
    r_[0][j + 1] = (aa[j] + xx[j] - yy[j] - zz[j]) / Mp(j + 1);
    r_[1][j + 1] = Mp(2) * (az[j] + xy[j]) / Mp(j + 1);
    r_[2][j + 1] = Mp(2) * (xz[j] - ay[j]) / Mp(j + 1);
    s_[j + 1] = (aa[j] + xx[j] + yy[j] + zz[j]) / Mp(j + 1);
  }
  for (int j = 0; j < 6; ++j) {
    for (int c3 = 0; c3 < 3; ++c3) rd_[c3][j] = r_[c3][j].to_double();
    sd_[j] = s_[j].to_double();
  }
  length_d_ = arc_length().to_double();
}

namespace {
template <class T, class C>
T horner(const C& c, const T& t) {
  T v = c[5];
  for (int j = 4; j >= 0; --j) v = v * t + c[j];
  return v;
}
}  // namespace

MpV OracleSpatialCurve::point(const Mp& t) const { return {horner(r_[0], t), horner(r_[1], t), horner(r_[2], t)}; }
std::array<double, 3> OracleSpatialCurve::point_d(double t) const {
  return {horner(rd_[0], t), horner(rd_[1], t), horner(rd_[2], t)};
}
Mp OracleSpatialCurve::arc_length(const Mp& t) const { return horner(s_, t); }
double OracleSpatialCurve::arc_length_d(double t) const { return horner(sd_, t); }

Mp OracleSpatialCurve::parameter_at_arc_length(const Mp& s) const {
  Mp lo(0), hi(1), t(parameter_at_arc_length_d(s.to_double()));
  for (int it = 0; it < 400; ++it) {
    const Mp f = arc_length(t) - s;
    if (f < Mp(0)) lo = t; else hi = t;
    const MpQ A = preimage(t);
    const Mp slope = A.a * A.a + A.x * A.x + A.y * A.y + A.z * A.z;
    Mp next = slope > Mp(0) ? t - f / slope : (lo + hi) / Mp(2);
    if (!(next > lo && next < hi)) next = (lo + hi) / Mp(2);
    if (abs(next - t) < Mp(1e-50) || hi - lo < Mp(1e-50)) return next;
    t = next;
  }
  return t;
}
double OracleSpatialCurve::parameter_at_arc_length_d(double s) const {
  double lo = 0, hi = 1;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (arc_length_d(mid) < s) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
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

// ---- clearance to prisms --------------------------------------------------------------------

namespace {
// dist(z, [floor, ceiling]) and the depth min(z - floor, ceiling - z) (either end may be
// infinite: a missing floor or ceiling).
template <class T>
T interval_distance(const T& z, double floor, double ceiling) {
  if (std::isfinite(floor) && z < T(floor)) return T(floor) - z;
  if (std::isfinite(ceiling) && z > T(ceiling)) return z - T(ceiling);
  return T(0);
}
template <class T>
T interval_depth(const T& z, double floor, double ceiling, const T& cap) {
  T depth = cap;
  if (std::isfinite(floor) && z - T(floor) < depth) depth = z - T(floor);
  if (std::isfinite(ceiling) && T(ceiling) - z < depth) depth = T(ceiling) - z;
  return depth;
}
}  // namespace

Mp prism_signed_distance(const MpV& q, const Prism& zone) {
  const Mp planar = signed_distance(MpC(q.x, q.y), zone.footprint);  // dist outside, -depth inside
  const Mp vertical = interval_distance(q.z, zone.altitude.floor, zone.altitude.ceiling);
  const bool inside = planar <= Mp(0) && vertical == Mp(0);
  if (!inside) return hypot(max(planar, Mp(0)), vertical);
  return -interval_depth(q.z, zone.altitude.floor, zone.altitude.ceiling, -planar);
}
double prism_signed_distance_d(const std::array<double, 3>& q, const Prism& zone) {
  const double planar = signed_distance_d({q[0], q[1]}, zone.footprint);
  const double vertical = interval_distance(q[2], zone.altitude.floor, zone.altitude.ceiling);
  if (!(planar <= 0 && vertical == 0)) return std::hypot(std::max(planar, 0.0), vertical);
  return -interval_depth(q[2], zone.altitude.floor, zone.altitude.ceiling, -planar);
}

// As the planar clearance (mp_oracle.cpp): a uniform grid, then the grid refined 256-fold
// around every sampled minimum that could be the least, each searched by golden section.
Extremum spatial_clearance(const OracleSpatialCurve& c, const Prism& zone) {
  const auto fd = [&](double t) { return prism_signed_distance_d(c.point_d(t), zone); };
  const auto fm = [&](const Mp& t) { return prism_signed_distance(c.point(t), zone); };
  std::vector<double> grid;
  const int n = 4096;
  for (int i = 0; i <= n; ++i) grid.push_back(static_cast<double>(i) / n);
  const Extremum coarse = minimize_on_grid(grid, fd, fm);
  std::vector<double> v(grid.size());
  double best = std::numeric_limits<double>::infinity(), maxdiff = 0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    v[i] = fd(grid[i]);
    best = std::min(best, v[i]);
    if (i > 0) maxdiff = std::max(maxdiff, std::abs(v[i] - v[i - 1]));
  }
  std::vector<double> refined = grid;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const bool lmin = (i == 0 || v[i] <= v[i - 1]) && (i + 1 == grid.size() || v[i] <= v[i + 1]);
    if (!lmin || v[i] > best + 2 * maxdiff) continue;
    const double a = grid[i == 0 ? 0 : i - 1], b = grid[std::min(i + 1, grid.size() - 1)];
    for (int k = 1; k < 256; ++k) refined.push_back(a + (b - a) * k / 256);
  }
  std::sort(refined.begin(), refined.end());
  refined.erase(std::unique(refined.begin(), refined.end()), refined.end());
  const Extremum fine = minimize_on_grid(refined, fd, fm);
  return fine.value < coarse.value ? fine : coarse;
}
Extremum min_spatial_clearance(const OracleSpatialCurve& c, std::span<const Prism> zones) {
  Extremum best{Mp(0), Mp(0), -1};
  for (std::size_t k = 0; k < zones.size(); ++k) {
    Extremum e = spatial_clearance(c, zones[k]);
    if (best.index < 0 || e.value < best.value) { best = e; best.index = static_cast<int>(k); }
  }
  return best;
}
Mp spatial_clearance_at(const OracleSpatialCurve& c, const Mp& t, std::span<const Prism> zones) {
  const MpV p = c.point(t);
  Mp best = prism_signed_distance(p, zones[0]);
  for (const Prism& z : zones) best = min(best, prism_signed_distance(p, z));
  return best;
}

// ---- separation -------------------------------------------------------------------------------

Mp spatial_separation_at(const OracleSpatialCurve& a, const OracleSpatialCurve& b, const Mp& tau, double va, double vb) {
  const MpV p = a.point(a.parameter_at_arc_length(min(Mp(va) * tau, a.arc_length())));
  const MpV q = b.point(b.parameter_at_arc_length(min(Mp(vb) * tau, b.arc_length())));
  const Mp dx = p.x - q.x, dy = p.y - q.y, dz = p.z - q.z;
  return sqrt(dx * dx + dy * dy + dz * dz);
}
Extremum min_spatial_separation(const OracleSpatialCurve& a, const OracleSpatialCurve& b, double va, double vb) {
  const Mp horizon = min(a.arc_length() / Mp(va), b.arc_length() / Mp(vb));
  const double hd = horizon.to_double();
  std::vector<double> grid;
  const int n = 4096;
  for (int i = 0; i <= n; ++i) grid.push_back(hd * i / n);
  return minimize_on_grid(
      grid,
      [&](double tau) {
        const auto p = a.point_d(a.parameter_at_arc_length_d(std::min(va * tau, a.length_d())));
        const auto q = b.point_d(b.parameter_at_arc_length_d(std::min(vb * tau, b.length_d())));
        return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
      },
      [&](const Mp& tau) { return spatial_separation_at(a, b, min(max(tau, Mp(0)), horizon), va, vb); });
}

}  // namespace phplan::oracle
