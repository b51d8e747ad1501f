// Figures of a spatial plan checked pixel by pixel: the top view (paths' projections, zone
// footprints, altitude ranges in the legend), the 3D view (tubes in the UAVs' colours, prisms
// where their projections fall, everything framed) and the profiles (z(s) over the bands of the
// zones passed over or under, gamma(s) with its bounds, kappa(s)). The scenario and report are
// built in code from kernel constructions (planar Hermite interpolants lifted to helices), their
// climb certificates from the kernel.
#include "hermite.h"
#include "pixel_checks.h"
#include "plan_figures.h"
#include "spatial_certificates.h"
#include "spatial_hermite.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

namespace phplan::figures {
namespace {

using render::Point;
using render::Rgba;
using namespace render::pixel_checks;

constexpr double kDeg = std::numbers::pi / 180;

UavSpec uav(std::string id, Pose start, double start_z, Pose goal, double goal_z) {
  UavSpec u;
  u.id = std::move(id);
  u.start = start, u.goal = goal, u.start_z = start_z, u.goal_z = goal_z;
  u.min_turn_radius = 30, u.safety_margin = 10, u.max_climb_deg = 12, u.max_descent_deg = 12;
  return u;
}

// UAV1 flies over STADIUM (ceiling 60), UAV2 over STADIUM and under CTR (floor 150); TOWER
// (20 to 80) is aside.
const Scenario& spatial_scenario() {
  static const Scenario s = [] {
    Scenario sc;
    sc.name = "over-and-under";
    sc.spatial = true;
    sc.uavs = {uav("UAV1", {0, 150, 0}, 70, {400, 150, 0}, 120), uav("UAV2", {0, 260, -20 * kDeg}, 80, {420, 60, 0}, 100)};
    sc.zones = {DiscZone{{200, 150}, 60}, PolygonZone{{{250, 0}, {400, 0}, {400, 120}, {250, 120}}},
                PolygonZone{{{100, 260}, {160, 260}, {160, 320}, {100, 320}}}};
    sc.zone_ids = {"STADIUM", "CTR", "TOWER"};
    const double inf = INFINITY;
    sc.zone_altitudes = {{-inf, 60}, {150, inf}, {20, 80}};
    return sc;
  }();
  return s;
}

const PlanReport& spatial_plan() {
  static const PlanReport r = [] {
    PlanReport report;
    report.scenario = spatial_scenario().name;
    report.status = "solved";
    UavReport a;
    a.id = "UAV1";
    // Climbing across STADIUM at a constant 7.1 degrees, its projection a straight line.
    const PHQuintic<double> line = hermite_least_energy(pose_hermite({0, 150, 0}, {400, 150, 0}, 400, 400));
    a.spatial_segments = {lifted_helix(line, 70, std::atan(50 / line.arc_length()))};
    UavReport b;
    b.id = "UAV2";
    const PHQuintic<double> planar = hermite_least_energy(pose_hermite({0, 260, -20 * kDeg}, {420, 60, 0}, 400, 400));
    b.spatial_segments = {lifted_helix(planar, 80, std::atan(20 / planar.arc_length()))};
    for (UavReport* u : {&a, &b}) u->climb = certify_climb(u->spatial_segments[0], 12, 12);
    report.uavs = {a, b};
    return report;
  }();
  return r;
}

// Signed distance to a disc or an axis-aligned rectangle's footprint (the test's zones).
double footprint_distance(const Zone& zone, double x, double y) {
  if (const auto* disc = std::get_if<DiscZone>(&zone)) return std::hypot(x - disc->center.re, y - disc->center.im) - disc->radius;
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const auto& v : std::get<PolygonZone>(zone).vertices)
    x0 = std::min(x0, v.re), x1 = std::max(x1, v.re), y0 = std::min(y0, v.im), y1 = std::max(y1, v.im);
  const double dx = std::max(x0 - x, x - x1), dy = std::max(y0 - y, y - y1);
  return dx > 0 && dy > 0 ? std::hypot(dx, dy) : std::max(dx, dy);
}

struct PathSample {
  double s;
  Vec3<double> p;
  double gamma_deg, kappa;
};
std::vector<PathSample> samples(const UavReport& u, int n = 300) {
  std::vector<PathSample> out;
  double before = 0;
  for (const SpatialPHQuintic<double>& seg : u.spatial_segments) {
    for (int k = 0; k <= n; ++k) {
      const double t = double(k) / n;
      out.push_back({before + seg.arc_length(t), seg.point(t), climb_angle(seg, t) / kDeg, curvature(seg, t)});
    }
    before += seg.arc_length();
  }
  return out;
}

TEST(SpatialFigures, AltitudeLabels) {
  EXPECT_EQ(altitude_label("STADIUM", {-INFINITY, 60}), "STADIUM z ≤ 60");
  EXPECT_EQ(altitude_label("CTR", {150, INFINITY}), "CTR z ≥ 150");
  EXPECT_EQ(altitude_label("TOWER", {20, 80.5}), "TOWER 20 ≤ z ≤ 80.5");
  EXPECT_EQ(altitude_label("Z1", {}), "Z1 all altitudes");
}

TEST(SpatialFigures, ComposedAsThreePngsTheSameBytesTwice) {
  const auto files = compose_figures(spatial_scenario(), spatial_plan());
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].first, "plan.png");
  EXPECT_EQ(files[1].first, "profiles.png");
  EXPECT_EQ(files[2].first, "plan3d.png");
  const render::Image view = render::decode_png(files[2].second);
  EXPECT_EQ(view.width, 1200);
  EXPECT_EQ(view.height, 900);
  EXPECT_EQ(files, compose_figures(spatial_scenario(), spatial_plan()));
  EXPECT_TRUE(spatial_figures(spatial_scenario(), spatial_plan().uavs));
}

