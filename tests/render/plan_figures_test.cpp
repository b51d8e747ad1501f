// Figures of plans checked for what they must show, pixel by pixel: the figure's size, the
// background where nothing is drawn, the zone fill inside a zone, each path's colour where its
// points map, dashes along the offsets, legend text, the marks of broken constraints at their
// certified witnesses, the profiles' curves and bounds, and byte-identical PNGs on a second
// render.
#include "ph_chain.h"
#include "plan.h"
#include "pixel_checks.h"
#include "plan_figures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace phplan::figures {
namespace {

using render::Point;
using render::Rgba;
using namespace render::pixel_checks;

const Scenario& paper_scenario() {
  static const Scenario s = parse_scenario(parse_json_text(default_scenario_json(), "default"));
  return s;
}
const PlanReport& optimal_plan() {
  static const PlanReport r = plan_scenario(paper_scenario(), {PlanMode::optimal, {}});
  return r;
}
const PlanReport& paper_plan() {
  static const PlanReport r = plan_scenario(paper_scenario(), {PlanMode::paper, {}});
  return r;
}

bool inside_image(const render::Image& image, Point p) {
  return p.x >= 0 && p.y >= 0 && p.x < image.width && p.y < image.height;
}

// Points of everything drawn along curves in a scene, in pixels: paths, offsets, tangent circles.
std::vector<Point> drawn_curve_pixels(const Scenario& scenario, const std::vector<UavReport>& uavs,
                                      const render::Axes& axes) {
  std::vector<Point> out;
  for (const UavReport& u : uavs) {
    const UavSpec& spec = *std::find_if(scenario.uavs.begin(), scenario.uavs.end(),
                                        [&](const UavSpec& s) { return s.id == u.id; });
    for (const PHQuintic<double>& seg : u.segments)
      for (int k = 0; k <= 2000; ++k) {
        const double t = k / 2000.0;
        const Complex<double> p = seg.point(t), n = seg.unit_normal(t);
        for (double d : {0.0, spec.safety_margin, -spec.safety_margin})
          out.push_back(axes.to_pixel({p.re + d * n.re, p.im + d * n.im}));
      }
    for (const Pose& pose : {spec.start, spec.goal})
      for (double side : {1.0, -1.0}) {
        const double rho = spec.min_turn_radius;
        const Point c{pose.x - side * rho * std::sin(pose.heading), pose.y + side * rho * std::cos(pose.heading)};
        for (int k = 0; k < 720; ++k)
          out.push_back(axes.to_pixel({c.x + rho * std::cos(k * M_PI / 360), c.y + rho * std::sin(k * M_PI / 360)}));
      }
    out.push_back(axes.to_pixel({spec.start.x, spec.start.y}));
    out.push_back(axes.to_pixel({spec.goal.x, spec.goal.y}));
  }
  return out;
}

double distance_to(const std::vector<Point>& points, Point q) {
  double best = INFINITY;
  for (const Point& p : points) best = std::min(best, std::hypot(p.x - q.x, p.y - q.y));
  return best;
}

bool inside_polygon(const std::vector<Complex<double>>& vs, double x, double y) {
  bool inside = false;
  for (std::size_t i = 0, j = vs.size() - 1; i < vs.size(); j = i++)
    if ((vs[j].im > y) != (vs[i].im > y) && x < vs[j].re + (y - vs[j].im) * (vs[i].re - vs[j].re) / (vs[i].im - vs[j].im))
      inside = !inside;
  return inside;
}

// Distance in pixels from q to a polygon's boundary.
double boundary_pixels(const std::vector<Complex<double>>& vs, const render::Axes& axes, Point q) {
  std::vector<Point> edge;
  for (std::size_t i = 0; i < vs.size(); ++i) {
    const Complex<double>& a = vs[i];
    const Complex<double>& b = vs[(i + 1) % vs.size()];
    for (int k = 0; k <= 200; ++k)
      edge.push_back(axes.to_pixel({a.re + (b.re - a.re) * k / 200, a.im + (b.im - a.im) * k / 200}));
  }
  return distance_to(edge, q);
}

class SceneTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    SceneOptions options;
    options.title = "test scene";
    options.separation = separation_mark(optimal_plan());
    drawn_ = new DrawnFigure(draw_scene(paper_scenario(), optimal_plan().uavs, options));
  }
  static void TearDownTestSuite() { delete drawn_; }
  static const render::Image& image() { return drawn_->image; }
  static const render::Axes& axes() { return drawn_->axes.at(0); }
  static DrawnFigure* drawn_;
};
DrawnFigure* SceneTest::drawn_ = nullptr;

