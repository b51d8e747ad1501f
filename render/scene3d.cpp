#include "scene3d.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <tuple>

#include "mesh.h"
#include "mesh3d.h"
#include "rasterize.h"
#include "tessellate.h"
#include "text.h"
#include "ticks.h"

namespace phplan::render {
namespace {

// The camera: azimuth and elevation of the direction it looks from (matplotlib's default view).
constexpr double azimuth_deg = -60, elevation_deg = 30;
// The vertical range is exaggerated by 1, 2, 5, 10, ... until it is about this share of the
// horizontal one, so a few hundred metres of altitude over kilometres of ground stay readable.
constexpr double target_height_ratio = 0.4;
constexpr double xy_margin = 0.04, z_margin = 0.12;  // of the spans, each side
constexpr double open_end_share = 0.3;
constexpr double fade_share = 0.2;  // of the range: how long an open end takes to fade out
constexpr double fit_share = 0.9;                     // of the plot area the scene's box fills
constexpr int tube_sides = 14, sphere_slices = 16, sphere_stacks = 10, disc_sides = 96;
constexpr double line_depth_bias = 1e-3;  // lines drawn on faces (grid, edges) win the depth test
constexpr int title_font = 18, tick_font = 12, label_font = 13, legend_font = 12;
constexpr int legend_padding = 6, legend_swatch = 22, legend_gap = 6, legend_row = 18;
constexpr Rgba ground_fill{247, 247, 247, 255}, grid_color{222, 222, 222, 255}, wall_grid_color{232, 232, 232, 255};
constexpr Rgba box_edge{150, 150, 150, 255}, axis_color{64, 64, 64, 255}, text_color{34, 34, 34, 255};
constexpr Rgba legend_fill{255, 255, 255, 224}, legend_border{176, 176, 176, 255};

struct V3 {
  double x = 0, y = 0, z = 0;
};
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double norm(V3 a) { return std::sqrt(dot(a, a)); }
V3 unit(V3 a) { return (1 / norm(a)) * a; }

struct PrismCommand { std::vector<Point> footprint; double floor, ceiling; Rgba fill; bool round; };
struct TubeCommand { std::vector<Point3> points; Rgba color; double radius_px; };
struct MarkerCommand { Point3 position; Marker3 shape; Rgba color; double size_px; };
struct LabelCommand { Point3 position; std::string text; Rgba color; double size_px; };
struct LegendEntry { std::string label; Rgba color; };

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
  bool empty() const { return lo > hi; }
};

// The largest of 1, 2, 5, 10, 20, ... not above `value` (1 below 1).
double nice_floor(double value) {
  if (!(value > 1)) return 1;
  const double magnitude = std::pow(10.0, std::floor(std::log10(value)));
  const double fraction = value / magnitude;
  return (fraction >= 5 ? 5 : fraction >= 2 ? 2 : 1) * magnitude;
}

std::uint8_t channel(double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0))); }
Rgba shaded(Rgba c, double shade, double alpha_factor = 1) {
  return {channel(c.r * shade), channel(c.g * shade), channel(c.b * shade), channel(c.a * alpha_factor)};
}
Rgba mixed_with_white(Rgba c, double white) {
  const auto mix = [&](std::uint8_t v) { return channel(v + (255 - v) * white); };
  return {mix(c.r), mix(c.g), mix(c.b), 255};
}

void require(bool condition, const char* message) {
  if (!condition) throw std::runtime_error(std::string("render: ") + message);
}
bool finite(Point3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

}  // namespace

struct Scene3D::Impl {
  int width, height;
  Rgba background;
  std::string title, xlabel = "x", ylabel = "y", zlabel = "z";
  std::vector<PrismCommand> prisms;
  std::vector<TubeCommand> tubes;
  std::vector<MarkerCommand> markers;
  std::vector<LabelCommand> labels;
  std::vector<LegendEntry> legend;

