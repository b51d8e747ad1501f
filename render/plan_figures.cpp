#include "plan_figures.h"
#include "plan_figures_common.h"

#include "measures.h"
#include "ph_chain.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <set>

namespace phplan::figures {
namespace {

using namespace detail;
using detail::signed_distance;  // overloaded below for a list of zones

struct PathPoint {
  std::size_t segment;
  double t;
};

// A UAV's path: its segments, and arc length along them (the exact length, and each segment's
// start, rounded; ph_chain.h).
struct Path {
  std::vector<PHQuintic<double>> segments;
  ChainArcLength along;

  explicit Path(const UavReport& uav) : segments(uav.segments), along(segments) {}
  Point at(const PathPoint& p) const { return to_point(segments[p.segment].point(p.t)); }
  // The point at arc length s, clamped to [0, L] (locate() refuses what rounding puts past it).
  Point at_arc_length(double s) const {
    const ChainArcLength::Location l = along.locate(std::clamp(s, 0.0, along.length()));
    return at({l.segment, l.t});
  }
  double length() const { return along.length(); }
};

ZoneDistance signed_distance(const Complex<double>& q, const std::vector<Zone>& zones) {
  ZoneDistance best;
  for (std::size_t k = 0; k < zones.size(); ++k) {
    ZoneDistance d = signed_distance(q, zones[k]);
    if (d.distance < best.distance) {
      best = d;
      best.zone = static_cast<int>(k);
    }
  }
  return best;
}

// The parameter minimising f on a path: dense samples, then golden section around the best.
template <class F>
PathPoint argmin_on_path(const Path& path, F f) {
  constexpr int kSamples = 400;
  PathPoint best{0, 0};
  double best_value = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < path.segments.size(); ++k)
    for (int i = 0; i <= kSamples; ++i) {
      const PathPoint p{k, double(i) / kSamples};
      const double v = f(p);
      if (v < best_value) best_value = v, best = p;
    }
  double lo = std::max(0.0, best.t - 1.0 / kSamples), hi = std::min(1.0, best.t + 1.0 / kSamples);
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int i = 0; i < 60; ++i) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (f({best.segment, a}) < f({best.segment, b})) hi = b; else lo = a;
  }
  const PathPoint refined{best.segment, (lo + hi) / 2};
  return f(refined) < best_value ? refined : best;
}

// World bounds of everything a scene draws.
struct Bounds {
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  void add(Point p) {
    xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
  }
  void add_disc(Point c, double r) { add({c.x - r, c.y - r}), add({c.x + r, c.y + r}); }
  double span() const { return std::max({xmax - xmin, ymax - ymin, 1e-9}); }
};

Point pose_point(const Pose& p) { return {p.x, p.y}; }

std::array<Point, 2> tangent_circle_centres(const Pose& p, double rho) {
  const double nx = -std::sin(p.heading), ny = std::cos(p.heading);
  return {Point{p.x + rho * nx, p.y + rho * ny}, Point{p.x - rho * nx, p.y - rho * ny}};
}

std::string length_label(const UavReport& uav, const Path& path, const std::string& note) {
  std::string label = uav.id + ": L = " + format("%.2f", path.length());
  if (path.segments.size() > 1) label += " (" + std::to_string(path.segments.size()) + " segments)";
  if (!note.empty()) label += " " + note;
  if (uav.clearance && std::isfinite(uav.clearance->lower)) label += ", clearance " + format("%.3f", uav.clearance->lower);
  return label;
}

// The text saying which constraint a certificate proves broken, at its witness.
std::string witness_label(const std::string& what, double t) { return what + " at t = " + format("%.3f", t); }

}  // namespace