TEST_F(SceneTest, HasTheRequestedSize) {
  EXPECT_EQ(image().width, 1200);
  EXPECT_EQ(image().height, 900);
  EXPECT_EQ(image().rgba.size(), 1200u * 900u * 4u);
}

TEST(Scene, BackgroundWhereNothingIsDrawn) {
  // A scene without closest-approach marks (their lines and labels lie off the curves); its
  // pixels at least 30 px from every curve, zone, pose, pose label and the legend.
  SceneOptions options;
  options.closest_approach = false;
  const DrawnFigure drawn = draw_scene(paper_scenario(), optimal_plan().uavs, options);
  const render::Axes& axes = drawn.axes.at(0);
  const std::vector<Point> curves = drawn_curve_pixels(paper_scenario(), optimal_plan().uavs, axes);
  const render::Viewport legend = axes.legend_box();
  const auto in_box = [](Point q, double x0, double y0, double x1, double y1) {
    return q.x > x0 && q.x < x1 && q.y > y0 && q.y < y1;
  };
  // The world point of a pixel: the view is an axis-aligned affine map.
  const Point o = axes.to_pixel({0, 0}), e = axes.to_pixel({1, 1});
  const Point lo = axes.to_pixel({0, 0}), hi = axes.to_pixel({36, 26});
  int checked = 0;
  for (double x = lo.x; x <= hi.x; x += 17)
    for (double y = hi.y; y <= lo.y; y += 17) {
      const Point q{x, y};
      if (distance_to(curves, q) < 30) continue;
      if (in_box(q, legend.x - 30, legend.y - 30, legend.x + legend.width + 30, legend.y + legend.height + 30)) continue;
      bool labelled = false;
      for (const UavSpec& spec : paper_scenario().uavs) {
        const Point p = axes.to_pixel({spec.start.x, spec.start.y});
        labelled = labelled || in_box(q, p.x - 30, p.y - 30, p.x + 160, p.y + 50);
      }
      bool near_zone = false;
      const double wx = (x - o.x) / (e.x - o.x), wy = (y - o.y) / (e.y - o.y);
      for (const Zone& z : paper_scenario().zones) {
        const auto& vs = std::get<PolygonZone>(z).vertices;
        near_zone = near_zone || inside_polygon(vs, wx, wy) || boundary_pixels(vs, axes, q) < 30;
      }
      if (labelled || near_zone) continue;
      EXPECT_EQ(pixel_at(drawn.image, q), kBackground) << "at pixel " << x << ", " << y;
      ++checked;
    }
  EXPECT_GT(checked, 50);
}

TEST_F(SceneTest, ZoneFillAtInteriorPoints) {
  const std::vector<Point> curves = drawn_curve_pixels(paper_scenario(), optimal_plan().uavs, axes());
  const Rgba expected = blend(kZoneFill, kBackground);
  for (std::size_t k = 0; k < paper_scenario().zones.size(); ++k) {
    const auto& vs = std::get<PolygonZone>(paper_scenario().zones[k]).vertices;
    double cx = 0, cy = 0;
    for (const auto& v : vs) cx += v.re / vs.size(), cy += v.im / vs.size();
    const Point label = axes().to_pixel({cx, cy});
    int checked = 0;
    for (double fx = 0.025; fx < 1; fx += 0.05)
      for (double fy = 0.025; fy < 1; fy += 0.05) {
        double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
        for (const auto& v : vs) xmin = std::min(xmin, v.re), xmax = std::max(xmax, v.re), ymin = std::min(ymin, v.im), ymax = std::max(ymax, v.im);
        const double x = xmin + fx * (xmax - xmin), y = ymin + fy * (ymax - ymin);
        if (!inside_polygon(vs, x, y)) continue;
        const Point q = axes().to_pixel({x, y});
        if (boundary_pixels(vs, axes(), q) < 6 || distance_to(curves, q) < 10) continue;
        if (std::abs(q.x - label.x) < 20 && std::abs(q.y - label.y) < 12) continue;  // the zone's name
        EXPECT_TRUE(near_colour(pixel_at(image(), q), expected, 3)) << paper_scenario().zone_ids[k];
        ++checked;
      }
    // A zone much larger than its label must show its fill somewhere (a small one may be all
    // boundary and label).
    double area = 0;
    for (std::size_t i = 0; i < vs.size(); ++i) {
      const Point a = axes().to_pixel({vs[i].re, vs[i].im}), b = axes().to_pixel({vs[(i + 1) % vs.size()].re, vs[(i + 1) % vs.size()].im});
      area += (a.x * b.y - b.x * a.y) / 2;
    }
    if (std::abs(area) > 4000) {
      EXPECT_GT(checked, 4) << paper_scenario().zone_ids[k];
    }
  }
}