  // Layout results.
  bool laid_out = false;
  double xmin = 0, xmax = 1, ymin = 0, ymax = 1, zlo = 0, zhi = 1;
  double exaggeration = 1, fade = 0;  // fade: the length (world z) over which an open end fades
  V3 right, up, forward, light;
  double scale = 1, u_center = 0, v_center = 0, depth_min = 0, depth_max = 1;
  Viewport plot, legend_box;
  std::vector<LegendEntry> shown_legend;  // what fits the figure's height

  void lay_out(GlyphAtlas& atlas);

  // Drawing space: world x, y and the exaggerated height above the ground.
  V3 scaled(Point3 p) const { return {p.x, p.y, (p.z - zlo) * exaggeration}; }
  Point pixel(V3 s) const {
    return {plot.x + plot.width / 2.0 + (dot(s, right) - u_center) * scale,
            plot.y + plot.height / 2.0 - (dot(s, up) - v_center) * scale};
  }
  float ndc_depth(V3 s, double bias = 0) const {
    const double d = -0.98 + 1.96 * (dot(s, forward) - depth_min) / (depth_max - depth_min) - bias;
    return static_cast<float>(std::clamp(d, -0.999, 0.999));
  }
  Vertex3 vertex(V3 s, Rgba c, double bias = 0) const {
    const Point p = pixel(s);
    return {static_cast<float>(p.x), static_cast<float>(p.y), ndc_depth(s, bias), {c.r, c.g, c.b, c.a}};
  }
  // Lambert shading with an ambient floor; translucent faces are lit from both sides.
  Rgba lit(Rgba c, V3 normal, double alpha_factor = 1) const {
    const double facing = dot(unit(normal), light);
    const double shade = c.a == 255 ? 0.38 + 0.62 * std::max(0.0, facing) : 0.72 + 0.28 * std::abs(facing);
    return shaded(c, shade, alpha_factor);
  }
  // A screen-space direction of a world direction (orthographic: the same everywhere).
  Point screen_direction(V3 w) const {
    const double dx = dot(w, right), dy = -dot(w, up), n = std::hypot(dx, dy);
    return {dx / n, dy / n};
  }

  void quad(Mesh3D& mesh, const Vertex3& a, const Vertex3& b, const Vertex3& c, const Vertex3& d) const {
    mesh.triangle(a, b, c);
    mesh.triangle(a, c, d);
  }
  // A line of `width_px` between two world points, depth-tested (a thin quad facing the camera).
  void line(Mesh3D& mesh, V3 a, V3 b, double width_px, Rgba ca, Rgba cb) const {
    const Point pa = pixel(a), pb = pixel(b);
    const double dx = pb.x - pa.x, dy = pb.y - pa.y, n = std::hypot(dx, dy);
    if (n < 1e-9) return;
    const double ox = -dy / n * width_px / 2, oy = dx / n * width_px / 2;
    const auto at = [&](Point p, V3 s, Rgba c, double sign) {
      return Vertex3{static_cast<float>(p.x + sign * ox), static_cast<float>(p.y + sign * oy),
                     ndc_depth(s, line_depth_bias), {c.r, c.g, c.b, c.a}};
    };
    quad(mesh, at(pa, a, ca, 1), at(pb, b, cb, 1), at(pb, b, cb, -1), at(pa, a, ca, -1));
  }

  void draw_ground_and_axes(Mesh3D& mesh, Mesh& overlay, GlyphAtlas& atlas) const;
  void draw_prism(Mesh3D& mesh, const PrismCommand& prism) const;
  void draw_tube(Mesh3D& mesh, const TubeCommand& tube) const;
  void draw_marker(Mesh3D& mesh, const MarkerCommand& marker) const;
  void draw_overlay(Mesh& overlay, GlyphAtlas& atlas) const;
  void text_centred(Mesh& overlay, GlyphAtlas& atlas, Point at, const std::string& text, int size, Rgba color,
                    Anchor anchor = Anchor::center) const {
    const LineMetrics m = atlas.metrics(size);
    draw_text(overlay, atlas, {at.x, at.y + (m.ascent - m.descent) / 2.0}, text, size, color, anchor);
  }
};

