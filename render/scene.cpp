#include "scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <variant>

#include "mesh.h"
#include "rasterize.h"
#include "tessellate.h"
#include "text.h"
#include "ticks.h"

namespace phplan::render {
namespace {

// The look of the decorations, in pixels.
constexpr int max_figure_side = 16384;
constexpr int tick_font = 12, label_font = 13, axes_title_font = 15, figure_title_font = 18;
constexpr int legend_font = 12;
constexpr int tick_length = 5, text_gap = 4, outer_padding = 6;
constexpr double x_tick_spacing = 90, y_tick_spacing = 60;
constexpr double data_margin = 0.05;  // of the data range, each side, when limits are automatic
constexpr int legend_inset = 8, legend_padding = 6, legend_sample = 28, legend_column_gap = 14;
constexpr double legend_max_height = 0.6;  // of the frame, before entries go into more columns
constexpr Rgba frame_color{64, 64, 64, 255}, text_color{34, 34, 34, 255};
constexpr Rgba legend_fill{255, 255, 255, 224}, legend_border{176, 176, 176, 255};

// Curve sampling: chords until the curve's midpoint is this close to the chord's.
constexpr double curve_tolerance_px = 0.25;
constexpr int curve_initial_pieces = 16, curve_max_depth = 16;
constexpr double curve_max_chord_px = 32;  // also splits chords that look straight at their middle

void require(bool condition, const char* message) {
  if (!condition) throw std::runtime_error(std::string("render: ") + message);
}

bool finite(Point p) { return std::isfinite(p.x) && std::isfinite(p.y); }

void require_finite(const std::vector<Point>& points, const char* what) {
  for (const Point& p : points)
    if (!finite(p)) throw std::runtime_error(std::string("render: ") + what + " has a non-finite point");
}

struct FillPolygon { std::vector<Point> vertices; Rgba fill; };
struct FillDisc { Point center; double radius; Rgba fill; };
struct Polyline { std::vector<Point> points; Stroke stroke; };
struct Curve { std::function<Point(double)> f; double t0, t1; Stroke stroke; };
struct Circle { Point center; double radius; Stroke stroke; };
struct HorizontalLine { double y; Stroke stroke; };
struct Pose { Point position; double heading; Rgba color; double size_px; };
struct MarkerAt { Point position; Marker shape; Rgba color; double size_px; };
struct Text { Point position; std::string text; Rgba color; double size_px; Anchor anchor; };
using Command = std::variant<FillPolygon, FillDisc, Polyline, Curve, Circle, HorizontalLine, Pose,
                             MarkerAt, Text>;

struct LegendEntry { std::string label; Stroke stroke; };

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
  bool empty() const { return lo > hi; }
};

// World to figure pixels for one axes.
struct View {
  double xmin = 0, xmax = 1, ymin = 0, ymax = 1;
  Viewport frame;
  double x_scale() const { return frame.width / (xmax - xmin); }
  double y_scale() const { return frame.height / (ymax - ymin); }
  Point to_pixel(Point world) const {
    return {frame.x + (world.x - xmin) * x_scale(), frame.y + frame.height - (world.y - ymin) * y_scale()};
  }
};

// A range with room around it; a single value gets a unit-sized (or 5 %) range.
std::array<double, 2> padded(Range range) {
  if (range.empty()) return {0, 1};
  if (range.lo == range.hi) {
    const double half = range.lo == 0 ? 0.5 : std::abs(range.lo) * data_margin;
    return {range.lo - half, range.hi + half};
  }
  const double margin = (range.hi - range.lo) * data_margin;
  return {range.lo - margin, range.hi + margin};
}

View fitted_view(std::array<double, 4> limits, Viewport frame, bool equal_aspect) {
  View view{limits[0], limits[1], limits[2], limits[3], frame};
  if (equal_aspect) {
    // One scale for both axes: the tighter one; the other axis widens about its centre.
    const double scale = std::min(view.x_scale(), view.y_scale());
    const double half_width = frame.width / scale / 2, half_height = frame.height / scale / 2;
    const double cx = (view.xmin + view.xmax) / 2, cy = (view.ymin + view.ymax) / 2;
    view = {cx - half_width, cx + half_width, cy - half_height, cy + half_height, frame};
  }
  return view;
}

int tick_count(int pixels, double spacing) {
  return std::max(2, static_cast<int>(std::lround(pixels / spacing)));
}

// Pixels along a curve, refined where the chord strays from the curve (see scene.h).
class CurveSampler {
 public:
  CurveSampler(const std::function<Point(double)>& f, const View& view) : f_(f), view_(view) {}