render::Rgba uav_colour(std::size_t i) {
  static constexpr Rgba kPalette[] = {{31, 119, 180, 255}, {255, 127, 14, 255}, {44, 160, 44, 255},
                                      {214, 39, 40, 255},  {148, 103, 189, 255}, {140, 86, 75, 255},
                                      {227, 119, 194, 255}, {188, 189, 34, 255}, {23, 190, 207, 255},
                                      {0, 0, 128, 255}};
  if (i < std::size(kPalette)) return kPalette[i];
  // Golden-angle hues, alternately dark and bright so that neighbours differ in lightness too
  // (and from the palette above, whose colours are mid-bright).
  const double h = std::fmod(double(i) * 0.618033988749895, 1.0) * 6;
  const int sector = static_cast<int>(h);
  const double f = h - sector, v = i % 2 == 0 ? 0.55 : 0.95, s = 0.9;
  const double p = v * (1 - s), q = v * (1 - s * f), u = v * (1 - s * (1 - f));
  const double rgb[6][3] = {{v, u, p}, {q, v, p}, {p, v, u}, {p, q, v}, {u, p, v}, {v, p, q}};
  const auto c = [](double x) { return static_cast<std::uint8_t>(std::lround(x * 255)); };
  return {c(rgb[sector][0]), c(rgb[sector][1]), c(rgb[sector][2]), 255};
}

