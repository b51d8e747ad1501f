// ED-269 zones to scenario zones. PROJ does the projection (the only file that includes it);
// the zones' planar parts are validated by parse_zones, so they obey every scenario rule.
#include "ed269_zones.h"

#include <proj.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace phplan {

// ---------------------------------------------------------------------------------------------
// The local frame

namespace {
// WGS 84: a = 6378137 m, f = 1 / 298.257223563; b = a (1 - f).
constexpr double kWgs84SemiMinorAxis = 6378137.0 * (1.0 - 1.0 / 298.257223563);

// The shortest decimal that reads back to v (so a PROJ definition holds the origin exactly).
std::string number_text(double v) { return nlohmann::json(v).dump(); }
}  // namespace

struct LocalFrame::Projection {
  PJ_CONTEXT* context = proj_context_create();
  PJ* pj = nullptr;
  ~Projection() {
    proj_destroy(pj);
    proj_context_destroy(context);
  }
};

LocalFrame::LocalFrame(double latitude_deg, double longitude_deg) : projection_(std::make_unique<Projection>()) {
  if (!(std::isfinite(latitude_deg) && std::fabs(latitude_deg) <= 90))
    throw std::invalid_argument("latitude " + number_text(latitude_deg) + " is outside [-90, 90]");
  if (!(std::isfinite(longitude_deg) && std::fabs(longitude_deg) <= 180))
    throw std::invalid_argument("longitude " + number_text(longitude_deg) + " is outside [-180, 180]");
  PJ_CONTEXT* ctx = projection_->context;
  if (!ctx) throw std::invalid_argument("PROJ: cannot create a context");
  proj_log_level(ctx, PJ_LOG_NONE);
  // EPSG:4326 axis order is (lat, lon) in degrees; the pipeline takes GeoJSON's (lon, lat) in
  // degrees, so it needs no proj.db lookup. %.17g gives the origin's binary64 exactly.
  const std::string definition = "+proj=pipeline +step +proj=unitconvert +xy_in=deg +xy_out=rad +step +proj=aeqd +lat_0=" +
                                 number_text(latitude_deg) + " +lon_0=" + number_text(longitude_deg) + " +ellps=WGS84";
  projection_->pj = proj_create(ctx, definition.c_str());
  if (!projection_->pj)
    throw std::invalid_argument(std::string("PROJ cannot build the projection: ") +
                                proj_context_errno_string(ctx, proj_context_errno(ctx)));
}

LocalFrame::~LocalFrame() = default;

Complex<double> LocalFrame::east_north(double longitude_deg, double latitude_deg) const {
  const PJ_COORD out = proj_trans(projection_->pj, PJ_FWD, proj_coord(longitude_deg, latitude_deg, 0, 0));
  if (!(std::isfinite(out.xy.x) && std::isfinite(out.xy.y)))
    throw std::invalid_argument("PROJ cannot project (" + number_text(longitude_deg) + ", " + number_text(latitude_deg) +
                                ") into the local frame");
  return {out.xy.x, out.xy.y};
}

double LocalFrame::max_scale_within(double distance) {
  const double x = distance / kWgs84SemiMinorAxis;
  if (x < 1e-4) return 1 + x * x / 6 + 1e-15;  // the series' next term is 7x^4/360 < 1e-17
  // A few roundings of relative size 2^-53 each: 1e-15 covers them.
  return x / std::sin(x) * (1 + 1e-15);
}

// ---------------------------------------------------------------------------------------------
// The import