  std::vector<Point> sample(double t0, double t1) {
    Point start = at(t0);
    points_.push_back(start);
    for (int i = 1; i <= curve_initial_pieces; ++i) {
      const double t = t0 + (t1 - t0) * i / curve_initial_pieces;
      const Point end = at(t);
      refine(t0 + (t1 - t0) * (i - 1) / curve_initial_pieces, start, t, end, 0);
      start = end;
    }
    return std::move(points_);
  }

 private:
  Point at(double t) const {
    const Point world = f_(t);
    if (!finite(world)) throw std::runtime_error("render: curve() gave a non-finite point");
    return view_.to_pixel(world);
  }
  void refine(double ta, Point pa, double tb, Point pb, int depth) {
    const double tm = (ta + tb) / 2;
    const Point pm = at(tm);
    const double deviation = std::hypot(pm.x - (pa.x + pb.x) / 2, pm.y - (pa.y + pb.y) / 2);
    const double chord = std::hypot(pb.x - pa.x, pb.y - pa.y);
    if (depth < curve_max_depth && (deviation >= curve_tolerance_px || chord > curve_max_chord_px)) {
      refine(ta, pa, tm, pm, depth + 1);
      refine(tm, pm, tb, pb, depth + 1);
    } else {
      points_.push_back(pm);
      points_.push_back(pb);
    }
  }

  const std::function<Point(double)>& f_;
  const View& view_;
  std::vector<Point> points_;
};

std::vector<Point> ellipse(Point center, double rx, double ry) {
  const int sides = circle_sides(std::max(rx, ry));
  std::vector<Point> points(sides);
  for (int i = 0; i < sides; ++i) {
    const double angle = 2 * std::numbers::pi * i / sides;
    points[i] = {center.x + rx * std::cos(angle), center.y - ry * std::sin(angle)};
  }
  return points;
}

void stroke(Mesh& mesh, const std::vector<Point>& points, bool closed, const Stroke& style) {
  stroke_polyline(mesh, points, closed, style.width, style.dash, style.color);
}

}  // namespace

struct Axes::Impl {
  Viewport viewport;
  std::optional<std::array<double, 4>> limits;
  bool equal_aspect = false;
  std::string title, xlabel, ylabel;
  std::vector<Command> commands;
  std::vector<LegendEntry> legend;

  // Layout results.
  bool laid_out = false;
  View view;
  Ticks x_ticks, y_ticks;
  int widest_y_tick_label = 0;  // pixels, places the y label clear of the tick labels
  Viewport legend_box;
  std::vector<Point> legend_origins;  // each entry's sample start, on its row's middle line

  std::array<double, 4> world_limits() const;
  void lay_out(GlyphAtlas& atlas);
  void lay_out_legend(GlyphAtlas& atlas);
  void draw(Mesh& mesh, GlyphAtlas& atlas) const;
  void draw_command(Mesh& mesh, GlyphAtlas& atlas, const Command& command) const;
  void draw_decorations(Mesh& mesh, GlyphAtlas& atlas) const;
  void draw_legend(Mesh& mesh, GlyphAtlas& atlas) const;
};

