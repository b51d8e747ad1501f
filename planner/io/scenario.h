// Scenario input (docs: /work/shared/spec/scenario.md): parsing and validation of the JSON
// scenario file, with every error naming the JSON path of the offending value.
#pragma once

#include "hermite.h"
#include "prism.h"
#include "zone.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace phplan {

// Bad input (scenario or report). what() is "<json path>: <detail>", e.g.
// "uavs[1].goal.heading_deg: expected a finite number". Errors about the file as a whole
// (cannot be read, JSON syntax) have an empty json_path and what() = "<file>: <detail>" with the
// parse position in the detail. file() names the file when the error came from load_*().
// The one-argument form carries a message that is not about a JSON value.
class InputError : public std::runtime_error {
 public:
  InputError(std::string json_path, std::string detail, std::string file = {});
  // A preformatted message (e.g. from a command-line option): json_path() is empty.
  explicit InputError(std::string message);

  const std::string& json_path() const { return path_; }
  const std::string& detail() const { return detail_; }
  const std::string& file() const { return file_; }
  // "<file>: <what()>" when the file is known and not already in what(), else what().
  std::string with_file() const;

 private:
  std::string path_, detail_, file_;
};

struct UavSpec {
  std::string id;                    // [A-Za-z0-9._-]+, not "." or "..": it names <id>.csv
  Pose start, goal;                  // headings in radians, reduced to (-pi, pi]
  double start_heading_deg = 0;      // the headings exactly as given in the file
  double goal_heading_deg = 0;
  double min_turn_radius = 0;        // rho > 0; kappa_max = 1 / rho
  double safety_margin = 0;          // d_s >= 0
  double speed = 1;                  // v > 0, length units per second (default: defaults.speed, else 1)
  double arrival_offset = 0;         // >= 0: arrives this long after the fleet's arrival time T
  bool speed_given = false;          // `speed` came from the file (the UAV's or defaults.speed)
  bool arrival_offset_given = false;
  // Spatial scenarios (scenario.md, "Spatial (3D) scenarios"); in a planar one z = 0, level ends.
  double start_z = 0, goal_z = 0;
  double start_climb_deg = 0, goal_climb_deg = 0;  // flight-path angles at the ends, as given
  double max_climb_deg = 15, max_descent_deg = 15; // bounds on gamma(t), in (0, 90)
};

struct Scenario {
  std::string name;
  std::vector<UavSpec> uavs;
  std::vector<Zone> zones;
  std::vector<std::string> zone_ids;  // zone_ids[j] names zones[j]
  // Spatial: every pose has z, and zone_altitudes[j] is zones[j]'s floor and ceiling (same size
  // as zones; unbounded where the file gives neither). Planar: false and all unbounded. A
  // scenario built in code may leave zone_altitudes empty: every zone is then unbounded.
  bool spatial = false;
  std::vector<AltitudeRange> zone_altitudes;
  std::vector<Prism> prisms() const;  // zones with their altitude ranges
  double separation = 0;              // 0: not required
  std::vector<std::string> warnings;  // accepted but questionable input (e.g. d_s <= rho)
  // Any UAV's speed or arrival_offset given: the plan has an arrival schedule (its report
  // carries arrival_time, speed); without, it is the equal-length plan (report.md).
  bool speeds_given() const;
  bool has_arrival_schedule() const;
};

// The command line's --speed (report.md): it applies only to a scenario that gives no speed at
// all, which then flies every UAV at `speed` (scenario.uavs[i].speed; an equal-length plan, so
// the lengths do not depend on it unless there are offsets). Returns false when the scenario
// gives speeds: the option is ignored.
bool apply_speed_option(Scenario& scenario, double speed);