TEST(TopView, PathColourAlongTheHorizontalProjection) {
  const DrawnFigure drawn = draw_top_view(spatial_scenario(), spatial_plan().uavs, "top");
  for (std::size_t i = 0; i < spatial_plan().uavs.size(); ++i) {
    const std::vector<PathSample> ps = samples(spatial_plan().uavs[i]);
    int hits = 0;
    for (const PathSample& p : ps) hits += near_colour(pixel_at(drawn.image, drawn.axes[0].to_pixel({p.p.x, p.p.y})), uav_colour(i), 12);
    EXPECT_GT(hits, 0.85 * ps.size()) << spatial_plan().uavs[i].id;
  }
}

TEST(TopView, ZoneFootprintFilledAndLegendHoldsText) {
  const DrawnFigure drawn = draw_top_view(spatial_scenario(), spatial_plan().uavs, "top");
  const render::Axes& axes = drawn.axes[0];
  // Inside STADIUM, well away from UAV1's path along y = 150 and the zone's name.
  int checked = 0;
  for (double x = 165; x <= 235; x += 10)
    for (double y : {105.0, 112.0, 188.0, 195.0}) {
      if (std::hypot(x - 200, y - 150) > 52) continue;
      EXPECT_TRUE(near_colour(pixel_at(drawn.image, axes.to_pixel({x, y})), blend(kZoneFill, kBackground), 3)) << x << ", " << y;
      ++checked;
    }
  EXPECT_GT(checked, 8);
  const render::Viewport box = axes.legend_box();
  int dark = 0;
  for (int y = box.y; y < box.y + box.height; ++y)
    for (int x = box.x; x < box.x + box.width; ++x) {
      const Rgba c = drawn.image.pixel(x, y);
      dark += c.r < 100 && c.g < 100 && c.b < 100;
    }
  EXPECT_GT(dark, 400);  // five entries: two UAVs and three zones with their altitude ranges
}

class View3D : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { drawn_ = new DrawnView3D(draw_view_3d(spatial_scenario(), spatial_plan().uavs, "3d")); }
  static void TearDownTestSuite() { delete drawn_; }
  static DrawnView3D* drawn_;
};
DrawnView3D* View3D::drawn_ = nullptr;