DrawnFigure draw_scene(const Scenario& scenario, const std::vector<UavReport>& uavs, const SceneOptions& options) {
  std::vector<Path> paths;
  for (const UavReport& u : uavs) paths.emplace_back(u);

  Bounds bounds;
  for (const Zone& z : scenario.zones) {
    if (const auto* disc = std::get_if<DiscZone>(&z)) bounds.add_disc(to_point(disc->center), disc->radius);
    else for (const auto& v : std::get<PolygonZone>(z).vertices) bounds.add(to_point(v));
  }
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    for (const auto& seg : paths[i].segments)
      for (int k = 0; k <= 64; ++k) bounds.add(to_point(seg.point(k / 64.0)));
    if (const UavSpec* spec = spec_of(scenario, uavs[i].id); spec && options.tangent_circles)
      for (const Pose& p : {spec->start, spec->goal})
        for (Point c : tangent_circle_centres(p, spec->min_turn_radius)) bounds.add_disc(c, spec->min_turn_radius);
  }
  const double pad = 0.06 * bounds.span();
  // Room below for the key to the marks, above for the legend.
  const int legend_rows = static_cast<int>(std::min<std::size_t>(uavs.size(), 8)) + 1;
  const double legend_room = (legend_rows * 20.0 + 20) / options.height * bounds.span();

  render::Figure figure(options.width, options.height, kBackground);
  const render::Viewport view{70, 50, options.width - 100, options.height - 110};
  render::Axes& axes = figure.add_axes(view);
  axes.set_equal_aspect(true);
  const double xmin = bounds.xmin - pad, xmax = bounds.xmax + pad;
  const double ymin = bounds.ymin - 2 * pad, ymax = bounds.ymax + pad + legend_room;
  axes.set_limits(xmin, xmax, ymin, ymax);
  axes.set_title(options.title);
  axes.set_labels("x", "y");
  draw_zones(axes, scenario);
  // One pixel in world units: equal aspect widens the tighter range to fill the viewport.
  const double unit = std::max((xmax - xmin) / view.width, (ymax - ymin) / view.height);

  for (std::size_t i = 0; i < uavs.size(); ++i) {
    const UavReport& uav = uavs[i];
    const Path& path = paths[i];
    const Rgba colour = uav_colour(i);
    const UavSpec* spec = spec_of(scenario, uav.id);
    if (spec && options.tangent_circles)
      for (const Pose& p : {spec->start, spec->goal})
        for (Point c : tangent_circle_centres(p, spec->min_turn_radius))
          axes.circle(c, spec->min_turn_radius, solid(with_alpha(colour, 90), 1.0));
    for (const auto& seg : path.segments) {
      if (spec && options.offsets && spec->safety_margin > 0)
        for (double side : {1.0, -1.0}) {
          const double d = side * spec->safety_margin;
          axes.curve([&seg, d](double t) { return to_point(seg.point(t) + d * seg.unit_normal(t)); }, 0, 1,
                     Stroke{with_alpha(colour, 200), 1.2, {7, 5}});
        }
      axes.curve([&seg](double t) { return to_point(seg.point(t)); }, 0, 1, solid(colour, 2.5));
    }
    for (std::size_t k = 1; k < path.segments.size(); ++k)
      axes.marker(to_point(path.segments[k].start()), render::Marker::square, colour, 8);
    if (spec) {
      axes.pose(pose_point(spec->start), spec->start.heading, colour);
      axes.pose(pose_point(spec->goal), spec->goal.heading, colour);
      axes.text({spec->start.x + 8 * unit, spec->start.y - 18 * unit}, uav.id + " start", colour, 12);
    }
    axes.legend(length_label(uav, path, i < options.legend_notes.size() ? options.legend_notes[i] : ""),
                solid(colour, 2.5));

    // Broken constraints at their certified witnesses (a chain's certificate names the segment
    // its witness parameter is on).
    const auto mark = [&](std::optional<int> segment, double t, const std::string& text) {
      const Point p = path.at({static_cast<std::size_t>(segment.value_or(0)), t});
      axes.marker(p, render::Marker::cross, kViolation, 14);
      axes.text({p.x + 9 * unit, p.y + 9 * unit}, text, kViolation, 12);
    };
    if (uav.curvature && !uav.curvature->certified && uav.curvature->witness_t) {
      const double t = *uav.curvature->witness_t;
      mark(uav.curvature->segment, t, witness_label(uav.curvature->cusp ? "cusp" : "|κ| > 1/ρ", t));
    }
    if (uav.clearance && !uav.clearance->certified && uav.clearance->witness_t) {
      const double t = *uav.clearance->witness_t;
      const std::string zone = uav.nearest_zone_id ? " " + *uav.nearest_zone_id : std::string();
      mark(uav.clearance->segment, t, witness_label(uav.clearance->upper < 0 ? "enters" + zone : "inside the margin of" + zone, t));
    }

    if (options.closest_approach && !scenario.zones.empty()) {
      const PathPoint p = argmin_on_path(path, [&](const PathPoint& q) {
        return signed_distance(path.segments[q.segment].point(q.t), scenario.zones).distance;
      });
      const ZoneDistance d = signed_distance(path.segments[p.segment].point(p.t), scenario.zones);
      // The line to the zone only where the approach is close: far ones would cross the scene.
      if (d.distance < std::max(3 * (spec ? spec->safety_margin : 0), 0.1 * bounds.span()))
        axes.polyline({path.at(p), d.nearest}, solid(kViolation, 1.0));
      axes.marker(path.at(p), render::Marker::ring, kViolation, 11);
    }
    if (options.closest_approach && uav.curvature) {
      const PathPoint p = argmin_on_path(path, [&](const PathPoint& q) {
        return -std::abs(path.segments[q.segment].curvature(q.t));
      });
      axes.marker(path.at(p), render::Marker::square, kViolation, 8);
    }
  }

  if (options.separation) {
    const Path* a = nullptr;
    const Path* b = nullptr;
    for (std::size_t i = 0; i < uavs.size(); ++i) {
      if (uavs[i].id == options.separation->first) a = &paths[i];
      if (uavs[i].id == options.separation->second) b = &paths[i];
    }
    if (a && b) {
      // Where the certificate's witness is known, there; else the sampled closest approach.
      const std::optional<SeparationCertificate>& cert = options.separation->certificate;
      const auto points = [&](double s) { return std::pair{a->at_arc_length(s), b->at_arc_length(s)}; };
      const auto gap = [&](double s) {
        const auto [p, q] = points(s);
        return std::hypot(p.x - q.x, p.y - q.y);
      };
      double at_s = 0;
      if (cert && cert->witness_s) {
        at_s = *cert->witness_s;
      } else {
        const double common = std::min(a->length(), b->length());
        for (int k = 1; k <= 2000; ++k)
          if (gap(common * k / 2000) < gap(at_s)) at_s = common * k / 2000;
      }
      const auto [p, q] = points(at_s);
      axes.polyline({p, q}, Stroke{kViolation, 1.2, {3, 3}});
      axes.marker(p, render::Marker::dot, kViolation, 7);
      axes.marker(q, render::Marker::dot, kViolation, 7);
      // Two lines beside the midpoint, towards the scene's middle (text is clipped at the frame).
      const Point mid{(p.x + q.x) / 2, (p.y + q.y) / 2};
      const bool right_half = mid.x > (bounds.xmin + bounds.xmax) / 2;
      const double dx = right_half ? -8 * unit : 8 * unit;
      const render::Anchor anchor = right_half ? render::Anchor::right : render::Anchor::left;
      axes.text({mid.x + dx, mid.y + 26 * unit}, "closest approach " + format("%.3f", gap(at_s)) + " at s = " + format("%.2f", at_s),
                kViolation, 12, anchor);
      if (cert)
        axes.text({mid.x + dx, mid.y + 10 * unit},
                  cert->certified ? "separation certified ≥ " + format("%.3f", cert->lower)
                                  : "separation certified ≤ " + format("%.3f", cert->upper),
                  kViolation, 12, anchor);
    }
  }

  const bool margins =
      std::any_of(scenario.uavs.begin(), scenario.uavs.end(), [](const UavSpec& u) { return u.safety_margin > 0; });
  if (options.offsets && margins) axes.legend("±d_s offsets", Stroke{{90, 90, 90, 220}, 1.2, {7, 5}});
  if (options.tangent_circles) axes.legend("tangent circles, radius ρ", solid({90, 90, 90, 120}, 1.0));
  axes.text({bounds.xmin - pad * 0.8, bounds.ymin - 1.6 * pad},
            "○ closest approach to a zone   □ largest |κ| (black), joint between segments (path colour)   "
            "× broken constraint at its certified witness",
            {60, 60, 60, 255}, 12);

  DrawnFigure drawn{figure.render(), {axes}};
  return drawn;
}