void Scene3D::Impl::lay_out(GlyphAtlas& atlas) {
  Range x, y, z;
  for (const PrismCommand& p : prisms) {
    for (const Point& v : p.footprint) x.add(v.x), y.add(v.y);
    for (double limit : {p.floor, p.ceiling})
      if (std::isfinite(limit)) z.add(limit);
  }
  for (const TubeCommand& t : tubes)
    for (const Point3& p : t.points) x.add(p.x), y.add(p.y), z.add(p.z);
  for (const MarkerCommand& m : markers) x.add(m.position.x), y.add(m.position.y), z.add(m.position.z);
  for (const LabelCommand& l : labels) x.add(l.position.x), y.add(l.position.y);
  if (x.empty()) x.add(0), x.add(1), y.add(0), y.add(1);
  const double horizontal = std::max({x.hi - x.lo, y.hi - y.lo, 1e-9});
  if (z.empty()) z.add(0);
  double vertical = z.hi - z.lo;
  if (vertical <= 1e-9 * horizontal) {
    // Level: a slab about the one altitude, as tall as the exaggeration would make it.
    vertical = target_height_ratio * horizontal;
    const double middle = (z.lo + z.hi) / 2;
    z = {middle - vertical / 2, middle + vertical / 2};
  }
  // A zone open upwards (downwards) shows at least this share of the range above its floor
  // (below its ceiling), so that it reads as a solid that goes on, not as a thin slab.
  for (const PrismCommand& p : prisms) {
    if (std::isfinite(p.floor) && !std::isfinite(p.ceiling)) z.add(p.floor + open_end_share * vertical);
    if (!std::isfinite(p.floor) && std::isfinite(p.ceiling)) z.add(p.ceiling - open_end_share * vertical);
  }
  vertical = z.hi - z.lo;
  exaggeration = nice_floor(target_height_ratio * horizontal / vertical);
  xmin = x.lo - xy_margin * horizontal, xmax = x.hi + xy_margin * horizontal;
  ymin = y.lo - xy_margin * horizontal, ymax = y.hi + xy_margin * horizontal;
  fade = fade_share * vertical;
  zlo = z.lo - z_margin * vertical, zhi = z.hi + z_margin * vertical;

  const double azimuth = azimuth_deg * std::numbers::pi / 180, elevation = elevation_deg * std::numbers::pi / 180;
  forward = -1 * V3{std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation)};
  right = unit({forward.y, -forward.x, 0});
  up = cross(right, forward);
  light = unit(-0.5 * forward + 0.7 * up - 0.45 * right);

  Range u, v, d;
  for (double cx : {xmin, xmax})
    for (double cy : {ymin, ymax})
      for (double cz : {zlo, zhi}) {
        const V3 s = scaled({cx, cy, cz});
        u.add(dot(s, right)), v.add(dot(s, up)), d.add(dot(s, forward));
      }
  const auto fitted_scale = [&](const Viewport& area) {
    return fit_share * std::min(area.width / (u.hi - u.lo), area.height / (v.hi - v.lo));
  };
  // The legend goes in a column at the right or in a band at the top, whichever leaves the
  // scene larger (the right column on a tie); the scene fills what is left.
  // Entries past the figure's height are left out, the last row saying how many.
  const int top = title.empty() ? 20 : 44;
  const std::size_t max_rows = static_cast<std::size_t>(std::max(1, (height - top - 2 * legend_padding - 16) / legend_row));
  shown_legend = legend;
  if (shown_legend.size() > max_rows) {
    const std::size_t left_out = shown_legend.size() - (max_rows - 1);
    shown_legend.resize(max_rows - 1);
    shown_legend.push_back({"and " + std::to_string(left_out) + " more", background});
  }
  int legend_width = 0;
  for (const LegendEntry& e : shown_legend)
    legend_width = std::max(legend_width, 2 * legend_padding + legend_swatch + legend_gap + atlas.text_width(e.label, legend_font));
  legend_width = std::min(legend_width, width * 2 / 5);  // longer labels run past the box
  const int legend_height = 2 * legend_padding + static_cast<int>(shown_legend.size()) * legend_row;
  constexpr int left = 60, bottom = 60, right_margin = 50;
  plot = {left, top + 10, width - right_margin - left, height - top - 10 - bottom};
  legend_box = {};
  if (!legend.empty()) {
    const Viewport beside{left, top + 10, width - 16 - legend_width - 40 - left, height - top - 10 - bottom};
    const Viewport below{left, top + legend_height + 20, width - right_margin - left, height - top - legend_height - 20 - bottom};
    const bool use_top = below.height > 0 && (beside.width <= 0 || fitted_scale(below) > fitted_scale(beside));
    plot = use_top ? below : beside;
    legend_box = use_top ? Viewport{16, top, legend_width, legend_height}
                         : Viewport{width - 16 - legend_width, top, legend_width, legend_height};
  }
  require(plot.width > 0 && plot.height > 0, "a 3D view needs a larger figure");
  scale = fitted_scale(plot);
  u_center = (u.lo + u.hi) / 2, v_center = (v.lo + v.hi) / 2;
  // Room in depth for what sticks out of the box: tube walls and markers (a few pixels).
  const double room = 40 / scale + 0.02 * (d.hi - d.lo);
  depth_min = d.lo - room, depth_max = d.hi + room;
  laid_out = true;
}

