// Real pixels from the off-screen renderer: colours where shapes map (Axes::to_pixel), blends,
// stroke widths and dashes, text, the legend, aspect and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <stdexcept>

#include "scene.h"

namespace phplan::render {
namespace {

constexpr Rgba white{255, 255, 255, 255};
constexpr Rgba black{0, 0, 0, 255};
constexpr Rgba grey_background{230, 235, 240, 255};

bool near(Rgba a, Rgba b, int tolerance = 2) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance &&
         std::abs(a.b - b.b) <= tolerance && std::abs(a.a - b.a) <= tolerance;
}

std::string show(Rgba c) {
  return "(" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + "," +
         std::to_string(c.a) + ")";
}

// The colour of the pixel a world point falls in.
Rgba at(const Image& image, const Axes& axes, Point world) {
  const Point p = axes.to_pixel(world);
  return image.pixel(static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)));
}

// A 400x300 figure, its axes showing [0, 10] x [0, 10] (unequal scales) with room for labels.
struct OneAxes {
  Figure figure{400, 300, grey_background};
  Axes& axes = figure.add_axes({60, 30, 320, 230});
  OneAxes() { axes.set_limits(0, 10, 0, 10); }
};

TEST(RenderScene, ImageHasTheFigureSize) {
  Figure figure(123, 77);
  const Image image = figure.render();
  EXPECT_EQ(image.width, 123);
  EXPECT_EQ(image.height, 77);
  EXPECT_EQ(image.rgba.size(), 123u * 77u * 4u);
}

TEST(RenderScene, BackgroundWhereNothingIsDrawn) {
  OneAxes f;
  f.axes.fill_polygon({{1, 1}, {2, 1}, {2, 2}}, black);
  const Image image = f.figure.render();
  EXPECT_EQ(image.pixel(0, 0), grey_background);
  EXPECT_EQ(at(image, f.axes, {8, 8}), grey_background);
}

TEST(RenderScene, TranslucentFillBlendsOverTheBackground) {
  OneAxes f;
  const Rgba fill{200, 40, 90, 128};
  f.axes.fill_polygon({{2, 2}, {8, 2}, {8, 8}, {2, 8}}, fill);
  const Image image = f.figure.render();
  const double alpha = fill.a / 255.0;
  auto blend = [&](int over, int under) {
    return static_cast<std::uint8_t>(std::lround(over * alpha + under * (1 - alpha)));
  };
  const Rgba expected{blend(fill.r, grey_background.r), blend(fill.g, grey_background.g),
                      blend(fill.b, grey_background.b), 255};
  const Rgba got = at(image, f.axes, {5, 5});
  EXPECT_TRUE(near(got, expected)) << show(got) << " vs " << show(expected);
}

TEST(RenderScene, ConcavePolygonLeavesItsNotchEmpty) {
  OneAxes f;
  // A "U": the notch between the arms, from y = 4 up, is outside the polygon.
  f.axes.fill_polygon({{2, 2}, {8, 2}, {8, 8}, {6, 8}, {6, 4}, {4, 4}, {4, 8}, {2, 8}}, black);
  const Image image = f.figure.render();
  EXPECT_EQ(at(image, f.axes, {5, 6}), grey_background);
  EXPECT_EQ(at(image, f.axes, {3, 6}), black);
  EXPECT_EQ(at(image, f.axes, {7, 6}), black);
  EXPECT_EQ(at(image, f.axes, {5, 3}), black);
}

TEST(RenderScene, PolylineIsDrawnWhereItsPointsMap) {
  OneAxes f;
  const Rgba blue{20, 60, 200, 255};
  f.axes.polyline({{1, 1}, {5, 7}, {9, 2}}, Stroke{blue, 4.0, {}});
  const Image image = f.figure.render();
  for (double s : {0.1, 0.5, 0.9}) {
    EXPECT_TRUE(near(at(image, f.axes, {1 + 4 * s, 1 + 6 * s}), blue)) << s;
    EXPECT_TRUE(near(at(image, f.axes, {5 + 4 * s, 7 - 5 * s}), blue)) << s;
  }
  EXPECT_TRUE(near(at(image, f.axes, {5, 7}), blue));  // the join
  EXPECT_EQ(at(image, f.axes, {5, 3}), grey_background);
}

