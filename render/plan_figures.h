// Figures of plans (docs/render.md): the scene of a plan's paths over its scenario, and the
// curvature and clearance profiles along each path. Drawn from a report alone (plus its
// scenario), so any stage of a paper-mode plan, or a report read back from disk, can be shown.
#pragma once

#include "report.h"
#include "scenario.h"
#include "scene.h"
#include "scene3d.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace phplan::figures {

// The colours figures use; tests look for them at the pixels where things are drawn.
inline constexpr render::Rgba kBackground{255, 255, 255, 255};
inline constexpr render::Rgba kZoneFill{120, 120, 130, 110};
inline constexpr render::Rgba kViolation{0, 0, 0, 255};
// Path colour of the i-th UAV: ten distinguishable hues, then evenly spread hues.
render::Rgba uav_colour(std::size_t i);

// The fleet's tightest pair and its separation certificate (when the report has one).
struct SeparationMark {
  std::string first, second;
  std::optional<SeparationCertificate> certificate;
};

// A plan's tightest pair (none when the report names none).
std::optional<SeparationMark> separation_mark(const PlanReport& report);

struct SceneOptions {
  std::string title;
  bool offsets = true;          // r +- d_s N, dashed
  bool tangent_circles = true;  // radius rho, both sides, at start and goal
  bool closest_approach = true; // where each certificate's minimum is attained
  // Shown after each UAV's length in the legend, e.g. "(paper 42.57)"; indexed like the UAVs.
  std::vector<std::string> legend_notes;
  // Its closest approach at equal arc length: at the certificate's witness when it has one,
  // else sampled; labelled with the certificate's bound.
  std::optional<SeparationMark> separation;
  int width = 1200, height = 900;
};

// A rendered figure with the views its pixels were drawn in (for tests and annotations).
struct DrawnFigure {
  render::Image image;
  std::vector<render::Axes> axes;  // the scene: one; profiles: a curvature and a clearance axes per row
};

// The paths of `uavs` (a plan's final UAVs or one stage's) over the scenario's zones: poses,
// tangent circles, paths, offsets, every broken constraint marked at its certified witness,
// every certificate's closest approach, the separation pair's closest approach.
DrawnFigure draw_scene(const Scenario& scenario, const std::vector<UavReport>& uavs, const SceneOptions& options);

// Per UAV (one row each; one shared row for more than six UAVs): signed curvature against arc
// length with the +-1/rho bounds, and signed clearance against arc length with the d_s line.
DrawnFigure draw_profiles(const Scenario& scenario, const std::vector<UavReport>& uavs, const std::string& title);

// ---- Spatial plans (docs/render.md, "Figures of spatial plans") ----

// Drawn as spatial: the scenario is spatial or a UAV flies spatial segments.
bool spatial_figures(const Scenario& scenario, const std::vector<UavReport>& uavs);
// A zone's name and altitude range for legends: "STADIUM z ≤ 60", "CTR z ≥ 150",
// "TOWER 20 ≤ z ≤ 80", "Z1 all altitudes".
std::string altitude_label(const std::string& zone_id, const AltitudeRange& range);

// The top view (plan.png): the zones' footprints, the paths' horizontal projections with their
// start and goal poses, broken constraints at their certified witnesses; the legend gives each
// path's 3D length and climb range and each zone's altitude range.
DrawnFigure draw_top_view(const Scenario& scenario, const std::vector<UavReport>& uavs, const std::string& title);

// The 3D view (plan3d.png): translucent prisms and cylinders between their floors and ceilings,
// the paths as shaded tubes with start (sphere) and goal (cube) markers.
struct DrawnView3D {
  render::Image image;
  render::Scene3D scene;  // laid out: to_pixel() gives where a world point was drawn
};
DrawnView3D draw_view_3d(const Scenario& scenario, const std::vector<UavReport>& uavs, const std::string& title);

// Per UAV (one row each; one shared row for more than six UAVs) four plots against 3D arc
// length: curvature with 1/rho, signed 3D clearance with d_s, altitude z(s) over the bands of
// the zones the path passes over or under (where its projection is over the footprint), and
// the flight-path angle with the climb and descent bounds. Axes per row: kappa, clearance, z,
// gamma.
DrawnFigure draw_spatial_profiles(const Scenario& scenario, const std::vector<UavReport>& uavs,
                                  const std::string& title);

// plan.png and profiles.png of a plan, as PNG bytes; a spatial plan also plan3d.png (third).
std::vector<std::pair<std::string, std::string>> compose_figures(const Scenario& scenario, const PlanReport& report);

}  // namespace phplan::figures
