// An independent high-precision oracle for phplan's PH-quintic measures and certificates.
//
// Everything here is derived from the defining formulas alone (see the comments in
// mp_oracle.cpp); nothing evaluates through phplan's Bernstein / PHQuintic code. The only
// things taken from phplan are its plain data types (Complex<double>, the zone structs) and the
// accessors PHQuintic<double>::start() / preimage() that return the defining binary64 numbers.
//
// Arithmetic is MPFR at kPrec = 192 bits (unit roundoff 2^-192 ~ 1.6e-58). Every binary64 input
// converts exactly (53 <= 192 bits), so the oracle works on the exact curve the doubles name.
//
// Error budget (why the oracle is far below the 1e-9 the certificates work to):
//  * Pointwise values (point, r', r'', sigma, kappa, distances) are short straight-line
//    computations (Horner of degree <= 5 plus a handful of products, one sqrt, one division):
//    relative error a few hundred ulps of 192 bits, i.e. <~ 1e-55 relative to the magnitudes
//    involved, far below anything a binary64 result can resolve.
//  * Arc length is the exact integral of the expanded power-basis polynomial sigma; only the
//    rounding of ~20 MPFR operations enters (<~ 1e-56 relative).
//  * Extrema (max |kappa|, min signed clearance, min separation) are located on a dense grid evaluated
//    in binary64 (location only), then every sampled local extremum within a Lipschitz-type
//    margin of the best sample is refined in MPFR by golden-section search down to a bracket of
//    1e-45 (relative to the domain). At a smooth interior extremum the value error is
//    f''/2 * (1e-45)^2, below the ~1e-56 rounding floor; at a V-shaped minimum (a curve
//    crossing a zone boundary) it is <= |f'| * 1e-45, i.e. < 1e-41 for |f'| < 1e4. Endpoint
//    extrema are evaluated exactly at t = 0, 1.
//  * Hence kValueTol = 1e-38 (absolute + relative) is a safe upper bound on the oracle's own
//    error in every quantity reported. It is far below the 1e-12 gaps of the near-tangent tests
//    and even below the gap between a value and its nearest binary64 (>= ~1e-17 relative unless
//    the value is that double to 21 digits), so the "nearest double" bounds are decided too.
//  * The residual risk is a missed extremum narrower than the grid spacing; grids are refined
//    around every sampled minimum of sigma (where kappa and offsets vary fastest), and a missed
//    extremum would show up as an enclosure whose *lower* end exceeds the oracle value, so it
//    cannot make a kernel bug disappear silently; it can only cause a spurious report, which is
//    then examined by hand.
#pragma once

#include <mpfr.h>

#include <array>
#include <complex>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "ph_quintic.h"
#include "zone.h"

namespace phplan::oracle {

inline constexpr mpfr_prec_t kPrec = 192;
// Upper bound on the oracle's own error in any reported value (absolute and relative; see above).
inline constexpr double kValueTol = 1e-38;

// Small RAII wrapper over one mpfr_t at kPrec bits, rounding to nearest.
class Mp {
 public:
  Mp() { mpfr_init2(v_, kPrec); mpfr_set_zero(v_, 1); }
  Mp(double d) { mpfr_init2(v_, kPrec); mpfr_set_d(v_, d, MPFR_RNDN); }  // exact
  Mp(int i) { mpfr_init2(v_, kPrec); mpfr_set_si(v_, i, MPFR_RNDN); }
  Mp(long i) { mpfr_init2(v_, kPrec); mpfr_set_si(v_, i, MPFR_RNDN); }
  explicit Mp(const mpq_class& q) { mpfr_init2(v_, kPrec); mpfr_set_q(v_, q.get_mpq_t(), MPFR_RNDN); }
  Mp(const Mp& o) { mpfr_init2(v_, kPrec); mpfr_set(v_, o.v_, MPFR_RNDN); }
  Mp(Mp&& o) noexcept { mpfr_init2(v_, kPrec); mpfr_swap(v_, o.v_); }
  Mp& operator=(const Mp& o) { if (this != &o) mpfr_set(v_, o.v_, MPFR_RNDN); return *this; }
  Mp& operator=(Mp&& o) noexcept { mpfr_swap(v_, o.v_); return *this; }
  ~Mp() { mpfr_clear(v_); }

