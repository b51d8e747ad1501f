// Helpers shared by the figures of planar and spatial plans (plan_figures.cpp,
// spatial_figures.cpp). Internal.
#pragma once

#include "plan_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace phplan::figures::detail {

using render::Point;
using render::Rgba;
using render::Stroke;

// Profiles: one row of plots per UAV, up to this many UAVs (more share one row).
inline constexpr int kProfileRowHeight = 280;
inline constexpr std::size_t kMaxProfileRows = 6;

inline Point to_point(const Complex<double>& z) { return {z.re, z.im}; }

inline std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

inline Rgba with_alpha(Rgba c, std::uint8_t a) { return {c.r, c.g, c.b, a}; }
inline Stroke solid(Rgba colour, double width) { return {colour, width, {}}; }

// The signed distance of the scenario's zones (negative inside) and the nearest boundary point;
// binary64, for drawing only (the certificates decide).
struct ZoneDistance {
  double distance = std::numeric_limits<double>::infinity();
  Point nearest;
  int zone = -1;
};

inline ZoneDistance signed_distance(const Complex<double>& q, const Zone& zone) {
  ZoneDistance d;
  if (const auto* disc = std::get_if<DiscZone>(&zone)) {
    const Complex<double> v = q - disc->center;
    const double r = std::sqrt(norm2(v));
    d.distance = r - disc->radius;
    const Complex<double> u = r > 0 ? v / r : Complex<double>(1, 0);
    d.nearest = to_point(disc->center + disc->radius * u);
    return d;
  }
  const auto& vs = std::get<PolygonZone>(zone).vertices;
  bool inside = false;
  for (std::size_t i = 0, j = vs.size() - 1; i < vs.size(); j = i++) {
    const Complex<double>& a = vs[j];
    const Complex<double>& b = vs[i];
    if ((a.im > q.im) != (b.im > q.im) && q.re < a.re + (q.im - a.im) * (b.re - a.re) / (b.im - a.im))
      inside = !inside;
    const Complex<double> e = b - a;
    const double len2 = norm2(e);
    const double u = len2 > 0 ? std::clamp(dot(q - a, e) / len2, 0.0, 1.0) : 0.0;
    const Complex<double> p = a + u * e;
    const double dist = std::sqrt(norm2(q - p));
    if (dist < d.distance) {
      d.distance = dist;
      d.nearest = to_point(p);
    }
  }
  if (inside) d.distance = -d.distance;
  return d;
}

inline const UavSpec* spec_of(const Scenario& scenario, const std::string& id) {
  for (const UavSpec& s : scenario.uavs)
    if (s.id == id) return &s;
  return nullptr;
}

// Each zone filled, outlined and named at its centre (or its vertices' mean).
inline void draw_zones(render::Axes& axes, const Scenario& scenario) {
  const Stroke edge = solid(with_alpha(kZoneFill, 255), 1.5);
  for (std::size_t k = 0; k < scenario.zones.size(); ++k) {
    Point label;
    if (const auto* disc = std::get_if<DiscZone>(&scenario.zones[k])) {
      axes.fill_disc(to_point(disc->center), disc->radius, kZoneFill);
      axes.circle(to_point(disc->center), disc->radius, edge);
      label = to_point(disc->center);
    } else {
      std::vector<Point> vs;
      for (const auto& v : std::get<PolygonZone>(scenario.zones[k]).vertices) vs.push_back(to_point(v));
      axes.fill_polygon(vs, kZoneFill);
      vs.push_back(vs.front());
      axes.polyline(vs, edge);
      for (const Point& v : vs) label.x += v.x / vs.size(), label.y += v.y / vs.size();
    }
    axes.text(label, scenario.zone_ids[k], {60, 60, 70, 255}, 12, render::Anchor::center);
  }
}

}  // namespace phplan::figures::detail