namespace {

using json = nlohmann::json;
using namespace jsonio;

// The frame is flat: zones farther than this from the origin are bad input (and the circle
// bound of max_scale_within holds well inside it).
constexpr double kMaxDistance = 5.0e6;
// PROJ's aeqd (GeographicLib geodesics) is accurate to nanometres; a circle's radius gains this
// on top of its scale bound so that the rounding of its centre is covered too.
constexpr double kProjectionSlack = 1e-6;
const Rational kMetresPerFoot(3048, 10000);  // exact: the international foot

// q rounded to a binary64 towards -inf or +inf (get_d truncates towards zero).
double round_down(const Rational& q) {
  const double d = q.get_d();
  return Rational(d) > q ? std::nextafter(d, -HUGE_VAL) : d;
}
double round_up(const Rational& q) {
  const double d = q.get_d();
  return Rational(d) < q ? std::nextafter(d, HUGE_VAL) : d;
}

// The position [longitude, latitude] at path, projected; far positions are errors at path.
Complex<double> position(const json& j, const std::string& path, const LocalFrame& frame) {
  const Complex<double> lon_lat = pair(j, path, "[longitude, latitude] (degrees)");
  if (std::fabs(lon_lat.re) > 180) fail(element(path, 0), "expected a longitude in [-180, 180] (got " + number_text(lon_lat.re) + ")");
  if (std::fabs(lon_lat.im) > 90) fail(element(path, 1), "expected a latitude in [-90, 90] (got " + number_text(lon_lat.im) + ")");
  Complex<double> p;
  try {
    p = frame.east_north(lon_lat.re, lon_lat.im);
  } catch (const std::invalid_argument& e) {
    fail(path, e.what());
  }
  const double distance = std::hypot(p.re, p.im);
  if (distance > kMaxDistance)
    fail(path, "is " + std::to_string(std::lround(distance / 1000)) + " km from the origin; the local frame reaches " +
                   std::to_string(std::lround(kMaxDistance / 1000)) + " km");
  return p;
}

std::string one_of(const json& j, const std::string& path, std::initializer_list<const char*> values) {
  const std::string s = string(j, path);
  std::string list;
  for (const char* v : values) {
    if (s == v) return s;
    list += (list.empty() ? "" : ", ") + string_literal(v);
  }
  fail(path, "expected one of " + list + " (got " + string_literal(s) + ")");
}

// The distance from p to the segment [a, b].
double distance_to_segment(const Complex<double>& p, const Complex<double>& a, const Complex<double>& b) {
  const Complex<double> ab = b - a, ap = p - a;
  const double t = norm2(ab) > 0 ? std::clamp(dot(ap, ab) / norm2(ab), 0.0, 1.0) : 0.0;
  const Complex<double> q = a + t * ab;
  return std::hypot(p.re - q.re, p.im - q.im);
}

std::string metres_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v < 10 ? "%.2f m" : "%.0f m", v);
  return buf;
}

// Warns where the two readings of an edge differ: straight in the frame (close to the
// geodesic) and straight in longitude and latitude (RFC 7946), compared at the edge's middle.
void warn_about_edges(const json& ring, const std::string& ring_path, const PolygonZone& zone, const LocalFrame& frame,
                      std::vector<std::string>& warnings) {
  const std::size_t n = zone.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Complex<double> a = zone.vertices[i], b = zone.vertices[(i + 1) % n];
    const double lon = (ring[i][0].get<double>() + ring[i + 1][0].get<double>()) / 2;
    const double lat = (ring[i][1].get<double>() + ring[i + 1][1].get<double>()) / 2;
    const double gap = distance_to_segment(frame.east_north(lon, lat), a, b);
    if (gap > kEdgeReadingsWarning)
      warnings.push_back(element(ring_path, i) + ": the edge to the next position (" +
                         metres_text(std::hypot(b.re - a.re, b.im - a.im)) + ") is straight in the local frame; read as a " +
                         "straight line in longitude and latitude (GeoJSON) its middle would be " + metres_text(gap) +
                         " away. Insert positions along it if that matters");
  }
}

PolygonZone polygon(const json& projection, const std::string& path, const LocalFrame& frame,
                    std::vector<std::string>& warnings) {
  const std::string coordinates = member(path, "coordinates");
  const json& rings = array(required(projection, path, "coordinates"), coordinates);
  if (rings.empty()) fail(coordinates, "a Polygon needs its outer ring (got no rings)");
  if (rings.size() > 1)
    fail(element(coordinates, 1), "holes (interior rings) are not supported: a scenario zone is a simple polygon");
  const std::string ring_path = element(coordinates, 0);
  const json& ring = array(rings[0], ring_path);
  if (ring.size() < 4)
    fail(ring_path, "a linear ring needs at least 4 positions, the last equal to the first (got " + std::to_string(ring.size()) + ")");
  if (ring.front() != ring.back())
    fail(element(ring_path, ring.size() - 1), "a linear ring ends where it starts (GeoJSON): expected the first position again");
  PolygonZone zone;
  for (std::size_t i = 0; i + 1 < ring.size(); ++i) zone.vertices.push_back(position(ring[i], element(ring_path, i), frame));
  warn_about_edges(ring, ring_path, zone, frame, warnings);
  return zone;
}

