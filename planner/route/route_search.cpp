#include "route_search.h"

#include "dubins.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>
#include <queue>

namespace phplan {
namespace {

using P = Complex<double>;


double length(const P& a) { return std::hypot(a.re, a.im); }

// From the nearest point of segment a-b to p.
P from_segment(const P& p, const P& a, const P& b) {
  const P e = b - a;
  const double len2 = norm2(e);
  const double t = len2 > 0 ? std::clamp(dot(p - a, e) / len2, 0.0, 1.0) : 0.0;
  return p - (a + t * e);
}

double point_segment_distance(const P& p, const P& a, const P& b) { return length(from_segment(p, a, b)); }
// Squared: the visibility tests compare it with a squared clearance (no hypot in their loops).
double point_segment_distance2(const P& p, const P& a, const P& b) { return norm2(from_segment(p, a, b)); }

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
  if (const auto* d = std::get_if<DiscZone>(&zone)) {
    const double reach = d->radius + clearance;
    return point_segment_distance2(d->center, a, b) >= reach * reach;
  }
  const auto& v = std::get<PolygonZone>(zone).vertices;
  if (inside_polygon(a, v)) return false;
  const double clearance2 = clearance * clearance;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const P& c = v[i];
    const P& d = v[(i + 1) % v.size()];
    if (segments_cross(a, b, c, d)) return false;
    const double gap2 = std::min({point_segment_distance2(c, a, b), point_segment_distance2(d, a, b),
                                  point_segment_distance2(a, c, d), point_segment_distance2(b, c, d)});
    if (gap2 < clearance2) return false;
  }
  return true;
}

// Inflations are circumscribed by polygons: a disc's of this many sides, a polygon corner's arc
// cut into pieces of at most this angle.
constexpr int kDiscSides = 32;
constexpr double kArcPiece = std::numbers::pi / 16;
// Segments tangent to an inflation pass at the clearance up to rounding.
constexpr double kTangentSlack = 1e-9;
// Labels settled at most (a search that gets there ends with what it found).
constexpr long kMaxSettled = 200000;

struct Node {
  P at;
  int zone;  // the zone whose inflation it circumscribes; -1 for the start and the goal
  // The nodes before and after it on its zone's circumscribing polygon, where that polygon is
  // convex (indices into inflation_nodes' output; -1: none).
  int prev = -1, next = -1;
};

// Gives each of nodes[first..] (one zone's, in order round its convex polygon) its neighbours.
void link_polygon(std::vector<Node>& nodes, std::size_t first) {
  const std::size_t m = nodes.size() - first;
  if (m < 3) return;
  for (std::size_t k = 0; k < m; ++k) {
    nodes[first + k].prev = static_cast<int>(first + (k + m - 1) % m);
    nodes[first + k].next = static_cast<int>(first + (k + 1) % m);
  }
}

std::vector<Node> inflation_nodes(std::span<const Zone> zones, double clearance) {
  std::vector<Node> out;
  for (int z = 0; z < static_cast<int>(zones.size()); ++z) {
    const std::size_t first = out.size();
    if (const auto* d = std::get_if<DiscZone>(&zones[z])) {
      const double r = (d->radius + clearance) / std::cos(std::numbers::pi / kDiscSides);
      for (int k = 0; k < kDiscSides; ++k) {
        const double a = 2 * std::numbers::pi * k / kDiscSides;
        out.push_back({d->center + P(r * std::cos(a), r * std::sin(a)), z});
      }
      link_polygon(out, first);
      continue;
    }
    const auto& v = std::get<PolygonZone>(zones[z]).vertices;
    const std::size_t n = v.size();
    double area = 0;
    for (std::size_t i = 0; i < n; ++i) area += cross(v[i], v[(i + 1) % n]);
    const double orientation = area > 0 ? 1 : -1;  // counter-clockwise: outer normals on the right of edges
    bool convex = true;
    const auto outer_normal_angle = [&](const P& a, const P& b) {
      const P e = b - a;
      return std::atan2(-orientation * e.re, orientation * e.im);
    };
    for (std::size_t i = 0; i < n; ++i) {
      const P& prev = v[(i + n - 1) % n];
      const P& next = v[(i + 1) % n];
      const double turning = orientation * cross(v[i] - prev, next - v[i]);
      convex = convex && turning >= 0;
      if (turning <= 0) continue;  // reflex or straight: no corner outside
      const double from = outer_normal_angle(prev, v[i]);
      double turn = outer_normal_angle(v[i], next) - from;
      while (turn <= 0) turn += 2 * std::numbers::pi;
      while (turn > 2 * std::numbers::pi) turn -= 2 * std::numbers::pi;
      const int pieces = std::max(1, static_cast<int>(std::ceil(turn / kArcPiece)));
      const double half = turn / (2 * pieces), r = clearance / std::cos(half);
      for (int k = 0; k < pieces; ++k) {
        const double a = from + (2 * k + 1) * half;
        out.push_back({v[i] + P(r * std::cos(a), r * std::sin(a)), z});
      }
    }
    if (convex) link_polygon(out, first);
  }
  return out;
}