std::array<double, 4> Axes::Impl::world_limits() const {
  if (limits) return *limits;
  Range x, y;
  auto add = [&](Point p) { x.add(p.x), y.add(p.y); };
  auto add_round = [&](Point c, double r) { add({c.x - r, c.y - r}), add({c.x + r, c.y + r}); };
  constexpr int bounds_samples = 256;
  for (const Command& command : commands) {
    std::visit(
        [&](const auto& c) {
          using T = std::decay_t<decltype(c)>;
          if constexpr (std::is_same_v<T, FillPolygon>) {
            for (const Point& p : c.vertices) add(p);
          } else if constexpr (std::is_same_v<T, Polyline>) {
            for (const Point& p : c.points) add(p);
          } else if constexpr (std::is_same_v<T, FillDisc> || std::is_same_v<T, Circle>) {
            add_round(c.center, c.radius);
          } else if constexpr (std::is_same_v<T, Curve>) {
            for (int i = 0; i <= bounds_samples; ++i) add(c.f(c.t0 + (c.t1 - c.t0) * i / bounds_samples));
          } else if constexpr (std::is_same_v<T, HorizontalLine>) {
            y.add(c.y);
          } else {
            add(c.position);
          }
        },
        command);
  }
  const auto [xmin, xmax] = padded(x);
  const auto [ymin, ymax] = padded(y);
  return {xmin, xmax, ymin, ymax};
}

// The viewport is the plotting area itself; ticks, labels and titles go around it.
void Axes::Impl::lay_out(GlyphAtlas& atlas) {
  view = fitted_view(world_limits(), viewport, equal_aspect);
  x_ticks = nice_ticks(view.xmin, view.xmax, tick_count(viewport.width, x_tick_spacing));
  y_ticks = nice_ticks(view.ymin, view.ymax, tick_count(viewport.height, y_tick_spacing));
  widest_y_tick_label = 0;
  for (double value : y_ticks.values)
    widest_y_tick_label =
        std::max(widest_y_tick_label, atlas.text_width(tick_label(value, y_ticks.decimals), tick_font));
  lay_out_legend(atlas);
  laid_out = true;
}

// Entries fill a column top to bottom, then the next, once a column would pass
// legend_max_height of the frame.
void Axes::Impl::lay_out_legend(GlyphAtlas& atlas) {
  legend_box = {};
  legend_origins.clear();
  if (legend.empty()) return;
  const LineMetrics metrics = atlas.metrics(legend_font);
  const int row_height = metrics.ascent + metrics.descent + 4;
  const int n = static_cast<int>(legend.size());
  const int max_rows = std::max(
      1, static_cast<int>((view.frame.height * legend_max_height - 2 * legend_padding) / row_height));
  const int columns = (n + max_rows - 1) / max_rows;
  const int rows = (n + columns - 1) / columns;
  std::vector<int> column_width(columns, 0);
  for (int i = 0; i < n; ++i)
    column_width[i / rows] = std::max(column_width[i / rows],
                                      legend_sample + text_gap + atlas.text_width(legend[i].label, legend_font));
  int width = 2 * legend_padding + (columns - 1) * legend_column_gap;
  for (int w : column_width) width += w;
  legend_box = {view.frame.x + legend_inset, view.frame.y + legend_inset, width,
                2 * legend_padding + rows * row_height};
  int column_x = legend_box.x + legend_padding;
  for (int i = 0; i < n; ++i) {
    if (i > 0 && i % rows == 0) column_x += column_width[i / rows - 1] + legend_column_gap;
    const int row = i % rows;
    legend_origins.push_back(
        {static_cast<double>(column_x), legend_box.y + legend_padding + row * row_height + row_height / 2.0});
  }
}

void Axes::Impl::draw(Mesh& mesh, GlyphAtlas& atlas) const {
  mesh.set_clip(view.frame);
  for (const Command& command : commands) draw_command(mesh, atlas, command);
  mesh.set_clip(std::nullopt);
  draw_decorations(mesh, atlas);
  draw_legend(mesh, atlas);
}

