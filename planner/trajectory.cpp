#include "trajectory.h"

#include "ph_chain.h"

#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace phplan {
namespace {

// Shortest round-trip form, so a reader gets the same binary64 values.
void append(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v == 0 ? 0.0 : v);  // no "-0"
  out.append(buf, r.ptr);
}

void row(std::string& out, const PHQuintic<double>& curve, double time, double s, double t) {
  const Complex<double> p = curve.point(t), d = curve.hodograph_at(t);
  append(out, time);
  for (double v : {s, p.re, p.im, std::atan2(d.im, d.re) * 180 / std::numbers::pi, curve.curvature(t)}) {
    out += ',';
    append(out, v);
  }
  out += '\n';
}

}  // namespace

std::string trajectory_csv(std::span<const PHQuintic<double>> path, double speed, double dt) {
  if (!(std::isfinite(speed) && speed > 0)) throw std::invalid_argument("speed: expected a finite number > 0");
  if (!(std::isfinite(dt) && dt > 0)) throw std::invalid_argument("dt: expected a finite number > 0");
  const ChainArcLength along(path);
  const double length = along.length();
  std::string out = "time,s,x,y,heading_deg,curvature\n";
  // Steps are k * dt (not accumulated sums, which drift); a step within rounding of the
  // arrival is the arrival row itself.
  for (long k = 0;; ++k) {
    const double time = k * dt, s = speed * time;
    if (s >= length * (1 - 1e-12)) break;
    const ChainArcLength::Location at = along.locate(s);
    row(out, path[at.segment], time, s, at.t);
  }
  row(out, path.back(), length / speed, length, 1.0);
  return out;
}

}  // namespace phplan
