#include "trajectory.h"

#include "measures.h"

#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace phplan {

// Shortest round-trip form, so a reader gets the same binary64 values.
std::string shortest_decimal(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v == 0 ? 0.0 : v);  // no "-0"
  return std::string(buf, r.ptr);
}

namespace {

TrajectoryRow row(const PHQuintic<double>& curve, double time, double s, double t) {
  const Complex<double> p = curve.point(t), d = curve.hodograph_at(t);
  return {time, s, p.re, p.im, std::atan2(d.im, d.re) * 180 / std::numbers::pi, curve.curvature(t)};
}

}  // namespace

std::vector<TrajectoryRow> trajectory_rows(const PHQuintic<double>& curve, double speed, double dt) {
  if (!(std::isfinite(speed) && speed > 0)) throw std::invalid_argument("speed: expected a finite number > 0");
  if (!(std::isfinite(dt) && dt > 0)) throw std::invalid_argument("dt: expected a finite number > 0");
  const ArcLengthInverse inverse(curve);
  const double length = inverse.length();
  std::vector<TrajectoryRow> rows;
  // Steps are k * dt (not accumulated sums, which drift); a step within rounding of the
  // arrival is the arrival row itself.
  for (long k = 0;; ++k) {
    const double time = k * dt, s = speed * time;
    if (s >= length * (1 - 1e-12)) break;
    rows.push_back(row(curve, time, s, k == 0 ? 0.0 : inverse(s)));
  }
  rows.push_back(row(curve, length / speed, length, 1.0));
  return rows;
}

std::string trajectory_csv(const PHQuintic<double>& curve, double speed, double dt) {
  std::string out = "time,s,x,y,heading_deg,curvature\n";
  for (const TrajectoryRow& r : trajectory_rows(curve, speed, dt)) {
    out += shortest_decimal(r.time);
    for (double v : {r.s, r.x, r.y, r.heading_deg, r.curvature}) {
      out += ',';
      out += shortest_decimal(v);
    }
    out += '\n';
  }
  return out;
}

}  // namespace phplan
