// Spatial clearance certificate: the planar certificate's branch and bound (clearance_search.h)
// on pieces of the spatial curve. sd(h, v) is nondecreasing in the planar signed distance h of
// the horizontal projection and in the signed vertical distance v, so bounds of h (the planar
// zone bounds on the projection's control hull, zone_distance.h) and of v (the hull's z range)
// bound sd. Where they straddle the margin d, a piece is decided exactly: sd >= d holds where
// v >= d (z - ceiling - d >= 0 or floor - d - z >= 0, degree-5 polynomials) or where h >= d (the
// planar exact decision on the projection); failing both, the piece is halved.
#include "spatial_clearance.h"

#include "clearance_search.h"
#include "nonnegativity.h"
#include "ph_chain.h"
#include "zone_distance.h"

#include <CGAL/FPU.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

namespace phplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The narrowest enclosure asked for, in ulps of the coordinates' magnitude.
constexpr double kUlpsOfMagnitude = 64;
// Halvings of a piece the exact decision may need before it reports `undecided`.
constexpr int kExactDepth = 12;

// A piece of the curve: its horizontal projection's control hull and its z control values.
struct SpatialPiece {
  double a = 0, b = 1;
  CurvePiece xy;
  std::array<Interval, 6> z;

  std::pair<SpatialPiece, SpatialPiece> split() const {
    const auto [lx, rx] = xy.split();
    const auto [lz, rz] = CurvePiece::halves(z);
    return {SpatialPiece{lx.a, lx.b, lx, lz}, SpatialPiece{rx.a, rx.b, rx, rz}};
  }
  std::pair<double, double> z_range() const {
    double lo = kInf, hi = -kInf;
    for (const Interval& v : z) { lo = std::min(lo, v.inf()); hi = std::max(hi, v.sup()); }
    return {lo, hi};
  }
};

// sd from h and v (both may be infinite), monotone in each: lower = true rounds down.
double combine(double h, double v, bool lower) {
  if (!(h > 0 && v > 0)) return std::max(h, v);
  if (h == kInf || v == kInf) return kInf;
  const Interval s = CGAL::sqrt(Interval(h) * Interval(h) + Interval(v) * Interval(v));
  return lower ? std::max({h, v, s.inf()}) : s.sup();
}

// The signed vertical distance v = max(floor - z, z - ceiling) over z in [lo, hi], bounded.
double vertical_lower(const AltitudeRange& r, double lo, double hi) {
  double v = -kInf;
  if (r.floor != -kInf) v = std::max(v, (Interval(r.floor) - Interval(hi)).inf());
  if (r.ceiling != kInf) v = std::max(v, (Interval(lo) - Interval(r.ceiling)).inf());
  return v;
}
double vertical_upper(const AltitudeRange& r, double lo, double hi) {
  double v = -kInf;
  if (r.floor != -kInf) v = std::max(v, (Interval(r.floor) - Interval(lo)).sup());
  if (r.ceiling != kInf) v = std::max(v, (Interval(hi) - Interval(r.ceiling)).sup());
  return v;
}

struct Zone3 {
  PlanarZoneDistance footprint;
  AltitudeRange altitude;
};

// The curve exactly, built on first use.
struct ExactCurve {
  const SpatialPHQuintic<double>& curve;
  std::optional<std::array<Bernstein<Rational>, 3>> xyz;

  const std::array<Bernstein<Rational>, 3>& coordinates() {
    if (!xyz) xyz = curve.convert<Rational>().coordinates();
    return *xyz;
  }
  ExactXY xy() { return {coordinates()[0], coordinates()[1]}; }
  Complex<Rational> planar_point(const Rational& t) { return {coordinates()[0](t), coordinates()[1](t)}; }
  Rational z(const Rational& t) { return coordinates()[2](t); }
};

struct Bounds {
  std::vector<Zone3>& zones;
  ExactCurve& exact;

  ExactPoint planar_at(double t) const {
    return [this, t] { return exact.planar_point(Rational(t)); };
  }
  // Lower bound of sd over the piece for zone k.
  double piece_lower(const SpatialPiece& p, const Zone3& z, double cap) const {
    const auto [lo, hi] = p.z_range();
    const double v = vertical_lower(z.altitude, lo, hi);
    if (v >= cap) return v;  // sd >= v when v > 0, whatever h
    return combine(z.footprint.lower(p.xy, planar_at(p.a), cap), v, true);
  }
  // Upper bound of sd at the piece's start point (its first control point).
  double point_upper(const SpatialPiece& p, const Zone3& z, double cap) const {
    const double v = vertical_upper(z.altitude, p.z[0].inf(), p.z[0].sup());
    return combine(z.footprint.upper(p.xy.p[0], planar_at(p.a), cap), v, false);
  }
};

