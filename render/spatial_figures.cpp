// Figures of spatial plans (docs/render.md, "Figures of spatial plans"): the top view, the 3D
// view and the profiles. Positions, distances and angles are sampled in binary64 for drawing
// only; the numbers printed as certified come from the report's certificates.
#include "plan_figures.h"
#include "plan_figures_common.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

namespace phplan::figures {
namespace {

using namespace detail;
using render::Point3;

constexpr int kSamplesPerSegment = 240;
constexpr double kDegrees = 180 / std::numbers::pi;

// One sample of a spatial path: where it is, how far along, on which segment at which t.
struct Sample {
  double s;
  Vec3<double> p;
  std::size_t segment;
  double t;
};

// A UAV's spatial path sampled evenly in t on every segment (the joints once). A planar path
// in a spatial plan is level flight at its start altitude.
struct SpatialPath {
  std::vector<SpatialPHQuintic<double>> segments;
  std::vector<double> starts;  // arc length before each segment
  double length = 0;
  std::vector<Sample> samples;

  SpatialPath(const UavReport& uav, const Scenario& scenario) : segments(uav.spatial_segments) {
    const UavSpec* spec = spec_of(scenario, uav.id);
    if (segments.empty())
      for (const PHQuintic<double>& planar : uav.segments)
        segments.push_back(SpatialPHQuintic<double>::from_planar(planar, spec ? spec->start_z : 0.0));
    for (std::size_t k = 0; k < segments.size(); ++k) {
      starts.push_back(length);
      for (int i = k == 0 ? 0 : 1; i <= kSamplesPerSegment; ++i) {
        const double t = double(i) / kSamplesPerSegment;
        samples.push_back({length + segments[k].arc_length(t), segments[k].point(t), k, t});
      }
      length += segments[k].arc_length();
    }
  }
  Vec3<double> at(std::optional<int> segment, double t) const {
    return segments.at(static_cast<std::size_t>(segment.value_or(0))).point(t);
  }
};

Point horizontal(const Vec3<double>& p) { return {p.x, p.y}; }
Point3 point3(const Vec3<double>& p) { return {p.x, p.y, p.z}; }

AltitudeRange altitude_of(const Scenario& scenario, std::size_t zone) {
  return zone < scenario.zone_altitudes.size() ? scenario.zone_altitudes[zone] : AltitudeRange{};
}

// Signed 3D distance to the prism footprint x [floor, ceiling] (negative inside): exact for
// the product of a planar set and an interval, from the planar signed distance d and the
// vertical one h.
double prism_distance(const Vec3<double>& q, const Zone& footprint, const AltitudeRange& altitude) {
  const double d = signed_distance(Complex<double>(q.x, q.y), footprint).distance;
  const double h = std::max(altitude.floor - q.z, q.z - altitude.ceiling);
  if (d > 0 && h > 0) return std::hypot(d, h);
  return std::max(d, h);
}

double clearance_at(const Vec3<double>& q, const Scenario& scenario) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < scenario.zones.size(); ++j)
    best = std::min(best, prism_distance(q, scenario.zones[j], altitude_of(scenario, j)));
  return best;
}

// The zones' legend entries: each zone's altitude range, at most kZoneLegendEntries of them
// (then one entry for the rest: the view names them all).
constexpr std::size_t kZoneLegendEntries = 8;
constexpr std::size_t kNamedZonesInView = 30;
std::vector<std::string> zone_legend(const Scenario& scenario) {
  std::vector<std::string> out;
  for (std::size_t j = 0; j < scenario.zones.size(); ++j) {
    if (j == kZoneLegendEntries && scenario.zones.size() > kZoneLegendEntries + 1) {
      out.push_back("and " + std::to_string(scenario.zones.size() - j) + " more zones");
      break;
    }
    out.push_back(altitude_label(scenario.zone_ids[j], altitude_of(scenario, j)));
  }
  return out;
}

std::string length_label(const UavReport& uav, const SpatialPath& path) {
  std::string label = uav.id + ": L = " + format("%.2f", path.length);
  if (path.segments.size() > 1) label += " (" + std::to_string(path.segments.size()) + " segments)";
  if (uav.climb) label += ", γ " + format("%.1f", uav.climb->lower) + "° to " + format("%.1f", uav.climb->upper) + "°";
  if (uav.clearance && std::isfinite(uav.clearance->lower)) label += ", clearance " + format("%.3f", uav.clearance->lower);
  return label;
}