// Does the line from node `at` towards `toward` leave both its polygon neighbours on one side?
// A shortest route of a class (pulled taut) bends only where its edges are so tangent to a
// zone's polygon, so the search skips the other edges without testing their visibility.
bool tangent_at(const P& at, const P& prev, const P& next, const P& toward) {
  const P d = toward - at;
  const double a = cross(d, prev - at), b = cross(d, next - at);
  // Along a polygon edge the cross product is 0 up to rounding.
  const double slack = 1e-9 * length(d) * std::max(length(prev - at), length(next - at));
  return !((a > slack && b < -slack) || (a < -slack && b > slack));
}

// The frame of the signature's rays: along the chord from start to goal (the start's x axis
// when they coincide), one reference point per zone and the side its ray goes to.
struct RayFrame {
  P origin, along, across;
  std::vector<P> reference;  // in (along, across) coordinates
  std::vector<double> side;

  RayFrame(const P& start, const P& goal, std::span<const Zone> zones) : origin(start) {
    const P chord = goal - start;
    const double l = length(chord);
    along = l > 0 ? chord / l : P(1, 0);
    across = P(-along.im, along.re);
    for (const Zone& zone : zones) {
      const P p = local(std::holds_alternative<DiscZone>(zone) ? std::get<DiscZone>(zone).center
                                                               : std::get<PolygonZone>(zone).vertices.front());
      reference.push_back(p);
      side.push_back(p.im < 0 ? -1 : 1);
    }
  }
  P local(const P& p) const { return {dot(p - origin, along), dot(p - origin, across)}; }
  // The signed crossings of segment a-b with each zone's ray, added to `signature`.
  void add_crossings(const P& a_world, const P& b_world, std::vector<int>& signature) const {
    const P a = local(a_world), b = local(b_world);
    for (std::size_t z = 0; z < reference.size(); ++z) {
      const double au = a.re - reference[z].re, bu = b.re - reference[z].re;
      if ((au < 0) == (bu < 0)) continue;
      const double w = a.im + au / (au - bu) * (b.im - a.im);
      if ((w - reference[z].im) * side[z] > 0) signature[z] += bu > au ? 1 : -1;
    }
  }
};

}  // namespace

double turn_then_straight(const Pose& from, const Complex<double>& p, double r) {
  const P a(from.x, from.y), u(std::cos(from.heading), std::sin(from.heading));
  double best = INFINITY;
  for (double side : {1.0, -1.0}) {
    const P center = a + side * r * P(-u.im, u.re);
    const P v = p - center;
    const double d = length(v);
    if (!(d >= r)) continue;
    const double tangent = std::sqrt(d * d - r * r);
    // Tangent point at angle phi on the circle: v = e^{i phi} (r + i side tangent).
    const double phi = std::atan2(v.im, v.re) - side * std::atan2(tangent, r);
    const double start_angle = std::atan2(a.im - center.im, a.re - center.re);
    const double arc =
        std::fmod(std::fmod(side * (phi - start_angle), 2 * std::numbers::pi) + 2 * std::numbers::pi, 2 * std::numbers::pi);
    best = std::min(best, r * arc + tangent);
  }
  return best;
}