void Axes::Impl::draw_command(Mesh& mesh, GlyphAtlas& atlas, const Command& command) const {
  auto pixels = [&](const std::vector<Point>& world) {
    std::vector<Point> out(world.size());
    std::transform(world.begin(), world.end(), out.begin(), [&](Point p) { return view.to_pixel(p); });
    return out;
  };
  std::visit(
      [&](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, FillPolygon>) {
          render::fill_polygon(mesh, pixels(c.vertices), c.fill);
        } else if constexpr (std::is_same_v<T, FillDisc>) {
          render::fill_polygon(mesh, ellipse(view.to_pixel(c.center), c.radius * view.x_scale(), c.radius * view.y_scale()),
                       c.fill);
        } else if constexpr (std::is_same_v<T, Polyline>) {
          stroke(mesh, pixels(c.points), false, c.stroke);
        } else if constexpr (std::is_same_v<T, Curve>) {
          const std::vector<Point> points = CurveSampler(c.f, view).sample(c.t0, c.t1);
          // A closed curve gets a join at its seam instead of two butt ends.
          const bool closed = std::hypot(points.front().x - points.back().x, points.front().y - points.back().y) < 1e-6;
          stroke(mesh, points, closed, c.stroke);
        } else if constexpr (std::is_same_v<T, Circle>) {
          stroke(mesh, ellipse(view.to_pixel(c.center), c.radius * view.x_scale(), c.radius * view.y_scale()),
                 true, c.stroke);
        } else if constexpr (std::is_same_v<T, HorizontalLine>) {
          const double y = view.to_pixel({0, c.y}).y;
          stroke(mesh, {{double(view.frame.x), y}, {double(view.frame.x + view.frame.width), y}}, false, c.stroke);
        } else if constexpr (std::is_same_v<T, Pose>) {
          // The heading is a world direction; unequal axis scales turn it on screen.
          const double dx = std::cos(c.heading) * view.x_scale(), dy = -std::sin(c.heading) * view.y_scale();
          const double norm = std::hypot(dx, dy);
          const Point d{dx / norm, dy / norm}, n{-d.y, d.x}, p = view.to_pixel(c.position);
          const double s = c.size_px;
          render::fill_polygon(mesh,
                       {{p.x + 0.6 * s * d.x, p.y + 0.6 * s * d.y},
                        {p.x - 0.4 * s * d.x + 0.35 * s * n.x, p.y - 0.4 * s * d.y + 0.35 * s * n.y},
                        {p.x - 0.4 * s * d.x - 0.35 * s * n.x, p.y - 0.4 * s * d.y - 0.35 * s * n.y}},
                       c.color);
        } else if constexpr (std::is_same_v<T, MarkerAt>) {
          const Point p = view.to_pixel(c.position);
          const double half = c.size_px / 2, line = std::max(1.5, c.size_px / 6);
          switch (c.shape) {
            case Marker::dot: render::fill_polygon(mesh, ellipse(p, half, half), c.color); break;
            case Marker::square: fill_rect(mesh, p.x - half, p.y - half, p.x + half, p.y + half, c.color); break;
            case Marker::ring: stroke_polyline(mesh, ellipse(p, half - line / 2, half - line / 2), true, line, {}, c.color); break;
            case Marker::cross:
              stroke_polyline(mesh, {{p.x - half, p.y - half}, {p.x + half, p.y + half}}, false, line, {}, c.color);
              stroke_polyline(mesh, {{p.x - half, p.y + half}, {p.x + half, p.y - half}}, false, line, {}, c.color);
              break;
          }
        } else if constexpr (std::is_same_v<T, Text>) {
          draw_text(mesh, atlas, view.to_pixel(c.position), c.text, text_pixel_size(c.size_px), c.color, c.anchor);
        }
      },
      command);
}