  mpfr_ptr get() { return v_; }
  mpfr_srcptr get() const { return v_; }
  double to_double() const { return mpfr_get_d(v_, MPFR_RNDN); }
  std::string str(int digits = 40) const;
  bool is_nan() const { return mpfr_nan_p(v_) != 0; }
  bool is_inf() const { return mpfr_inf_p(v_) != 0; }

  Mp& operator+=(const Mp& b) { mpfr_add(v_, v_, b.v_, MPFR_RNDN); return *this; }
  Mp& operator-=(const Mp& b) { mpfr_sub(v_, v_, b.v_, MPFR_RNDN); return *this; }
  Mp& operator*=(const Mp& b) { mpfr_mul(v_, v_, b.v_, MPFR_RNDN); return *this; }
  Mp& operator/=(const Mp& b) { mpfr_div(v_, v_, b.v_, MPFR_RNDN); return *this; }
  friend Mp operator+(Mp a, const Mp& b) { a += b; return a; }
  friend Mp operator-(Mp a, const Mp& b) { a -= b; return a; }
  friend Mp operator*(Mp a, const Mp& b) { a *= b; return a; }
  friend Mp operator/(Mp a, const Mp& b) { a /= b; return a; }
  friend Mp operator-(Mp a) { mpfr_neg(a.v_, a.v_, MPFR_RNDN); return a; }
  friend bool operator<(const Mp& a, const Mp& b) { return mpfr_less_p(a.v_, b.v_) != 0; }
  friend bool operator>(const Mp& a, const Mp& b) { return mpfr_greater_p(a.v_, b.v_) != 0; }
  friend bool operator<=(const Mp& a, const Mp& b) { return mpfr_lessequal_p(a.v_, b.v_) != 0; }
  friend bool operator>=(const Mp& a, const Mp& b) { return mpfr_greaterequal_p(a.v_, b.v_) != 0; }
  friend bool operator==(const Mp& a, const Mp& b) { return mpfr_equal_p(a.v_, b.v_) != 0; }
  friend bool operator!=(const Mp& a, const Mp& b) { return !(a == b); }

 private:
  mpfr_t v_;
};

Mp sqrt(const Mp& a);
Mp abs(const Mp& a);
Mp hypot(const Mp& a, const Mp& b);
Mp atan2(const Mp& y, const Mp& x);
Mp pi();
inline const Mp& min(const Mp& a, const Mp& b) { return b < a ? b : a; }
inline const Mp& max(const Mp& a, const Mp& b) { return a < b ? b : a; }

struct MpC {
  Mp re, im;
  MpC() = default;
  MpC(Mp r, Mp i) : re(std::move(r)), im(std::move(i)) {}
  explicit MpC(const Complex<double>& z) : re(z.re), im(z.im) {}
  friend MpC operator+(const MpC& a, const MpC& b) { return {a.re + b.re, a.im + b.im}; }
  friend MpC operator-(const MpC& a, const MpC& b) { return {a.re - b.re, a.im - b.im}; }
  friend MpC operator-(const MpC& a) { return {-a.re, -a.im}; }
  friend MpC operator*(const MpC& a, const MpC& b) {
    return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
  }
  friend MpC operator*(const Mp& s, const MpC& a) { return {s * a.re, s * a.im}; }
  friend MpC operator/(const MpC& a, const Mp& s) { return {a.re / s, a.im / s}; }
  Complex<double> to_double() const { return {re.to_double(), im.to_double()}; }
};
inline Mp norm2(const MpC& a) { return a.re * a.re + a.im * a.im; }
inline Mp cabs(const MpC& a) { return hypot(a.re, a.im); }
inline MpC cconj(const MpC& a) { return {a.re, -a.im}; }
inline Mp cross(const MpC& a, const MpC& b) { return a.re * b.im - a.im * b.re; }
inline Mp dot(const MpC& a, const MpC& b) { return a.re * b.re + a.im * b.im; }
MpC csqrt(const MpC& z);  // principal branch (re >= 0; im >= 0 on the negative real axis)

// The result of an extremum search: the value and where it is attained (t, or s for
// separation), plus the index of the zone attaining it (clearance) or -1.
struct Extremum {
  Mp value;
  Mp where;
  int index = -1;
};

class OracleCurve {
 public:
  OracleCurve(const MpC& p0, const MpC& w0, const MpC& w1, const MpC& w2);
  OracleCurve(const Complex<double>& p0, const Complex<double>& w0, const Complex<double>& w1,
              const Complex<double>& w2);
  explicit OracleCurve(const PHQuintic<double>& c);  // reads only start() and preimage()

