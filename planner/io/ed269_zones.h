// Real zone data: EUROCAE ED-269 UAS geographical zones (`UASZoneList[]`, WGS 84 lon/lat) as
// scenario zones in a local frame in metres (docs/formats.md "Real zone data", docs/math.md
// "The local frame of imported zones"). The projection is PROJ's; nothing here is geodesy.
#pragma once

#include "scenario.h"
#include "zone.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace phplan {

// The local east-north frame centred at an origin: PROJ's azimuthal equidistant projection on
// the WGS 84 ellipsoid (+proj=aeqd, geodesics from the origin map to straight lines of their
// length). Not copyable (it owns a PROJ context).
class LocalFrame {
 public:
  // Throws std::invalid_argument for a latitude outside [-90, 90] or a longitude outside
  // [-180, 180], or when PROJ cannot build the projection.
  LocalFrame(double latitude_deg, double longitude_deg);
  ~LocalFrame();
  LocalFrame(const LocalFrame&) = delete;
  LocalFrame& operator=(const LocalFrame&) = delete;

  // (east, north) in metres of the WGS 84 position; the caller checks the ranges.
  Complex<double> east_north(double longitude_deg, double latitude_deg) const;

  // An upper bound on the frame's largest scale factor at every point within `distance` metres
  // (geodesic) of the origin, for distance < pi b / 2: (x / b) / sin(x / b), b the ellipsoid's
  // semi-minor axis (docs/math.md). The radial scale is exactly 1, so the smallest is >= 1.
  static double max_scale_within(double distance);

 private:
  struct Projection;
  std::unique_ptr<Projection> projection_;
};

// Where the frame is: z = 0 is the ground at the origin, `altitude_m` above mean sea level.
struct ZoneImportOrigin {
  double latitude_deg = 0, longitude_deg = 0;
  double altitude_m = 0;
};

// One ED-269 geometry (one volume of a UAS zone) as a scenario zone, a prism over `zone`.
struct ImportedZone {
  std::string id;           // the zone's identifier, plus ".<k>" when it has several geometries
  Zone zone;                // the planar part: a simple polygon or a disc in (east, north) metres
  std::optional<double> floor, ceiling;  // metres above the origin's ground; absent: -inf, +inf
  std::string restriction;  // as given (PROHIBITED, REQ_AUTHORISATION, CONDITIONAL, NO_RESTRICTION)
  std::string source;       // the JSON path of the geometry, "UASZoneList[i].geometry[k]"
  double given_radius = 0;  // a Circle's radius as given (metres); zone's radius bounds its image
};

struct ZoneImport {
  std::vector<ImportedZone> zones;    // in document order
  std::vector<std::string> warnings;  // accepted but worth a look, each naming its JSON path
};

// A polygon edge whose straight line in longitude and latitude (GeoJSON's reading) leaves the
// frame's straight edge by more than this (metres, at the edge's middle) is warned about.
inline constexpr double kEdgeReadingsWarning = 1.0;

// Converts an ED-269 document (an object with `UASZoneList`) into scenario zones. Every zone
// passes parse_zones' checks. Bad input is an InputError naming the JSON path of the offending
// value, e.g. "UASZoneList[2].geometry[0].horizontalProjection.coordinates[0]: ...". Throws
// std::invalid_argument for an origin out of range.
ZoneImport import_ed269_zones(const nlohmann::json& doc, const ZoneImportOrigin& origin);

// The scenario's `zones` array for them (floor and ceiling only when finite), inside
// { "zones": [...] }.
nlohmann::ordered_json scenario_zones_json(const std::vector<ImportedZone>& zones);
// The same as JSON text with one zone a line (what `phplan zones` writes), numbers round-trip.
std::string scenario_zones_text(const std::vector<ImportedZone>& zones);

}  // namespace phplan