namespace {

// The cost of a route's leg from a to b (RouteTurns): from_start when a is the start, to_goal
// when b is the goal.
struct LegCost {
  P start, goal;
  std::optional<RouteTurns> turns;
  double operator()(const P& a, const P& b, bool from_start, bool to_goal) const {
    if (!turns) return length(b - a);
    if (from_start && to_goal)
      return dubins_shortest_path({start.re, start.im, turns->start_heading}, {goal.re, goal.im, turns->goal_heading}, turns->radius)
          .length();
    if (from_start) return turn_then_straight({start.re, start.im, turns->start_heading}, b, turns->radius);
    if (to_goal) return turn_then_straight({goal.re, goal.im, turns->goal_heading + std::numbers::pi}, a, turns->radius);
    return length(b - a);
  }
};

}  // namespace

double signed_distance_estimate(const Complex<double>& p, const Zone& zone) {
  if (const auto* d = std::get_if<DiscZone>(&zone)) return length(p - d->center) - d->radius;
  const auto& v = std::get<PolygonZone>(zone).vertices;
  double boundary = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) boundary = std::min(boundary, point_segment_distance(p, v[i], v[(i + 1) % v.size()]));
  return inside_polygon(p, v) ? -boundary : boundary;
}


namespace {

// The zone's box grown by the clearance: a segment whose box misses it keeps the clearance.
std::array<double, 4> grown_box(const Zone& z, double clearance) {
  std::array<double, 4> b{INFINITY, INFINITY, -INFINITY, -INFINITY};
  const auto grow = [&](const P& p, double r) {
    b = {std::min(b[0], p.re - r), std::min(b[1], p.im - r), std::max(b[2], p.re + r), std::max(b[3], p.im + r)};
  };
  if (const auto* d = std::get_if<DiscZone>(&z)) grow(d->center, d->radius + clearance);
  else
    for (const P& v : std::get<PolygonZone>(z).vertices) grow(v, clearance);
  return b;
}

bool box_meets(const std::array<double, 4>& box, const P& a, const P& b) {
  return !(std::max(a.re, b.re) < box[0] || std::min(a.re, b.re) > box[2] || std::max(a.im, b.im) < box[1] ||
           std::min(a.im, b.im) > box[3]);
}

// Where a zone kept `clearance` and its graph nodes can come no nearer: a lower bound of
// |p - start| + |p - goal| over its points p grown by the clearance circumscribed (its bounding
// circle's centre c and radius R give |c - start| + |c - goal| - 2 R). A path of length L lies
// where the sum is at most L (the ellipse of foci start and goal).
double least_focal_sum(const Zone& zone, const P& start, const P& goal, double clearance) {
  P c;
  double r = 0;
  if (const auto* d = std::get_if<DiscZone>(&zone)) {
    c = d->center, r = d->radius;
  } else {
    const auto& v = std::get<PolygonZone>(zone).vertices;
    for (const P& p : v) c = c + p;
    c = c / static_cast<double>(v.size());
    for (const P& p : v) r = std::max(r, length(p - c));
  }
  return length(c - start) + length(c - goal) - 2 * (r + clearance / std::cos(std::numbers::pi / kDiscSides));
}

// search_routes among the zones `among` (indices into `all_zones`, whose grown boxes are
// `all_boxes`; the others are taken as absent), signatures over all of them. tangent_only: edges
// only where tangent to their nodes' polygons (the routes' search); without it every visible
// edge, so that no route is a proof over the whole graph.
RouteSearch search_among(const P& start, const P& goal, std::span<const Zone> all_zones,
                         std::span<const std::array<double, 4>> all_boxes, const std::vector<int>& among, double clearance,
                         int count, const std::optional<RouteTurns>& turns, bool tangent_only) {
  std::vector<Zone> zones;
  std::vector<std::array<double, 4>> boxes;
  for (int z : among) zones.push_back(all_zones[z]), boxes.push_back(all_boxes[z]);
  const LegCost leg{start, goal, turns};
  const double tested = clearance * (1 - kTangentSlack);
  const auto clear_of_all = [&](const P& a, const P& b) {
    for (std::size_t z = 0; z < zones.size(); ++z)
      if (box_meets(boxes[z], a, b) && !keeps_clear(a, b, zones[z], tested)) return false;
    return true;
  };
  std::vector<Node> nodes{{start, -1}, {goal, -1}};
  const std::vector<Node> inflation = inflation_nodes(zones, clearance);
  std::vector<bool> kept(inflation.size());
  for (std::size_t k = 0; k < inflation.size(); ++k) kept[k] = clear_of_all(inflation[k].at, inflation[k].at);
  // Each node's polygon neighbours, where both are nodes too (beside a dropped one, in a gap
  // between overlapping inflations, every edge is searched).
  std::vector<std::optional<std::pair<P, P>>> neighbours(2);
  for (std::size_t k = 0; k < inflation.size(); ++k) {
    if (!kept[k]) continue;
    const Node& node = inflation[k];
    nodes.push_back(node);
    neighbours.emplace_back();
    if (tangent_only && node.prev >= 0 && kept[node.prev] && kept[node.next])
      neighbours.back() = std::pair{inflation[node.prev].at, inflation[node.next].at};
  }
  const std::size_t n = nodes.size();
  const auto tangent = [&](std::size_t i, std::size_t j) {
    const auto at = [&](std::size_t k, std::size_t other) {
      return !neighbours[k] || tangent_at(nodes[k].at, neighbours[k]->first, neighbours[k]->second, nodes[other].at);
    };
    return at(i, j) && at(j, i);
  };
  std::vector<signed char> seen(n * n, -1);  // the edge tests, made as the search needs them
  const auto visible = [&](std::size_t i, std::size_t j) {
    signed char& s = seen[std::min(i, j) * n + std::max(i, j)];
    if (s < 0) s = clear_of_all(nodes[i].at, nodes[j].at) ? 1 : 0;
    return s == 1;
  };
  const RayFrame frame(start, goal, all_zones);

  struct Label {
    double g;
    std::size_t node;
    long parent;  // index into `settled`, -1 for the start
  };
  struct Settled {
    Label label;
    std::vector<int> signature;
  };
  std::vector<Settled> settled;
  std::vector<std::vector<long>> at_node(n);
  using Item = std::tuple<double, long, Label>;  // (g + distance to goal, push order, label)
  const auto later = [](const Item& a, const Item& b) {
    return std::get<0>(a) != std::get<0>(b) ? std::get<0>(a) > std::get<0>(b) : std::get<1>(a) > std::get<1>(b);
  };
  std::priority_queue<Item, std::vector<Item>, decltype(later)> open(later);
  long pushed = 0;
  open.push({length(goal - start), pushed++, Label{0, 0, -1}});
  RouteSearch out;
  while (!open.empty() && static_cast<int>(out.routes.size()) < count && static_cast<long>(settled.size()) < kMaxSettled) {
    const Label label = std::get<2>(open.top());
    open.pop();
    std::vector<int> signature(all_zones.size(), 0);
    if (label.parent >= 0) {
      signature = settled[label.parent].signature;
      frame.add_crossings(nodes[settled[label.parent].label.node].at, nodes[label.node].at, signature);
      if (std::any_of(signature.begin(), signature.end(), [](int s) { return s < 0 || s > 1; })) continue;
    }
    auto& here = at_node[label.node];
    if (static_cast<int>(here.size()) >= count) continue;
    if (std::any_of(here.begin(), here.end(), [&](long k) { return settled[k].signature == signature; })) continue;
    here.push_back(static_cast<long>(settled.size()));
    settled.push_back({label, std::move(signature)});
    const long self = static_cast<long>(settled.size()) - 1;
    if (label.node == 1) {
      Route r;
      r.length = label.g;
      r.signature = settled[self].signature;
      for (long k = settled[self].label.parent; k > 0; k = settled[k].label.parent) r.corners.push_back(nodes[settled[k].label.node].at);
      std::reverse(r.corners.begin(), r.corners.end());
      out.routes.push_back(std::move(r));
      continue;
    }
    for (std::size_t j = 1; j < n; ++j) {
      if (j == label.node || static_cast<int>(at_node[j].size()) >= count || !tangent(label.node, j) || !visible(label.node, j))
        continue;
      const double g = label.g + leg(nodes[label.node].at, nodes[j].at, label.node == 0, j == 1);
      open.push({g + length(goal - nodes[j].at), pushed++, Label{g, j, self}});
    }
  }
  if (!out.routes.empty()) return out;
  // No route: the end with the smaller free region is enclosed; name what blocks its sight lines.
  const auto reachable = [&](std::size_t from) {
    std::vector<bool> in(n, false);
    std::vector<std::size_t> stack{from};
    in[from] = true;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      for (std::size_t j = 0; j < n; ++j)
        if (!in[j] && visible(i, j)) { in[j] = true; stack.push_back(j); }
    }
    return in;
  };
  const std::vector<bool> from_start = reachable(0), from_goal = reachable(1);
  const auto size = [](const std::vector<bool>& v) { return std::count(v.begin(), v.end(), true); };
  const std::vector<bool>& enclosed = size(from_goal) < size(from_start) ? from_goal : from_start;
  std::vector<bool> closing(zones.size(), false);
  for (std::size_t i = 0; i < n; ++i) {
    if (!enclosed[i]) continue;
    for (std::size_t j = 0; j < n; ++j) {
      if (enclosed[j]) continue;
      int nearest = -1;
      double nearest_distance = INFINITY;
      for (int z = 0; z < static_cast<int>(zones.size()); ++z) {
        if (keeps_clear(nodes[i].at, nodes[j].at, zones[z], tested)) continue;
        const double d = signed_distance_estimate(nodes[i].at, zones[z]);
        if (d < nearest_distance) { nearest_distance = d; nearest = z; }
      }
      if (nearest >= 0) closing[nearest] = true;
    }
  }
  for (int z = 0; z < static_cast<int>(zones.size()); ++z)
    if (closing[z]) out.closing_zones.push_back(among[z]);
  return out;
}

}  // namespace