// Points of the zones' drawn surfaces (walls cut at the view's altitude range, closed caps).
std::vector<render::Point3> zone_surface_points(const Scenario& scenario, std::array<double, 2> range) {
  std::vector<render::Point3> out;
  for (std::size_t j = 0; j < scenario.zones.size(); ++j) {
    const AltitudeRange a = scenario.zone_altitudes[j];
    const double bottom = std::max(a.floor, range[0]), top = std::min(a.ceiling, range[1]);
    std::vector<Point> outline;
    if (const auto* disc = std::get_if<DiscZone>(&scenario.zones[j])) {
      for (int k = 0; k < 240; ++k)
        outline.push_back({disc->center.re + disc->radius * std::cos(k * std::numbers::pi / 120),
                           disc->center.im + disc->radius * std::sin(k * std::numbers::pi / 120)});
    } else {
      const auto& vs = std::get<PolygonZone>(scenario.zones[j]).vertices;
      for (std::size_t k = 0; k < vs.size(); ++k)
        for (int m = 0; m < 60; ++m) {
          const auto& p = vs[k];
          const auto& q = vs[(k + 1) % vs.size()];
          outline.push_back({p.re + (q.re - p.re) * m / 60, p.im + (q.im - p.im) * m / 60});
        }
    }
    for (const Point& o : outline)
      for (int m = 0; m <= 80; ++m) out.push_back({o.x, o.y, bottom + (top - bottom) * m / 80});
    for (double level : {a.floor, a.ceiling}) {
      if (!std::isfinite(level)) continue;
      double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
      for (const Point& o : outline) x0 = std::min(x0, o.x), x1 = std::max(x1, o.x), y0 = std::min(y0, o.y), y1 = std::max(y1, o.y);
      for (int u = 0; u <= 80; ++u)
        for (int v = 0; v <= 80; ++v) {
          const double x = x0 + (x1 - x0) * u / 80, y = y0 + (y1 - y0) * v / 80;
          if (footprint_distance(scenario.zones[j], x, y) <= 0) out.push_back({x, y, level});
        }
    }
  }
  return out;
}

TEST_F(View3D, PathColourAlongTheTubesWhereNoZoneIsInFront) {
  const render::Scene3D& scene = drawn_->scene;
  const std::vector<render::Point3> surface = zone_surface_points(spatial_scenario(), scene.altitude_range());
  std::vector<Point> labels;  // the zones' names are drawn over the view
  for (const render::Point3& p : {render::Point3{200, 150, 60}, render::Point3{325, 60, 150}, render::Point3{130, 290, 80}})
    labels.push_back(scene.to_pixel(p));
  for (std::size_t i = 0; i < spatial_plan().uavs.size(); ++i) {
    const std::vector<PathSample> ps = samples(spatial_plan().uavs[i]);
    int clear = 0, exact = 0;
    for (const PathSample& p : ps) {
      const render::Point3 q{p.p.x, p.p.y, p.p.z};
      const Point at = scene.to_pixel(q);
      const Rgba c = pixel_at(drawn_->image, at);
      EXPECT_FALSE(near_colour(c, kBackground, 10)) << spatial_plan().uavs[i].id << " at s = " << p.s;
      bool hidden = false;
      for (const Point& l : labels) hidden = hidden || std::hypot(l.x - at.x, l.y - at.y) < 30;
      for (const render::Point3& z : surface) {
        if (hidden) break;
        const Point zp = scene.to_pixel(z);
        hidden = std::hypot(zp.x - at.x, zp.y - at.y) < 4 && scene.depth(z) < scene.depth(q);
      }
      if (hidden) continue;
      ++clear;
      exact += shade_of(c, uav_colour(i), 8);
    }
    EXPECT_GT(clear, 100) << spatial_plan().uavs[i].id;
    EXPECT_GT(exact, 0.97 * clear) << spatial_plan().uavs[i].id;
  }
}