void Scene3D::Impl::draw_ground_and_axes(Mesh3D& mesh, Mesh& overlay, GlyphAtlas& atlas) const {
  const auto s = [&](double x, double y, double z) { return scaled({x, y, z}); };
  const Vertex3 g0 = vertex(s(xmin, ymin, zlo), ground_fill), g1 = vertex(s(xmax, ymin, zlo), ground_fill),
                g2 = vertex(s(xmax, ymax, zlo), ground_fill), g3 = vertex(s(xmin, ymax, zlo), ground_fill);
  quad(mesh, g0, g1, g2, g3);

  const Point px = pixel(s(xmin, ymin, zlo)), qx = pixel(s(xmax, ymin, zlo));
  const Point qy = pixel(s(xmax, ymax, zlo)), qz = pixel(s(xmin, ymin, zhi));
  const auto count = [](Point a, Point b, double spacing) {
    return std::max(2, static_cast<int>(std::lround(std::hypot(b.x - a.x, b.y - a.y) / spacing)));
  };
  const Ticks x_ticks = nice_ticks(xmin, xmax, count(px, qx, 110));
  const Ticks y_ticks = nice_ticks(ymin, ymax, count(qx, qy, 110));
  const Ticks z_ticks = nice_ticks(zlo, zhi, count(px, qz, 60));
  // Ground grid, and altitude lines on the two back walls (the far corner is xmin, ymax).
  for (double v : x_ticks.values) line(mesh, s(v, ymin, zlo), s(v, ymax, zlo), 1, grid_color, grid_color);
  for (double v : y_ticks.values) line(mesh, s(xmin, v, zlo), s(xmax, v, zlo), 1, grid_color, grid_color);
  for (double v : z_ticks.values) {
    line(mesh, s(xmin, ymin, v), s(xmin, ymax, v), 1, wall_grid_color, wall_grid_color);
    line(mesh, s(xmin, ymax, v), s(xmax, ymax, v), 1, wall_grid_color, wall_grid_color);
  }
  line(mesh, s(xmin, ymax, zlo), s(xmin, ymax, zhi), 1, box_edge, box_edge);
  line(mesh, s(xmin, ymax, zlo), s(xmax, ymax, zlo), 1, box_edge, box_edge);
  line(mesh, s(xmin, ymin, zlo), s(xmin, ymax, zlo), 1, box_edge, box_edge);
  // The three axes: x along the front edge, y along the right edge, z up the front-left corner.
  line(mesh, s(xmin, ymin, zlo), s(xmax, ymin, zlo), 1.5, axis_color, axis_color);
  line(mesh, s(xmax, ymin, zlo), s(xmax, ymax, zlo), 1.5, axis_color, axis_color);
  line(mesh, s(xmin, ymin, zlo), s(xmin, ymin, zhi), 1.5, axis_color, axis_color);

  const auto ticks = [&](const Ticks& t, auto point_at, Point outward, const std::string& name, Point name_at) {
    const Anchor anchor = outward.x < -0.3 ? Anchor::right : outward.x > 0.3 ? Anchor::left : Anchor::center;
    for (double v : t.values) {
      const Point p = point_at(v);
      stroke_polyline(overlay, {p, {p.x + 6 * outward.x, p.y + 6 * outward.y}}, false, 1.2, {}, axis_color);
      text_centred(overlay, atlas, {p.x + 10 * outward.x, p.y + 10 * outward.y + (anchor == Anchor::center ? 6 : 0)},
                   tick_label(v, t.decimals), tick_font, text_color, anchor);
    }
    text_centred(overlay, atlas, name_at, name, label_font, text_color, Anchor::center);
  };
  const Point out_x = screen_direction({0, -1, 0}), out_y = screen_direction({1, 0, 0});
  const Point mid_x = pixel(s((xmin + xmax) / 2, ymin, zlo)), mid_y = pixel(s(xmax, (ymin + ymax) / 2, zlo));
  ticks(x_ticks, [&](double v) { return pixel(s(v, ymin, zlo)); }, out_x, xlabel,
        {mid_x.x + 42 * out_x.x, mid_x.y + 42 * out_x.y});
  ticks(y_ticks, [&](double v) { return pixel(s(xmax, v, zlo)); }, out_y, ylabel,
        {mid_y.x + 42 * out_y.x, mid_y.y + 42 * out_y.y});
  const std::string z_name =
      exaggeration > 1 ? zlabel + " (vertical ×" + tick_label(exaggeration, 0) + ")" : zlabel;
  ticks(z_ticks, [&](double v) { return pixel(s(xmin, ymin, v)); }, {-1, 0}, z_name, {qz.x, qz.y - 16});
}