TEST_F(SceneTest, PathColourWherePathPointsMap) {
  for (std::size_t i = 0; i < optimal_plan().uavs.size(); ++i) {
    const UavReport& u = optimal_plan().uavs[i];
    int hits = 0, samples = 0;
    for (const PHQuintic<double>& seg : u.segments)
      for (int k = 0; k <= 300; ++k, ++samples) {
        const Complex<double> p = seg.point(k / 300.0);
        hits += near_colour(pixel_at(image(), axes().to_pixel({p.re, p.im})), uav_colour(i), 12);
      }
    EXPECT_GT(hits, 0.85 * samples) << u.id;
  }
}

TEST_F(SceneTest, OffsetsAreDashed) {
  for (std::size_t i = 0; i < optimal_plan().uavs.size(); ++i) {
    const UavReport& u = optimal_plan().uavs[i];
    const double d = paper_scenario().uavs[i].safety_margin;
    int on = 0, total = 0;
    for (const PHQuintic<double>& seg : u.segments) {
      for (int k = 0; k <= 3000; ++k) {
        const double t = k / 3000.0;
        const Complex<double> p = seg.point(t), n = seg.unit_normal(t);
        const Point q = axes().to_pixel({p.re + d * n.re, p.im + d * n.im});
        if (!inside_image(image(), q)) continue;
        const Rgba c = pixel_at(image(), q);
        ++total;
        on += !near_colour(c, kBackground, 20) && !near_colour(c, blend(kZoneFill, kBackground), 20);
      }
    }
    ASSERT_GT(total, 1000);
    EXPECT_GT(on, 0.3 * total) << u.id;
    EXPECT_LT(on, 0.9 * total) << u.id;  // gaps: a dashed line, not a solid one
  }
}

TEST_F(SceneTest, LegendHoldsText) {
  const render::Viewport box = axes().legend_box();
  ASSERT_GT(box.width, 0);
  ASSERT_GT(box.height, 0);
  int dark = 0;
  for (int y = box.y; y < box.y + box.height; ++y)
    for (int x = box.x; x < box.x + box.width; ++x) {
      const Rgba c = image().pixel(x, y);
      dark += c.r < 100 && c.g < 100 && c.b < 100;
    }
  EXPECT_GT(dark, 200);  // glyphs of the labels, not only the stroke samples
}

TEST_F(SceneTest, SecondRenderGivesTheSameBytes) {
  SceneOptions options;
  options.title = "test scene";
  options.separation = separation_mark(optimal_plan());
  const std::string again = render::encode_png(draw_scene(paper_scenario(), optimal_plan().uavs, options).image);
  EXPECT_EQ(again, render::encode_png(image()));
}

TEST(PaperFigures, BrokenConstraintsMarkedAtTheirWitness) {
  const auto stage = std::find_if(paper_plan().stages.begin(), paper_plan().stages.end(),
                                  [](const StageReport& s) { return s.name == "initial"; });
  ASSERT_NE(stage, paper_plan().stages.end());
  SceneOptions options;
  options.offsets = false;
  const DrawnFigure drawn = draw_scene(paper_scenario(), stage->uavs, options);
  int marks = 0;
  for (const UavReport& u : stage->uavs)
    for (const auto& witness : {u.curvature->witness_t, u.clearance->witness_t}) {
      ASSERT_EQ(u.segments.size(), 1u);  // paper mode: the paper's single quintics
      if (!witness) continue;
      const Complex<double> p = u.segments.at(0).point(*witness);
      const Point q = drawn.axes[0].to_pixel({p.re, p.im});
      // The cross's centre is drawn in the mark colour, over the path.
      bool found = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          found = found || near_colour(pixel_at(drawn.image, {q.x + dx, q.y + dy}), kViolation, 40);
      EXPECT_TRUE(found) << u.id << " witness t = " << *witness;
      ++marks;
    }
  EXPECT_GE(marks, 4);  // both initial paths break both constraints
}