TEST_F(View3D, FramesEveryZoneCornerAndPathEnd) {
  const render::Scene3D& scene = drawn_->scene;
  const render::Viewport plot = scene.plot_area();
  const auto [ground, top] = scene.altitude_range();
  const auto inside = [&](render::Point3 p) {
    const Point q = scene.to_pixel(p);
    return q.x >= plot.x && q.y >= plot.y && q.x <= plot.x + plot.width && q.y <= plot.y + plot.height;
  };
  for (std::size_t j = 0; j < spatial_scenario().zones.size(); ++j) {
    const AltitudeRange a = spatial_scenario().zone_altitudes[j];
    std::vector<Point> corners;
    if (const auto* disc = std::get_if<DiscZone>(&spatial_scenario().zones[j])) {
      for (int k = 0; k < 8; ++k)
        corners.push_back({disc->center.re + disc->radius * std::cos(k * std::numbers::pi / 4),
                           disc->center.im + disc->radius * std::sin(k * std::numbers::pi / 4)});
    } else {
      for (const auto& v : std::get<PolygonZone>(spatial_scenario().zones[j]).vertices) corners.push_back({v.re, v.im});
    }
    for (const Point& c : corners)
      for (double z : {std::isfinite(a.floor) ? a.floor : ground, std::isfinite(a.ceiling) ? a.ceiling : top})
        EXPECT_TRUE(inside({c.x, c.y, z})) << spatial_scenario().zone_ids[j];
  }
  for (const UavReport& u : spatial_plan().uavs) {
    const auto& segs = u.spatial_segments;
    for (const Vec3<double>& p : {segs.front().start(), segs.back().end()}) EXPECT_TRUE(inside({p.x, p.y, p.z})) << u.id;
  }
}

TEST_F(View3D, PrismColourWhereItsProjectionFalls) {
  // TOWER (20 to 80) is crossed by no path: inside its projection the zone's grey over the
  // ground, bluish like kZoneFill, not the background.
  int checked = 0;
  for (double x : {115.0, 130.0, 145.0})
    for (double z : {35.0, 50.0, 65.0}) {
      const Rgba c = pixel_at(drawn_->image, drawn_->scene.to_pixel({x, 290, z}));
      EXPECT_LT(c.r, 235) << x << ", " << z;
      EXPECT_GE(c.b, c.r) << x << ", " << z;
      EXPECT_LT(std::abs(c.r - c.g), 6) << x << ", " << z;
      ++checked;
    }
  EXPECT_EQ(checked, 9);
}

class SpatialProfiles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    drawn_ = new DrawnFigure(draw_spatial_profiles(spatial_scenario(), spatial_plan().uavs, "profiles"));
  }
  static void TearDownTestSuite() { delete drawn_; }
  static DrawnFigure* drawn_;
  static const render::Axes& axes(std::size_t uav, std::size_t plot) { return drawn_->axes.at(4 * uav + plot); }
};
DrawnFigure* SpatialProfiles::drawn_ = nullptr;

TEST_F(SpatialProfiles, FourPlotsPerUavWithTheCurves) {
  ASSERT_EQ(drawn_->axes.size(), 4 * spatial_plan().uavs.size());
  for (std::size_t i = 0; i < spatial_plan().uavs.size(); ++i) {
    const std::vector<PathSample> ps = samples(spatial_plan().uavs[i]);
    int kappa = 0, altitude = 0, gamma = 0;
    for (const PathSample& p : ps) {
      kappa += near_colour(pixel_at(drawn_->image, axes(i, 0).to_pixel({p.s, p.kappa})), uav_colour(i), 12);
      altitude += near_colour(pixel_at(drawn_->image, axes(i, 2).to_pixel({p.s, p.p.z})), uav_colour(i), 12);
      gamma += near_colour(pixel_at(drawn_->image, axes(i, 3).to_pixel({p.s, p.gamma_deg})), uav_colour(i), 12);
    }
    EXPECT_GT(kappa, 0.85 * ps.size()) << spatial_plan().uavs[i].id;
    EXPECT_GT(altitude, 0.85 * ps.size()) << spatial_plan().uavs[i].id;
    EXPECT_GT(gamma, 0.85 * ps.size()) << spatial_plan().uavs[i].id;
  }
}