TEST(RenderScene, TranslucentStrokeBlendsOnceWhereItsPiecesOverlap) {
  OneAxes f;
  const Rgba fill{0, 0, 0, 100};
  // A sharp turn: the two segments' quads and the round join overlap around (5, 8).
  f.axes.polyline({{1, 2}, {5, 8}, {9, 2}}, Stroke{fill, 12.0, {}});
  const Image image = f.figure.render();
  const Rgba segment = at(image, f.axes, {3, 5}), join = at(image, f.axes, {5, 7.9});
  EXPECT_TRUE(near(segment, join)) << show(segment) << " vs " << show(join);
  EXPECT_FALSE(near(segment, grey_background, 20));
}

TEST(RenderScene, DashedLineAlternatesInItsDashProportion) {
  OneAxes f;
  f.axes.horizontal_line(5, Stroke{black, 3.0, {12, 8}});
  const Image image = f.figure.render();
  const Point left = f.axes.to_pixel({0, 5}), right = f.axes.to_pixel({10, 5});
  const int row = static_cast<int>(std::floor(left.y));
  int stroke = 0, background = 0;
  for (int x = static_cast<int>(left.x) + 1; x < static_cast<int>(right.x) - 1; ++x) {
    const Rgba c = image.pixel(x, row);
    stroke += near(c, black, 40);
    background += near(c, grey_background, 40);
  }
  ASSERT_GT(stroke, 0);
  ASSERT_GT(background, 0);
  EXPECT_NEAR(static_cast<double>(stroke) / (stroke + background), 12.0 / 20.0, 0.06);
}

TEST(RenderScene, CurveOfACircleIsStrokedAllAroundAndNotInside) {
  Figure figure(500, 500, white);
  Axes& axes = figure.add_axes({0, 0, 500, 500});
  axes.set_limits(-2, 2, -2, 2);
  axes.set_equal_aspect(true);
  const Rgba red{220, 30, 30, 255};
  const double r = 1.3;
  axes.curve([r](double t) { return Point{r * std::cos(t), r * std::sin(t)}; }, 0, 2 * std::numbers::pi,
             Stroke{red, 3.0, {}});
  const Image image = figure.render();
  for (int i = 0; i < 97; ++i) {
    const double t = 2 * std::numbers::pi * i / 97;
    EXPECT_TRUE(near(at(image, axes, {r * std::cos(t), r * std::sin(t)}), red)) << "t = " << t;
  }
  EXPECT_EQ(at(image, axes, {0, 0}), white);
  EXPECT_EQ(at(image, axes, {0.9 * r, 0}), white);
}

// Coverage summed across a black stroke on white, in pixels.
double coverage_along_column(const Image& image, int x, int y0, int y1) {
  double covered = 0;
  for (int y = y0; y <= y1; ++y) covered += (255 - image.pixel(x, y).g) / 255.0;
  return covered;
}

TEST(RenderScene, ThickLineIsAsWideAsItsStroke) {
  Figure figure(400, 300, white);
  Axes& axes = figure.add_axes({0, 0, 400, 300});
  axes.set_limits(0, 10, 0, 10);
  const double width = 9;
  axes.polyline({{1, 3}, {9, 3}}, Stroke{black, width, {}});
  // A line rising 30 degrees on screen: a pixel column crosses it over width / cos(30°).
  figure.layout();  // fixes the view, so the world slope for 30 pixel-degrees is known
  const double angle = std::numbers::pi / 6;
  const double pixels_per_x = axes.to_pixel({1, 0}).x - axes.to_pixel({0, 0}).x;
  const double pixels_per_y = axes.to_pixel({0, 0}).y - axes.to_pixel({0, 1}).y;
  const double rise = 2 * pixels_per_x * std::tan(angle) / pixels_per_y;
  axes.polyline({{4, 6}, {6, 6 + rise}}, Stroke{black, width, {}});
  const Image image = figure.render();

  const Point flat = axes.to_pixel({5, 3}), slanted = axes.to_pixel({5, 6 + rise / 2});
  EXPECT_NEAR(coverage_along_column(image, static_cast<int>(flat.x), static_cast<int>(flat.y) - 15,
                                    static_cast<int>(flat.y) + 15),
              width, 0.35);
  EXPECT_NEAR(coverage_along_column(image, static_cast<int>(slanted.x), static_cast<int>(slanted.y) - 20,
                                    static_cast<int>(slanted.y) + 20),
              width / std::cos(angle), 0.5);
}

