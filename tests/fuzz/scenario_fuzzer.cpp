// libFuzzer target for the scenario reader (scripts/fuzz.sh; replayed over the committed corpus
// by every build). Bad input must end in phplan::InputError; any other exception escaping, a
// crash, a sanitizer report or a broken postcondition of an accepted scenario is a finding.
#include "scenario.h"

#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <string_view>
#include <variant>

namespace {

using phplan::Scenario;

// Postconditions fail loudly in every build type (assert would vanish under NDEBUG).
void require(bool holds, const char* what) {
  if (holds) return;
  std::fprintf(stderr, "scenario_fuzzer: accepted scenario breaks: %s\n", what);
  std::abort();
}

bool file_name(const std::string& s) {
  if (s.empty() || s == "." || s == "..") return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-') return false;
  return true;
}
bool finite(const phplan::Pose& p) { return std::isfinite(p.x) && std::isfinite(p.y); }
bool heading_reduced(double h) { return h > -std::numbers::pi && h <= std::numbers::pi; }

// What scenario.md promises of every scenario the reader accepts.
void check_postconditions(const Scenario& sc) {
  require(file_name(sc.name), "name is a file name");
  require(!sc.uavs.empty(), "at least one UAV");
  for (const phplan::UavSpec& u : sc.uavs) {
    require(file_name(u.id), "id is a file name");
    require(finite(u.start) && finite(u.goal), "finite positions");
    require(heading_reduced(u.start.heading) && heading_reduced(u.goal.heading), "headings in (-pi, pi]");
    require(std::isfinite(u.min_turn_radius) && u.min_turn_radius > 0, "rho > 0");
    require(std::isfinite(u.safety_margin) && u.safety_margin >= 0, "d_s >= 0");
    require(u.max_climb_deg > 0 && u.max_climb_deg < 90 && u.max_descent_deg > 0 && u.max_descent_deg < 90,
            "flight-path angle bounds in (0, 90)");
    for (double climb : {u.start_climb_deg, u.goal_climb_deg})
      require(climb >= -u.max_descent_deg && climb <= u.max_climb_deg, "end flight-path angles within the bounds");
    require(std::isfinite(u.start_z) && std::isfinite(u.goal_z), "finite altitudes");
    require(sc.spatial || (u.start_z == 0 && u.goal_z == 0 && u.start_climb_deg == 0 && u.goal_climb_deg == 0),
            "a planar scenario flies level at z = 0");
  }
  require(sc.zones.size() == sc.zone_ids.size(), "one id per zone");
  require(sc.zone_altitudes.size() == sc.zones.size(), "one altitude range per zone");
  for (const phplan::AltitudeRange& a : sc.zone_altitudes) {
    require(a.floor < a.ceiling, "floor < ceiling");
    require(sc.spatial || a.unbounded(), "a planar scenario's zones are unbounded");
  }
  for (const phplan::Zone& z : sc.zones) {
    if (const auto* poly = std::get_if<phplan::PolygonZone>(&z)) require(poly->vertices.size() >= 3, "3 vertices");
    else require(std::get<phplan::DiscZone>(z).radius > 0, "radius > 0");
  }
  require(std::isfinite(sc.separation) && sc.separation >= 0, "separation >= 0");
}

bool same_pose(const phplan::Pose& a, const phplan::Pose& b) {
  return a.x == b.x && a.y == b.y && a.heading == b.heading;
}

bool same(const Scenario& a, const Scenario& b) {
  if (a.name != b.name || a.spatial != b.spatial || a.uavs.size() != b.uavs.size() || a.zone_ids != b.zone_ids ||
      a.separation != b.separation || a.warnings != b.warnings)
    return false;
  if (a.zone_altitudes.size() != b.zone_altitudes.size()) return false;
  for (std::size_t j = 0; j < a.zone_altitudes.size(); ++j)
    if (a.zone_altitudes[j].floor != b.zone_altitudes[j].floor || a.zone_altitudes[j].ceiling != b.zone_altitudes[j].ceiling)
      return false;
  for (std::size_t i = 0; i < a.uavs.size(); ++i) {
    const phplan::UavSpec &u = a.uavs[i], &v = b.uavs[i];
    if (u.id != v.id || !same_pose(u.start, v.start) || !same_pose(u.goal, v.goal) ||
        u.min_turn_radius != v.min_turn_radius || u.safety_margin != v.safety_margin || u.start_z != v.start_z ||
        u.goal_z != v.goal_z || u.start_climb_deg != v.start_climb_deg || u.goal_climb_deg != v.goal_climb_deg ||
        u.max_climb_deg != v.max_climb_deg || u.max_descent_deg != v.max_descent_deg)
      return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  nlohmann::json doc;
  Scenario scenario;
  try {
    doc = phplan::parse_json_text(text, "fuzz-input");
    scenario = phplan::parse_scenario(doc);
  } catch (const phplan::InputError&) {
    return 0;  // bad input, reported as such
  }
  check_postconditions(scenario);
  // The verdict depends on the JSON value alone: its canonical text must read the same (an
  // InputError escaping from here is a finding too).
  require(same(phplan::parse_scenario(phplan::parse_json_text(doc.dump(), "fuzz-redump")), scenario),
          "the same scenario from the re-serialised document");
  return 0;
}