TEST_F(SpatialProfiles, ClimbAndDescentBoundsDashed) {
  for (std::size_t i = 0; i < spatial_plan().uavs.size(); ++i) {
    const double length = samples(spatial_plan().uavs[i]).back().s;
    for (double bound : {12.0, -12.0}) {
      int dark = 0;
      for (int k = 0; k <= 100; ++k)
        dark += near_colour(pixel_at(drawn_->image, axes(i, 3).to_pixel({length * k / 100, bound})), kViolation, 60);
      EXPECT_GT(dark, 20) << bound;
      EXPECT_LT(dark, 95) << bound;
    }
  }
}

// Where the path's projection is over a zone's footprint, the zone's band spans its altitude
// range and the path's z(s) lies outside it (over STADIUM's ceiling, under CTR's floor).
TEST_F(SpatialProfiles, ZoneBandsWhereThePathPassesOverOrUnder) {
  const Rgba band = blend(kZoneFill, kBackground);
  struct Case { std::size_t uav; std::size_t zone; bool over; };
  for (const Case& c : {Case{0, 0, true}, Case{1, 1, false}}) {
    const render::Axes& alt = axes(c.uav, 2);
    const AltitudeRange a = spatial_scenario().zone_altitudes[c.zone];
    const double limit = c.over ? a.ceiling : a.floor;
    int inside_band = 0, outside = 0;
    // The zone's name is written at the middle of the stretch over it, on its limit line.
    double first = INFINITY, last = -INFINITY;
    for (const PathSample& p : samples(spatial_plan().uavs[c.uav]))
      if (footprint_distance(spatial_scenario().zones[c.zone], p.p.x, p.p.y) <= 0) first = std::min(first, p.s), last = std::max(last, p.s);
    const double name_x = alt.to_pixel({(first + last) / 2, limit}).x;
    for (const PathSample& p : samples(spatial_plan().uavs[c.uav])) {
      const double d = footprint_distance(spatial_scenario().zones[c.zone], p.p.x, p.p.y);
      const bool over_footprint = d < -4, clear_of_footprint = d > 4;
      const Point line = alt.to_pixel({p.s, limit});
      const Point into_band{line.x, line.y + (c.over ? 6 : -6)}, beyond{line.x, line.y + (c.over ? -6 : 6)};
      const double path_px = alt.to_pixel({p.s, p.p.z}).y;
      if (over_footprint) {
        EXPECT_TRUE(c.over ? p.p.z > limit : p.p.z < limit) << "s = " << p.s;
        const bool by_name = std::abs(line.x - name_x) < 45;
        if (!by_name) EXPECT_TRUE(near_colour(pixel_at(drawn_->image, into_band), band, 3)) << "s = " << p.s;
        if (std::abs(beyond.y - path_px) > 6 && !by_name) {
          EXPECT_TRUE(near_colour(pixel_at(drawn_->image, beyond), kBackground, 3)) << "s = " << p.s;
        }
        ++inside_band;
      } else if (clear_of_footprint && std::abs(into_band.y - path_px) > 6) {
        EXPECT_FALSE(near_colour(pixel_at(drawn_->image, into_band), band, 3)) << "s = " << p.s;
        ++outside;
      }
    }
    EXPECT_GT(inside_band, 20) << spatial_scenario().zone_ids[c.zone];
    EXPECT_GT(outside, 20) << spatial_scenario().zone_ids[c.zone];
  }
}

TEST(SpatialFigures, PlanarPathInASpatialPlanFliesLevelAtItsStartAltitude) {
  UavReport level;
  level.id = "UAV1";  // starts at z = 70
  level.segments = {hermite_least_energy(pose_hermite({0, 150, 0}, {400, 150, 0}, 400, 400))};
  const DrawnView3D drawn = draw_view_3d(spatial_scenario(), {level}, "level");
  int checked = 0, hits = 0;
  for (int k = 0; k <= 100; ++k) {
    const Complex<double> p = level.segments[0].point(k / 100.0);
    if (p.re > 170) continue;  // beyond, CTR's floor is nearer the camera than the path
    hits += shade_of(pixel_at(drawn.image, drawn.scene.to_pixel({p.re, p.im, 70})), uav_colour(0), 8);
    ++checked;
  }
  EXPECT_GT(checked, 30);
  EXPECT_GT(hits, 0.95 * checked);
}