TEST(Profiles, CurvatureAndClearanceCurvesAndBounds) {
  const PlanReport& plan = optimal_plan();
  const DrawnFigure drawn = draw_profiles(paper_scenario(), plan.uavs, "profiles");
  EXPECT_EQ(drawn.image.width, 1200);
  ASSERT_EQ(drawn.axes.size(), 2 * plan.uavs.size());
  for (std::size_t i = 0; i < plan.uavs.size(); ++i) {
    const UavReport& u = plan.uavs[i];
    const render::Axes& kappa = drawn.axes[2 * i];
    int hits = 0, samples = 0;
    double before = 0;  // arc length flown before the segment
    for (const PHQuintic<double>& seg : u.segments) {
      for (int k = 0; k <= 200; ++k, ++samples) {
        const double t = k / 200.0;
        hits += near_colour(pixel_at(drawn.image, kappa.to_pixel({before + seg.arc_length(t), seg.curvature(t)})),
                            uav_colour(i), 12);
      }
      before += seg.arc_length();
    }
    EXPECT_GT(hits, 0.85 * samples) << u.id;
    // The bound lines +-1/rho are dashed in the mark colour.
    const double rho = paper_scenario().uavs[i].min_turn_radius;
    for (double side : {1.0, -1.0}) {
      int dark = 0;
      for (int k = 0; k <= 100; ++k)
        dark += near_colour(pixel_at(drawn.image, kappa.to_pixel({before * k / 100, side / rho})), kViolation, 60);
      EXPECT_GT(dark, 20) << u.id;
      EXPECT_LT(dark, 95) << u.id;
    }
  }
}

TEST(Scene, ChainsAreDrawnWithTheirJointsMarked) {
  // UAV1's path cut into a chain: its own first segment, then two G2 successors.
  UavReport uav = optimal_plan().uavs.at(0);
  uav.segments.push_back(g2_successor(uav.segments.back(), 1, 1.0, {1.2, 0.2}));
  uav.segments.push_back(g2_successor(uav.segments.back(), 1, 0.9, {1.0, -0.1}));
  SceneOptions options;
  options.closest_approach = false;
  options.offsets = false;
  const DrawnFigure drawn = draw_scene(paper_scenario(), {uav}, options);
  for (std::size_t k = 1; k < uav.segments.size(); ++k) {
    const PHQuintic<double>& seg = uav.segments[k];
    // Off the path's 2.5 px stroke, inside the joint's 8 px square: the square is there.
    const Complex<double> p = seg.start(), n = seg.unit_normal(0);
    const Point q = drawn.axes[0].to_pixel({p.re, p.im});
    const Point n_px = drawn.axes[0].to_pixel({p.re + n.re, p.im + n.im});
    const double len = std::hypot(n_px.x - q.x, n_px.y - q.y);
    const Point beside{q.x + 3 * (n_px.x - q.x) / len, q.y + 3 * (n_px.y - q.y) / len};
    EXPECT_TRUE(near_colour(pixel_at(drawn.image, beside), uav_colour(0), 12)) << "joint " << k - 1;
    // Beside the middle of a segment, where no joint is, only background.
    const Complex<double> m = seg.point(0.5), mn = seg.unit_normal(0.5);
    const Point mq = drawn.axes[0].to_pixel({m.re, m.im}), mq1 = drawn.axes[0].to_pixel({m.re + mn.re, m.im + mn.im});
    const double mlen = std::hypot(mq1.x - mq.x, mq1.y - mq.y);
    EXPECT_FALSE(near_colour(pixel_at(drawn.image, {mq.x + 3 * (mq1.x - mq.x) / mlen, mq.y + 3 * (mq1.y - mq.y) / mlen}),
                             uav_colour(0), 12)) << "segment " << k;
    // And every segment is drawn in the path's colour.
    int hits = 0;
    for (int j = 0; j <= 100; ++j) {
      const Complex<double> r = seg.point(j / 100.0);
      hits += near_colour(pixel_at(drawn.image, drawn.axes[0].to_pixel({r.re, r.im})), uav_colour(0), 12);
    }
    EXPECT_GT(hits, 85) << "segment " << k;
  }
}

TEST(Figures, ComposedForAPlanAsPngs) {
  const auto files = compose_figures(paper_scenario(), optimal_plan());
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].first, "plan.png");
  EXPECT_EQ(files[1].first, "profiles.png");
  const render::Image plan = render::decode_png(files[0].second);
  EXPECT_EQ(plan.width, 1200);
  EXPECT_EQ(plan.height, 900);
  EXPECT_EQ(files, compose_figures(paper_scenario(), optimal_plan()));
}

}  // namespace
}  // namespace phplan::figures