// The broken constraints of a UAV, each at its certified witness: (segment, t, text).
struct Witness {
  std::optional<int> segment;
  double t;
  std::string text;
};
std::vector<Witness> witnesses(const UavReport& uav) {
  std::vector<Witness> out;
  const auto at = [](const std::string& what, double t) { return what + " at t = " + format("%.3f", t); };
  if (uav.curvature && !uav.curvature->certified && uav.curvature->witness_t)
    out.push_back({uav.curvature->segment, *uav.curvature->witness_t,
                   at(uav.curvature->cusp ? "cusp" : "κ > 1/ρ", *uav.curvature->witness_t)});
  if (uav.clearance && !uav.clearance->certified && uav.clearance->witness_t) {
    const std::string zone = uav.nearest_zone_id ? " " + *uav.nearest_zone_id : std::string();
    out.push_back({uav.clearance->segment, *uav.clearance->witness_t,
                   at(uav.clearance->upper < 0 ? "enters" + zone : "inside the margin of" + zone, *uav.clearance->witness_t)});
  }
  if (uav.climb && !uav.climb->certified && uav.climb->witness_t)
    out.push_back({uav.climb->segment, *uav.climb->witness_t, at("γ outside its bounds", *uav.climb->witness_t)});
  return out;
}

}  // namespace

bool spatial_figures(const Scenario& scenario, const std::vector<UavReport>& uavs) {
  return scenario.spatial ||
         std::any_of(uavs.begin(), uavs.end(), [](const UavReport& u) { return !u.spatial_segments.empty(); });
}

std::string altitude_label(const std::string& zone_id, const AltitudeRange& range) {
  const bool low = std::isfinite(range.floor), high = std::isfinite(range.ceiling);
  const auto number = [](double v) { return format("%g", v); };
  if (low && high) return zone_id + " " + number(range.floor) + " ≤ z ≤ " + number(range.ceiling);
  if (high) return zone_id + " z ≤ " + number(range.ceiling);
  if (low) return zone_id + " z ≥ " + number(range.floor);
  return zone_id + " all altitudes";
}

DrawnFigure draw_top_view(const Scenario& scenario, const std::vector<UavReport>& uavs, const std::string& title) {
  constexpr int width = 1200, height = 900;
  std::vector<SpatialPath> paths;
  for (const UavReport& u : uavs) paths.emplace_back(u, scenario);
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  const auto add = [&](Point p) { xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x), ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y); };
  for (const Zone& z : scenario.zones) {
    if (const auto* disc = std::get_if<DiscZone>(&z)) {
      add({disc->center.re - disc->radius, disc->center.im - disc->radius});
      add({disc->center.re + disc->radius, disc->center.im + disc->radius});
    } else {
      for (const auto& v : std::get<PolygonZone>(z).vertices) add(to_point(v));
    }
  }
  for (const SpatialPath& path : paths)
    for (const Sample& s : path.samples) add(horizontal(s.p));
  if (!(xmin <= xmax)) xmin = 0, xmax = 1, ymin = 0, ymax = 1;
  const double span = std::max({xmax - xmin, ymax - ymin, 1e-9}), pad = 0.06 * span;
  const std::vector<std::string> zone_entries = zone_legend(scenario);
  const std::size_t entries = uavs.size() + zone_entries.size();
  const double legend_room = (std::min<std::size_t>(entries, 10) * 20.0 + 20) / height * span;

  render::Figure figure(width, height, kBackground);
  render::Axes& axes = figure.add_axes({70, 50, width - 100, height - 110});
  axes.set_equal_aspect(true);
  axes.set_limits(xmin - pad, xmax + pad, ymin - pad, ymax + pad + legend_room);
  axes.set_title(title.empty() ? "top view" : title + " (top view)");
  axes.set_labels("x", "y");
  draw_zones(axes, scenario);
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    const SpatialPath& path = paths[i];
    const Rgba colour = uav_colour(i);
    for (const auto& seg : path.segments)
      axes.curve([&seg](double t) { return horizontal(seg.point(t)); }, 0, 1, solid(colour, 2.5));
    for (std::size_t k = 1; k < path.segments.size(); ++k)
      axes.marker(horizontal(path.segments[k].start()), render::Marker::square, colour, 8);
    if (const UavSpec* spec = spec_of(scenario, uavs[i].id)) {
      axes.pose({spec->start.x, spec->start.y}, spec->start.heading, colour);
      axes.pose({spec->goal.x, spec->goal.y}, spec->goal.heading, colour);
    }
    for (const Witness& w : witnesses(uavs[i])) {
      const Point p = horizontal(path.at(w.segment, w.t));
      axes.marker(p, render::Marker::cross, kViolation, 14);
      axes.text({p.x + 0.01 * span, p.y + 0.01 * span}, w.text, kViolation, 12);
    }
    axes.legend(length_label(uavs[i], path), solid(colour, 2.5));
  }
  for (const std::string& entry : zone_entries) axes.legend(entry, solid(with_alpha(kZoneFill, 255), 8));
  DrawnFigure drawn{figure.render(), {axes}};
  return drawn;
}