// The disc that contains the image of the geodesic circle: radius times the largest scale
// within its farthest point's distance from the origin (docs/math.md).
DiscZone circle(const json& projection, const std::string& path, const LocalFrame& frame, double& given_radius) {
  DiscZone disc;
  disc.center = position(required(projection, path, "center"), member(path, "center"), frame);
  const std::string radius_path = member(path, "radius");
  given_radius = finite_number(required(projection, path, "radius"), radius_path);
  if (!(given_radius > 0)) fail(radius_path, "expected a number > 0 (metres)");
  const double farthest = std::hypot(disc.center.re, disc.center.im) + given_radius + kProjectionSlack;
  if (farthest > kMaxDistance)
    fail(radius_path, "the circle reaches " + std::to_string(std::lround(farthest / 1000)) +
                          " km from the origin; the local frame reaches " + std::to_string(std::lround(kMaxDistance / 1000)) + " km");
  disc.radius = round_up(Rational(given_radius) * Rational(LocalFrame::max_scale_within(farthest)) + Rational(kProjectionSlack));
  return disc;
}

// A vertical limit as metres above the origin's ground, rounded outward (`floor`: down).
double height(double value, const std::string& unit, const std::string& reference, double origin_altitude, bool floor) {
  Rational metres = unit == "FT" ? Rational(value) * kMetresPerFoot : Rational(value);
  if (reference == "AMSL") metres -= Rational(origin_altitude);
  return floor ? round_down(metres) : round_up(metres);
}

struct Limit {
  std::optional<double> value;
  std::string path;
};

// `lowerLimit`/`upperLimit` with its reference; absent: no limit.
Limit limit(const json& geometry, const std::string& path, const char* key, const char* reference_key,
            const std::optional<std::string>& unit, double origin_altitude, bool floor) {
  Limit out{std::nullopt, member(path, key)};
  const json* reference = optional(geometry, reference_key);
  const std::string reference_path = member(path, reference_key);
  const std::string ref = reference ? one_of(*reference, reference_path, {"AGL", "AMSL"}) : std::string();
  const json* value = optional(geometry, key);
  if (!value) return out;
  const double v = finite_number(*value, out.path);
  if (!unit) fail(member(path, "uomDimensions"), std::string("missing required key (the unit of ") + key + ")");
  if (!reference) fail(reference_path, std::string("missing required key (the reference of ") + key + ")");
  out.value = height(v, *unit, ref, origin_altitude, floor);
  return out;
}

ImportedZone geometry_zone(const json& geometry, const std::string& path, const LocalFrame& frame, double origin_altitude,
                           std::vector<std::string>& warnings) {
  object(geometry, path);
  only_keys(geometry, path, {"uomDimensions", "lowerLimit", "lowerVerticalReference", "upperLimit", "upperVerticalReference",
                             "horizontalProjection"});
  ImportedZone out;
  out.source = path;
  std::optional<std::string> unit;
  if (const json* u = optional(geometry, "uomDimensions")) unit = one_of(*u, member(path, "uomDimensions"), {"M", "FT"});
  const Limit lower = limit(geometry, path, "lowerLimit", "lowerVerticalReference", unit, origin_altitude, true);
  const Limit upper = limit(geometry, path, "upperLimit", "upperVerticalReference", unit, origin_altitude, false);
  if (lower.value && upper.value && !(*lower.value < *upper.value))
    fail(upper.path, "the upper limit (" + number_text(*upper.value) + " m above the origin's ground) is not above the lower limit (" +
                         number_text(*lower.value) + " m)");
  out.floor = lower.value;
  out.ceiling = upper.value;

  const std::string hp = member(path, "horizontalProjection");
  const json& projection = object(required(geometry, path, "horizontalProjection"), hp);
  const std::string type = one_of(required(projection, hp, "type"), member(hp, "type"), {"Polygon", "Circle"});
  if (type == "Polygon") {
    only_keys(projection, hp, {"type", "coordinates"});
    out.zone = polygon(projection, hp, frame, warnings);
  } else {
    only_keys(projection, hp, {"type", "center", "radius"});
    out.zone = circle(projection, hp, frame, out.given_radius);
  }
  return out;
}