void Scene3D::Impl::draw_prism(Mesh3D& mesh, const PrismCommand& prism) const {
  const bool open_floor = !std::isfinite(prism.floor), open_ceiling = !std::isfinite(prism.ceiling);
  const double bottom = open_floor ? zlo : std::max(prism.floor, zlo);
  const double top = open_ceiling ? zhi : std::min(prism.ceiling, zhi);
  if (!(top > bottom)) return;
  const std::vector<Point>& f = prism.footprint;
  const std::size_t n = f.size();
  if (n < 3) return;
  double twice_area = 0;
  for (std::size_t i = 0; i < n; ++i) twice_area += f[i].x * f[(i + 1) % n].y - f[(i + 1) % n].x * f[i].y;
  if (twice_area == 0) return;
  const double orientation = twice_area > 0 ? 1 : -1;

  // Wall levels with the share of the fill's alpha they keep: an open end fades to nothing.
  const double band = std::min(fade, (top - bottom) / 2);
  std::vector<std::pair<double, double>> levels{{bottom, open_floor ? 0.0 : 1.0}};
  if (open_floor) levels.push_back({bottom + band, 1});
  if (open_ceiling) levels.push_back({top - band, 1});
  levels.push_back({top, open_ceiling ? 0.0 : 1.0});

  const auto outward = [&](std::size_t i, std::size_t j) {
    return V3{orientation * (f[j].y - f[i].y), -orientation * (f[j].x - f[i].x), 0};
  };
  const auto vertex_normal = [&](std::size_t i) {  // round footprints: smooth walls
    const V3 a = unit(outward((i + n - 1) % n, i)), b = unit(outward(i, (i + 1) % n));
    return a + b;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const V3 face = outward(i, j);
    const V3 ni = prism.round ? vertex_normal(i) : face, nj = prism.round ? vertex_normal(j) : face;
    for (std::size_t k = 0; k + 1 < levels.size(); ++k) {
      const auto [z0, a0] = levels[k];
      const auto [z1, a1] = levels[k + 1];
      quad(mesh, vertex(scaled({f[i].x, f[i].y, z0}), lit(prism.fill, ni, a0)),
           vertex(scaled({f[j].x, f[j].y, z0}), lit(prism.fill, nj, a0)),
           vertex(scaled({f[j].x, f[j].y, z1}), lit(prism.fill, nj, a1)),
           vertex(scaled({f[i].x, f[i].y, z1}), lit(prism.fill, ni, a1)));
    }
  }
  const std::vector<std::array<Point, 3>> cap = triangulate_polygon(f);
  for (const auto& [level, is_open, normal_z] :
       {std::tuple{bottom, open_floor, -1.0}, std::tuple{top, open_ceiling, 1.0}}) {
    if (is_open) continue;
    const Rgba c = lit(prism.fill, {0, 0, normal_z});
    for (const auto& [a, b, d] : cap)
      mesh.triangle(vertex(scaled({a.x, a.y, level}), c), vertex(scaled({b.x, b.y, level}), c),
                    vertex(scaled({d.x, d.y, level}), c));
  }

  // Edges: rims of the closed ends; for polygons also the vertical edges, fading like the walls.
  const Rgba edge = shaded({prism.fill.r, prism.fill.g, prism.fill.b, 255}, 0.75);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (!open_floor) line(mesh, scaled({f[i].x, f[i].y, bottom}), scaled({f[j].x, f[j].y, bottom}), 1.2, edge, edge);
    if (!open_ceiling) line(mesh, scaled({f[i].x, f[i].y, top}), scaled({f[j].x, f[j].y, top}), 1.2, edge, edge);
    if (prism.round) continue;
    for (std::size_t k = 0; k + 1 < levels.size(); ++k)
      line(mesh, scaled({f[i].x, f[i].y, levels[k].first}), scaled({f[i].x, f[i].y, levels[k + 1].first}), 1.2,
           shaded(edge, 1, levels[k].second), shaded(edge, 1, levels[k + 1].second));
  }
}

