// Spatial scenarios (/work/shared/spec/scenario.md, "Spatial (3D) scenarios"): what the reader
// accepts, what it rejects (with the JSON path), and the ends' exact 3D clearance to prisms.
#include "ed269_zones.h"
#include "scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace phplan {
namespace {

using nlohmann::json;

constexpr double kInf = std::numeric_limits<double>::infinity();

// The spec's example.
const char* const kOverTheLowZone = R"({
  "name": "over-the-low-zone",
  "defaults": { "min_turn_radius": 30, "safety_margin": 10, "max_climb_deg": 12, "max_descent_deg": 12 },
  "uavs": [
    { "id": "UAV1",
      "start": { "x": 0,   "y": 0,   "z": 50,  "heading_deg": 90, "climb_deg": 0 },
      "goal":  { "x": 400, "y": 300, "z": 120, "heading_deg": 0 } }
  ],
  "zones": [
    { "id": "STADIUM", "circle": { "center": [200, 150], "radius": 60 }, "ceiling": 60 },
    { "id": "CTR",     "polygon": [[250, 0], [400, 0], [400, 120], [250, 120]], "floor": 150 }
  ]
})";

json example() { return parse_json_text(kOverTheLowZone, "spec-example"); }

void expect_error(const json& doc, const std::string& path, const std::string& detail) {
  try {
    parse_scenario(doc);
    ADD_FAILURE() << "accepted; expected an error at " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.json_path(), path) << e.what();
    EXPECT_NE(std::string(e.what()).find(detail), std::string::npos) << e.what();
  }
}

TEST(SpatialScenario, TheSpecExampleReadsItsValues) {
  const Scenario sc = parse_scenario(example());
  EXPECT_TRUE(sc.spatial);
  const UavSpec& u = sc.uavs.at(0);
  EXPECT_EQ(u.start_z, 50);
  EXPECT_EQ(u.goal_z, 120);
  EXPECT_EQ(u.start_climb_deg, 0);
  EXPECT_EQ(u.goal_climb_deg, 0);  // default: level
  EXPECT_EQ(u.max_climb_deg, 12);
  EXPECT_EQ(u.max_descent_deg, 12);
  ASSERT_EQ(sc.zone_altitudes.size(), 2u);
  EXPECT_EQ(sc.zone_altitudes[0].floor, -kInf);
  EXPECT_EQ(sc.zone_altitudes[0].ceiling, 60);
  EXPECT_EQ(sc.zone_altitudes[1].floor, 150);
  EXPECT_EQ(sc.zone_altitudes[1].ceiling, kInf);
  const std::vector<Prism> prisms = sc.prisms();
  ASSERT_EQ(prisms.size(), 2u);
  EXPECT_EQ(prisms[1].altitude.floor, 150);
  EXPECT_TRUE(std::holds_alternative<PolygonZone>(prisms[1].footprint));
}

TEST(SpatialScenario, OwnBoundsOverrideDefaultsAndTheDefaultIs15) {
  json doc = example();
  doc["uavs"][0]["max_climb_deg"] = 20;
  doc["uavs"][0]["goal"]["climb_deg"] = -11.5;
  Scenario sc = parse_scenario(doc);
  EXPECT_EQ(sc.uavs[0].max_climb_deg, 20);
  EXPECT_EQ(sc.uavs[0].max_descent_deg, 12);
  EXPECT_EQ(sc.uavs[0].goal_climb_deg, -11.5);
  doc["defaults"].erase("max_descent_deg");
  doc["defaults"].erase("max_climb_deg");
  doc["uavs"][0].erase("max_climb_deg");
  sc = parse_scenario(doc);
  EXPECT_EQ(sc.uavs[0].max_climb_deg, 15);
  EXPECT_EQ(sc.uavs[0].max_descent_deg, 15);
}

TEST(SpatialScenario, AltitudesAloneOrFloorsAloneMakeItSpatial) {
  // Every pose with z and no zone limits: spatial, the zones infinite prisms.
  json doc = example();
  for (auto& z : doc["zones"]) z.erase(z.contains("floor") ? "floor" : "ceiling");
  Scenario sc = parse_scenario(doc);
  EXPECT_TRUE(sc.spatial);
  EXPECT_TRUE(sc.zone_altitudes[0].unbounded() && sc.zone_altitudes[1].unbounded());
  // A planar scenario: z = 0, level, every zone unbounded.
  for (const char* end : {"start", "goal"}) {
    doc["uavs"][0][end].erase("z");
    doc["uavs"][0][end].erase("climb_deg");
  }
  doc["defaults"].erase("max_climb_deg");
  doc["defaults"].erase("max_descent_deg");
  sc = parse_scenario(doc);
  EXPECT_FALSE(sc.spatial);
  EXPECT_EQ(sc.uavs[0].start_z, 0);
  EXPECT_EQ(sc.zone_altitudes.size(), 2u);
  EXPECT_TRUE(sc.zone_altitudes[0].unbounded());
}