// The scenario zone object of its planar part (what parse_zones checks today).
nlohmann::ordered_json planar_json(const ImportedZone& z) {
  nlohmann::ordered_json j;
  j["id"] = z.id;
  if (const auto* p = std::get_if<PolygonZone>(&z.zone)) {
    j["polygon"] = nlohmann::ordered_json::array();
    for (const auto& v : p->vertices) j["polygon"].push_back({v.re, v.im});
  } else {
    const auto& d = std::get<DiscZone>(z.zone);
    j["circle"] = {{"center", {d.center.re, d.center.im}}, {"radius", d.radius}};
  }
  return j;
}

// parse_zones' message about "zones[j]..." restated at the ED-269 value it came from.
[[noreturn]] void fail_at_source(const InputError& e, const std::vector<ImportedZone>& zones,
                                 const std::vector<std::string>& identifier_paths) {
  const std::string& p = e.json_path();
  for (std::size_t j = 0; j < zones.size(); ++j) {
    const std::string zone = element("zones", j);
    if (p.rfind(zone, 0) != 0 || (p.size() > zone.size() && p[zone.size()] != '.')) continue;
    const std::string rest = p.substr(zone.size());
    const std::string hp = member(zones[j].source, "horizontalProjection");
    if (rest == ".id") fail(identifier_paths[j], e.detail());
    if (rest.rfind(".polygon", 0) == 0) fail(element(member(hp, "coordinates"), 0) + rest.substr(8), e.detail());
    if (rest.rfind(".circle", 0) == 0) fail(hp + rest.substr(7), e.detail());
    fail(zones[j].source, e.detail());
  }
  throw e;
}

}  // namespace

ZoneImport import_ed269_zones(const json& doc, const ZoneImportOrigin& origin) {
  if (!std::isfinite(origin.altitude_m)) throw std::invalid_argument("the origin's altitude must be a finite number");
  const LocalFrame frame(origin.latitude_deg, origin.longitude_deg);
  object(doc, "");
  const json& list = array(required(doc, "", "UASZoneList"), "UASZoneList");
  ZoneImport result;
  std::vector<ImportedZone>& zones = result.zones;
  std::vector<std::string> identifier_paths;  // per output zone
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string p = element("UASZoneList", i);
    const json& uas_zone = object(list[i], p);
    // Only the fields that shape the volume are read; ED-269's others (name, reason,
    // applicability, zoneAuthority, message, ...) do not change where a UAV may fly.
    const std::string identifier = string(required(uas_zone, p, "identifier"), member(p, "identifier"));
    const std::string restriction = one_of(required(uas_zone, p, "restriction"), member(p, "restriction"),
                                           {"PROHIBITED", "REQ_AUTHORISATION", "CONDITIONAL", "NO_RESTRICTION"});
    const std::string gp = member(p, "geometry");
    const json& geometries = array(required(uas_zone, p, "geometry"), gp);
    if (geometries.empty()) fail(gp, "a UAS zone needs at least one geometry");
    for (std::size_t k = 0; k < geometries.size(); ++k) {
      ImportedZone z = geometry_zone(geometries[k], element(gp, k), frame, origin.altitude_m, result.warnings);
      z.id = geometries.size() == 1 ? identifier : identifier + "." + std::to_string(k);
      z.restriction = restriction;
      zones.push_back(std::move(z));
      identifier_paths.push_back(member(p, "identifier"));
    }
  }
  nlohmann::ordered_json planar = nlohmann::ordered_json::array();
  for (const ImportedZone& z : zones) planar.push_back(planar_json(z));
  try {
    parse_zones(json::parse(planar.dump()));
  } catch (const InputError& e) {
    fail_at_source(e, zones, identifier_paths);
  }
  return result;
}

nlohmann::ordered_json scenario_zones_json(const std::vector<ImportedZone>& zones) {
  nlohmann::ordered_json out;
  out["zones"] = nlohmann::ordered_json::array();
  for (const ImportedZone& z : zones) {
    nlohmann::ordered_json j = planar_json(z);
    if (z.floor) j["floor"] = *z.floor;
    if (z.ceiling) j["ceiling"] = *z.ceiling;
    out["zones"].push_back(std::move(j));
  }
  return out;
}

std::string scenario_zones_text(const std::vector<ImportedZone>& zones) {
  const nlohmann::ordered_json doc = scenario_zones_json(zones);
  std::string text = "{\n  \"zones\": [";
  for (std::size_t j = 0; j < doc["zones"].size(); ++j) text += (j ? ",\n    " : "\n    ") + doc["zones"][j].dump();
  return text + (zones.empty() ? "]\n}\n" : "\n  ]\n}\n");
}

}  // namespace phplan
