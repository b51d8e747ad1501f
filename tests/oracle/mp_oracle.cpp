// Implementation of the independent MPFR oracle. Derivations (all from the definitions):
//
//  w(t) = w0 (1-t)^2 + 2 w1 (1-t) t + w2 t^2 = a0 + a1 t + a2 t^2 with
//         a0 = w0, a1 = 2 (w1 - w0), a2 = w0 - 2 w1 + w2.
//  r'(t) = w(t)^2 = sum_k h_k t^k,  h_k = sum_{i+j=k} a_i a_j  (complex products).
//  r(t)  = p0 + sum_k h_k t^(k+1) / (k+1).
//  r''(t) = sum_k (k+1) h_(k+1) t^k.
//  sigma(t) = |w(t)|^2 = sum_{i,j} Re(a_i conj a_j) t^(i+j).
//  s(t) = sum_k sigma_k t^(k+1) / (k+1),  L = s(1).
//  kappa = (x'y'' - y'x'') / sigma^3 (primary), 2 Im(conj(w) w') / sigma^2 (cross-check).
//  kappa^2 ds = (x'y'' - y'x'')^2 / sigma^5 dt;  kappa ds = (x'y'' - y'x'') / sigma^2 dt.
#include "mp_oracle.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace phplan::oracle {

// ---- Mp helpers --------------------------------------------------------------------------
std::string Mp::str(int digits) const {
  char* s = nullptr;
  mpfr_asprintf(&s, "%.*Rg", digits, v_);
  std::string out(s);
  mpfr_free_str(s);
  return out;
}
Mp sqrt(const Mp& a) { Mp r; mpfr_sqrt(r.get(), a.get(), MPFR_RNDN); return r; }
Mp abs(const Mp& a) { Mp r; mpfr_abs(r.get(), a.get(), MPFR_RNDN); return r; }
Mp hypot(const Mp& a, const Mp& b) { Mp r; mpfr_hypot(r.get(), a.get(), b.get(), MPFR_RNDN); return r; }
Mp atan2(const Mp& y, const Mp& x) { Mp r; mpfr_atan2(r.get(), y.get(), x.get(), MPFR_RNDN); return r; }
Mp pi() { Mp r; mpfr_const_pi(r.get(), MPFR_RNDN); return r; }

MpC csqrt(const MpC& z) {
  // sqrt(z) = sqrt((|z| + x)/2) + i sign(y) sqrt((|z| - x)/2), principal branch.
  const Mp m = cabs(z);
  Mp re = sqrt((m + z.re) / Mp(2));
  Mp im = sqrt(max(Mp(0), (m - z.re) / Mp(2)));
  if (z.im < Mp(0)) im = -im;
  return {re, im};
}

namespace {

const Mp& mp_inf() {
  static const Mp v(std::numeric_limits<double>::infinity());
  return v;
}

template <std::size_t N>
MpC horner(const std::array<MpC, N>& c, const Mp& t) {
  MpC acc = c[N - 1];
  for (std::size_t k = N - 1; k-- > 0;) acc = MpC(acc.re * t + c[k].re, acc.im * t + c[k].im);
  return acc;
}
template <std::size_t N>
Mp horner(const std::array<Mp, N>& c, const Mp& t) {
  Mp acc = c[N - 1];
  for (std::size_t k = N - 1; k-- > 0;) { acc *= t; acc += c[k]; }
  return acc;
}
template <std::size_t N>
std::complex<double> horner_d(const std::array<std::complex<double>, N>& c, double t) {
  std::complex<double> acc = c[N - 1];
  for (std::size_t k = N - 1; k-- > 0;) acc = acc * t + c[k];
  return acc;
}
template <std::size_t N>
double horner_d(const std::array<double, N>& c, double t) {
  double acc = c[N - 1];
  for (std::size_t k = N - 1; k-- > 0;) acc = acc * t + c[k];
  return acc;
}

std::complex<double> to_cd(const MpC& z) { return {z.re.to_double(), z.im.to_double()}; }

void append_double(std::ostringstream& os, const char* name, const Complex<double>& z) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s=(%.17g, %.17g) [%a, %a] ", name, z.re, z.im, z.re, z.im);
  os << buf;
}