TEST(SpatialScenarioErrors, EveryPoseHasZOnceAnyHas) {
  json doc = example();
  doc["uavs"][0]["goal"].erase("z");
  expect_error(doc, "uavs[0].goal.z", "missing: the scenario is spatial (uavs[0].start.z is given)");
  // A floor makes it spatial too.
  doc = example();
  for (const char* end : {"start", "goal"}) {
    doc["uavs"][0][end].erase("z");
    doc["uavs"][0][end].erase("climb_deg");
  }
  expect_error(doc, "uavs[0].start.z", "(zones[0].ceiling is given)");
  doc["uavs"][0]["start"]["climb_deg"] = 3;
  expect_error(doc, "uavs[0].start.climb_deg", "needs an altitude");
}

TEST(SpatialScenarioErrors, FloorBelowCeiling) {
  json doc = example();
  doc["zones"][1]["ceiling"] = 150;
  expect_error(doc, "zones[1].ceiling", "must be above the floor 150");
  doc["zones"][1]["ceiling"] = 149;
  expect_error(doc, "zones[1].ceiling", "must be above the floor 150");
  doc["zones"][1]["ceiling"] = "high";
  expect_error(doc, "zones[1].ceiling", "expected a finite number");
  doc["zones"][1]["ceiling"] = std::nextafter(150.0, 200.0);
  EXPECT_NO_THROW(parse_scenario(doc));
  doc["zones"][0]["floor"] = nullptr;
  expect_error(doc, "zones[0].floor", "expected a finite number");
}

TEST(SpatialScenarioErrors, FlightPathAngleBoundsAreInZeroToNinety) {
  for (double bad : {0.0, 90.0, -5.0, 120.0}) {
    json doc = example();
    doc["defaults"]["max_climb_deg"] = bad;
    expect_error(doc, "defaults.max_climb_deg", "must be in (0, 90) degrees");
    doc = example();
    doc["uavs"][0]["max_descent_deg"] = bad;
    expect_error(doc, "uavs[0].max_descent_deg", "must be in (0, 90) degrees");
  }
  json doc = example();
  doc["uavs"][0]["max_climb_deg"] = std::nextafter(90.0, 0.0);
  EXPECT_NO_THROW(parse_scenario(doc));
}

TEST(SpatialScenarioErrors, EndAnglesWithinTheUavsBounds) {
  json doc = example();
  doc["uavs"][0]["start"]["climb_deg"] = 12;  // the bound itself
  doc["uavs"][0]["goal"]["climb_deg"] = -12;
  EXPECT_NO_THROW(parse_scenario(doc));
  doc["uavs"][0]["start"]["climb_deg"] = std::nextafter(12.0, 13.0);
  expect_error(doc, "uavs[0].start.climb_deg", "outside the UAV's flight-path angle bounds [-12.0, 12.0]");
  doc["uavs"][0]["start"]["climb_deg"] = 0;
  doc["uavs"][0]["max_descent_deg"] = 5;
  expect_error(doc, "uavs[0].goal.climb_deg", "-12.0 is outside the UAV's flight-path angle bounds [-5.0, 12.0]");
}

TEST(SpatialScenarioErrors, SpatialKeysInAPlanarScenarioAndUnknownKeys) {
  json doc = example();
  doc["zones"] = json::array();
  for (const char* end : {"start", "goal"}) {
    doc["uavs"][0][end].erase("z");
    doc["uavs"][0][end].erase("climb_deg");
  }
  expect_error(doc, "defaults.max_climb_deg", "applies to spatial scenarios only");
  doc["defaults"].erase("max_climb_deg");
  doc["defaults"].erase("max_descent_deg");
  EXPECT_NO_THROW(parse_scenario(doc));
  doc["uavs"][0]["max_descent_deg"] = 10;
  expect_error(doc, "uavs[0].max_descent_deg", "applies to spatial scenarios only");
  doc = example();
  doc["uavs"][0]["start"]["altitude"] = 3;
  expect_error(doc, "uavs[0].start.altitude", "unknown key");
  doc = example();
  doc["zones"][0]["top"] = 3;
  expect_error(doc, "zones[0].top", "unknown key");
}

// One UAV at `start` (goal far away) against one zone, margin d_s.
json one_end(double x, double y, double z, json zone, double margin) {
  json doc = parse_json_text(R"({"name": "ends", "defaults": {"min_turn_radius": 1, "safety_margin": 1},
    "uavs": [{"id": "A", "start": {"x": 0, "y": 0, "z": 0, "heading_deg": 0},
                         "goal": {"x": 1000, "y": 0, "z": 0, "heading_deg": 0}}]})", "ends");
  doc["uavs"][0]["start"]["x"] = x;
  doc["uavs"][0]["start"]["y"] = y;
  doc["uavs"][0]["start"]["z"] = z;
  doc["defaults"]["safety_margin"] = margin;
  doc["zones"] = json::array({std::move(zone)});
  return doc;
}

