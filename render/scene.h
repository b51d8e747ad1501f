// A small 2D scene in world coordinates, drawn off-screen into an RGBA image (docs/render.md).
//
// A Figure is a pixel canvas holding one or more Axes; each Axes maps a world rectangle into its
// pixel viewport (aspect-preserving when asked), draws a frame with ticks and numeric labels, a
// title, axis labels and a legend. Everything is recorded first and drawn by Figure::render(),
// once every view is known, so curves are sampled for the output size (adaptive in curvature:
// no facet shows) and the same calls always give the same pixels.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace phplan::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

struct Point {
  double x = 0, y = 0;
};

// A line style. Widths and dash lengths are in output pixels; an empty dash is a solid line,
// otherwise {on, off, on, off, ...} repeated along the line's length.
struct Stroke {
  Rgba color;
  double width = 2.0;
  std::vector<double> dash;
};

enum class Marker { dot, cross, ring, square };
enum class Anchor { left, center, right };

// An RGBA8 image, rows top to bottom (as PNG stores them).
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4
  Rgba pixel(int x, int y) const;  // x from the left, y from the top
};

// Pixel rectangle inside a figure, origin top-left.
struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;
};

class Axes {
 public:
  // The world rectangle to show; without it, the bounds of everything drawn plus a margin.
  void set_limits(double xmin, double xmax, double ymin, double ymax);
  // One world unit is as long in x as in y (plans); off for plots such as kappa(s).
  void set_equal_aspect(bool equal);
  void set_title(std::string title);
  void set_labels(std::string xlabel, std::string ylabel);

  void fill_polygon(std::vector<Point> vertices, Rgba fill);  // simple polygon, any orientation
  void fill_disc(Point center, double radius, Rgba fill);
  void polyline(std::vector<Point> points, Stroke stroke);
  // A parametric curve on [t0, t1], sampled at render time until every chord deviates from the
  // curve by well under a pixel.
  void curve(std::function<Point(double)> f, double t0, double t1, Stroke stroke);
  void circle(Point center, double radius, Stroke stroke);
  void horizontal_line(double y, Stroke stroke);  // across the whole x range
  // A pose: a filled triangle at `position` pointing along `heading` (radians, CCW from +x).
  void pose(Point position, double heading, Rgba color, double size_px = 14);
  void marker(Point position, Marker shape, Rgba color, double size_px = 10);
  void text(Point position, std::string text, Rgba color, double size_px = 13,
            Anchor anchor = Anchor::left);  // baseline-left (or centre/right) at a world point
  // A legend entry (a short line in the stroke's style, then the label); entries are laid out
  // in as many columns as they need inside the axes' top-left corner.
  void legend(std::string label, Stroke stroke);

  // The pixel (in figure coordinates, x right, y down) a world point maps to. Valid after the
  // owning Figure has been rendered (or laid out by Figure::layout()).
  Point to_pixel(Point world) const;
  // The legend's pixel box in figure coordinates (after layout); empty when there is no legend.
  Viewport legend_box() const;

 private:
  friend class Figure;
  struct Impl;
  explicit Axes(Viewport viewport);
  std::shared_ptr<Impl> impl_;
};

class Figure {
 public:
  Figure(int width, int height, Rgba background = {255, 255, 255, 255});
  // The returned reference stays valid for the figure's lifetime.
  Axes& add_axes(Viewport viewport);
  // A title centred across the top of the figure.
  void set_title(std::string title);
  // Fixes every axes' view (limits, ticks, legend box) without drawing.
  void layout();
  // Lays out and draws everything off-screen (4x multisampled) and reads the image back.
  Image render();

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_;
  Rgba background_;
  std::string title_;
  std::vector<std::unique_ptr<Axes>> axes_;
};

// PNG bytes (8-bit RGBA, no time stamp or other varying chunk: same image, same bytes).
std::string encode_png(const Image& image);
// Reads a PNG written by encode_png (for tests and checkers).
Image decode_png(const std::string& bytes);

}  // namespace phplan::render