// Gauss-Legendre nodes and weights on [-1, 1], computed in MPFR by Newton on P_n.
constexpr int kGaussN = 24;
struct GaussRule {
  std::vector<Mp> x, w;
};
const GaussRule& gauss_rule() {
  static const GaussRule rule = [] {
    GaussRule g;
    const Mp one(1), eps(1e-55);
    // P_n(x) and P_n'(x) by the three-term recurrence.
    const auto legendre = [&](const Mp& x) {
      Mp p0(1), p1 = x;
      for (int k = 1; k < kGaussN; ++k) {
        Mp p2 = (Mp(2 * k + 1) * x * p1 - Mp(k) * p0) / Mp(k + 1);
        p0 = p1;
        p1 = p2;
      }
      return std::pair<Mp, Mp>(p1, Mp(kGaussN) * (x * p1 - p0) / (x * x - one));
    };
    for (int i = 0; i < kGaussN; ++i) {
      Mp x(std::cos(M_PI * (i + 0.75) / (kGaussN + 0.5)));
      for (int it = 0; it < 100; ++it) {
        const auto [p, dp] = legendre(x);
        const Mp dx = p / dp;
        x -= dx;
        if (abs(dx) < eps) break;
      }
      const Mp dp = legendre(x).second;  // at the converged node
      g.x.push_back(x);
      g.w.push_back(Mp(2) / ((one - x * x) * dp * dp));
    }
    return g;
  }();
  return rule;
}

Mp gauss(const std::function<Mp(const Mp&)>& f, const Mp& a, const Mp& b) {
  const GaussRule& g = gauss_rule();
  const Mp m = (a + b) / Mp(2), h = (b - a) / Mp(2);
  Mp sum;
  for (int i = 0; i < kGaussN; ++i) sum += g.w[i] * f(m + h * g.x[i]);
  return sum * h;
}

Mp adaptive(const std::function<Mp(const Mp&)>& f, const Mp& a, const Mp& b, const Mp& whole,
            const Mp& tol, int depth) {
  const Mp m = (a + b) / Mp(2);
  const Mp left = gauss(f, a, m), right = gauss(f, m, b);
  const Mp both = left + right;
  if (both.is_nan() || both.is_inf()) return both;
  // Converged to the requested tolerance, or to the rounding floor of the sums themselves
  // (1e-48 relative, far above 2^-192 noise), or out of depth.
  const Mp diff = abs(both - whole);
  if (depth >= 48 || diff <= tol || diff <= Mp(1e-48) * (abs(left) + abs(right))) return both;
  const Mp half = tol / Mp(2);
  return adaptive(f, a, m, left, half, depth + 1) + adaptive(f, m, b, right, half, depth + 1);
}

// Adaptive integral over [0, 1] to an absolute tolerance of 1e-40 relative to a first estimate.
Mp integrate01(const std::function<Mp(const Mp&)>& f) {
  Mp est;
  std::vector<Mp> pieces;
  const int panels = 16;
  for (int k = 0; k < panels; ++k) {
    pieces.push_back(gauss(f, Mp(k) / Mp(panels), Mp(k + 1) / Mp(panels)));
    est += abs(pieces.back());
  }
  const Mp tol = max(est * Mp(1e-40), Mp(1e-90)) / Mp(panels);
  Mp total;
  for (int k = 0; k < panels; ++k)
    total += adaptive(f, Mp(k) / Mp(panels), Mp(k + 1) / Mp(panels), pieces[k], tol, 0);
  return total;
}