void Scene3D::Impl::draw_tube(Mesh3D& mesh, const TubeCommand& tube) const {
  std::vector<V3> p;
  const double same = 1e-9 * std::max(xmax - xmin, ymax - ymin);
  for (const Point3& q : tube.points) {
    const V3 s = scaled(q);
    if (p.empty() || norm(s - p.back()) > same) p.push_back(s);
  }
  // The shadow on the ground, under everything.
  const Rgba shadow = mixed_with_white(tube.color, 0.6);
  for (std::size_t i = 0; i + 1 < p.size(); ++i)
    line(mesh, {p[i].x, p[i].y, 0}, {p[i + 1].x, p[i + 1].y, 0}, 1.5, shadow, shadow);
  if (p.size() < 2) return;

  const double radius = tube.radius_px / scale;
  const std::size_t n = p.size();
  // Frames carried along by projection (a discrete parallel transport): no twist between rings.
  std::vector<V3> tangent(n), normal(n);
  for (std::size_t i = 0; i < n; ++i) tangent[i] = unit(p[std::min(i + 1, n - 1)] - p[i == 0 ? 0 : i - 1]);
  const V3 seed = std::abs(tangent[0].z) < 0.9 ? V3{0, 0, 1} : V3{1, 0, 0};
  normal[0] = unit(cross(tangent[0], seed));
  for (std::size_t i = 1; i < n; ++i) {
    const V3 carried = normal[i - 1] - dot(normal[i - 1], tangent[i]) * tangent[i];
    normal[i] = norm(carried) > 1e-6 ? unit(carried) : unit(cross(tangent[i], seed));
  }
  const auto ring_point = [&](std::size_t i, int k, V3& direction) {
    const double a = 2 * std::numbers::pi * k / tube_sides;
    direction = std::cos(a) * normal[i] + std::sin(a) * cross(tangent[i], normal[i]);
    return p[i] + radius * direction;
  };
  for (std::size_t i = 0; i + 1 < n; ++i)
    for (int k = 0; k < tube_sides; ++k) {
      V3 d00, d01, d10, d11;
      const V3 a = ring_point(i, k, d00), b = ring_point(i, k + 1, d01);
      const V3 c = ring_point(i + 1, k + 1, d11), d = ring_point(i + 1, k, d10);
      quad(mesh, vertex(a, lit(tube.color, d00)), vertex(b, lit(tube.color, d01)), vertex(c, lit(tube.color, d11)),
           vertex(d, lit(tube.color, d10)));
    }
  for (std::size_t end : {std::size_t{0}, n - 1}) {
    const V3 cap_normal = end == 0 ? -1 * tangent[0] : tangent[n - 1];
    const Vertex3 centre = vertex(p[end], lit(tube.color, cap_normal));
    for (int k = 0; k < tube_sides; ++k) {
      V3 unused;
      mesh.triangle(centre, vertex(ring_point(end, k, unused), lit(tube.color, cap_normal)),
                    vertex(ring_point(end, k + 1, unused), lit(tube.color, cap_normal)));
    }
  }
}