DrawnView3D draw_view_3d(const Scenario& scenario, const std::vector<UavReport>& uavs, const std::string& title) {
  render::Scene3D scene(1200, 900, kBackground);
  scene.set_title(title);
  scene.set_labels("x", "y", "z");
  double path_top = -INFINITY;
  bool broken = false;
  std::vector<SpatialPath> paths;
  for (const UavReport& u : uavs) paths.emplace_back(u, scenario);
  for (const SpatialPath& path : paths)
    for (const Sample& s : path.samples) path_top = std::max(path_top, s.p.z);
  for (std::size_t j = 0; j < scenario.zones.size(); ++j) {
    const AltitudeRange a = altitude_of(scenario, j);
    Point centre;
    if (const auto* disc = std::get_if<DiscZone>(&scenario.zones[j])) {
      scene.cylinder(to_point(disc->center), disc->radius, a.floor, a.ceiling, kZoneFill);
      centre = to_point(disc->center);
    } else {
      std::vector<Point> footprint;
      for (const auto& v : std::get<PolygonZone>(scenario.zones[j]).vertices) {
        footprint.push_back(to_point(v));
        centre.x += v.re, centre.y += v.im;
      }
      centre.x /= footprint.size(), centre.y /= footprint.size();
      scene.prism(std::move(footprint), a.floor, a.ceiling, kZoneFill);
    }
    // The name where the zone ends above (or starts, for one open upwards); a crowd of zones
    // goes unnamed (the names would cover the view).
    if (scenario.zones.size() > kNamedZonesInView) continue;
    const double z = std::isfinite(a.ceiling) ? a.ceiling : std::isfinite(a.floor) ? a.floor : std::isfinite(path_top) ? path_top : 0;
    scene.label({centre.x, centre.y, z}, scenario.zone_ids[j], {60, 60, 70, 255}, 12);
  }
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    const Rgba colour = uav_colour(i);
    std::vector<Point3> points;
    for (const Sample& s : paths[i].samples) points.push_back(point3(s.p));
    if (points.empty()) continue;
    scene.tube(points, colour, 3);
    scene.marker(points.front(), render::Marker3::sphere, colour, 13);
    scene.marker(points.back(), render::Marker3::cube, colour, 12);
    scene.legend(length_label(uavs[i], paths[i]), colour);
    for (const Witness& w : witnesses(uavs[i])) {
      scene.marker(point3(paths[i].at(w.segment, w.t)), render::Marker3::sphere, kViolation, 10);
      broken = true;
    }
  }
  for (const std::string& entry : zone_legend(scenario)) scene.legend(entry, kZoneFill);
  scene.legend("start ●, goal ■", {90, 90, 90, 255});
  if (broken) scene.legend("● broken constraint at its certified witness", kViolation);
  render::Image image = scene.render();
  return {std::move(image), scene};
}