// Golden-section minimisation of fm over [a, b]; updates best (value, where).
void golden(const std::function<Mp(const Mp&)>& fm, Mp a, Mp b, const Mp& stop, Extremum& best) {
  static const Mp invphi = (sqrt(Mp(5)) - Mp(1)) / Mp(2);
  auto consider = [&](const Mp& x, const Mp& v) {
    if (v < best.value) { best.value = v; best.where = x; }
  };
  Mp c = b - invphi * (b - a), d = a + invphi * (b - a);
  Mp fc = fm(c), fd = fm(d);
  consider(c, fc);
  consider(d, fd);
  for (int it = 0; it < 600 && (b - a) > stop; ++it) {
    if (fc < fd) {
      b = d; d = c; fd = fc;
      c = b - invphi * (b - a);
      fc = fm(c);
      consider(c, fc);
    } else {
      a = c; c = d; fc = fd;
      d = a + invphi * (b - a);
      fd = fm(d);
      consider(d, fd);
    }
  }
}

// Squared distance from p to segment [a, b]; the perpendicular case uses the cross product so
// that points close to the line lose no accuracy.
template <class S>
S seg_dist2(const S& px, const S& py, const S& ax, const S& ay, const S& bx, const S& by) {
  const S ex = bx - ax, ey = by - ay, qx = px - ax, qy = py - ay;
  const S len2 = ex * ex + ey * ey;
  const S proj = qx * ex + qy * ey;
  if (!(proj > S(0)) || !(len2 > S(0))) return qx * qx + qy * qy;
  if (proj >= len2) {
    const S rx = px - bx, ry = py - by;
    return rx * rx + ry * ry;
  }
  const S c = ex * qy - ey * qx;
  return c * c / len2;
}

template <class S>
bool point_in_polygon(const S& px, const S& py, const std::vector<Complex<double>>& v) {
  bool in = false;
  const std::size_t n = v.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const S ax(v[j].re), ay(v[j].im), bx(v[i].re), by(v[i].im);
    if ((ay > py) != (by > py)) {
      const S xcross = ax + (py - ay) * (bx - ax) / (by - ay);
      if (px < xcross) in = !in;
    }
  }
  return in;
}

}  // namespace

// ---- OracleCurve -------------------------------------------------------------------------
OracleCurve::OracleCurve(const MpC& p0, const MpC& w0, const MpC& w1, const MpC& w2)
    : p0_(p0), w_{w0, w1, w2} {
  init();
}
OracleCurve::OracleCurve(const Complex<double>& p0, const Complex<double>& w0,
                         const Complex<double>& w1, const Complex<double>& w2)
    : p0_(p0), w_{MpC(w0), MpC(w1), MpC(w2)} {
  from_doubles_ = true;
  dbl_ = {p0, w0, w1, w2};
  init();
}
OracleCurve::OracleCurve(const PHQuintic<double>& c)
    : OracleCurve(c.start(), c.preimage()[0], c.preimage()[1], c.preimage()[2]) {}

void OracleCurve::init() {
  const Mp two(2);
  a_[0] = w_[0];
  a_[1] = two * (w_[1] - w_[0]);
  a_[2] = w_[0] - two * w_[1] + w_[2];
  h_[0] = a_[0] * a_[0];
  h_[1] = two * (a_[0] * a_[1]);
  h_[2] = a_[1] * a_[1] + two * (a_[0] * a_[2]);
  h_[3] = two * (a_[1] * a_[2]);
  h_[4] = a_[2] * a_[2];
  for (int k = 0; k < 4; ++k) hh_[k] = Mp(k + 1) * h_[k + 1];
  r_[0] = p0_;
  for (int k = 0; k < 5; ++k) r_[k + 1] = h_[k] / Mp(k + 1);
  sig_[0] = norm2(a_[0]);
  sig_[1] = two * dot(a_[0], a_[1]);
  sig_[2] = norm2(a_[1]) + two * dot(a_[0], a_[2]);
  sig_[3] = two * dot(a_[1], a_[2]);
  sig_[4] = norm2(a_[2]);
  s_[0] = Mp(0);
  for (int k = 0; k < 5; ++k) s_[k + 1] = sig_[k] / Mp(k + 1);
  length_ = Mp(0);
  for (const Mp& c : s_) length_ += c;
  for (int k = 0; k < 3; ++k) ad_[k] = to_cd(a_[k]);
  for (int k = 0; k < 6; ++k) rd_[k] = to_cd(r_[k]);
  for (int k = 0; k < 5; ++k) sigd_[k] = sig_[k].to_double();
  for (int k = 0; k < 6; ++k) sd_[k] = s_[k].to_double();
  length_d_ = length_.to_double();
}

