// The 3D view checked pixel by pixel: a prism's colour where its projection falls, a tube's
// colour along its projected points, depth (a nearer tube hides a farther one), translucency (a
// tube behind a prism shows through it, one in front is not tinted), open ends fading, the
// camera framing every corner for any extent and figure aspect, and identical bytes on a second
// render. Projections come from Scene3D::to_pixel; no golden images.
#include "pixel_checks.h"
#include "scene3d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <cstdlib>
#include <tuple>

namespace phplan::render {
namespace {

constexpr Rgba white{255, 255, 255, 255};

using namespace pixel_checks;

bool shade_of(Rgba pixel, Rgba colour) { return pixel_checks::shade_of(pixel, colour, 6); }

std::vector<Point3> line_points(Point3 a, Point3 b, int n) {
  std::vector<Point3> out;
  for (int k = 0; k <= n; ++k) {
    const double u = double(k) / n;
    out.push_back({a.x + u * (b.x - a.x), a.y + u * (b.y - a.y), a.z + u * (b.z - a.z)});
  }
  return out;
}

// Some point of the box [x0, x1] x [y0, y1] x [z0, z1] is drawn within half a pixel of q.
bool covered(const Scene3D& scene, Point q, std::array<double, 6> box) {
  const auto [x0, x1, y0, y1, z0, z1] = box;
  for (double x = x0; x <= x1; x += (x1 - x0) / 60)
    for (double y = y0; y <= y1; y += (y1 - y0) / 60)
      for (double z = z0; z <= z1; z += (z1 - z0) / 60) {
        const Point r = scene.to_pixel({x, y, z});
        if (std::hypot(q.x - r.x, q.y - r.y) < 0.5) return true;
      }
  return false;
}

bool inside(const Viewport& v, Point p) {
  return p.x >= v.x && p.y >= v.y && p.x <= v.x + v.width && p.y <= v.y + v.height;
}

TEST(Scene3D, PrismColourWhereItsProjectionFalls) {
  Scene3D scene(800, 600);
  const Rgba red{210, 40, 40, 140};
  scene.prism({{0, 0}, {100, 0}, {100, 60}, {0, 60}}, 10, 50, red);
  scene.marker({-40, -30, 0}, Marker3::cube, {0, 0, 0, 255}, 1);  // more ground around it
  scene.marker({140, 90, 0}, Marker3::cube, {0, 0, 0, 255}, 1);
  const Image image = scene.render();
  int checked = 0;
  for (double fx : {0.3, 0.5, 0.7})
    for (double fy : {0.3, 0.5, 0.7})
      for (double z : {20.0, 30.0, 40.0}) {
        const Rgba c = pixel_at(image, scene.to_pixel({100 * fx, 60 * fy, z}));
        EXPECT_GT(c.r, c.g + 40) << fx << " " << fy << " " << z;  // red over the light ground
        EXPECT_NEAR(c.g, c.b, 6);
        ++checked;
      }
  EXPECT_EQ(checked, 27);
  // Ground points whose pixels no prism point covers: no red there (the ground, the grid).
  int outside = 0;
  for (double x = -40; x <= 140; x += 20)
    for (double y : {-30.0, 90.0}) {
      const Point q = scene.to_pixel({x, y, scene.altitude_range()[0]});
      if (covered(scene, q, {0, 100, 0, 60, 10, 50})) continue;
      const Rgba c = pixel_at(image, q);
      EXPECT_LT(std::abs(c.r - c.g), 8) << x << ", " << y;
      ++outside;
    }
  EXPECT_GT(outside, 5);
}

TEST(Scene3D, TubeColourAlongItsProjectedPoints) {
  Scene3D scene(800, 600);
  const Rgba blue{31, 119, 180, 255};
  std::vector<Point3> helix;
  for (int k = 0; k <= 400; ++k) {
    const double a = k * 0.02;
    helix.push_back({100 * std::cos(a), 100 * std::sin(a), 10 * a});
  }
  scene.tube(helix, blue, 3);
  const Image image = scene.render();
  int hits = 0;
  for (const Point3& p : helix) hits += shade_of(pixel_at(image, scene.to_pixel(p)), blue);
  EXPECT_GT(hits, 0.95 * helix.size());
}

TEST(Scene3D, NearerTubeHidesFartherOne) {
  // A red tube along x at z = 20; a green one along y above it and a blue one below it. The
  // camera looks down, so where two cross on screen the higher one is nearer and must show.
  Scene3D scene(800, 600);
  const Rgba red{214, 39, 40, 255}, green{44, 160, 44, 255}, blue{31, 119, 180, 255};
  const std::vector<Point3> r = line_points({0, 0, 20}, {100, 0, 20}, 400);
  scene.tube(r, red, 4);
  scene.tube(line_points({50, -60, 40}, {50, 100, 40}, 640), green, 4);
  scene.tube(line_points({30, -60, 2}, {30, 100, 2}, 640), blue, 4);
  const Image image = scene.render();
  int crossings = 0;
  for (const auto& [x, z, colour] : {std::tuple{50.0, 40.0, green}, std::tuple{30.0, 2.0, blue}})
    for (double y = -60; y <= 100; y += 0.25) {
      const Point3 other{x, y, z};
      const Point q = scene.to_pixel(other);
      for (const Point3& on_red : r) {
        const Point p = scene.to_pixel(on_red);
        if (std::hypot(p.x - q.x, p.y - q.y) >= 0.3) continue;
        const bool other_nearer = scene.depth(other) < scene.depth(on_red);
        EXPECT_EQ(other_nearer, z > 20);
        EXPECT_TRUE(shade_of(pixel_at(image, q), other_nearer ? colour : red)) << "x = " << x << ", y = " << y;
        ++crossings;
      }
    }
  EXPECT_GE(crossings, 2);
}

TEST(Scene3D, TubeBehindATranslucentPrismShowsThroughIt) {
  const Rgba grey{120, 120, 130, 110}, red{214, 39, 40, 255};
  // The prism is the box [40, 60] x [40, 60] x [0, 80]; one tube passes behind it (large y:
  // the camera looks from -y), one in front (small y), both at z = 20 across x.
  Scene3D scene(800, 600);
  scene.prism({{40, 40}, {60, 40}, {60, 60}, {40, 60}}, 0, 80, grey);
  scene.tube(line_points({0, 90, 20}, {100, 90, 20}, 100), red, 3);
  scene.tube(line_points({0, 10, 20}, {100, 10, 20}, 100), red, 3);
  Scene3D bare(800, 600);  // the same frame without the tubes' colour: the prism alone
  bare.prism({{40, 40}, {60, 40}, {60, 60}, {40, 60}}, 0, 80, grey);
  bare.tube(line_points({0, 90, 20}, {100, 90, 20}, 100), white, 3);
  bare.tube(line_points({0, 10, 20}, {100, 10, 20}, 100), white, 3);
  const Image with = scene.render(), without = bare.render();
  ASSERT_EQ(scene.to_pixel({50, 90, 20}).x, bare.to_pixel({50, 90, 20}).x);

  const auto covered_by_prism = [&](Point3 p) { return covered(scene, scene.to_pixel(p), {40, 60, 40, 60, 0, 80}); };
  int behind = 0, in_front = 0;
  for (double x = 30; x <= 70; x += 2) {
    const Point3 back{x, 90, 20}, front{x, 10, 20};
    if (covered_by_prism(back)) {
      const Rgba c = pixel_at(with, scene.to_pixel(back)), alone = pixel_at(without, scene.to_pixel(back));
      // Tinted red through the grey faces, yet not the bare tube colour.
      EXPECT_GT(c.r - c.g, alone.r - alone.g + 25) << "x = " << x;
      EXPECT_FALSE(shade_of(c, red)) << "x = " << x;
      ++behind;
    }
    if (covered_by_prism(front)) {
      EXPECT_TRUE(shade_of(pixel_at(with, scene.to_pixel(front)), red)) << "x = " << x;
      ++in_front;
    }
  }
  EXPECT_GT(behind, 3);
  EXPECT_GT(in_front, 3);
}

TEST(Scene3D, OpenCeilingFadesOutAtTheTop) {
  Scene3D scene(800, 600);
  const Rgba blue{40, 60, 200, 150};
  scene.prism({{0, 0}, {50, 0}, {50, 50}, {0, 50}}, 10, INFINITY, blue);
  scene.tube(line_points({-40, -40, 0}, {90, 90, 100}, 20), {0, 0, 0, 255}, 1);
  const Image image = scene.render();
  const auto [ground, top] = scene.altitude_range();
  EXPECT_GE(top, 100);
  // On the back wall (y = 50; the camera looks from -y, and in front of these points the
  // walls are cut off below them): strong at mid-height, faded out near the top of the view.
  const auto blueness = [&](Point3 p) {
    const Rgba c = pixel_at(image, scene.to_pixel(p));
    return c.b - c.r;
  };
  EXPECT_GT(blueness({5, 50, 50}), 40);
  EXPECT_LT(blueness({5, 50, top - 0.02 * (top - ground)}), blueness({5, 50, 50}) / 3);
  // A closed floor: the front wall starts at 10, not below.
  EXPECT_GT(blueness({25, 0, 15}), 40);
  EXPECT_LT(std::abs(blueness({25, 0, 3})), 20);
}

struct Extent {
  double x0, x1, y0, y1, z0, z1;
  int width, height;
};

class Framing : public ::testing::TestWithParam<Extent> {};

TEST_P(Framing, EveryCornerInsideThePlotArea) {
  const Extent e = GetParam();
  Scene3D scene(e.width, e.height);
  scene.prism({{e.x0, e.y0}, {e.x1, e.y0}, {e.x1, e.y1}, {e.x0, e.y1}}, -INFINITY, e.z1, {120, 120, 130, 110});
  scene.cylinder({(e.x0 + e.x1) / 2, (e.y0 + e.y1) / 2}, (e.x1 - e.x0) / 4, e.z0, INFINITY, {120, 120, 130, 110});
  scene.tube(line_points({e.x0, e.y0, e.z0}, {e.x1, e.y1, e.z1}, 10), {31, 119, 180, 255});
  scene.legend("UAV1: L = 123.45", {31, 119, 180, 255});
  scene.layout();
  const Viewport plot = scene.plot_area();
  const auto [ground, top] = scene.altitude_range();
  EXPECT_LE(ground, e.z0);
  EXPECT_GE(top, e.z1);
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  const double r = (e.x1 - e.x0) / 4, cy = (e.y0 + e.y1) / 2;  // the cylinder may reach beyond in y
  for (double x : {e.x0, e.x1})
    for (double y : {std::min(e.y0, cy - r), std::max(e.y1, cy + r)})
      for (double z : {ground, e.z0, e.z1, top}) {
        const Point p = scene.to_pixel({x, y, z});
        EXPECT_TRUE(inside(plot, p)) << x << " " << y << " " << z << " -> " << p.x << ", " << p.y;
        xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x), ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
      }
  // Framed, not lost in a corner: the scene spans most of the plot area in one direction.
  EXPECT_TRUE(xmax - xmin > 0.75 * plot.width || ymax - ymin > 0.75 * plot.height);
  // The legend is right of the scene or above it, inside the figure.
  const Viewport legend = scene.legend_box();
  EXPECT_TRUE(legend.x >= plot.x + plot.width || legend.y + legend.height <= plot.y);
  EXPECT_LE(legend.x + legend.width, e.width);
  EXPECT_LE(legend.y + legend.height, e.height);
}

INSTANTIATE_TEST_SUITE_P(
    ExtentsAndAspects, Framing,
    ::testing::Values(Extent{0, 400, 0, 300, 50, 120, 1200, 900},       // the spec's example
                      Extent{-1, 1, -0.5, 0.5, 0, 0.1, 1200, 900},      // tiny
                      Extent{0, 50000, 0, 8000, 0, 300, 1200, 900},     // long and flat: exaggerated
                      Extent{0, 10, 0, 10, 0, 5000, 900, 1200},         // a tall column, portrait
                      Extent{1e5, 1e5 + 300, 2e5, 2e5 + 900, 30, 30, 1600, 500}));  // far origin, level

TEST(Scene3D, VerticalExaggerationForFlatScenes) {
  Scene3D flat(1200, 900);
  flat.tube(line_points({0, 0, 100}, {50000, 8000, 400}, 10), {31, 119, 180, 255});
  flat.layout();
  EXPECT_GT(flat.vertical_exaggeration(), 1);
  Scene3D cube(1200, 900);
  cube.tube(line_points({0, 0, 0}, {100, 100, 100}, 10), {31, 119, 180, 255});
  cube.layout();
  EXPECT_EQ(cube.vertical_exaggeration(), 1);
}

TEST(Scene3D, AxisLabelsAndLegendText) {
  Scene3D scene(800, 600);
  scene.set_title("a title");
  scene.tube(line_points({0, 0, 0}, {100, 100, 50}, 10), {31, 119, 180, 255});
  scene.legend("UAV1", {31, 119, 180, 255});
  const Image image = scene.render();
  const auto dark_in = [&](int x0, int y0, int x1, int y1) {
    int dark = 0;
    for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y)
      for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) {
        const Rgba c = image.pixel(x, y);
        dark += c.r < 110 && c.g < 110 && c.b < 110;
      }
    return dark;
  };
  const Viewport legend = scene.legend_box();
  EXPECT_GT(dark_in(legend.x, legend.y, legend.x + legend.width, legend.y + legend.height), 20);
  EXPECT_GT(dark_in(0, 0, image.width, 30), 20);  // the title
  // Tick labels below the front edge (x axis) near its middle.
  const Point mid = scene.to_pixel({50, -4, 0});
  EXPECT_GT(dark_in(int(mid.x) - 120, int(mid.y), int(mid.x) + 120, int(mid.y) + 60), 20);
}