bool any_not(const Image& image, Viewport box, Rgba background) {
  for (int y = box.y; y < box.y + box.height; ++y)
    for (int x = box.x; x < box.x + box.width; ++x)
      if (!near(image.pixel(x, y), background, 10)) return true;
  return false;
}

TEST(RenderScene, TextIsDrawnAtItsAnchor) {
  OneAxes f;
  f.axes.text({2, 5}, "Hello, κ(s)", black, 16);
  const Image image = f.figure.render();
  const Point p = f.axes.to_pixel({2, 5});
  const int x = static_cast<int>(p.x), y = static_cast<int>(p.y);
  EXPECT_TRUE(any_not(image, {x, y - 14, 90, 14}, grey_background));
  EXPECT_FALSE(any_not(image, {x - 30, y - 14, 28, 14}, grey_background));  // left-anchored
}

TEST(RenderScene, LegendHasABoxWithContent) {
  OneAxes f;
  f.axes.polyline({{6, 1}, {9, 2}}, Stroke{{200, 0, 0, 255}, 2, {}});
  f.axes.legend("certified path", Stroke{{200, 0, 0, 255}, 2, {}});
  f.axes.legend("sampled path", Stroke{{0, 0, 200, 255}, 2, {5, 3}});
  const Image image = f.figure.render();
  const Viewport box = f.axes.legend_box();
  ASSERT_GT(box.width, 0);
  ASSERT_GT(box.height, 0);
  EXPECT_TRUE(any_not(image, {box.x + 2, box.y + 2, box.width - 4, box.height - 4}, grey_background));
  // The backing box is white-ish, over a grey background.
  EXPECT_GT(image.pixel(box.x + box.width - 3, box.y + 3).r, grey_background.r);
}

TEST(RenderScene, LegendTakesMoreColumnsWhenEntriesDoNotFitOne) {
  Figure few_figure(600, 300), many_figure(600, 300);
  Axes& few = few_figure.add_axes({0, 0, 600, 300});
  Axes& many = many_figure.add_axes({0, 0, 600, 300});
  for (int i = 0; i < 3; ++i) few.legend("UAV " + std::to_string(i), Stroke{});
  for (int i = 0; i < 30; ++i) many.legend("UAV " + std::to_string(i), Stroke{});
  Axes& none = few_figure.add_axes({0, 0, 600, 300});
  few_figure.layout();
  many_figure.layout();
  EXPECT_GT(many.legend_box().width, 2 * few.legend_box().width);
  EXPECT_LT(many.legend_box().height, 300);
  EXPECT_EQ(none.legend_box().width, 0);
  EXPECT_EQ(none.legend_box().height, 0);
}

TEST(RenderScene, EqualAspectMapsAWorldSquareToAPixelSquare) {
  Figure figure(800, 300);
  Axes& axes = figure.add_axes({60, 20, 680, 250});
  axes.set_limits(0, 2, 0, 2);  // square data in a wide axes: x widens about its centre
  axes.set_equal_aspect(true);
  axes.fill_polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, black);
  const Image image = figure.render();
  const Point o = axes.to_pixel({0, 0}), ex = axes.to_pixel({1, 0}), ey = axes.to_pixel({0, 1});
  EXPECT_NEAR(ex.x - o.x, o.y - ey.y, 1e-9);
  EXPECT_NEAR(ex.y, o.y, 1e-9);
  EXPECT_NEAR(ey.x, o.x, 1e-9);
  // The data range is centred in the viewport, its height filling it.
  EXPECT_NEAR(axes.to_pixel({1, 1}).x, 60 + 680 / 2.0, 1e-9);
  EXPECT_NEAR(axes.to_pixel({1, 0}).y, 20 + 250, 1e-9);
  EXPECT_NEAR(axes.to_pixel({1, 2}).y, 20, 1e-9);
  // And the drawn square is square: count its black pixels along a row and a column.
  const Point c = axes.to_pixel({0.5, 0.5});
  int across = 0, down = 0;
  for (int x = 0; x < 800; ++x) across += image.pixel(x, static_cast<int>(c.y)) == black;
  for (int y = 0; y < 300; ++y) down += image.pixel(static_cast<int>(c.x), y) == black;
  EXPECT_NEAR(across, down, 1);
}