MpC OracleCurve::preimage(const Mp& t) const { return horner(a_, t); }
MpC OracleCurve::preimage_derivative(const Mp& t) const { return a_[1] + (Mp(2) * t) * a_[2]; }
MpC OracleCurve::point(const Mp& t) const { return horner(r_, t); }
MpC OracleCurve::derivative(const Mp& t) const { return horner(h_, t); }
MpC OracleCurve::second_derivative(const Mp& t) const { return horner(hh_, t); }
Mp OracleCurve::sigma(const Mp& t) const { return horner(sig_, t); }
Mp OracleCurve::curvature(const Mp& t) const {
  const Mp sg = sigma(t);
  if (sg == Mp(0)) return mp_inf();
  return cross(derivative(t), second_derivative(t)) / (sg * sg * sg);
}
Mp OracleCurve::curvature_preimage_form(const Mp& t) const {
  const MpC w = preimage(t);
  const Mp sg = norm2(w);
  if (sg == Mp(0)) return mp_inf();
  return Mp(2) * cross(w, preimage_derivative(t)) / (sg * sg);
}
MpC OracleCurve::unit_normal(const Mp& t) const {
  const MpC h = derivative(t);
  const Mp sg = sigma(t);
  return {h.im / sg, -h.re / sg};
}
MpC OracleCurve::offset(const Mp& t, const Mp& d) const { return point(t) + d * unit_normal(t); }

std::array<MpC, 6> OracleCurve::control_points() const {
  const Mp five(5), fifteen(15), two(2);
  std::array<MpC, 6> p;
  p[0] = p0_;
  p[1] = p[0] + (w_[0] * w_[0]) / five;
  p[2] = p[1] + (w_[0] * w_[1]) / five;
  p[3] = p[2] + (two * (w_[1] * w_[1]) + w_[0] * w_[2]) / fifteen;
  p[4] = p[3] + (w_[1] * w_[2]) / five;
  p[5] = p[4] + (w_[2] * w_[2]) / five;
  return p;
}

Mp OracleCurve::arc_length(const Mp& t) const { return horner(s_, t); }

Mp OracleCurve::parameter_at_arc_length(const Mp& s, double hint) const {
  if (s <= Mp(0)) return Mp(0);
  if (s >= length_) return Mp(1);
  Mp lo(0), hi(1);
  Mp t = (hint >= 0 && hint <= 1) ? Mp(hint) : s / length_;
  const Mp eps(1e-50);
  for (int it = 0; it < 600; ++it) {
    const Mp f = arc_length(t) - s;
    if (f == Mp(0)) return t;
    if (f > Mp(0)) hi = t; else lo = t;
    const Mp sg = sigma(t);
    Mp next = (sg > Mp(0)) ? t - f / sg : (lo + hi) / Mp(2);
    if (!(next > lo && next < hi)) next = (lo + hi) / Mp(2);
    const Mp step = abs(next - t);
    t = next;
    if (step < eps || (hi - lo) < eps) break;
  }
  return t;
}

Mp OracleCurve::bending_energy() const {
  return integrate01([this](const Mp& t) {
    const Mp c = cross(derivative(t), second_derivative(t));
    const Mp sg = sigma(t);
    const Mp s2 = sg * sg;
    return c * c / (s2 * s2 * sg);
  });
}
Mp OracleCurve::total_turning() const {
  return integrate01([this](const Mp& t) {
    const Mp sg = sigma(t);
    return cross(derivative(t), second_derivative(t)) / (sg * sg);
  });
}

