#include "via_route.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>

namespace phplan {
namespace {

using P = Complex<double>;

constexpr double kRoom = 1.2;  // node distance from a zone, in clearances
constexpr int kDiscSides = 8;

double length(const P& a) { return std::hypot(a.re, a.im); }

double point_segment_distance(const P& p, const P& a, const P& b) {
  const P e = b - a;
  const double len2 = norm2(e);
  const double t = len2 > 0 ? std::clamp(dot(p - a, e) / len2, 0.0, 1.0) : 0.0;
  return length(p - (a + t * e));
}

bool segments_cross(const P& a, const P& b, const P& c, const P& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

bool inside_polygon(const P& p, const std::vector<P>& v) {
  bool in = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
    if ((v[i].im > p.im) != (v[j].im > p.im) && p.re < (v[j].re - v[i].re) * (p.im - v[i].im) / (v[j].im - v[i].im) + v[i].re)
      in = !in;
  return in;
}

// Does the segment a-b keep `clearance` from the zone?
bool keeps_clear(const P& a, const P& b, const Zone& zone, double clearance) {
  if (const auto* d = std::get_if<DiscZone>(&zone)) return point_segment_distance(d->center, a, b) >= d->radius + clearance;
  const auto& v = std::get<PolygonZone>(zone).vertices;
  if (inside_polygon(a, v)) return false;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const P& c = v[i];
    const P& d = v[(i + 1) % v.size()];
    if (segments_cross(a, b, c, d)) return false;
    const double gap = std::min({point_segment_distance(c, a, b), point_segment_distance(d, a, b),
                                 point_segment_distance(a, c, d), point_segment_distance(b, c, d)});
    if (gap < clearance) return false;
  }
  return true;
}

std::vector<P> graph_nodes(std::span<const Zone> zones, double clearance) {
  std::vector<P> out;
  const double room = kRoom * clearance;
  for (const Zone& zone : zones) {
    if (const auto* d = std::get_if<DiscZone>(&zone)) {
      const double r = (d->radius + room) / std::cos(std::numbers::pi / kDiscSides);
      for (int k = 0; k < kDiscSides; ++k) {
        const double a = 2 * std::numbers::pi * k / kDiscSides;
        out.push_back(d->center + P(r * std::cos(a), r * std::sin(a)));
      }
      continue;
    }
    const auto& v = std::get<PolygonZone>(zone).vertices;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const P& prev = v[(i + v.size() - 1) % v.size()];
      const P& next = v[(i + 1) % v.size()];
      // Along the outer bisector (the normalised directions from the neighbours, summed), far
      // enough to be `room` from both edges: room / sin(half the vertex angle), at most 4 room.
      const P u = (v[i] - prev) / length(v[i] - prev) + (v[i] - next) / length(v[i] - next);
      const double half_cos = length(u) / 2;
      if (half_cos == 0) continue;
      const double along = std::min(4 * room, room / std::sqrt(std::max(1e-12, 1 - half_cos * half_cos)));
      const P node = v[i] + (along / length(u)) * u;
      if (!inside_polygon(node, v)) out.push_back(node);  // reflex vertices point inside
    }
  }
  return out;
}

}  // namespace

double signed_distance_estimate(const Complex<double>& p, const Zone& zone) {
  if (const auto* d = std::get_if<DiscZone>(&zone)) return length(p - d->center) - d->radius;
  const auto& v = std::get<PolygonZone>(zone).vertices;
  double boundary = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) boundary = std::min(boundary, point_segment_distance(p, v[i], v[(i + 1) % v.size()]));
  return inside_polygon(p, v) ? -boundary : boundary;
}

std::vector<Pose> via_route(const Pose& from, const Pose& to, std::span<const Zone> zones, double clearance) {
  const P start{from.x, from.y}, goal{to.x, to.y};
  const auto visible = [&](const P& a, const P& b) {
    return std::all_of(zones.begin(), zones.end(), [&](const Zone& z) { return keeps_clear(a, b, z, clearance); });
  };
  if (visible(start, goal)) return {};
  std::vector<P> nodes{start, goal};
  for (const P& n : graph_nodes(zones, clearance))
    if (std::all_of(zones.begin(), zones.end(), [&](const Zone& z) { return keeps_clear(n, n, z, clearance); })) nodes.push_back(n);
  // Dijkstra from the start (node 0) to the goal (node 1), edges tested as they are relaxed.
  std::vector<double> dist(nodes.size(), std::numeric_limits<double>::infinity());
  std::vector<std::size_t> previous(nodes.size(), 0);
  std::vector<bool> done(nodes.size(), false);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[0] = 0;
  open.push({0, 0});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (done[i]) continue;
    done[i] = true;
    if (i == 1) break;
    for (std::size_t j = 0; j < nodes.size(); ++j) {
      if (done[j]) continue;
      const double nd = d + length(nodes[j] - nodes[i]);
      if (nd < dist[j] && visible(nodes[i], nodes[j])) {
        dist[j] = nd;
        previous[j] = i;
        open.push({nd, j});
      }
    }
  }
  if (!done[1]) return {};
  std::vector<P> corners;
  for (std::size_t i = previous[1]; i != 0; i = previous[i]) corners.push_back(nodes[i]);
  std::reverse(corners.begin(), corners.end());
  std::vector<Pose> out;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const P in = corners[k] - (k == 0 ? start : corners[k - 1]);
    const P out_dir = (k + 1 == corners.size() ? goal : corners[k + 1]) - corners[k];
    const P bisector = in / length(in) + out_dir / length(out_dir);
    out.push_back({corners[k].re, corners[k].im, std::atan2(bisector.im, bisector.re)});
  }
  return out;
}

}  // namespace phplan
