// Plan reports (docs: /work/shared/spec/report.md): the JSON written by `phplan plan` and read
// back by phplan and by independent checkers.
//
// Numbers. Every double is written in the shortest form that round-trips to the same binary64
// (nlohmann::json's dump), so a reader rebuilds exactly the curve the report names. A value that
// is not finite cannot be a JSON number; it is written as one of the strings "Infinity",
// "-Infinity", "NaN" (the spellings Python's float() and JavaScript's Number() accept). The one
// that occurs in practice: with no zones the clearance is +infinity, so clearance.lower and
// clearance.upper are "Infinity" (and nearest_zone is omitted). Reading accepts these strings
// wherever a bound, length, error or derived coordinate (bezier) is expected; the defining data
// (start, preimage) and c0, c5 must be finite numbers.
//
// Compatible extensions to the spec's shape (docs/formats.md): curvature and clearance carry
// `nodes`, `exact_fallback` and (on failure) `witness_t`; separation carries `nodes` and
// `witness_s` (when known); the report carries `mode`; a UAV carries `status`, `reason`,
// `dubins_length`, `length_over_dubins`, `common_length_deviation`, `paper_offset_test` and
// `search`; with an arrival schedule (report.md) the report carries `arrival_time` and a UAV
// `speed` and `arrival_time`; a multi-segment path's `curvature`/`clearance` carry `segment` (the segment of the
// witness or extreme) and its `segments` entries carry `bezier`, `length` and their own
// `curvature`/`clearance`. Absent optionals
// are omitted, never written as null.
#pragma once

#include "certificates.h"
#include "ph_quintic.h"
#include "scenario.h"
#include "spatial_certificates.h"
#include "spatial_ph_quintic.h"  // InputError

#include <nlohmann/json.hpp>

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace phplan {

// What the seed paper's own safety test says of a path (docs/math.md, erratum 4): it is not
// clearance, and is recorded beside it for comparison.
struct PaperOffsetReport {
  OffsetCrossing result;
  double offset = 0;                      // d_s
  std::optional<std::string> zone_id;     // the zone whose boundary an offset meets
};

// How the planner's search saw one UAV: the (c0, c5) grid it certified and the lengths the
// certified-feasible part of it reaches.
struct SearchReport {
  int grid_points = 0;
  int feasible_points = 0;
  std::optional<std::pair<double, double>> feasible_lengths;  // [min, max] over feasible points
};

// One segment's own certificates in a multi-segment path (written inside its `segments` entry).
struct SegmentReport {
  std::optional<CurvatureCertificate> curvature;
  std::optional<ClearanceCertificate> clearance;
  std::optional<std::string> nearest_zone_id;
  std::optional<ClimbCertificate> climb = std::nullopt;  // spatial paths (explicit: planar code leaves it out)
};

struct UavReport {
  std::string id;
  std::optional<std::string> status;  // "solved" or "infeasible" (written by the planner)
  std::optional<std::string> reason;  // with "infeasible": the constraint that failed, and by how much
  std::optional<double> c0, c5;   // the parametric end speeds the curve was built with
  // The path: PH quintics flown in order, each exactly its start + preimage (never empty; one
  // segment is the single-quintic form with `preimage`, more are written as `segments`).
  std::vector<PHQuintic<double>> segments;
  // A spatial path (report.md, "Spatial paths"): its spatial quintics, and then `segments` is
  // empty. Exactly one of the two is non-empty in a UAV read from or written to a report.
  std::vector<SpatialPHQuintic<double>> spatial_segments;
  std::optional<ClimbCertificate> climb;  // spatial: the flight-path angle's range, combined
  // Over the whole path (ph_chain.h: the segments' certificates combined).
  std::optional<CurvatureCertificate> curvature;
  std::optional<ClearanceCertificate> clearance;
  // Per segment, for multi-segment paths: empty, or one entry per segment.
  std::vector<SegmentReport> segment_certificates;
  std::optional<std::string> nearest_zone_id;  // written as clearance.nearest_zone
  std::optional<double> end_error;             // |p5 - goal|, computed
  std::optional<double> dubins_length;         // the Dubins shortest length for the same poses and rho
  // (exact length - common_length) / common_length, computed exactly, then rounded.
  std::optional<double> common_length_deviation;
  std::optional<PaperOffsetReport> paper_offset_test;
  std::optional<SearchReport> search;
  // Under an arrival schedule (report.md): the UAV's speed, and its arrival T + offset.
  std::optional<double> speed, arrival_time;
};

struct StageReport {
  std::string name;  // "initial", "curvature", "safety", "equal_length", ...
  std::vector<UavReport> uavs;
};

struct PlanReport {
  std::string scenario;
  std::optional<std::string> mode;    // "paper" or "optimal" (written by the planner)
  std::string status;                 // "solved" or "infeasible"
  std::optional<std::string> reason;  // with "infeasible": the UAV and the constraint not met
  std::optional<double> common_length;  // solved, and every length the same
  std::optional<double> arrival_time;   // solved under an arrival schedule: the fleet's T
  std::vector<UavReport> uavs;
  std::optional<SeparationCertificate> separation;
  std::optional<std::pair<std::string, std::string>> separation_pair;
  // With separation required: the pairs whose first-choice paths conflicted, so that the
  // planner chose other paths of the same length for them (docs/planner.md, "Deconfliction").
  std::optional<int> deconflicted_pairs;
  std::vector<StageReport> stages;
};

// Output failed (the destination is left as it was). Input problems are InputError.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The report in the spec's shape. to_json's keys come out sorted (nlohmann::json is a map);
// to_ordered_json keeps the spec's order and is what write_report writes.
nlohmann::json to_json(const PlanReport& report);
nlohmann::ordered_json to_ordered_json(const PlanReport& report);
// One per-UAV object (as found in `uavs` and in each stage's `uavs`).
nlohmann::ordered_json to_ordered_json(const UavReport& uav);

// Reads a report, including one phplan did not write: a UAV needs only `id`, `start` and
// `preimage`, or `id` and `segments` (each with `start` and `preimage`; the UAV's `start`, when
// given, must be the first segment's); everything else is optional. Unknown keys are errors, except inside `stages`
// items, which are read leniently (unknown keys ignored, non-object `uavs` entries skipped).
// Wrong types are InputError naming the JSON path, e.g. "uavs[0].preimage.w1: expected [re, im]".
// `bezier` and `length` are derived from start + preimage, so they are shape-checked and
// dropped; clearance.nearest_zone is kept as nearest_zone_id (the certificate's zone index,
// which needs the scenario, is left at -1).
PlanReport parse_report(const nlohmann::json& doc);
PlanReport load_report(const std::string& path);

// Writes `json` (2-space indent, trailing newline) to a temporary file in the same directory,
// flushes it to disk and renames it over `path`: `path` is either untouched or complete, and no
// temporary file is left behind. Throws OutputError.
void write_json_file_atomically(const std::string& path, const nlohmann::json& json);
void write_json_file_atomically(const std::string& path, const nlohmann::ordered_json& json);
void write_text_file_atomically(const std::string& path, const std::string& text);
// write_json_file_atomically(path, to_ordered_json(report)).
void write_report(const std::string& path, const PlanReport& report);

}  // namespace phplan