std::complex<double> OracleCurve::point_d(double t) const { return horner_d(rd_, t); }
std::complex<double> OracleCurve::preimage_d(double t) const { return horner_d(ad_, t); }
std::complex<double> OracleCurve::derivative_d(double t) const {
  const auto w = preimage_d(t);
  return w * w;
}
double OracleCurve::sigma_d(double t) const { return std::norm(preimage_d(t)); }
std::complex<double> OracleCurve::unit_normal_d(double t) const {
  const auto h = derivative_d(t);
  const double sg = std::norm(preimage_d(t));
  return {h.imag() / sg, -h.real() / sg};
}
double OracleCurve::curvature_d(double t) const {
  const auto w = preimage_d(t);
  const auto dw = ad_[1] + (2 * t) * ad_[2];
  const double sg = std::norm(w);
  if (sg == 0) return std::numeric_limits<double>::infinity();
  return 2 * (w.real() * dw.imag() - w.imag() * dw.real()) / (sg * sg);
}
double OracleCurve::arc_length_d(double t) const { return horner_d(sd_, t); }
double OracleCurve::parameter_at_arc_length_d(double s, double hint) const {
  if (s <= 0) return 0;
  if (s >= length_d_) return 1;
  double lo = 0, hi = 1, t = (hint >= 0 && hint <= 1) ? hint : s / length_d_;
  for (int it = 0; it < 200; ++it) {
    const double f = arc_length_d(t) - s;
    if (f == 0) return t;
    if (f > 0) hi = t; else lo = t;
    const double sg = horner_d(sigd_, t);
    double next = sg > 0 ? t - f / sg : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const double step = std::abs(next - t);
    t = next;
    if (step < 1e-17 || hi - lo < 1e-17) break;
  }
  return t;
}

std::vector<double> OracleCurve::refined_grid(int n, int local) const {
  std::vector<double> g;
  std::vector<double> sg(n + 1);
  for (int i = 0; i <= n; ++i) {
    g.push_back(static_cast<double>(i) / n);
    sg[i] = sigma_d(g.back());
  }
  for (int i = 0; i <= n; ++i) {
    const bool lmin = (i == 0 || sg[i] <= sg[i - 1]) && (i == n || sg[i] <= sg[i + 1]);
    if (!lmin) continue;
    const double a = static_cast<double>(std::max(i - 1, 0)) / n;
    const double b = static_cast<double>(std::min(i + 1, n)) / n;
    for (int k = 1; k < local; ++k) g.push_back(a + (b - a) * k / local);
  }
  std::sort(g.begin(), g.end());
  g.erase(std::unique(g.begin(), g.end()), g.end());
  return g;
}

std::string OracleCurve::describe() const {
  std::ostringstream os;
  if (from_doubles_) {
    append_double(os, "p0", dbl_[0]);
    append_double(os, "w0", dbl_[1]);
    append_double(os, "w1", dbl_[2]);
    append_double(os, "w2", dbl_[3]);
  } else {
    os << "p0=(" << p0_.re.str(20) << "," << p0_.im.str(20) << ") ";
    for (int k = 0; k < 3; ++k) os << "w" << k << "=(" << w_[k].re.str(20) << "," << w_[k].im.str(20) << ") ";
  }
  return os.str();
}