  const MpC& p0() const { return p0_; }
  const std::array<MpC, 3>& w() const { return w_; }

  // Pointwise, in MPFR.
  MpC preimage(const Mp& t) const;             // w(t)
  MpC preimage_derivative(const Mp& t) const;  // w'(t)
  MpC point(const Mp& t) const;                // r(t) from the integrated power basis
  MpC derivative(const Mp& t) const;           // r'(t) = w(t)^2 (expanded power basis)
  MpC second_derivative(const Mp& t) const;    // r''(t)
  Mp sigma(const Mp& t) const;                 // u^2 + v^2 (expanded power basis)
  Mp curvature(const Mp& t) const;             // (x'y'' - y'x'') / sigma^3
  Mp curvature_preimage_form(const Mp& t) const;  // 2 (u v' - u' v) / sigma^2, a cross-check
  MpC unit_normal(const Mp& t) const;          // (y', -x') / sigma
  MpC offset(const Mp& t, const Mp& d) const;  // r + d N
  std::array<MpC, 6> control_points() const;   // the p0..p5 recurrence from the definition

  // Arc length: exact integration of the power-basis sigma.
  const Mp& arc_length() const { return length_; }
  Mp arc_length(const Mp& t) const;
  // t(s) by safeguarded Newton/bisection in MPFR down to |dt| < 1e-50.
  Mp parameter_at_arc_length(const Mp& s, double hint = -1) const;

  // Quadratures (adaptive Gauss-Legendre, 24 nodes, MPFR): integral of kappa^2 ds, and the
  // total turning integral of kappa ds.
  Mp bending_energy() const;
  Mp total_turning() const;

  // Extremum searches (see the header comment for the error argument).
  Extremum max_abs_curvature() const;
  Extremum min_sigma() const;

  // Binary64 versions used only to place grid points and candidate brackets.
  std::complex<double> point_d(double t) const;
  std::complex<double> derivative_d(double t) const;
  std::complex<double> preimage_d(double t) const;
  std::complex<double> unit_normal_d(double t) const;
  double sigma_d(double t) const;
  double curvature_d(double t) const;
  double arc_length_d(double t) const;
  double parameter_at_arc_length_d(double s, double hint = -1) const;
  double length_d() const { return length_d_; }

  // Grid on [0, 1]: uniform plus dense local refinements around every sampled minimum of sigma.
  std::vector<double> refined_grid(int n = 4096, int local = 256) const;

  // "p0=(..) w0=(..) w1=(..) w2=(..)" with %.17g and hex floats when built from doubles.
  std::string describe() const;