// ---- The exact decision on a piece, for one prism ------------------------------------------

struct ExactPrismDecider {
  double d;
  ExactCurve& exact;
  const Bounds& bounds;
  ClearanceCertificate& cert;

  SpatialPiece hull(double a, double b) {
    const auto& c = exact.coordinates();
    SpatialPiece p{a, b, {a, b, {}}, {}};
    const Rational ra(a), rb(b);
    std::array<Bernstein<Rational>, 3> on{c[0].restrict(ra, rb), c[1].restrict(ra, rb), c[2].restrict(ra, rb)};
    for (int i = 0; i < 6; ++i) {
      p.xy.p[i] = {to_interval(on[0][i]), to_interval(on[1][i])};
      p.z[i] = to_interval(on[2][i]);
    }
    return p;
  }

  // Exactly: sign * (z - level) >= 0 on [a, b] (a dyadic interval).
  NonnegativityResult altitude_side(double a, double b, int sign, const Rational& level) {
    const Bernstein<Rational> f =
        Rational(sign) * (exact.coordinates()[2] - Bernstein<Rational>::constant(level));
    const auto interval_on = [&](double s, double t) { return f.restrict(Rational(s), Rational(t)).convert<Interval>(); };
    NonnegativityResult r = prove_nonnegative(interval_on(a, b), [&] { return f; }, a, b, interval_on);
    cert.nodes += r.nodes;
    cert.exact_fallback = true;
    return r;
  }

  // Is sd(r(t), zone) < d proven at the rational t? Where the horizontal projection is in the
  // footprint (h <= 0; h < 0 strictly inside) or z is within the altitude range (v <= 0), sd is
  // max(v, 0) or max(h, 0) (or below 0), so one exact comparison decides.
  bool below_at(const Zone3& z, const Rational& t, std::optional<bool> planar_below) {
    const Rational zt = exact.z(t);
    const Rational dd(d);
    const bool has_floor = z.altitude.floor != -kInf, has_ceiling = z.altitude.ceiling != kInf;
    // v < d (v < 0 when d = 0) exactly.
    const bool v_below = (!has_floor || Rational(z.altitude.floor) - zt < dd) &&
                         (!has_ceiling || zt - Rational(z.altitude.ceiling) < dd);
    const bool v_nonpositive = (!has_floor || Rational(z.altitude.floor) <= zt) &&
                               (!has_ceiling || zt <= Rational(z.altitude.ceiling));
    if (planar_below && *planar_below && (d > 0 ? v_nonpositive : v_below)) return true;
    if (!v_below) return false;
    const Complex<Rational> q = exact.planar_point(t);
    if (d > 0) return z.footprint.contains(q);
    // d = 0: strictly inside the footprint too (h < 0).
    if (!z.footprint.contains(q)) return false;
    const auto b2 = z.footprint.boundary_distance2(q);
    if (b2) return *b2 > 0;
    return false;  // a disc: left to the planar decision
  }

  ClearanceDecision decide(const Zone3& z, double a, double b, int depth = 0) {
    const SpatialPiece p = hull(a, b);
    if (bounds.piece_lower(p, z, d) >= d) return {ClearanceOutcome::holds, std::nullopt};
    const auto [lo, hi] = p.z_range();
    const Rational dd(d);
    // Outside the footprint (h > 0) and above the ceiling or below the floor (v > 0)
    // throughout: sd is the 3D distance to the footprint's boundary lifted to that level.
    if (d > 0 && z.footprint.lower(p.xy, bounds.planar_at(a), d) > 0) {
      const bool above = std::isfinite(z.altitude.ceiling) && lo > z.altitude.ceiling;
      const bool below = std::isfinite(z.altitude.floor) && hi < z.altitude.floor;
      if (above || below) {
        const Rational level(above ? z.altitude.ceiling : z.altitude.floor);
        const Bernstein<Rational> lift = exact.coordinates()[2] - Bernstein<Rational>::constant(level);
        const ClearanceDecision corner = decide_lifted_clearance(exact.xy(), lift, a, b, z.footprint, d, cert);
        if (corner.outcome != ClearanceOutcome::undecided) return corner;
        return halved(z, a, b, depth);
      }
    }
    // v >= d: above the ceiling or below the floor by d, throughout.
    std::optional<ClearanceViolation> vertical_miss;
    for (const int sign : {1, -1}) {
      const double level = sign > 0 ? z.altitude.ceiling : z.altitude.floor;
      if (!std::isfinite(level)) continue;
      if (sign > 0 ? !(hi >= level) : !(lo <= level)) continue;  // cannot hold
      const NonnegativityResult r = altitude_side(a, b, sign, Rational(level) + Rational(sign) * dd);
      if (r.holds) return {ClearanceOutcome::holds, std::nullopt};
      if (r.witness_exact && below_at(z, *r.witness_exact, std::nullopt))
        return {ClearanceOutcome::fails, ClearanceViolation{*r.witness_t, r.witness_is_exact ? std::nullopt : r.witness_exact}};
    }
    // h >= d: the horizontal projection keeps its planar clearance.
    const ClearanceDecision planar = decide_planar_clearance(exact.xy(), a, b, z.footprint, d, cert);
    if (planar.outcome == ClearanceOutcome::holds) return planar;
    if (planar.outcome == ClearanceOutcome::fails && below_at(z, planar.violation->parameter(), true)) return planar;
    return halved(z, a, b, depth);
  }