// ---- generic minimiser -------------------------------------------------------------------
Extremum minimize_on_grid(const std::vector<double>& grid, const std::function<double(double)>& fd,
                          const std::function<Mp(const Mp&)>& fm, int max_candidates) {
  const std::size_t n = grid.size();
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = fd(grid[i]);
    if (std::isnan(v[i])) v[i] = -std::numeric_limits<double>::infinity();
  }
  double best = v[0], maxdiff = 0;
  for (std::size_t i = 0; i < n; ++i) {
    best = std::min(best, v[i]);
    if (i + 1 < n && std::isfinite(v[i]) && std::isfinite(v[i + 1]))
      maxdiff = std::max(maxdiff, std::abs(v[i + 1] - v[i]));
  }
  const double margin = 2 * maxdiff;
  std::vector<std::size_t> cand;
  for (std::size_t i = 0; i < n; ++i) {
    const bool lmin = (i == 0 || v[i] <= v[i - 1]) && (i + 1 == n || v[i] <= v[i + 1]);
    if (lmin && (v[i] <= best + margin)) cand.push_back(i);
  }
  std::stable_sort(cand.begin(), cand.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  if (cand.size() > static_cast<std::size_t>(max_candidates)) cand.resize(max_candidates);

  Extremum res;
  res.where = Mp(grid[0]);
  res.value = fm(res.where);
  auto consider = [&](const Mp& x) {
    const Mp val = fm(x);
    if (val < res.value) { res.value = val; res.where = x; }
  };
  consider(Mp(grid[n - 1]));
  const Mp stop = Mp(1e-45) * max(Mp(1), Mp(grid[n - 1] - grid[0]));
  for (std::size_t i : cand) {
    consider(Mp(grid[i]));
    const std::size_t lo = i == 0 ? 0 : i - 1, hi = std::min(i + 1, n - 1);
    if (lo == hi) continue;
    golden(fm, Mp(grid[lo]), Mp(grid[hi]), stop, res);
  }
  return res;
}

Extremum OracleCurve::max_abs_curvature() const {
  const std::vector<double> grid = refined_grid();
  Extremum e = minimize_on_grid(
      grid,
      [this](double t) { return -std::abs(curvature_d(t)); },
      [this](const Mp& t) { return -abs(curvature(t)); });
  e.value = -e.value;
  return e;
}

Extremum OracleCurve::min_sigma() const {
  const std::vector<double> grid = refined_grid();
  return minimize_on_grid(grid, [this](double t) { return sigma_d(t); },
                          [this](const Mp& t) { return sigma(t); });
}

// ---- zones -------------------------------------------------------------------------------
Mp distance_to_boundary(const MpC& p, const Zone& z) {
  if (const auto* d = std::get_if<DiscZone>(&z)) {
    const Mp r = hypot(p.re - Mp(d->center.re), p.im - Mp(d->center.im));
    return abs(r - Mp(d->radius));
  }
  const auto& v = std::get<PolygonZone>(z).vertices;
  Mp best = mp_inf();
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    const Mp d2 = seg_dist2<Mp>(p.re, p.im, Mp(v[j].re), Mp(v[j].im), Mp(v[i].re), Mp(v[i].im));
    if (d2 < best) best = d2;
  }
  return sqrt(best);
}
double distance_to_boundary_d(std::complex<double> p, const Zone& z) {
  if (const auto* d = std::get_if<DiscZone>(&z))
    return std::abs(std::hypot(p.real() - d->center.re, p.imag() - d->center.im) - d->radius);
  const auto& v = std::get<PolygonZone>(z).vertices;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
    best = std::min(best, seg_dist2<double>(p.real(), p.imag(), v[j].re, v[j].im, v[i].re, v[i].im));
  return std::sqrt(best);
}
// A disc's is |p - c| - R on both sides; a polygon's is the distance to the boundary with the
// sign of the crossing test. Rounding in that test only matters for points within ~1e-55 of
// the boundary, where the signed distance is ~0 either way.
Mp signed_distance(const MpC& p, const Zone& z) {
  if (const auto* d = std::get_if<DiscZone>(&z))
    return hypot(p.re - Mp(d->center.re), p.im - Mp(d->center.im)) - Mp(d->radius);
  const Mp b = distance_to_boundary(p, z);
  return point_in_polygon<Mp>(p.re, p.im, std::get<PolygonZone>(z).vertices) ? -b : b;
}
double signed_distance_d(std::complex<double> p, const Zone& z) {
  if (const auto* d = std::get_if<DiscZone>(&z))
    return std::hypot(p.real() - d->center.re, p.imag() - d->center.im) - d->radius;
  const double b = distance_to_boundary_d(p, z);
  return point_in_polygon<double>(p.real(), p.imag(), std::get<PolygonZone>(z).vertices) ? -b : b;
}

