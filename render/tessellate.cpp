#include "tessellate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace phplan::render {
namespace {

// Chord-to-arc distance of round joins and circles: below what anti-aliasing can show.
constexpr double max_sagitta_px = 0.1;

Point operator+(Point a, Point b) { return {a.x + b.x, a.y + b.y}; }
Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }
Point operator*(double s, Point a) { return {s * a.x, s * a.y}; }
double cross(Point a, Point b) { return a.x * b.y - a.y * b.x; }
double dot(Point a, Point b) { return a.x * b.x + a.y * b.y; }
double length(Point a) { return std::hypot(a.x, a.y); }
Point rotate(Point a, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}

// Drops repeated points (and the closing repeat of a closed path): they have no direction.
std::vector<Point> without_repeats(const std::vector<Point>& points, bool closed) {
  constexpr double same_px = 1e-9;
  std::vector<Point> out;
  for (const Point& p : points)
    if (out.empty() || length(p - out.back()) > same_px) out.push_back(p);
  if (closed)
    while (out.size() > 1 && length(out.front() - out.back()) <= same_px) out.pop_back();
  return out;
}

// The angle between successive polygon chords of a circle of `radius` with the given sagitta.
double arc_step(double radius) {
  return radius <= max_sagitta_px ? std::numbers::pi / 2 : 2 * std::acos(1 - max_sagitta_px / radius);
}

// Point p strictly or on-edge inside triangle abc (orientation given by `sign`).
bool inside_triangle(Point p, Point a, Point b, Point c, double sign) {
  return sign * cross(b - a, p - a) >= 0 && sign * cross(c - b, p - b) >= 0 &&
         sign * cross(a - c, p - c) >= 0;
}

void solid_stroke(Mesh& mesh, const std::vector<Point>& raw, bool closed, double width) {
  const std::vector<Point> points = without_repeats(raw, closed);
  const std::size_t n = points.size();
  if (n < 2) return;
  const double half = width / 2;
  const std::size_t segments = closed ? n : n - 1;
  auto direction = [&](std::size_t i) {
    const Point d = points[(i + 1) % n] - points[i];
    return (1 / length(d)) * d;
  };
  for (std::size_t i = 0; i < segments; ++i) {
    const Point a = points[i], b = points[(i + 1) % n], d = direction(i);
    const Point offset = half * Point{-d.y, d.x};
    mesh.triangle(a + offset, b + offset, b - offset);
    mesh.triangle(a + offset, b - offset, a - offset);
  }
  // Round joins: a fan on the outer side of each turn, from one segment's edge to the next's.
  const double step = arc_step(half);
  for (std::size_t j = closed ? 0 : 1; j < (closed ? n : n - 1); ++j) {
    const Point incoming = direction((j + n - 1) % n), outgoing = direction(j);
    const double turn = std::atan2(cross(incoming, outgoing), dot(incoming, outgoing));
    if (std::abs(turn) < 1e-12) continue;
    const double outer_side = turn > 0 ? -1 : 1;
    const Point start = outer_side * half * Point{-incoming.y, incoming.x};
    const int pieces = std::max(1, static_cast<int>(std::ceil(std::abs(turn) / step)));
    const Point center = points[j];
    Point previous = center + start;
    for (int k = 1; k <= pieces; ++k) {
      const Point next = center + rotate(start, turn * k / pieces);
      mesh.triangle(center, previous, next);
      previous = next;
    }
  }
}

// The "on" stretches of a dashed path, as open polylines; the pattern runs on across vertices.
std::vector<std::vector<Point>> dash_pieces(std::vector<Point> points, bool closed,
                                            std::vector<double> pattern) {
  if (pattern.size() % 2 == 1) pattern.insert(pattern.end(), pattern.begin(), pattern.end());
  if (closed && !points.empty()) points.push_back(points.front());
  std::vector<std::vector<Point>> pieces;
  std::vector<Point> current;
  std::size_t index = 0;
  double remaining = pattern[0];
  bool on = true;
  if (!points.empty()) current.push_back(points[0]);
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Point p = points[i - 1], q = points[i];
    const double segment = length(q - p);
    double travelled = 0;
    while (segment - travelled > remaining) {
      travelled += remaining;
      const Point at = p + (travelled / segment) * (q - p);
      if (on) {
        current.push_back(at);
        pieces.push_back(std::move(current));
        current.clear();
      } else {
        current = {at};
      }
      on = !on;
      index = (index + 1) % pattern.size();
      remaining = pattern[index];
    }
    remaining -= segment - travelled;
    if (on) current.push_back(q);
  }
  if (on && current.size() >= 2) pieces.push_back(std::move(current));
  return pieces;
}

}  // namespace