RouteSearch search_routes(const Complex<double>& start, const Complex<double>& goal, std::span<const Zone> zones,
                          double clearance, int count, const std::optional<RouteTurns>& turns) {
  // Zones join the search as its routes meet them (first those across the straight line), then
  // every zone that reaches into the ellipse holding all paths no longer than the count-th route
  // (every zone when fewer routes are found), until neither adds one: then every route of length
  // up to the count-th lies among the zones searched and keeps the clearance from the others, so
  // the routes are those the search among all zones finds (their classes are signed over all
  // zones). Without a route every zone joins, and the search among all, over every visible edge,
  // proves the blockage and names it.
  const double tested = clearance * (1 - kTangentSlack);
  std::vector<std::array<double, 4>> boxes;
  for (const Zone& z : zones) boxes.push_back(grown_box(z, clearance));
  std::vector<bool> in(zones.size(), false);
  std::vector<int> among;
  const auto add_if = [&](auto&& joins) {
    bool added = false;
    for (std::size_t z = 0; z < zones.size(); ++z)
      if (!in[z] && joins(z)) {
        in[z] = true;
        among.push_back(static_cast<int>(z));
        added = true;
      }
    return added;
  };
  const auto add_meeting = [&](const P& a, const P& b) {
    return add_if([&](std::size_t z) { return box_meets(boxes[z], a, b) && !keeps_clear(a, b, zones[z], tested); });
  };
  add_meeting(start, goal);
  for (;;) {
    std::sort(among.begin(), among.end());
    RouteSearch found = search_among(start, goal, zones, boxes, among, clearance, count, turns, true);
    bool added = false;
    for (const Route& r : found.routes) {
      P from = start;
      for (const P& corner : r.corners) added = add_meeting(from, corner) || added, from = corner;
      added = add_meeting(from, goal) || added;
    }
    if (!added) {
      const double bound = static_cast<int>(found.routes.size()) >= count ? found.routes[count - 1].length : INFINITY;
      added = add_if([&](std::size_t z) { return least_focal_sum(zones[z], start, goal, clearance) <= bound; });
    }
    if (!added) return found.routes.empty() ? search_among(start, goal, zones, boxes, among, clearance, count, turns, false) : found;
  }
}