json square(double floor, double ceiling) {  // [-10, 10]^2 between floor and ceiling
  json z = {{"id", "Q"}, {"polygon", {{-10, -10}, {10, -10}, {10, 10}, {-10, 10}}}};
  if (std::isfinite(floor)) z["floor"] = floor;
  if (std::isfinite(ceiling)) z["ceiling"] = ceiling;
  return z;
}

TEST(SpatialSafeEnds, UnderAFloorOrOverACeilingBeyondTheMarginIsSafe) {
  EXPECT_NO_THROW(parse_scenario(one_end(0, 0, 40, square(50, kInf), 10)));  // exactly d_s under
  expect_error(one_end(0, 0, std::nextafter(40.0, 50.0), square(50, kInf), 10), "uavs[0].start",
               "start is 9.999999999999993 from zone \"Q\", closer than its safety_margin 10");
  EXPECT_NO_THROW(parse_scenario(one_end(0, 0, 70, square(-kInf, 60), 10)));  // over the ceiling
  expect_error(one_end(0, 0, 69, square(-kInf, 60), 10), "uavs[0].start", "start is 9 from zone \"Q\"");
  // Within [floor, ceiling] the planar rules apply: inside, on a side wall, near one.
  expect_error(one_end(0, 0, 55, square(50, 60), 0), "uavs[0].start", "start is inside zone \"Q\"");
  expect_error(one_end(10, 0, 55, square(50, 60), 1), "uavs[0].start", "on the boundary of zone \"Q\"");
  EXPECT_NO_THROW(parse_scenario(one_end(10, 0, 55, square(50, 60), 0)));
  expect_error(one_end(12, 0, 55, square(50, 60), 3), "uavs[0].start", "start is 2 from zone \"Q\"");
  // On the floor face: the boundary, allowed only without margin.
  expect_error(one_end(0, 0, 50, square(50, 60), 1), "uavs[0].start", "on the boundary of zone \"Q\"");
  EXPECT_NO_THROW(parse_scenario(one_end(0, 0, 50, square(50, 60), 0)));
  // The planar distance alone would reject this start; under the floor it is far enough.
  EXPECT_NO_THROW(parse_scenario(one_end(0, 0, 0, square(50, 60), 10)));
}

TEST(SpatialSafeEnds, NearAnEdgeOfThePrismTheDistanceIsTheHypotenuse) {
  // 3 beyond the side x = 10 and 4 under the floor: 5 from the floor's edge, decided exactly.
  EXPECT_NO_THROW(parse_scenario(one_end(13, 0, 46, square(50, 60), 5)));
  expect_error(one_end(13, 0, 46, square(50, 60), std::nextafter(5.0, 6.0)), "uavs[0].start",
               "start is 5 from zone \"Q\", closer than its safety_margin 5.000000000000001");
  // A disc of radius 2: 3 from its rim horizontally and 4 over its ceiling.
  const json disc = {{"id", "D"}, {"circle", {{"center", {0, 0}}, {"radius", 2}}}, {"ceiling", 10}};
  EXPECT_NO_THROW(parse_scenario(one_end(5, 0, 14, disc, 5)));
  expect_error(one_end(5, 0, 14, disc, std::nextafter(5.0, 6.0)), "uavs[0].start", "start is 5 from zone \"D\"");
  expect_error(one_end(5, 0, std::nextafter(14.0, 0.0), disc, 5), "uavs[0].start", "start is 4.99999");
  // Straight over the disc: the vertical distance alone.
  expect_error(one_end(1, 1, 14.5, disc, 5), "uavs[0].start", "start is 4.5 from zone \"D\"");
}

TEST(SpatialZones, ParseZonesReadsAltitudesAndWhatPhplanZonesWrites) {
  std::vector<ImportedZone> imported(2);
  imported[0].id = "LOW";
  imported[0].zone = DiscZone{{10, 20}, 30};
  imported[0].ceiling = 60.25;
  imported[1].id = "HIGH";
  imported[1].zone = PolygonZone{{{0, 0}, {5, 0}, {5, 5}}};
  imported[1].floor = 150;
  imported[1].ceiling = 300.5;
  const json doc = parse_json_text(scenario_zones_text(imported), "zones.json");
  const ZoneList list = parse_zones(doc.at("zones"));
  ASSERT_EQ(list.altitudes.size(), 2u);
  EXPECT_EQ(list.ids, (std::vector<std::string>{"LOW", "HIGH"}));
  EXPECT_EQ(list.altitudes[0].floor, -kInf);
  EXPECT_EQ(list.altitudes[0].ceiling, 60.25);
  EXPECT_EQ(list.altitudes[1].floor, 150);
  EXPECT_EQ(list.altitudes[1].ceiling, 300.5);
  EXPECT_EQ(std::get<DiscZone>(list.zones[0]).radius, 30);
}

}  // namespace
}  // namespace phplan