DrawnFigure draw_profiles(const Scenario& scenario, const std::vector<UavReport>& uavs, const std::string& title) {
  const bool one_row_each = uavs.size() <= kMaxProfileRows;
  const std::size_t rows = one_row_each ? std::max<std::size_t>(uavs.size(), 1) : 1;
  const int width = 1200, height = 40 + static_cast<int>(rows) * kProfileRowHeight;
  render::Figure figure(width, height, kBackground);
  figure.set_title(title);
  std::vector<Path> paths;
  for (const UavReport& u : uavs) paths.emplace_back(u);
  DrawnFigure drawn;

  for (std::size_t row = 0; row < rows; ++row) {
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < uavs.size(); ++i)
      if (!one_row_each || i == row) members.push_back(i);
    const int top = 40 + static_cast<int>(row) * kProfileRowHeight;
    render::Axes& kappa = figure.add_axes({70, top + 25, width / 2 - 110, kProfileRowHeight - 75});
    render::Axes& clear = figure.add_axes({width / 2 + 60, top + 25, width / 2 - 110, kProfileRowHeight - 75});
    const std::string who = one_row_each && !members.empty() ? uavs[members[0]].id + ": " : std::string();
    kappa.set_title(who + "signed curvature κ(s), bounds ±1/ρ");
    kappa.set_labels("arc length s", "κ");
    clear.set_title(who + "signed clearance to the zones, margin d_s");
    clear.set_labels("arc length s", "clearance");

    double s_max = 1e-9, k_max = 0, c_min = 0, c_max = 0, d_max = 0;
    std::set<double> rhos, margins;
    for (std::size_t i : members) {
      s_max = std::max(s_max, paths[i].length());
      if (const UavSpec* spec = spec_of(scenario, uavs[i].id)) {
        rhos.insert(spec->min_turn_radius);
        margins.insert(spec->safety_margin);
        k_max = std::max(k_max, 1 / spec->min_turn_radius);
        d_max = std::max(d_max, spec->safety_margin);
      }
      for (const auto& seg : paths[i].segments) {
        const double k = max_abs_curvature_estimate(seg);
        if (std::isfinite(k)) k_max = std::max(k_max, k);
      }
    }
    k_max *= 1.15;
    // The clearance axis shows the neighbourhood of 0 and d_s; far-away stretches are clipped.
    double lowest = std::numeric_limits<double>::infinity();
    for (std::size_t i : members)
      for (const auto& seg : paths[i].segments)
        for (int k = 0; k <= 200; ++k) lowest = std::min(lowest, signed_distance(seg.point(k / 200.0), scenario.zones).distance);
    const bool zones = !scenario.zones.empty();
    if (zones) {
      c_max = std::max(3 * d_max, lowest + 2 * d_max) + 1;
      c_min = std::min(0.0, lowest) - 0.08 * (c_max - std::min(0.0, lowest));
    } else {
      c_min = -1, c_max = 1;
    }
    kappa.set_limits(0, s_max, -k_max, k_max);
    clear.set_limits(0, s_max, c_min, c_max);

    for (double rho : rhos)
      for (double side : {1.0, -1.0}) kappa.horizontal_line(side / rho, Stroke{kViolation, 1.2, {6, 4}});
    kappa.horizontal_line(0, solid({170, 170, 170, 255}, 1.0));
    if (zones) {
      clear.horizontal_line(0, solid({170, 170, 170, 255}, 1.0));
      for (double d : margins) clear.horizontal_line(d, Stroke{kViolation, 1.2, {6, 4}});
    } else {
      clear.text({s_max / 2, 0}, "no zones", {60, 60, 60, 255}, 14, render::Anchor::center);
    }

    for (std::size_t i : members) {
      const Rgba colour = uav_colour(i);
      const Path& path = paths[i];
      for (std::size_t k = 0; k < path.segments.size(); ++k) {
        const PHQuintic<double>& seg = path.segments[k];
        const double s0 = path.along.segment_start(k);
        kappa.curve([&seg, s0, k_max](double t) {
          return Point{s0 + seg.arc_length(t), std::clamp(seg.curvature(t), -k_max, k_max)};
        }, 0, 1, solid(colour, 2.0));
        if (zones)
          clear.curve([&seg, s0, c_min, c_max, &scenario](double t) {
            return Point{s0 + seg.arc_length(t),
                         std::clamp(signed_distance(seg.point(t), scenario.zones).distance, c_min, c_max)};
          }, 0, 1, solid(colour, 2.0));
      }
      if (!one_row_each) kappa.legend(uavs[i].id, solid(colour, 2.0));
    }
    drawn.axes.push_back(kappa);
    drawn.axes.push_back(clear);
  }
  drawn.image = figure.render();
  return drawn;
}

std::optional<SeparationMark> separation_mark(const PlanReport& report) {
  if (!report.separation_pair) return std::nullopt;
  return SeparationMark{report.separation_pair->first, report.separation_pair->second, report.separation};
}

std::vector<std::pair<std::string, std::string>> compose_figures(const Scenario& scenario, const PlanReport& report) {
  std::string title = scenario.name + " - " + report.mode.value_or("plan") + " mode, " + report.status;
  if (report.common_length) title += ", common length " + format("%.4f", *report.common_length);
  if (spatial_figures(scenario, report.uavs))
    return {{"plan.png", render::encode_png(draw_top_view(scenario, report.uavs, title).image)},
            {"profiles.png", render::encode_png(draw_spatial_profiles(scenario, report.uavs, title).image)},
            {"plan3d.png", render::encode_png(draw_view_3d(scenario, report.uavs, title).image)}};
  SceneOptions options;
  options.title = title;
  options.separation = separation_mark(report);
  return {{"plan.png", render::encode_png(draw_scene(scenario, report.uavs, options).image)},
          {"profiles.png", render::encode_png(draw_profiles(scenario, report.uavs, title).image)}};
}

}  // namespace phplan::figures
