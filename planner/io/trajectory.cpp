#include "trajectory.h"

#include "ph_chain.h"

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

std::vector<TrajectoryRow> trajectory_rows(std::span<const PHQuintic<double>> path, double speed, double dt,
                                           std::optional<double> arrival) {
  if (!(std::isfinite(speed) && speed > 0)) throw std::invalid_argument("speed: expected a finite number > 0");
  if (!(std::isfinite(dt) && dt > 0)) throw std::invalid_argument("dt: expected a finite number > 0");
  const ChainArcLength along(path);
  const double length = along.length();
  std::vector<TrajectoryRow> rows;
  // Steps are k * dt (not accumulated sums, which drift); a step within rounding of the
  // arrival is the arrival row itself.
  for (long k = 0;; ++k) {
    const double time = k * dt, s = speed * time;
    if (s >= length * (1 - 1e-12)) break;
    const ChainArcLength::Location at = along.locate(s);
    rows.push_back(row(path[at.segment], time, s, at.t));
  }
  rows.push_back(row(path.back(), arrival.value_or(length / speed), length, 1.0));
  return rows;
}

std::string trajectory_csv(std::span<const PHQuintic<double>> path, double speed, double dt,
                           std::optional<double> arrival) {
  std::string out = "time,s,x,y,heading_deg,curvature\n";
  for (const TrajectoryRow& r : trajectory_rows(path, speed, dt, arrival)) {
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