// The signed distance along the curve is continuous in t (0 where it crosses the boundary),
// so a grid search finds its minimum, inside or outside. A path that crosses a polygon near a
// vertex may have two minima within a golden-section bracket (one on each side of the vertex),
// so the search is repeated on the grid refined 256-fold around every sampled minimum that
// could be the least (finer, the binary64 samples would differ by their own rounding); both
// results are attained values, and the lower is kept.
Extremum minimize_signed_distance(const std::function<double(double)>& fd, const std::function<Mp(const Mp&)>& fm) {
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
Extremum clearance(const OracleCurve& c, const Zone& z) {
  return minimize_signed_distance([&](double t) { return signed_distance_d(c.point_d(t), z); },
                                  [&](const Mp& t) { return signed_distance(c.point(t), z); });
}
Extremum min_clearance(const OracleCurve& c, std::span<const Zone> zones) {
  Extremum best{mp_inf(), Mp(0), -1};
  for (std::size_t k = 0; k < zones.size(); ++k) {
    Extremum e = clearance(c, zones[k]);
    if (best.index < 0 || e.value < best.value) { best = e; best.index = static_cast<int>(k); }
  }
  return best;
}
Mp clearance_at(const OracleCurve& c, const Mp& t, std::span<const Zone> zones) {
  const MpC p = c.point(t);
  Mp best = mp_inf();
  for (const Zone& z : zones) best = min(best, signed_distance(p, z));
  return best;
}

Extremum offset_boundary_distance(const OracleCurve& c, const Zone& z, double d, int side) {
  const double sd = side * d;
  const Mp smp(sd);
  return minimize_on_grid(
      c.refined_grid(),
      [&](double t) { return distance_to_boundary_d(c.point_d(t) + sd * c.unit_normal_d(t), z); },
      [&](const Mp& t) { return distance_to_boundary(c.offset(t, smp), z); });
}
Mp offset_boundary_distance_at(const OracleCurve& c, const Zone& z, double d, int side, const Mp& t) {
  return distance_to_boundary(c.offset(t, Mp(side * d)), z);
}

// ---- separation --------------------------------------------------------------------------
Mp separation_at(const OracleCurve& a, const OracleCurve& b, const Mp& tau, double va, double vb) {
  const Mp sa = min(Mp(va) * tau, a.arc_length()), sb = min(Mp(vb) * tau, b.arc_length());
  const Mp ta = a.parameter_at_arc_length(sa, a.parameter_at_arc_length_d(sa.to_double()));
  const Mp tb = b.parameter_at_arc_length(sb, b.parameter_at_arc_length_d(sb.to_double()));
  return cabs(a.point(ta) - b.point(tb));
}
Extremum min_separation(const OracleCurve& a, const OracleCurve& b, double va, double vb) {
  const Mp horizon = min(a.arc_length() / Mp(va), b.arc_length() / Mp(vb));
  const double hd = horizon.to_double();
  std::vector<double> grid;
  const int n = 4096;
  for (int i = 0; i <= n; ++i) grid.push_back(hd * i / n);
  double ha = -1, hb = -1;
  return minimize_on_grid(
      grid,
      [&](double tau) {
        ha = a.parameter_at_arc_length_d(std::min(va * tau, a.length_d()), ha);
        hb = b.parameter_at_arc_length_d(std::min(vb * tau, b.length_d()), hb);
        return std::abs(a.point_d(ha) - b.point_d(hb));
      },
      [&](const Mp& tau) { return separation_at(a, b, min(max(tau, Mp(0)), horizon), va, vb); });
}

Mp chain_length(const std::vector<OracleCurve>& chain) {
  Mp sum(0);
  for (const OracleCurve& c : chain) sum += c.arc_length();
  return sum;
}
MpC chain_point_at(const std::vector<OracleCurve>& chain, const Mp& s) {
  Mp start(0);
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const Mp end = start + chain[k].arc_length();
    if (s < end || k + 1 == chain.size()) {
      const Mp local = min(max(s - start, Mp(0)), chain[k].arc_length());
      const double ld = local.to_double();
      return chain[k].point(chain[k].parameter_at_arc_length(local, chain[k].parameter_at_arc_length_d(ld)));
    }
    start = end;
  }
  return chain.back().point(Mp(1));
}
Mp chain_separation_at(const std::vector<OracleCurve>& a, const std::vector<OracleCurve>& b, const Mp& s) {
  return cabs(chain_point_at(a, s) - chain_point_at(b, s));
}
Extremum min_chain_separation(const std::vector<OracleCurve>& a, const std::vector<OracleCurve>& b) {
  const Mp lmin = min(chain_length(a), chain_length(b));
  const double ld = lmin.to_double();
  // Dense in s, with every joint of either chain on the grid (the distance may have a kink there).
  std::vector<double> grid;
  const int n = 4096;
  for (int i = 0; i <= n; ++i) grid.push_back(ld * i / n);
  for (const auto* chain : {&a, &b}) {
    Mp joint(0);
    for (const OracleCurve& c : *chain) {
      joint += c.arc_length();
      if (joint < lmin) grid.push_back(joint.to_double());
    }
  }
  std::sort(grid.begin(), grid.end());
  const auto at_d = [&](const std::vector<OracleCurve>& chain, double s) {
    double start = 0;
    for (std::size_t k = 0; k < chain.size(); ++k) {
      const double len = chain[k].length_d();
      if (s < start + len || k + 1 == chain.size())
        return chain[k].point_d(chain[k].parameter_at_arc_length_d(std::clamp(s - start, 0.0, len)));
      start += len;
    }
    return chain.back().point_d(1);
  };
  return minimize_on_grid(
      grid, [&](double s) { return std::abs(at_d(a, s) - at_d(b, s)); },
      [&](const Mp& s) { return chain_separation_at(a, b, min(max(s, Mp(0)), lmin)); });
}