Route pull_taut(const Route& route, const Complex<double>& start, const Complex<double>& goal, std::span<const Zone> zones,
                double clearance, const std::optional<RouteTurns>& turns) {
  const LegCost leg{start, goal, turns};
  const RayFrame frame(start, goal, zones);
  std::vector<P> points{start};
  points.insert(points.end(), route.corners.begin(), route.corners.end());
  points.push_back(goal);
  const auto crossings = [&](std::size_t from, std::size_t to) {  // along the polyline points[from..to]
    std::vector<int> s(zones.size(), 0);
    for (std::size_t k = from; k < to; ++k) frame.add_crossings(points[k], points[k + 1], s);
    return s;
  };
  const std::size_t last = points.size() - 1;
  const auto cost = [&](std::size_t from, std::size_t to) { return leg(points[from], points[to], from == 0, to == last); };
  const auto shortcut_keeps_class = [&](std::size_t from, std::size_t to) {
    std::vector<int> s(zones.size(), 0);
    frame.add_crossings(points[from], points[to], s);
    if (s != crossings(from, to) ||
        !std::all_of(zones.begin(), zones.end(), [&](const Zone& z) { return keeps_clear(points[from], points[to], z, clearance); }))
      return false;
    if (!turns || (from != 0 && to != last)) return true;
    double along = 0;
    for (std::size_t k = from; k < to; ++k) along += cost(k, k + 1);
    return cost(from, to) <= along * (1 + 1e-12);
  };
  Route out;
  out.signature = route.signature;
  // From each kept point, the farthest later point it sees within the class.
  for (std::size_t i = 0; i + 1 < points.size();) {
    std::size_t next = i + 1;
    for (std::size_t j = points.size() - 1; j > i + 1; --j)
      if (shortcut_keeps_class(i, j)) { next = j; break; }
    out.length += cost(i, next);
    if (next + 1 < points.size()) out.corners.push_back(points[next]);
    i = next;
  }
  return out;
}