void Axes::Impl::draw_decorations(Mesh& mesh, GlyphAtlas& atlas) const {
  const Viewport& f = view.frame;
  const double left = f.x, top = f.y, right = f.x + f.width, bottom = f.y + f.height;
  // A one-pixel frame just outside the plotting area, on whole pixels so it stays crisp.
  fill_rect(mesh, left - 1, top - 1, right + 1, top, frame_color);
  fill_rect(mesh, left - 1, bottom, right + 1, bottom + 1, frame_color);
  fill_rect(mesh, left - 1, top, left, bottom, frame_color);
  fill_rect(mesh, right, top, right + 1, bottom, frame_color);

  const LineMetrics tick = atlas.metrics(tick_font);
  const double x_label_baseline = bottom + 1 + tick_length + text_gap + tick.ascent;
  for (double value : x_ticks.values) {
    const double column = std::clamp(std::floor(view.to_pixel({value, 0}).x), left, right - 1);
    fill_rect(mesh, column, bottom + 1, column + 1, bottom + 1 + tick_length, frame_color);
    draw_text(mesh, atlas, {column + 0.5, x_label_baseline}, tick_label(value, x_ticks.decimals), tick_font,
              text_color, Anchor::center);
  }
  const int digit_height = atlas.glyph(U'0', tick_font).top;
  for (double value : y_ticks.values) {
    const double row = std::clamp(std::floor(view.to_pixel({0, value}).y), top, bottom - 1);
    fill_rect(mesh, left - 1 - tick_length, row, left - 1, row + 1, frame_color);
    draw_text(mesh, atlas, {left - 1 - tick_length - text_gap, row + 0.5 + digit_height / 2.0},
              tick_label(value, y_ticks.decimals), tick_font, text_color, Anchor::right);
  }

  const LineMetrics label = atlas.metrics(label_font);
  const double center_x = left + f.width / 2.0, center_y = top + f.height / 2.0;
  if (!xlabel.empty())
    draw_text(mesh, atlas,
              {center_x, x_label_baseline + tick.descent + text_gap + label.ascent}, xlabel,
              label_font, text_color, Anchor::center);
  if (!ylabel.empty()) {
    // Its baseline is vertical with the glyph tops to the left; kept inside the figure.
    const double baseline_x = left - 1 - tick_length - text_gap - widest_y_tick_label - text_gap - label.descent;
    draw_text(mesh, atlas, {std::max(baseline_x, double(label.ascent + 1)), center_y}, ylabel, label_font,
              text_color, Anchor::center, true);
  }
  if (!title.empty())
    draw_text(mesh, atlas, {center_x, top - 1 - text_gap - atlas.metrics(axes_title_font).descent},
              title, axes_title_font, text_color, Anchor::center);
}

void Axes::Impl::draw_legend(Mesh& mesh, GlyphAtlas& atlas) const {
  if (legend.empty()) return;
  framed_box(mesh, legend_box, legend_fill, legend_border);
  const LineMetrics metrics = atlas.metrics(legend_font);
  const double sample_width_limit = metrics.ascent + metrics.descent;
  for (std::size_t i = 0; i < legend.size(); ++i) {
    const Point origin = legend_origins[i];
    const Stroke& s = legend[i].stroke;
    stroke_polyline(mesh, {origin, {origin.x + legend_sample, origin.y}}, false,
                    std::min(s.width, sample_width_limit), s.dash, s.color);
    draw_text(mesh, atlas, {origin.x + legend_sample + text_gap, origin.y + (metrics.ascent - metrics.descent) / 2.0},
              legend[i].label, legend_font, text_color, Anchor::left);
  }
}

// ---- public API ----