TEST(SharedProfiles, MoreThanSixUavsShareOneRow) {
  const PHQuintic<double> line = hermite_least_energy(pose_hermite({0, 150, 0}, {400, 150, 0}, 400, 400));
  std::vector<UavReport> fleet;
  for (int k = 0; k < 7; ++k) {
    UavReport u;
    u.id = "U" + std::to_string(k);
    u.spatial_segments = {lifted_helix(line, 70 + 15 * k, 0.05)};
    fleet.push_back(u);
  }
  const DrawnFigure drawn = draw_spatial_profiles(spatial_scenario(), fleet, "fleet");
  ASSERT_EQ(drawn.axes.size(), 4u);
  EXPECT_EQ(drawn.image.height, 40 + 2 * 280);
  for (std::size_t i = 0; i < fleet.size(); ++i) {
    int hits = 0;
    const std::vector<PathSample> ps = samples(fleet[i]);
    for (const PathSample& p : ps) hits += near_colour(pixel_at(drawn.image, drawn.axes[2].to_pixel({p.s, p.p.z})), uav_colour(i), 12);
    EXPECT_GT(hits, 0.85 * ps.size()) << fleet[i].id;
  }
}

// The benchmark's sizes (16 UAVs, 200 prisms at mixed altitude ranges) still draw: the legends
// stay inside the figures and name at most nine zone entries, every path end is framed.
TEST(SpatialFigures, SixteenUavsOverTwoHundredZones) {
  Scenario sc;
  sc.name = "crowded";
  sc.spatial = true;
  const double inf = INFINITY;
  for (int k = 0; k < 200; ++k) {
    const double x = 30 * (k % 20), y = 30 * (k / 20);
    sc.zones.push_back(PolygonZone{{{x, y}, {x + 12, y}, {x + 12, y + 12}, {x, y + 12}}});
    sc.zone_ids.push_back("Z" + std::to_string(k));
    const AltitudeRange ranges[] = {{-inf, 40}, {90, inf}, {20, 60}, {}};
    sc.zone_altitudes.push_back(ranges[k % 4]);
  }
  PlanReport report;
  report.status = "solved";
  for (int i = 0; i < 16; ++i) {
    const PHQuintic<double> planar = hermite_least_energy(pose_hermite({-20, 10.0 + 18 * i, 0}, {600, 300.0 - 18 * i, 0}, 600, 600));
    UavReport u;
    u.id = "UAV" + std::to_string(i + 1);
    u.spatial_segments = {lifted_helix(planar, 45 + 2 * i, 0.02)};
    report.uavs.push_back(u);
  }
  const auto files = compose_figures(sc, report);
  ASSERT_EQ(files.size(), 3u);
  const DrawnView3D view = draw_view_3d(sc, report.uavs, "crowded");
  const render::Viewport legend = view.scene.legend_box(), plot = view.scene.plot_area();
  EXPECT_LE(legend.y + legend.height, view.image.height);
  EXPECT_LE(legend.x + legend.width, view.image.width);
  for (const UavReport& u : report.uavs)
    for (const Vec3<double>& p : {u.spatial_segments[0].start(), u.spatial_segments[0].end()}) {
      const Point q = view.scene.to_pixel({p.x, p.y, p.z});
      EXPECT_TRUE(q.x >= plot.x && q.y >= plot.y && q.x <= plot.x + plot.width && q.y <= plot.y + plot.height) << u.id;
    }
  const DrawnFigure top = draw_top_view(sc, report.uavs, "crowded");
  const render::Viewport box = top.axes[0].legend_box();
  // 16 UAVs, 8 zones and one "and 192 more zones" entry: 25 rows of 18 px at most in columns.
  EXPECT_LE(box.height, static_cast<int>(0.6 * (900 - 110)) + 20);
  EXPECT_LE(box.x + box.width, 1200);
}

}  // namespace
}  // namespace phplan::figures