void Scene3D::Impl::draw_marker(Mesh3D& mesh, const MarkerCommand& marker) const {
  const V3 c = scaled(marker.position);
  const double r = marker.size_px / 2 / scale;
  const Rgba drop = mixed_with_white(marker.color, 0.35);
  line(mesh, c, {c.x, c.y, 0}, 1, drop, drop);
  if (marker.shape == Marker3::sphere) {
    const auto at = [&](int stack, int slice) {
      const double polar = std::numbers::pi * stack / sphere_stacks, around = 2 * std::numbers::pi * slice / sphere_slices;
      return V3{std::sin(polar) * std::cos(around), std::sin(polar) * std::sin(around), std::cos(polar)};
    };
    for (int i = 0; i < sphere_stacks; ++i)
      for (int j = 0; j < sphere_slices; ++j) {
        const V3 a = at(i, j), b = at(i, j + 1), d = at(i + 1, j + 1), e = at(i + 1, j);
        quad(mesh, vertex(c + r * a, lit(marker.color, a)), vertex(c + r * b, lit(marker.color, b)),
             vertex(c + r * d, lit(marker.color, d)), vertex(c + r * e, lit(marker.color, e)));
      }
    return;
  }
  const double h = r * 0.85;
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-1.0, 1.0}) {
      V3 n{}, u{}, v{};
      (axis == 0 ? n.x : axis == 1 ? n.y : n.z) = side;
      (axis == 0 ? u.y : axis == 1 ? u.z : u.x) = 1;
      v = cross(n, u);
      const Rgba colour = lit(marker.color, n);
      quad(mesh, vertex(c + h * (n - u - v), colour), vertex(c + h * (n + u - v), colour),
           vertex(c + h * (n + u + v), colour), vertex(c + h * (n - u + v), colour));
    }
}

void Scene3D::Impl::draw_overlay(Mesh& overlay, GlyphAtlas& atlas) const {
  for (const LabelCommand& l : labels)
    text_centred(overlay, atlas, pixel(scaled(l.position)), l.text, text_pixel_size(l.size_px), l.color);
  if (!title.empty())
    draw_text(overlay, atlas, {width / 2.0, 6.0 + atlas.metrics(title_font).ascent}, title, title_font, text_color,
              Anchor::center);
  if (shown_legend.empty()) return;
  const Viewport& b = legend_box;
  framed_box(overlay, b, legend_fill, legend_border);
  for (std::size_t i = 0; i < shown_legend.size(); ++i) {
    const double middle = b.y + legend_padding + (i + 0.5) * legend_row;
    const double sx = b.x + legend_padding;
    fill_rect(overlay, sx, middle - 5, sx + legend_swatch, middle + 5, shown_legend[i].color);
    text_centred(overlay, atlas, {sx + legend_swatch + legend_gap, middle}, shown_legend[i].label, legend_font, text_color,
                 Anchor::left);
  }
}

// ---- public API ----

Scene3D::Scene3D(int width, int height, Rgba background) : impl_(std::make_shared<Impl>()) {
  const Figure size_check(width, height);  // the same limits as Figure's, checked there
  impl_->width = width, impl_->height = height, impl_->background = background;
}

void Scene3D::set_title(std::string title) { impl_->title = std::move(title); }
void Scene3D::set_labels(std::string xlabel, std::string ylabel, std::string zlabel) {
  impl_->xlabel = std::move(xlabel), impl_->ylabel = std::move(ylabel), impl_->zlabel = std::move(zlabel);
}