DrawnFigure draw_spatial_profiles(const Scenario& scenario, const std::vector<UavReport>& uavs,
                                  const std::string& title) {
  const bool one_row_each = uavs.size() <= kMaxProfileRows;
  const std::size_t rows = one_row_each ? std::max<std::size_t>(uavs.size(), 1) : 1;
  const int width = 1200, row_height = 2 * kProfileRowHeight;
  render::Figure figure(width, 40 + static_cast<int>(rows) * row_height, kBackground);
  figure.set_title(title);
  std::vector<SpatialPath> paths;
  for (const UavReport& u : uavs) paths.emplace_back(u, scenario);
  const Stroke bound{kViolation, 1.2, {6, 4}};
  const Stroke zero = solid({170, 170, 170, 255}, 1.0);
  DrawnFigure drawn;

  for (std::size_t row = 0; row < rows; ++row) {
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < uavs.size(); ++i)
      if (!one_row_each || i == row) members.push_back(i);
    const int top = 40 + static_cast<int>(row) * row_height;
    const int plot_w = width / 2 - 110, plot_h = kProfileRowHeight - 75;
    const auto plot = [&](int column, int line) {
      return render::Viewport{column == 0 ? 70 : width / 2 + 60, top + 25 + line * kProfileRowHeight, plot_w, plot_h};
    };
    render::Axes& kappa = figure.add_axes(plot(0, 0));
    render::Axes& clear = figure.add_axes(plot(1, 0));
    render::Axes& alt = figure.add_axes(plot(0, 1));
    render::Axes& gamma = figure.add_axes(plot(1, 1));
    const std::string who = one_row_each && !members.empty() ? uavs[members[0]].id + ": " : std::string();
    kappa.set_title(who + "curvature κ(s), bound 1/ρ");
    kappa.set_labels("arc length s", "κ");
    clear.set_title(who + "signed 3D clearance to the zones, margin d_s");
    clear.set_labels("arc length s", "clearance");
    alt.set_title(who + "altitude z(s), zones passed over or under");
    alt.set_labels("arc length s", "z");
    gamma.set_title(who + "flight-path angle γ(s), climb and descent bounds");
    gamma.set_labels("arc length s", "γ (degrees)");

    double s_max = 1e-9, k_max = 0, d_max = 0, g_max = 0, lowest = INFINITY;
    double z_lo = INFINITY, z_hi = -INFINITY;
    std::set<double> rhos, margins, climbs, descents;
    for (std::size_t i : members) {
      s_max = std::max(s_max, paths[i].length);
      if (const UavSpec* spec = spec_of(scenario, uavs[i].id)) {
        rhos.insert(spec->min_turn_radius);
        margins.insert(spec->safety_margin);
        climbs.insert(spec->max_climb_deg);
        descents.insert(spec->max_descent_deg);
        k_max = std::max(k_max, 1 / spec->min_turn_radius);
        d_max = std::max(d_max, spec->safety_margin);
        g_max = std::max({g_max, spec->max_climb_deg, spec->max_descent_deg});
      }
      for (const Sample& s : paths[i].samples) {
        const auto& seg = paths[i].segments[s.segment];
        const double k = curvature(seg, s.t), g = climb_angle(seg, s.t) * kDegrees;
        if (std::isfinite(k)) k_max = std::max(k_max, k);
        if (std::isfinite(g)) g_max = std::max(g_max, std::abs(g));
        lowest = std::min(lowest, clearance_at(s.p, scenario));
        z_lo = std::min(z_lo, s.p.z), z_hi = std::max(z_hi, s.p.z);
      }
    }
    // The zones each member passes over or under: runs of samples whose projection is over the
    // footprint, as (zone, s from, s to); their finite floors and ceilings widen the z axis.
    struct Run { std::size_t zone; double from, to; };
    std::vector<Run> runs;
    for (std::size_t i : members)
      for (std::size_t j = 0; j < scenario.zones.size(); ++j) {
        std::optional<double> from;
        const std::vector<Sample>& samples = paths[i].samples;
        for (std::size_t k = 0; k <= samples.size(); ++k) {
          const bool over = k < samples.size() &&
                            signed_distance(Complex<double>(samples[k].p.x, samples[k].p.y), scenario.zones[j]).distance <= 0;
          if (over && !from) from = samples[k].s;
          if (!over && from) {
            runs.push_back({j, *from, samples[k - 1].s});
            from.reset();
          }
        }
      }
    for (const Run& r : runs)
      for (double limit : {altitude_of(scenario, r.zone).floor, altitude_of(scenario, r.zone).ceiling})
        if (std::isfinite(limit)) z_lo = std::min(z_lo, limit), z_hi = std::max(z_hi, limit);
    if (!(z_lo <= z_hi)) z_lo = 0, z_hi = 1;
    const double z_pad = std::max(0.08 * (z_hi - z_lo), 1.0);
    z_lo -= z_pad, z_hi += z_pad;
    k_max *= 1.15, g_max *= 1.15;
    const bool zones = !scenario.zones.empty();
    double c_min = -1, c_max = 1;
    if (zones && std::isfinite(lowest)) {
      c_max = std::max(3 * d_max, lowest + 2 * d_max) + 1;
      c_min = std::min(0.0, lowest) - 0.08 * (c_max - std::min(0.0, lowest));
    }
    // A little room below 0, so that straight stretches (kappa = 0) are not drawn on the frame.
    kappa.set_limits(0, s_max, -0.04 * std::max(k_max, 1e-9), std::max(k_max, 1e-9));
    clear.set_limits(0, s_max, c_min, c_max);
    alt.set_limits(0, s_max, z_lo, z_hi);
    gamma.set_limits(0, s_max, -std::max(g_max, 1e-9), std::max(g_max, 1e-9));

    for (double rho : rhos) kappa.horizontal_line(1 / rho, bound);
    if (zones) {
      clear.horizontal_line(0, zero);
      for (double d : margins) clear.horizontal_line(d, bound);
    } else {
      clear.text({s_max / 2, 0}, "no zones", {60, 60, 60, 255}, 14, render::Anchor::center);
    }
    for (const Run& r : runs) {
      const AltitudeRange a = altitude_of(scenario, r.zone);
      const double floor = std::max(a.floor, z_lo), ceiling = std::min(a.ceiling, z_hi);
      const double to = std::max(r.to, r.from + 1e-9 * s_max);
      alt.fill_polygon({{r.from, floor}, {to, floor}, {to, ceiling}, {r.from, ceiling}}, kZoneFill);
      for (double limit : {a.floor, a.ceiling})
        if (std::isfinite(limit)) alt.polyline({{r.from, limit}, {to, limit}}, solid(with_alpha(kZoneFill, 255), 1.5));
      alt.text({(r.from + to) / 2, std::isfinite(a.ceiling) ? ceiling : floor}, scenario.zone_ids[r.zone],
               {60, 60, 70, 255}, 12, render::Anchor::center);
    }
    gamma.horizontal_line(0, zero);
    for (double c : climbs) gamma.horizontal_line(c, bound);
    for (double d : descents) gamma.horizontal_line(-d, bound);

    for (std::size_t i : members) {
      const Rgba colour = uav_colour(i);
      const SpatialPath& path = paths[i];
      for (std::size_t k = 0; k < path.segments.size(); ++k) {
        const SpatialPHQuintic<double>& seg = path.segments[k];
        const double s0 = path.starts[k];
        const auto along = [&seg, s0](auto value) {
          return [&seg, s0, value](double t) { return Point{s0 + seg.arc_length(t), value(t)}; };
        };
        kappa.curve(along([&seg, k_max](double t) { return std::min(curvature(seg, t), k_max); }), 0, 1, solid(colour, 2.0));
        if (zones)
          clear.curve(along([&seg, c_min, c_max, &scenario](double t) {
                        return std::clamp(clearance_at(seg.point(t), scenario), c_min, c_max);
                      }), 0, 1, solid(colour, 2.0));
        alt.curve(along([&seg](double t) { return seg.point(t).z; }), 0, 1, solid(colour, 2.0));
        gamma.curve(along([&seg](double t) { return climb_angle(seg, t) * kDegrees; }), 0, 1, solid(colour, 2.0));
      }
      if (!one_row_each) kappa.legend(uavs[i].id, solid(colour, 2.0));
    }
    for (render::Axes* a : {&kappa, &clear, &alt, &gamma}) drawn.axes.push_back(*a);
  }
  drawn.image = figure.render();
  return drawn;
}

}  // namespace phplan::figures