TEST(Scene3D, LegendLongerThanTheFigureIsCut) {
  Scene3D scene(800, 600);
  scene.tube(line_points({0, 0, 0}, {100, 100, 50}, 10), {31, 119, 180, 255});
  for (int k = 0; k < 100; ++k) scene.legend("entry " + std::to_string(k), {31, 119, 180, 255});
  scene.layout();
  const Viewport legend = scene.legend_box();
  EXPECT_LE(legend.y + legend.height, 600);
  EXPECT_GT(legend.height, 400);  // as many rows as fit, the last one counting the rest
}

TEST(Scene3D, SecondRenderGivesTheSameBytes) {
  const auto draw = [] {
    Scene3D scene(640, 480);
    scene.prism({{0, 0}, {40, 0}, {20, 30}}, 5, 25, {120, 120, 130, 110});
    scene.cylinder({60, 20}, 15, -INFINITY, 30, {120, 120, 130, 110});
    scene.tube(line_points({-10, -10, 0}, {90, 50, 40}, 30), {255, 127, 14, 255});
    scene.marker({-10, -10, 0}, Marker3::sphere, {255, 127, 14, 255});
    scene.marker({90, 50, 40}, Marker3::cube, {255, 127, 14, 255});
    scene.label({20, 10, 25}, "Z1", {60, 60, 70, 255});
    scene.legend("Z1 5 ≤ z ≤ 25", {120, 120, 130, 110});
    return encode_png(scene.render());
  };
  EXPECT_EQ(draw(), draw());
}

TEST(Scene3D, RejectsBadInput) {
  Scene3D scene(100, 100);
  EXPECT_THROW(scene.prism({{0, 0}, {1, 0}, {0, 1}}, 5, 5, {}), std::runtime_error);
  EXPECT_THROW(scene.prism({{0, 0}, {1, 0}, {0, NAN}}, 0, 5, {}), std::runtime_error);
  EXPECT_THROW(scene.cylinder({0, 0}, -1, 0, 5, {}), std::runtime_error);
  EXPECT_THROW(scene.tube({{0, 0, INFINITY}}, {}), std::runtime_error);
  EXPECT_THROW(scene.to_pixel({0, 0, 0}), std::runtime_error);  // before layout
  EXPECT_THROW(Scene3D(0, 10), std::runtime_error);
}

}  // namespace
}  // namespace phplan::render