// A scenario's `zones` array on its own (every rule of scenario.md, floor and ceiling included;
// messages name "zones[j]..."), e.g. for certifying clearance outside a plan. Throws InputError.
struct ZoneList {
  std::vector<Zone> zones;
  std::vector<std::string> ids;  // ids[j] names zones[j]
  // altitudes[j]: zones[j]'s `floor` and `ceiling` (unbounded where absent; floor < ceiling).
  // Built in code it may be left empty: every zone is then unbounded.
  std::vector<AltitudeRange> altitudes;
};
ZoneList parse_zones(const nlohmann::json& zones);

// A start or goal that no path can leave or reach safely (inside a zone, or closer to one than
// the UAV's safety margin; decided exactly): bad input for planning (`reject`: an InputError at
// uavs[i].start / .goal), a claim to judge for verification (`accept`: `verify` reports the
// clearance that fails).
enum class UnsafeEnds { reject, accept };

// Validates and converts a parsed scenario document: every rule of scenario.md, and the ends'
// safety as `ends` says. Throws InputError.
Scenario parse_scenario(const nlohmann::json& doc, UnsafeEnds ends = UnsafeEnds::reject);
// Reads, parses (duplicate keys are errors too) and validates a scenario file. Throws InputError.
Scenario load_scenario(const std::string& path, UnsafeEnds ends = UnsafeEnds::reject);
// The built-in sample scenario (planner/io/default_scenario.json, embedded at configure time).
std::string_view default_scenario_json();

// A whole file's bytes. A missing or unreadable file is an InputError naming it.
std::string read_text_file(const std::string& path);
// Parses JSON text; `source` names it in messages. Syntax errors (with line and column),
// numbers outside the binary64 range and duplicate object keys are InputErrors.
nlohmann::json parse_json_text(std::string_view text, const std::string& source);
// Reads a JSON file: read_text_file, then parse_json_text.
nlohmann::json read_json_file(const std::string& path);

// Parses JSON text (a file's, kept by the caller) with parse; an InputError from parse gains
// the source's name.
template <class Parse>
auto load_json_text(std::string_view text, const std::string& source, Parse parse) {
  const nlohmann::json doc = parse_json_text(text, source);
  try {
    return parse(doc);
  } catch (const InputError& e) {
    throw InputError(e.json_path(), e.detail(), source);
  }
}
// The same for the JSON file at path.
template <class Parse>
auto load_json_file(const std::string& path, Parse parse) {
  return load_json_text(read_text_file(path), path, parse);
}

// Strict JSON-reading helpers shared by scenario.cpp and report.cpp (not a stable API).
namespace jsonio {
using json = nlohmann::json;
// Path building: member("uavs[1]", "goal") = "uavs[1].goal"; keys that are not identifiers are
// quoted: member("defaults", "a b") = "defaults[\"a b\"]". element("uavs", 1) = "uavs[1]".
std::string member(const std::string& parent, std::string_view key);
std::string element(const std::string& parent, std::size_t index);
// A string as a JSON literal for messages ("a\"b"); invalid UTF-8 is replaced, not thrown on.
std::string string_literal(std::string_view s);
// The root document is named "(root)" in messages.
std::string display(const std::string& path);
[[noreturn]] void fail(const std::string& path, const std::string& detail);

const json& object(const json& j, const std::string& path);
const json& array(const json& j, const std::string& path);
// Every key of the object `j` must be in `allowed`, else "<path>.<key>: unknown key".
void only_keys(const json& j, const std::string& path, std::initializer_list<std::string_view> allowed);
// The member or nullptr (j must be an object).
const json* optional(const json& j, std::string_view key);
const json& required(const json& j, const std::string& path, std::string_view key);
double finite_number(const json& j, const std::string& path);
std::string string(const json& j, const std::string& path);
bool boolean(const json& j, const std::string& path);
long integer(const json& j, const std::string& path);
// [x, y] with finite numbers; `what` is the shape named in the message, e.g. "[x, y]".
Complex<double> pair(const json& j, const std::string& path, const char* what = "[x, y]");
}  // namespace jsonio

}  // namespace phplan