 private:
  MpC p0_;
  std::array<MpC, 3> w_;
  std::array<MpC, 3> a_;   // w(t) = a0 + a1 t + a2 t^2
  std::array<MpC, 5> h_;   // r'(t) = sum h_k t^k
  std::array<MpC, 4> hh_;  // r''(t)
  std::array<MpC, 6> r_;   // r(t)
  std::array<Mp, 5> sig_;  // sigma(t)
  std::array<Mp, 6> s_;    // s(t)
  Mp length_;
  // Binary64 roundings of the power-basis coefficients (for the scans only).
  std::array<std::complex<double>, 3> ad_;
  std::array<std::complex<double>, 6> rd_;
  std::array<double, 5> sigd_;
  std::array<double, 6> sd_;
  double length_d_ = 0;
  bool from_doubles_ = false;
  std::array<Complex<double>, 4> dbl_{};
  void init();
};

// ---- zones -------------------------------------------------------------------------------
// Distance from a point to a zone's boundary, and the signed distance of the spec: the
// distance to the closed region outside, minus the distance to the boundary inside.
Mp distance_to_boundary(const MpC& p, const Zone& z);
Mp signed_distance(const MpC& p, const Zone& z);  // point-in-polygon decided in MPFR
double distance_to_boundary_d(std::complex<double> p, const Zone& z);
double signed_distance_d(std::complex<double> p, const Zone& z);

// Clearance: min over t of the signed distance from r(t) to the zone (negative: the path
// enters it, by that depth); the minimum over all zones with the index attaining it.
Extremum clearance(const OracleCurve& c, const Zone& z);
// The search behind it, for any signed distance along a curve on t in [0, 1] (fd in binary64
// to place the search, fm in MPFR).
Extremum minimize_signed_distance(const std::function<double(double)>& fd, const std::function<Mp(const Mp&)>& fm);
Extremum min_clearance(const OracleCurve& c, std::span<const Zone> zones);
// The least signed distance from r(t) to the zones at a single parameter.
Mp clearance_at(const OracleCurve& c, const Mp& t, std::span<const Zone> zones);

// Offsets r + side * d * N: min over t of the distance from the offset to the zone boundary
// (0 exactly when the offset meets the boundary).
Extremum offset_boundary_distance(const OracleCurve& c, const Zone& z, double d, int side);
Mp offset_boundary_distance_at(const OracleCurve& c, const Zone& z, double d, int side, const Mp& t);

// ---- separation --------------------------------------------------------------------------
// Two UAVs leaving together at constant speeds v_a, v_b: at time tau they are at arc lengths
// v_a tau and v_b tau; the minimum is over tau in [0, min(L_a / v_a, L_b / v_b)] (`where` is
// the time). At unit speeds tau is the common arc length s.
Mp separation_at(const OracleCurve& a, const OracleCurve& b, const Mp& tau, double va = 1, double vb = 1);
Extremum min_separation(const OracleCurve& a, const OracleCurve& b, double va = 1, double vb = 1);
// Paths flown as chains of curves, one after the other: at time s a chain is on the curve k
// with S_k <= s < S_k+1 (S_k the exact sum of the lengths before it), at local arc length
// s - S_k.
MpC chain_point_at(const std::vector<OracleCurve>& chain, const Mp& s);
Mp chain_length(const std::vector<OracleCurve>& chain);
Mp chain_separation_at(const std::vector<OracleCurve>& a, const std::vector<OracleCurve>& b, const Mp& s);
Extremum min_chain_separation(const std::vector<OracleCurve>& a, const std::vector<OracleCurve>& b);

// ---- generic 1-D minimiser ----------------------------------------------------------------
// Minimises f over the sorted grid's span: samples fd (binary64) on the grid, then refines in
// MPFR (fm) by golden section every sampled local minimum whose value is within
// 2 * max |f_{i+1} - f_i| of the best sample (at most max_candidates of them, best first).
Extremum minimize_on_grid(const std::vector<double>& grid, const std::function<double(double)>& fd,
                          const std::function<Mp(const Mp&)>& fm, int max_candidates = 24);

std::string describe_zone(const Zone& z);

// ---- Hermite interpolation ----------------------------------------------------------------
// The four PH quintics through (p0, p5) with r'(0) = d0, r'(1) = d5, in MPFR:
// w0 = sqrt(d0) (principal), w2 = s2 sqrt(d5), w1 = -(3/4)(w0 + w2) + sr (1/4) sqrt(120 (p5 - p0)
// - 15 (d0 + d5) + 10 w0 w2), with s2 = (k & 2) ? -1 : 1, sr = (k & 1) ? -1 : 1 (hermite.h).
std::vector<OracleCurve> hermite_branches(const Complex<double>& p0, const Complex<double>& p5,
                                          const Complex<double>& d0, const Complex<double>& d5);

}  // namespace phplan::oracle