std::string describe_zone(const Zone& z) {
  std::ostringstream os;
  char buf[200];
  if (const auto* d = std::get_if<DiscZone>(&z)) {
    std::snprintf(buf, sizeof buf, "Disc{c=(%.17g, %.17g) [%a, %a], r=%.17g [%a]}", d->center.re,
                  d->center.im, d->center.re, d->center.im, d->radius, d->radius);
    return buf;
  }
  os << "Polygon{";
  for (const auto& v : std::get<PolygonZone>(z).vertices) {
    std::snprintf(buf, sizeof buf, "(%.17g, %.17g) ", v.re, v.im);
    os << buf;
  }
  os << "}";
  return os.str();
}

std::vector<OracleCurve> hermite_branches(const Complex<double>& p0, const Complex<double>& p5,
                                          const Complex<double>& d0, const Complex<double>& d5) {
  const MpC P0(p0), P5(p5), D0(d0), D5(d5);
  const MpC w0 = csqrt(D0);
  std::vector<OracleCurve> out;
  for (int k = 0; k < 4; ++k) {
    MpC w2 = csqrt(D5);
    if (k & 2) w2 = -w2;
    MpC root = csqrt(Mp(120) * (P5 - P0) - Mp(15) * (D0 + D5) + Mp(10) * (w0 * w2));
    if (k & 1) root = -root;
    const MpC w1 = Mp(-0.75) * (w0 + w2) + Mp(0.25) * root;
    out.emplace_back(P0, w0, w1, w2);
  }
  return out;
}

}  // namespace phplan::oracle
