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

constexpr double kDegrees = 180 / std::numbers::pi;

TrajectoryRow row(const PHQuintic<double>& curve, double time, double s, double t) {
  const Complex<double> p = curve.point(t), d = curve.hodograph_at(t);
  return {time, s, p.re, p.im, std::atan2(d.im, d.re) * kDegrees, curve.curvature(t)};
}

SpatialTrajectoryRow row(const SpatialPHQuintic<double>& curve, double time, double s, double t) {
  const Vec3<double> p = curve.point(t), d = curve.hodograph_at(t);
  return {time, s, p.x, p.y, p.z, std::atan2(d.y, d.x) * kDegrees, climb_angle(curve, t) * kDegrees, curvature(curve, t)};
}

// The rows at time k dt along the chain, then the arrival row (t = 1 on the last segment).
template <class Row, class Curve>
std::vector<Row> rows_along(std::span<const Curve> path, double speed, double dt, std::optional<double> arrival) {
  if (!(std::isfinite(speed) && speed > 0)) throw std::invalid_argument("speed: expected a finite number > 0");
  if (!(std::isfinite(dt) && dt > 0)) throw std::invalid_argument("dt: expected a finite number > 0");
  const ChainArcLength along(path);
  const double length = along.length();
  std::vector<Row> rows;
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

void append_line(std::string& out, std::initializer_list<double> values) {
  bool first = true;
  for (double v : values) {
    if (!first) out += ',';
    out += shortest_decimal(v);
    first = false;
  }
  out += '\n';
}

}  // namespace

std::vector<TrajectoryRow> trajectory_rows(std::span<const PHQuintic<double>> path, double speed, double dt,
                                           std::optional<double> arrival) {
  return rows_along<TrajectoryRow>(path, speed, dt, arrival);
}

std::vector<SpatialTrajectoryRow> spatial_trajectory_rows(std::span<const SpatialPHQuintic<double>> path, double speed,
                                                          double dt, std::optional<double> arrival) {
  return rows_along<SpatialTrajectoryRow>(path, speed, dt, arrival);
}

std::string trajectory_csv(std::span<const PHQuintic<double>> path, double speed, double dt,
                           std::optional<double> arrival) {
  std::string out = "time,s,x,y,heading_deg,curvature\n";
  for (const TrajectoryRow& r : trajectory_rows(path, speed, dt, arrival))
    append_line(out, {r.time, r.s, r.x, r.y, r.heading_deg, r.curvature});
  return out;
}

std::string trajectory_csv(std::span<const SpatialPHQuintic<double>> path, double speed, double dt,
                           std::optional<double> arrival) {
  std::string out = "time,s,x,y,z,heading_deg,climb_deg,curvature\n";
  for (const SpatialTrajectoryRow& r : spatial_trajectory_rows(path, speed, dt, arrival))
    append_line(out, {r.time, r.s, r.x, r.y, r.z, r.heading_deg, r.climb_deg, r.curvature});
  return out;
}

}  // namespace phplan