  ClearanceDecision halved(const Zone3& z, double a, double b, int depth) {
    const double mid = 0.5 * (a + b);
    if (depth >= kExactDepth || !(mid > a && mid < b)) return {ClearanceOutcome::undecided, std::nullopt};
    const ClearanceDecision left = decide(z, a, mid, depth + 1);
    if (left.outcome == ClearanceOutcome::fails) return left;
    const ClearanceDecision right = decide(z, mid, b, depth + 1);
    if (right.outcome == ClearanceOutcome::fails) return right;
    return {left.outcome == ClearanceOutcome::holds && right.outcome == ClearanceOutcome::holds ? ClearanceOutcome::holds
                                                                                                  : ClearanceOutcome::undecided,
            std::nullopt};
  }
};

}  // namespace

ClearanceCertificate certify_spatial_clearance(const SpatialPHQuintic<double>& curve, std::span<const Prism> zones,
                                               double required, double tolerance) {
  if (!(required >= 0)) throw std::invalid_argument("certify_spatial_clearance: required must be >= 0");
  ClearanceCertificate cert;
  cert.required = required;
  if (zones.empty()) {
    cert.certified = true;
    cert.lower = cert.upper = kInf;
    return cert;
  }
  CGAL::Protect_FPU_rounding<true> upward;
  std::vector<Zone3> prisms;
  for (const Prism& z : zones) prisms.push_back({PlanarZoneDistance(z.footprint), z.altitude});
  ExactCurve exact{curve, std::nullopt};
  const Bounds bounds{prisms, exact};

  SpatialPiece root;
  const auto control = curve.convert<Interval>().control_points();
  for (int i = 0; i < 6; ++i) {
    root.xy.p[i] = {control[i].x, control[i].y};
    root.z[i] = control[i].z;
  }
  ClearanceUpper best{kInf};
  const auto evaluate = [&](const SpatialPiece& p) {
    for (std::size_t k = 0; k < prisms.size(); ++k) {
      const double d = bounds.point_upper(p, prisms[k], best.value);
      if (d < best.value) best = {d, p.a, static_cast<int>(k)};
    }
  };
  const auto lower_of = [&](const SpatialPiece& p, double cap) {
    double lb = kInf;
    for (const Zone3& z : prisms) lb = std::min(lb, bounds.piece_lower(p, z, cap));
    return lb;
  };
  // As in the plane: no enclosure is narrower than a few ulps of the coordinates' magnitude.
  double magnitude = 0;
  for (double v : root.xy.box()) magnitude = std::max(magnitude, std::abs(v));
  const auto [z_lo, z_hi] = root.z_range();
  magnitude = std::max({magnitude, std::abs(z_lo), std::abs(z_hi)});
  for (const Zone3& z : prisms) {
    for (double v : z.footprint.box()) magnitude = std::max(magnitude, std::abs(v));
    for (double v : {z.altitude.floor, z.altitude.ceiling})
      if (std::isfinite(v)) magnitude = std::max(magnitude, std::abs(v));
  }
  tolerance = std::max(tolerance, kUlpsOfMagnitude * std::numeric_limits<double>::epsilon() * magnitude);
  evaluate(root);
  {
    SpatialPiece end = root;  // the end point as a piece's start
    end.a = 1;
    end.xy.p[0] = root.xy.p[5];
    end.z[0] = root.z[5];
    evaluate(end);
  }
  const auto pending = clearance_branch_and_bound(root, required, tolerance, best, cert, lower_of, evaluate);
  if (pending.empty()) return cert;

  ExactPrismDecider decider{required, exact, bounds, cert};
  decide_pending(pending, prisms.size(), cert,
                 [&](std::size_t k, double a, double b) { return decider.decide(prisms[k], a, b); });
  return cert;
}

ClearanceCertificate certify_spatial_chain_clearance(std::span<const SpatialPHQuintic<double>> chain,
                                                     std::span<const Prism> zones, double required, double tolerance) {
  std::vector<ClearanceCertificate> segments;
  for (const auto& c : chain) segments.push_back(certify_spatial_clearance(c, zones, required, tolerance));
  return combine_clearance(segments);
}

}  // namespace phplan
