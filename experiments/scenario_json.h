// A Scenario written back as a scenario.md document, for benchmarks that let a user replay a
// generated case with `phplan plan` (planar scenarios: poses, radii, margins, zones, separation).
#pragma once

#include "scenario.h"

#include <nlohmann/json.hpp>

#include <variant>

namespace phplan::bench {

// The scenario as a scenario.md document (numbers round-trip; headings in degrees).
inline nlohmann::ordered_json scenario_json(const Scenario& s) {
  using nlohmann::ordered_json;
  ordered_json doc;
  doc["name"] = s.name;
  const auto pose = [](const Pose& p, double heading_deg) { return ordered_json{{"x", p.x}, {"y", p.y}, {"heading_deg", heading_deg}}; };
  doc["uavs"] = ordered_json::array();
  for (const auto& u : s.uavs)
    doc["uavs"].push_back({{"id", u.id}, {"start", pose(u.start, u.start_heading_deg)}, {"goal", pose(u.goal, u.goal_heading_deg)},
                           {"min_turn_radius", u.min_turn_radius}, {"safety_margin", u.safety_margin}});
  doc["zones"] = ordered_json::array();
  for (std::size_t j = 0; j < s.zones.size(); ++j) {
    ordered_json z{{"id", s.zone_ids[j]}};
    if (const auto* d = std::get_if<DiscZone>(&s.zones[j])) {
      z["circle"] = {{"center", {d->center.re, d->center.im}}, {"radius", d->radius}};
    } else {
      z["polygon"] = ordered_json::array();
      for (const auto& v : std::get<PolygonZone>(s.zones[j]).vertices) z["polygon"].push_back({v.re, v.im});
    }
    doc["zones"].push_back(std::move(z));
  }
  doc["separation"] = s.separation;
  return doc;
}

}  // namespace phplan::bench