TEST(RenderScene, AutomaticLimitsShowEverythingDrawn) {
  Figure figure(400, 300);
  Axes& axes = figure.add_axes({60, 30, 320, 230});
  axes.fill_polygon({{-50, 3}, {120, 3}, {40, 90}}, black);
  axes.circle({0, 0}, 10, Stroke{});
  figure.layout();
  for (Point p : {Point{-50, 3}, Point{120, 3}, Point{40, 90}, Point{0, -10}, Point{-10, 0}}) {
    const Point q = axes.to_pixel(p);
    EXPECT_GT(q.x, 60);
    EXPECT_LT(q.x, 380);
    EXPECT_GT(q.y, 30);
    EXPECT_LT(q.y, 260);
  }
}

TEST(RenderScene, DrawingIsClippedToTheFrame) {
  OneAxes f;
  f.axes.fill_polygon({{-100, -100}, {100, -100}, {100, 100}, {-100, 100}}, black);
  const Image image = f.figure.render();
  EXPECT_EQ(image.pixel(1, 1), grey_background);
  EXPECT_EQ(at(image, f.axes, {5, 5}), black);
}

void draw_everything(Figure& figure) {
  figure.set_title("Determinism");
  Axes& axes = figure.add_axes({50, 40, 250, 160});
  axes.set_title("plan");
  axes.set_labels("x", "y");
  axes.set_equal_aspect(true);
  axes.fill_polygon({{0, 0}, {3, 0}, {3, 2}, {1.5, 1}, {0, 2}}, {40, 160, 80, 90});
  axes.fill_disc({4, 1}, 0.5, {200, 40, 40, 200});
  axes.curve([](double t) { return Point{t, std::sin(t)}; }, 0, 6, Stroke{{0, 0, 200, 255}, 2, {6, 3}});
  axes.circle({2, 1}, 1.5, Stroke{black, 1.5, {}});
  axes.pose({1, 1}, 0.5, black);
  axes.marker({5, 0}, Marker::ring, black);
  axes.text({2, 2.5}, "goal", black, 12, Anchor::center);
  axes.legend("path", Stroke{{0, 0, 200, 255}, 2, {6, 3}});
}

TEST(RenderScene, SameCallsGiveByteIdenticalPngs) {
  Figure first(320, 240), second(320, 240);
  draw_everything(first);
  draw_everything(second);
  const std::string bytes = encode_png(first.render());
  EXPECT_EQ(bytes, encode_png(second.render()));
  EXPECT_EQ(bytes, encode_png(first.render()));
}

TEST(RenderScene, BadInputIsAClearError) {
  EXPECT_THROW(Figure(0, 10), std::runtime_error);
  EXPECT_THROW(Figure(10, 100000), std::runtime_error);
  Figure figure(100, 100);
  EXPECT_THROW(figure.add_axes({0, 0, 0, 10}), std::runtime_error);
  Axes& axes = figure.add_axes({0, 0, 100, 100});
  EXPECT_THROW(axes.to_pixel({0, 0}), std::runtime_error);  // before layout
  EXPECT_THROW(axes.set_limits(1, 1, 0, 1), std::runtime_error);
  EXPECT_THROW(axes.polyline({{0, 0}, {NAN, 1}}, Stroke{}), std::runtime_error);
  axes.polyline({{0, 0}, {1, 1}}, Stroke{black, -1, {}});
  EXPECT_THROW(figure.render(), std::runtime_error);
}

}  // namespace
}  // namespace phplan::render