Rgba Image::pixel(int x, int y) const {
  if (x < 0 || y < 0 || x >= width || y >= height)
    throw std::runtime_error("render: pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                             ") is outside the " + std::to_string(width) + "x" + std::to_string(height) + " image");
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

Axes::Axes(Viewport viewport) : impl_(std::make_shared<Impl>()) {
  require(viewport.width > 0 && viewport.height > 0, "an axes viewport needs a positive width and height");
  impl_->viewport = viewport;
}

void Axes::set_limits(double xmin, double xmax, double ymin, double ymax) {
  require(std::isfinite(xmin) && std::isfinite(xmax) && std::isfinite(ymin) && std::isfinite(ymax) &&
              xmin < xmax && ymin < ymax,
          "set_limits needs finite limits with xmin < xmax and ymin < ymax");
  impl_->limits = {xmin, xmax, ymin, ymax};
}
void Axes::set_equal_aspect(bool equal) { impl_->equal_aspect = equal; }
void Axes::set_title(std::string title) { impl_->title = std::move(title); }
void Axes::set_labels(std::string xlabel, std::string ylabel) {
  impl_->xlabel = std::move(xlabel);
  impl_->ylabel = std::move(ylabel);
}

void Axes::fill_polygon(std::vector<Point> vertices, Rgba fill) {
  require_finite(vertices, "fill_polygon");
  impl_->commands.emplace_back(std::in_place_type<FillPolygon>, std::move(vertices), fill);
}
void Axes::fill_disc(Point center, double radius, Rgba fill) {
  require(finite(center) && std::isfinite(radius) && radius >= 0, "fill_disc needs a finite centre and radius >= 0");
  impl_->commands.emplace_back(std::in_place_type<FillDisc>, center, radius, fill);
}
void Axes::polyline(std::vector<Point> points, Stroke stroke) {
  require_finite(points, "polyline");
  impl_->commands.emplace_back(std::in_place_type<Polyline>, std::move(points), std::move(stroke));
}
void Axes::curve(std::function<Point(double)> f, double t0, double t1, Stroke stroke) {
  require(static_cast<bool>(f) && std::isfinite(t0) && std::isfinite(t1), "curve needs a function and finite t0, t1");
  impl_->commands.emplace_back(std::in_place_type<Curve>, std::move(f), t0, t1, std::move(stroke));
}
void Axes::circle(Point center, double radius, Stroke stroke) {
  require(finite(center) && std::isfinite(radius) && radius >= 0, "circle needs a finite centre and radius >= 0");
  impl_->commands.emplace_back(std::in_place_type<Circle>, center, radius, std::move(stroke));
}
void Axes::horizontal_line(double y, Stroke stroke) {
  require(std::isfinite(y), "horizontal_line needs a finite y");
  impl_->commands.emplace_back(std::in_place_type<HorizontalLine>, y, std::move(stroke));
}
void Axes::pose(Point position, double heading, Rgba color, double size_px) {
  require(finite(position) && std::isfinite(heading) && std::isfinite(size_px) && size_px >= 0,
          "pose needs a finite position, heading and size");
  impl_->commands.emplace_back(std::in_place_type<Pose>, position, heading, color, size_px);
}
void Axes::marker(Point position, Marker shape, Rgba color, double size_px) {
  require(finite(position) && std::isfinite(size_px) && size_px >= 0, "marker needs a finite position and size");
  impl_->commands.emplace_back(std::in_place_type<MarkerAt>, position, shape, color, size_px);
}
void Axes::text(Point position, std::string text, Rgba color, double size_px, Anchor anchor) {
  require(finite(position), "text needs a finite position");
  text_pixel_size(size_px);
  impl_->commands.emplace_back(std::in_place_type<Text>, position, std::move(text), color, size_px, anchor);
}
void Axes::legend(std::string label, Stroke stroke) {
  impl_->legend.push_back({std::move(label), std::move(stroke)});
}

Point Axes::to_pixel(Point world) const {
  require(impl_->laid_out, "Axes::to_pixel before Figure::layout() or Figure::render()");
  return impl_->view.to_pixel(world);
}

Viewport Axes::legend_box() const {
  require(impl_->laid_out, "Axes::legend_box before Figure::layout() or Figure::render()");
  return impl_->legend_box;
}

Figure::Figure(int width, int height, Rgba background) : width_(width), height_(height), background_(background) {
  if (width <= 0 || height <= 0 || width > max_figure_side || height > max_figure_side)
    throw std::runtime_error("render: a figure must be 1 to " + std::to_string(max_figure_side) +
                             " px a side, not " + std::to_string(width) + "x" + std::to_string(height));
}

Axes& Figure::add_axes(Viewport viewport) {
  axes_.push_back(std::unique_ptr<Axes>(new Axes(viewport)));
  return *axes_.back();
}

void Figure::set_title(std::string title) { title_ = std::move(title); }

void Figure::layout() {
  GlyphAtlas atlas;
  for (const auto& axes : axes_) axes->impl_->lay_out(atlas);
}

Image Figure::render() {
  GlyphAtlas atlas;
  Mesh mesh;
  for (const auto& axes : axes_) axes->impl_->lay_out(atlas);
  if (!title_.empty()) {
    const int size = figure_title_font;
    draw_text(mesh, atlas, {width_ / 2.0, double(outer_padding + atlas.metrics(size).ascent)}, title_, size,
              text_color, Anchor::center);
  }
  for (const auto& axes : axes_) axes->impl_->draw(mesh, atlas);
  return rasterize(mesh, atlas, width_, height_, background_);
}

}  // namespace phplan::render