void Scene3D::prism(std::vector<Point> footprint, double floor, double ceiling, Rgba fill) {
  for (const Point& p : footprint) require(std::isfinite(p.x) && std::isfinite(p.y), "prism has a non-finite footprint point");
  require(!std::isnan(floor) && !std::isnan(ceiling) && floor < ceiling && floor != INFINITY && ceiling != -INFINITY,
          "prism needs floor < ceiling (either may be infinite)");
  impl_->prisms.push_back({std::move(footprint), floor, ceiling, fill, false});
}

void Scene3D::cylinder(Point center, double radius, double floor, double ceiling, Rgba fill) {
  require(std::isfinite(center.x) && std::isfinite(center.y) && std::isfinite(radius) && radius > 0,
          "cylinder needs a finite centre and radius > 0");
  std::vector<Point> circle(disc_sides);
  for (int i = 0; i < disc_sides; ++i) {
    const double a = 2 * std::numbers::pi * i / disc_sides;
    circle[i] = {center.x + radius * std::cos(a), center.y + radius * std::sin(a)};
  }
  prism(std::move(circle), floor, ceiling, fill);
  impl_->prisms.back().round = true;
}

void Scene3D::tube(std::vector<Point3> points, Rgba color, double radius_px) {
  for (const Point3& p : points) require(finite(p), "tube has a non-finite point");
  require(std::isfinite(radius_px) && radius_px >= 0, "tube needs a radius >= 0");
  impl_->tubes.push_back({std::move(points), color, radius_px});
}

void Scene3D::marker(Point3 position, Marker3 shape, Rgba color, double size_px) {
  require(finite(position) && std::isfinite(size_px) && size_px >= 0, "marker needs a finite position and size");
  impl_->markers.push_back({position, shape, color, size_px});
}

void Scene3D::label(Point3 position, std::string text, Rgba color, double size_px) {
  require(finite(position), "label needs a finite position");
  text_pixel_size(size_px);
  impl_->labels.push_back({position, std::move(text), color, size_px});
}

void Scene3D::legend(std::string label, Rgba color) { impl_->legend.push_back({std::move(label), color}); }

void Scene3D::layout() {
  GlyphAtlas atlas;
  impl_->lay_out(atlas);
}

Image Scene3D::render() {
  GlyphAtlas atlas;
  Impl& s = *impl_;
  s.lay_out(atlas);
  Mesh3D solids;
  Mesh overlay;
  s.draw_ground_and_axes(solids, overlay, atlas);
  for (const TubeCommand& t : s.tubes) s.draw_tube(solids, t);
  for (const MarkerCommand& m : s.markers) s.draw_marker(solids, m);
  for (const PrismCommand& p : s.prisms) s.draw_prism(solids, p);
  s.draw_overlay(overlay, atlas);
  return rasterize(overlay, atlas, s.width, s.height, s.background, &solids);
}

Point Scene3D::to_pixel(Point3 world) const {
  require(impl_->laid_out, "Scene3D::to_pixel before layout() or render()");
  return impl_->pixel(impl_->scaled(world));
}
double Scene3D::depth(Point3 world) const {
  require(impl_->laid_out, "Scene3D::depth before layout() or render()");
  return dot(impl_->scaled(world), impl_->forward);
}
double Scene3D::vertical_exaggeration() const {
  require(impl_->laid_out, "Scene3D::vertical_exaggeration before layout() or render()");
  return impl_->exaggeration;
}
std::array<double, 2> Scene3D::altitude_range() const {
  require(impl_->laid_out, "Scene3D::altitude_range before layout() or render()");
  return {impl_->zlo, impl_->zhi};
}
Viewport Scene3D::plot_area() const {
  require(impl_->laid_out, "Scene3D::plot_area before layout() or render()");
  return impl_->plot;
}
Viewport Scene3D::legend_box() const {
  require(impl_->laid_out, "Scene3D::legend_box before layout() or render()");
  return impl_->legend_box;
}
int Scene3D::width() const { return impl_->width; }
int Scene3D::height() const { return impl_->height; }

}  // namespace phplan::render
