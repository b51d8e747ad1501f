// ED-269 import: the local frame against geodesy computed independently of PROJ (Vincenty's
// 1975 inverse and direct formulas, and the meridian arc as an integral, in long double), the
// vertical limits against exact rationals, the circles' bound, and every kind of bad input.
#include "ed269_zones.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace phplan {
namespace {

using nlohmann::json;
using Real = long double;

constexpr Real kA = 6378137.0L, kF = 1 / 298.257223563L, kB = kA * (1 - kF);
constexpr Real kDeg = std::numbers::pi_v<Real> / 180;

const std::string kData = std::string(PHPLAN_TEST_DATA) + "/ed269-zones.json";

// Vincenty's A and B (u^2 series) and the sigma correction, shared by both problems.
struct VincentySeries {
  Real a, b;
  explicit VincentySeries(Real cos2_alpha) {
    const Real u2 = cos2_alpha * (kA * kA - kB * kB) / (kB * kB);
    a = 1 + u2 / 16384 * (4096 + u2 * (-768 + u2 * (320 - 175 * u2)));
    b = u2 / 1024 * (256 + u2 * (-128 + u2 * (74 - 47 * u2)));
  }
  Real delta_sigma(Real sigma, Real cos2sm) const {
    const Real s = std::sin(sigma), c = std::cos(sigma);
    return b * s * (cos2sm + b / 4 * (c * (-1 + 2 * cos2sm * cos2sm) - b / 6 * cos2sm * (-3 + 4 * s * s) * (-3 + 4 * cos2sm * cos2sm)));
  }
};

// Geodesic distance and forward azimuth (from north, clockwise) from (lat1, lon1) to (lat2, lon2).
std::pair<Real, Real> vincenty_inverse(Real lat1, Real lon1, Real lat2, Real lon2) {
  const Real u1 = std::atan((1 - kF) * std::tan(lat1 * kDeg)), u2 = std::atan((1 - kF) * std::tan(lat2 * kDeg));
  const Real L = (lon2 - lon1) * kDeg;
  Real lambda = L, sin_sigma = 0, cos_sigma = 1, sigma = 0, cos2_alpha = 1, cos2sm = 0;
  for (int i = 0; i < 200; ++i) {
    const Real sl = std::sin(lambda), cl = std::cos(lambda);
    sin_sigma = std::hypot(std::cos(u2) * sl, std::cos(u1) * std::sin(u2) - std::sin(u1) * std::cos(u2) * cl);
    cos_sigma = std::sin(u1) * std::sin(u2) + std::cos(u1) * std::cos(u2) * cl;
    sigma = std::atan2(sin_sigma, cos_sigma);
    const Real sin_alpha = std::cos(u1) * std::cos(u2) * sl / sin_sigma;
    cos2_alpha = 1 - sin_alpha * sin_alpha;
    cos2sm = cos2_alpha == 0 ? 0 : cos_sigma - 2 * std::sin(u1) * std::sin(u2) / cos2_alpha;
    const Real c = kF / 16 * cos2_alpha * (4 + kF * (4 - 3 * cos2_alpha));
    const Real next = L + (1 - c) * kF * sin_alpha *
                              (sigma + c * sin_sigma * (cos2sm + c * cos_sigma * (-1 + 2 * cos2sm * cos2sm)));
    const bool done = std::fabs(next - lambda) < 1e-18L;
    lambda = next;
    if (done) break;
  }
  const VincentySeries series(cos2_alpha);
  const Real s = kB * series.a * (sigma - series.delta_sigma(sigma, cos2sm));
  const Real azimuth = std::atan2(std::cos(u2) * std::sin(lambda),
                                  std::cos(u1) * std::sin(u2) - std::sin(u1) * std::cos(u2) * std::cos(lambda));
  return {s, azimuth};
}

// The point `distance` metres from (lat1, lon1) along azimuth `azimuth` (radians): {lat, lon}.
std::pair<Real, Real> vincenty_direct(Real lat1, Real lon1, Real azimuth, Real distance) {
  const Real tan_u1 = (1 - kF) * std::tan(lat1 * kDeg), cos_u1 = 1 / std::sqrt(1 + tan_u1 * tan_u1), sin_u1 = tan_u1 * cos_u1;
  const Real sigma1 = std::atan2(tan_u1, std::cos(azimuth));
  const Real sin_alpha = cos_u1 * std::sin(azimuth), cos2_alpha = 1 - sin_alpha * sin_alpha;
  const VincentySeries series(cos2_alpha);
  Real sigma = distance / (kB * series.a), cos2sm = 0;
  for (int i = 0; i < 200; ++i) {
    cos2sm = std::cos(2 * sigma1 + sigma);
    const Real next = distance / (kB * series.a) + series.delta_sigma(sigma, cos2sm);
    const bool done = std::fabs(next - sigma) < 1e-18L;
    sigma = next;
    if (done) break;
  }
  const Real ss = std::sin(sigma), cs = std::cos(sigma);
  const Real x = sin_u1 * ss - cos_u1 * cs * std::cos(azimuth);
  const Real lat2 = std::atan2(sin_u1 * cs + cos_u1 * ss * std::cos(azimuth), (1 - kF) * std::hypot(sin_alpha, x));
  const Real lambda = std::atan2(ss * std::sin(azimuth), cos_u1 * cs - sin_u1 * ss * std::cos(azimuth));
  const Real c = kF / 16 * cos2_alpha * (4 + kF * (4 - 3 * cos2_alpha));
  const Real L = lambda - (1 - c) * kF * sin_alpha * (sigma + c * ss * (cos2sm + c * cs * (-1 + 2 * cos2sm * cos2sm)));
  return {lat2 / kDeg, lon1 + L / kDeg};
}

// The azimuthal equidistant frame by definition: east = s sin(azimuth), north = s cos(azimuth).
Complex<double> reference_east_north(Real origin_lat, Real origin_lon, Real lat, Real lon) {
  const auto [s, azimuth] = vincenty_inverse(origin_lat, origin_lon, lat, lon);
  return {static_cast<double>(s * std::sin(azimuth)), static_cast<double>(s * std::cos(azimuth))};
}

// The meridian arc from lat1 to lat2: the integral of M = a (1 - e^2) / (1 - e^2 sin^2)^(3/2)
// (composite Simpson, 2000 panels: the error is far below a nanometre at these lengths).
Real meridian_arc(Real lat1, Real lat2) {
  const Real e2 = kF * (2 - kF);
  auto m = [&](Real phi) { return kA * (1 - e2) / std::pow(1 - e2 * std::sin(phi) * std::sin(phi), 1.5L); };
  const int n = 2000;
  const Real h = (lat2 - lat1) * kDeg / n;
  Real sum = m(lat1 * kDeg) + m(lat2 * kDeg);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * m(lat1 * kDeg + i * h);
  return sum * h / 3;
}

// Vincenty's truncated series are good to well under a micrometre at tens of kilometres;
// PROJ's geodesics to nanometres.
constexpr double kTolerance = 1e-6;

TEST(LocalFrame, AlongTheMeridianNorthIsTheMeridianArc) {
  const LocalFrame frame(48.85, 2.35);
  for (double lat : {48.9, 49.0, 49.5, 47.3}) {
    const Complex<double> p = frame.east_north(2.35, lat);
    EXPECT_NEAR(p.re, 0.0, kTolerance) << lat;
    EXPECT_NEAR(p.im, static_cast<double>(meridian_arc(48.85L, lat)), kTolerance) << lat;
  }
}

TEST(LocalFrame, AlongTheEquatorEastIsTheEquatorialArc) {
  const LocalFrame frame(0, 10);
  for (double lon : {10.1, 10.5, 9.2}) {
    const Complex<double> p = frame.east_north(lon, 0);
    EXPECT_NEAR(p.re, static_cast<double>(kA * (lon - 10) * kDeg), kTolerance) << lon;
    EXPECT_NEAR(p.im, 0.0, kTolerance) << lon;
  }
}

TEST(LocalFrame, AnyPointIsItsGeodesicDistanceAlongItsAzimuth) {
  for (auto [olat, olon] : {std::pair{48.85, 2.35}, {-33.9, 151.2}, {64.1, -21.9}, {0.5, -179.9}}) {
    const LocalFrame frame(olat, olon);
    for (auto [dlat, dlon] : {std::pair{0.3, 0.4}, {-0.2, 0.05}, {0.01, -0.3}, {-0.25, -0.25}}) {
      double lon = olon + dlon;
      if (lon < -180) lon += 360;
      const Complex<double> p = frame.east_north(lon, olat + dlat);
      const Complex<double> q = reference_east_north(olat, olon, olat + dlat, lon);
      EXPECT_NEAR(p.re, q.re, kTolerance) << olat << " " << olon << " " << dlat << " " << dlon;
      EXPECT_NEAR(p.im, q.im, kTolerance) << olat << " " << olon << " " << dlat << " " << dlon;
    }
  }
}

TEST(LocalFrame, ScaleBoundIsTheComparisonSphereAndAnUpperBound) {
  EXPECT_EQ(LocalFrame::max_scale_within(0), 1 + 1e-15);
  for (double d : {100.0, 1e4, 5e4, 1e6, 5e6}) {
    const Real x = d / kB;
    const Real exact = x / std::sin(x);
    const double bound = LocalFrame::max_scale_within(d);
    EXPECT_GE(static_cast<Real>(bound), exact) << d;
    EXPECT_LT(static_cast<Real>(bound) - exact, 3e-15L) << d;
  }
  EXPECT_THROW(LocalFrame(90.5, 0), std::invalid_argument);
  EXPECT_THROW(LocalFrame(0, -180.25), std::invalid_argument);
  EXPECT_THROW(LocalFrame(std::nan(""), 0), std::invalid_argument);
}

std::vector<ImportedZone> import_file(double altitude = 35) {
  return load_json_file(kData, [&](const json& doc) { return import_ed269_zones(doc, {48.85, 2.35, altitude}); }).zones;
}

// The binary64 that `value` was rounded to lies on the stated side of the exact rational, within an ulp.
void expect_rounded(double value, const Rational& exact, bool down) {
  if (down) EXPECT_LE(Rational(value), exact) << value;
  else EXPECT_GE(Rational(value), exact) << value;
  EXPECT_LE(std::fabs(value - exact.get_d()), std::fabs(std::nextafter(value, 0.0) - value)) << value;
}

TEST(Ed269Import, TheTestFileConvertsZoneByZone) {
  const auto zones = import_file();
  ASSERT_EQ(zones.size(), 5u);
  EXPECT_EQ(zones[0].id, "PRKSQ");
  EXPECT_EQ(zones[1].id, "STADE");
  EXPECT_EQ(zones[2].id, "CTR1.0");  // one identifier, two geometries: indexed
  EXPECT_EQ(zones[3].id, "CTR1.1");
  EXPECT_EQ(zones[4].id, "NORTH");
  EXPECT_EQ(zones[1].restriction, "REQ_AUTHORISATION");
  EXPECT_EQ(zones[3].source, "UASZoneList[2].geometry[1]");

  // PRKSQ: the ring without its closing position, each vertex where the geodesy puts it.
  const auto& park = std::get<PolygonZone>(zones[0].zone);
  const double ring[4][2] = {{2.352, 48.851}, {2.356, 48.851}, {2.356, 48.853}, {2.352, 48.853}};
  ASSERT_EQ(park.vertices.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const Complex<double> q = reference_east_north(48.85, 2.35, ring[i][1], ring[i][0]);
    EXPECT_NEAR(park.vertices[i].re, q.re, kTolerance) << i;
    EXPECT_NEAR(park.vertices[i].im, q.im, kTolerance) << i;
  }
  // NORTH's first vertex is on the origin's meridian.
  const auto& north = std::get<PolygonZone>(zones[4].zone);
  EXPECT_NEAR(north.vertices[0].im, static_cast<double>(meridian_arc(48.85L, 48.95L)), kTolerance);

  // Vertical limits: M or FT (0.3048 m exactly), AGL on flat ground, AMSL minus the origin's 35 m.
  EXPECT_EQ(zones[0].floor, 0.0);
  EXPECT_EQ(zones[0].ceiling, 60.0);
  EXPECT_EQ(zones[1].floor, 0.0);
  expect_rounded(*zones[1].ceiling, Rational(400) * Rational(3048, 10000), false);
  expect_rounded(*zones[2].floor, Rational(1500) * Rational(3048, 10000) - 35, true);
  EXPECT_FALSE(zones[2].ceiling.has_value());  // no upper limit: +infinity
  EXPECT_EQ(zones[3].floor, 150.0);
  EXPECT_EQ(zones[3].ceiling, 1965.0);
  EXPECT_FALSE(zones[4].floor.has_value());  // no limits at all: an infinite prism
  EXPECT_FALSE(zones[4].ceiling.has_value());

  // The origin's altitude moves AMSL limits only.
  const auto higher = import_file(135);
  EXPECT_EQ(higher[3].floor, 150.0);
  EXPECT_EQ(higher[3].ceiling, 1865.0);
}

TEST(Ed269Import, WarnsWhereAnEdgeReadInLongitudeAndLatitudeWouldBowOut) {
  const ZoneImport import =
      load_json_file(kData, [](const json& doc) { return import_ed269_zones(doc, {48.85, 2.35, 0}); });
  // Only CTR1.0's southern edge, 0.1 degrees along the parallel 48.8 N, bows out by > 1 m.
  ASSERT_EQ(import.warnings.size(), 1u);
  const std::string& w = import.warnings[0];
  EXPECT_EQ(w.rfind("UASZoneList[2].geometry[0].horizontalProjection.coordinates[0][0]: ", 0), 0u) << w;
  // The parallel's middle lies south of the great circle through the edge's ends, whose middle
  // is at tan(lat_m) = tan(48.8) / cos(0.05 degrees) on the sphere: about a metre.
  const Real lat_m = std::atan(std::tan(48.8L * kDeg) / std::cos(0.05L * kDeg)) / kDeg;
  const double expected = static_cast<double>(meridian_arc(48.8L, lat_m));
  const std::size_t at = w.find("would be ");
  ASSERT_NE(at, std::string::npos) << w;
  EXPECT_NEAR(std::stod(w.substr(at + 9)), expected, 0.05 * expected) << w;
}

TEST(Ed269Import, CirclesBecomeDiscsThatContainTheGeodesicCircle) {
  const auto zones = import_file();
  for (int j : {1, 3}) {
    const auto& disc = std::get<DiscZone>(zones[j].zone);
    const double given = zones[j].given_radius;
    const Real center_lat = j == 1 ? 48.86L : 49.1L, center_lon = j == 1 ? 2.34L : 2.6L;
    const Complex<double> c = reference_east_north(48.85, 2.35, center_lat, center_lon);
    EXPECT_NEAR(disc.center.re, c.re, kTolerance);
    EXPECT_NEAR(disc.center.im, c.im, kTolerance);
    // Points of the geodesic circle (Vincenty direct from the centre), projected by the frame.
    const LocalFrame frame(48.85, 2.35);
    double farthest = 0, nearest = HUGE_VAL;
    for (int k = 0; k < 360; ++k) {
      const auto [lat, lon] = vincenty_direct(center_lat, center_lon, k * kDeg, given);
      const Complex<double> p = frame.east_north(static_cast<double>(lon), static_cast<double>(lat));
      const double r = std::hypot(p.re - disc.center.re, p.im - disc.center.im);
      farthest = std::max(farthest, r);
      nearest = std::min(nearest, r);
    }
    EXPECT_LE(farthest, disc.radius) << zones[j].id;
    EXPECT_GE(nearest, given - kTolerance) << zones[j].id;  // the radial scale is 1: no point is nearer
    // The bound is tight: of the order of the image's own deviation from a circle.
    EXPECT_GT(farthest - given, 0.3 * (disc.radius - given)) << zones[j].id;
  }
}

TEST(Ed269Import, ThePlanarPartIsAValidScenarioZoneList) {
  const auto zones = import_file();
  const nlohmann::ordered_json out = scenario_zones_json(zones);
  json planar = json::parse(out.dump());
  for (json& z : planar["zones"]) {
    z.erase("floor");
    z.erase("ceiling");
  }
  const ZoneList list = parse_zones(planar["zones"]);
  ASSERT_EQ(list.zones.size(), zones.size());
  for (std::size_t j = 0; j < zones.size(); ++j) {
    EXPECT_EQ(list.ids[j], zones[j].id);
    EXPECT_EQ(list.zones[j].index(), zones[j].zone.index());
  }
  EXPECT_EQ(std::get<DiscZone>(list.zones[3]).radius, std::get<DiscZone>(zones[3].zone).radius);
  // The limits appear only where finite.
  EXPECT_EQ(out["zones"][2].count("ceiling"), 0u);
  EXPECT_EQ(out["zones"][2]["floor"], *zones[2].floor);
  EXPECT_EQ(out["zones"][4].count("floor"), 0u);
  // The text written is the same JSON, one zone a line.
  const std::string text = scenario_zones_text(zones);
  EXPECT_EQ(parse_json_text(text, "zones text"), json::parse(out.dump()));
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), static_cast<long>(zones.size() + 4));
  EXPECT_EQ(parse_json_text(scenario_zones_text({}), "no zones"), json::parse(R"({"zones": []})"));
}