std::vector<Pose> via_poses(const Route& route, const Complex<double>& start, const Complex<double>& goal, double merge_spacing,
                            double merge_turn) {
  std::vector<P> points{start};
  points.insert(points.end(), route.corners.begin(), route.corners.end());
  points.push_back(goal);
  const auto turn_at = [&](std::size_t k) {  // the route's turning angle at points[k]
    const P in = points[k] - points[k - 1], out = points[k + 1] - points[k];
    return std::abs(std::atan2(in.re * out.im - in.im * out.re, in.re * out.re + in.im * out.im));
  };
  std::vector<Pose> out;
  // Runs of corners each closer than merge_spacing to the next (a wrap round one zone, its
  // inflation's polygon), turning at most merge_turn in all, become one pose: the middle of the
  // run's polyline, heading along it there (tangent to the inflation, whose polygon
  // circumscribes it).
  for (std::size_t first = 1; first + 1 < points.size();) {
    std::size_t last = first;
    double turn = turn_at(first);
    while (last + 2 < points.size() && length(points[last + 1] - points[last]) < merge_spacing && turn + turn_at(last + 1) <= merge_turn)
      turn += turn_at(++last);
    if (first == last) {
      const P in = points[first] - points[first - 1], out_dir = points[first + 1] - points[first];
      const P bisector = in / length(in) + out_dir / length(out_dir);
      out.push_back({points[first].re, points[first].im, std::atan2(bisector.im, bisector.re)});
    } else {
      double half = 0;
      for (std::size_t k = first; k < last; ++k) half += 0.5 * length(points[k + 1] - points[k]);
      std::size_t k = first;
      for (; k + 1 < last && length(points[k + 1] - points[k]) < half; ++k) half -= length(points[k + 1] - points[k]);
      const P edge = points[k + 1] - points[k];
      const double edge_length = length(edge);
      const P at = points[k] + (half / edge_length) * edge;
      // At a corner (the middle of a symmetric wrap), along the bisector of its edges.
      constexpr double kAtCorner = 1e-9;
      P along = edge / edge_length;
      if (half >= (1 - kAtCorner) * edge_length && k + 1 < last) along += (points[k + 2] - points[k + 1]) / length(points[k + 2] - points[k + 1]);
      else if (half <= kAtCorner * edge_length && k > first) along += (points[k] - points[k - 1]) / length(points[k] - points[k - 1]);
      out.push_back({at.re, at.im, std::atan2(along.im, along.re)});
    }
    first = last + 1;
  }
  return out;
}

}  // namespace phplan