int circle_sides(double radius_px) {
  return std::max(8, static_cast<int>(std::ceil(2 * std::numbers::pi / arc_step(radius_px))));
}

std::vector<std::array<Point, 3>> triangulate_polygon(const std::vector<Point>& vertices) {
  std::vector<Point> polygon = without_repeats(vertices, true);
  std::vector<std::array<Point, 3>> triangles;
  if (polygon.size() < 3) return triangles;
  double twice_area = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i)
    twice_area += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  if (twice_area == 0 || !std::isfinite(twice_area)) return triangles;
  const double sign = twice_area > 0 ? 1 : -1;

  // Ear clipping over a ring of indices: cut a convex corner whose triangle holds no other
  // vertex. O(n^2) per polygon, fine for obstacle outlines.
  std::vector<std::size_t> ring(polygon.size());
  for (std::size_t i = 0; i < ring.size(); ++i) ring[i] = i;
  auto corner_convex = [&](std::size_t k) {
    const std::size_t m = ring.size();
    const Point a = polygon[ring[(k + m - 1) % m]], b = polygon[ring[k]], c = polygon[ring[(k + 1) % m]];
    return sign * cross(b - a, c - b) >= 0;  // a straight corner is a zero-area ear
  };
  auto is_ear = [&](std::size_t k) {
    const std::size_t m = ring.size();
    const std::size_t ia = ring[(k + m - 1) % m], ib = ring[k], ic = ring[(k + 1) % m];
    if (!corner_convex(k)) return false;
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t other = ring[j];
      if (other == ia || other == ib || other == ic) continue;
      const Point p = polygon[other];
      if (length(p - polygon[ia]) == 0 || length(p - polygon[ib]) == 0 || length(p - polygon[ic]) == 0)
        continue;
      if (inside_triangle(p, polygon[ia], polygon[ib], polygon[ic], sign)) return false;
    }
    return true;
  };
  std::size_t k = 0, tried = 0;
  while (ring.size() > 3) {
    const std::size_t m = ring.size();
    // A self-touching or numerically degenerate outline may have no clean ear: cut anyway so
    // the loop ends; the fill is then as good as the input allows.
    if (is_ear(k) || tried >= m) {
      triangles.push_back({polygon[ring[(k + m - 1) % m]], polygon[ring[k]], polygon[ring[(k + 1) % m]]});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
      if (k >= ring.size()) k = 0;
      tried = 0;
    } else {
      k = (k + 1) % m;
      ++tried;
    }
  }
  triangles.push_back({polygon[ring[0]], polygon[ring[1]], polygon[ring[2]]});
  return triangles;
}

void fill_polygon(Mesh& mesh, std::vector<Point> vertices, Rgba color) {
  const std::vector<std::array<Point, 3>> triangles = triangulate_polygon(vertices);
  if (triangles.empty()) return;
  mesh.begin_shape(color);
  for (const auto& [a, b, c] : triangles) mesh.triangle(a, b, c);
}

void fill_rect(Mesh& mesh, double x0, double y0, double x1, double y1, Rgba color) {
  fill_polygon(mesh, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, color);
}

void framed_box(Mesh& mesh, const Viewport& box, Rgba fill, Rgba border) {
  fill_rect(mesh, box.x, box.y, box.x + box.width, box.y + box.height, fill);
  const double x0 = box.x, y0 = box.y, x1 = box.x + box.width, y1 = box.y + box.height;
  fill_rect(mesh, x0, y0, x1, y0 + 1, border);
  fill_rect(mesh, x0, y1 - 1, x1, y1, border);
  fill_rect(mesh, x0, y0 + 1, x0 + 1, y1 - 1, border);
  fill_rect(mesh, x1 - 1, y0 + 1, x1, y1 - 1, border);
}

void stroke_polyline(Mesh& mesh, const std::vector<Point>& points, bool closed, double width,
                     const std::vector<double>& dash, Rgba color) {
  if (!std::isfinite(width) || width < 0)
    throw std::runtime_error("render: stroke width must be a non-negative number of pixels");
  double period = 0;
  for (double length_px : dash) {
    if (!std::isfinite(length_px) || length_px < 0)
      throw std::runtime_error("render: dash lengths must be non-negative numbers of pixels");
    period += length_px;
  }
  if (width == 0 || points.size() < 2) return;
  mesh.begin_shape(color);
  if (period == 0) {
    solid_stroke(mesh, points, closed, width);
    return;
  }
  for (const std::vector<Point>& piece : dash_pieces(points, closed, dash))
    solid_stroke(mesh, piece, false, width);
}

}  // namespace phplan::render