// A minimal valid document with one polygon zone; the error tests mutate it.
json document() {
  return json::parse(R"({"UASZoneList": [{"identifier": "Z", "restriction": "PROHIBITED", "geometry": [{
      "uomDimensions": "M", "lowerLimit": 0, "lowerVerticalReference": "AGL",
      "upperLimit": 100, "upperVerticalReference": "AGL",
      "horizontalProjection": {"type": "Polygon",
        "coordinates": [[[2.35, 48.85], [2.36, 48.85], [2.36, 48.86], [2.35, 48.85]]]}}]}]})");
}

void expect_error(const json& doc, const std::string& path, const std::string& detail) {
  try {
    import_ed269_zones(doc, {48.85, 2.35, 0});
    ADD_FAILURE() << "accepted; expected an error at " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.json_path(), path) << e.what();
    EXPECT_NE(std::string(e.what()).find(detail), std::string::npos) << e.what();
  }
}

TEST(Ed269Import, BadInputNamesTheOffendingValue) {
  ASSERT_EQ(import_ed269_zones(document(), {48.85, 2.35, 0}).zones.size(), 1u);
  const std::string g = "UASZoneList[0].geometry[0]";
  const std::string hp = g + ".horizontalProjection";
  const json::json_pointer geometry("/UASZoneList/0/geometry/0"), projection("/UASZoneList/0/geometry/0/horizontalProjection");
  auto with = [](const json::json_pointer& at, const json& value) {
    json doc = document();
    doc[at] = value;
    return doc;
  };
  auto without = [](const json::json_pointer& parent, const std::string& key) {
    json doc = document();
    doc[parent].erase(key);
    return doc;
  };
  expect_error(json::array(), "(root)", "expected an object");
  expect_error(json::object(), "UASZoneList", "missing required key");
  expect_error(without(json::json_pointer("/UASZoneList/0"), "identifier"), "UASZoneList[0].identifier", "missing");
  expect_error(with(json::json_pointer("/UASZoneList/0/restriction"), "FORBIDDEN"), "UASZoneList[0].restriction",
               "expected one of \"PROHIBITED\"");
  expect_error(with(json::json_pointer("/UASZoneList/0/geometry"), json::array()), "UASZoneList[0].geometry", "at least one");
  expect_error(with(geometry / "upperlimit", 50), g + ".upperlimit", "unknown key");
  expect_error(with(geometry / "uomDimensions", "KM"), g + ".uomDimensions", "\"FT\"");
  expect_error(without(geometry, "uomDimensions"), g + ".uomDimensions", "the unit of lowerLimit");
  expect_error(without(geometry, "upperVerticalReference"), g + ".upperVerticalReference", "the reference of upperLimit");
  expect_error(with(geometry / "lowerVerticalReference", "WGS84"), g + ".lowerVerticalReference", "\"AMSL\"");
  expect_error(with(geometry / "lowerLimit", "0"), g + ".lowerLimit", "expected a finite number");
  expect_error(with(geometry / "upperLimit", 0), g + ".upperLimit", "not above the lower limit");
  expect_error(without(geometry, "horizontalProjection"), hp, "missing required key");
  expect_error(with(projection / "type", "MultiPolygon"), hp + ".type", "\"Circle\"");
  expect_error(with(projection / "radius", 5), hp + ".radius", "unknown key");

  const std::string ring = hp + ".coordinates[0]";
  auto ring_with = [&](const json& positions) { return with(projection / "coordinates", json::array({positions})); };
  expect_error(ring_with(json::parse("[[2.35, 48.85], [2.36, 48.85], [2.36, 48.86], [2.35, 48.86]]")), ring + "[3]",
               "ends where it starts");
  expect_error(ring_with(json::parse("[[2.35, 48.85], [2.36, 48.85], [2.35, 48.85]]")), ring, "at least 4 positions");
  expect_error(ring_with(json::parse("[[2.35, 48.85], [2.36, 48.85, 10], [2.36, 48.86], [2.35, 48.85]]")), ring + "[1]",
               "[longitude, latitude]");
  expect_error(ring_with(json::parse("[[2.35, 48.85], [2.36, 91], [2.36, 48.86], [2.35, 48.85]]")), ring + "[1][1]",
               "latitude in [-90, 90]");
  expect_error(ring_with(json::parse("[[2.35, 48.85], [182, 48.85], [2.36, 48.86], [2.35, 48.85]]")), ring + "[1][0]",
               "longitude in [-180, 180]");
  expect_error(ring_with(json::parse("[[2.35, 48.85], [-60, 10], [2.36, 48.86], [2.35, 48.85]]")), ring + "[1]",
               "km from the origin");
  // A bow tie: parse_zones' verdict, at the ED-269 ring.
  expect_error(ring_with(json::parse("[[2.35, 48.85], [2.36, 48.86], [2.36, 48.85], [2.35, 48.86], [2.35, 48.85]]")), ring,
               "not a simple polygon (edges 0 and 2 cross)");
  // Positions on the origin's meridian project onto the north axis: collinear.
  expect_error(ring_with(json::parse("[[2.35, 48.85], [2.35, 48.86], [2.35, 48.87], [2.35, 48.85]]")), ring, "collinear");
  json holes = document();
  holes[projection / "coordinates"].push_back(holes[projection / "coordinates"][0]);
  expect_error(holes, hp + ".coordinates[1]", "holes");

  const json circle = json::parse(R"({"type": "Circle", "center": [2.36, 48.86], "radius": 300})");
  ASSERT_NO_THROW(import_ed269_zones(with(projection, circle), {48.85, 2.35, 0}));
  json bad_circle = circle;
  bad_circle["radius"] = 0;
  expect_error(with(projection, bad_circle), hp + ".radius", "> 0");
  bad_circle = circle;
  bad_circle.erase("center");
  expect_error(with(projection, bad_circle), hp + ".center", "missing required key");

  // One identifier twice: the second zone's identifier is the duplicate.
  json twice = document();
  twice["UASZoneList"].push_back(twice["UASZoneList"][0]);
  expect_error(twice, "UASZoneList[1].identifier", "duplicate id \"Z\"");
  EXPECT_THROW(import_ed269_zones(document(), {95, 2.35, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace phplan
