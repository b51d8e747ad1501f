#include "scenario.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

namespace phplan {
namespace {

using nlohmann::json;

const std::string kPlannerDir = std::string(PHPLAN_SOURCE_DIR) + "/planner";

// A valid scenario to mutate in the error tests.
json sample() { return parse_json_text(default_scenario_json(), "default"); }

// Parses `doc` expecting an InputError whose JSON path is `path` and whose message is
// "<path>: ..." containing `detail`.
void expect_error(const json& doc, const std::string& path, const std::string& detail) {
  try {
    parse_scenario(doc);
    ADD_FAILURE() << "accepted; expected an error at " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.json_path(), path) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(detail), std::string::npos) << e.what();
  }
}

void expect_text_error(const std::string& text, const std::string& path, const std::string& detail) {
  try {
    parse_scenario(parse_json_text(text, "inline.json"));
    ADD_FAILURE() << "accepted; expected an error at " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.json_path(), path) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(detail), std::string::npos) << e.what();
  }
}

json with_polygon(json vertices) {
  json doc = sample();
  doc["zones"][0]["polygon"] = std::move(vertices);
  return doc;
}

TEST(Scenario, SampleLoadsWithTheRightValues) {
  const Scenario sc = load_scenario(kPlannerDir + "/default_scenario.json");
  EXPECT_EQ(sc.name, "two-uav-sample");
  ASSERT_EQ(sc.uavs.size(), 2u);
  const UavSpec& a = sc.uavs[0];
  EXPECT_EQ(a.id, "UAV1");
  EXPECT_EQ(a.start.x, 0.0);
  EXPECT_EQ(a.start.y, 0.0);
  EXPECT_EQ(a.start.heading, std::numbers::pi / 2);
  EXPECT_EQ(a.start_heading_deg, 90.0);
  EXPECT_EQ(a.goal.x, 30.0);
  EXPECT_EQ(a.goal.y, 24.0);
  EXPECT_EQ(a.goal.heading, 0.0);
  EXPECT_EQ(a.goal_heading_deg, 0.0);
  EXPECT_EQ(a.min_turn_radius, 3.0);   // from defaults
  EXPECT_EQ(a.safety_margin, 3.01);
  const UavSpec& b = sc.uavs[1];
  EXPECT_EQ(b.id, "UAV2");
  EXPECT_EQ(b.start.x, 4.0);
  EXPECT_EQ(b.goal.y, 18.0);
  EXPECT_EQ(b.min_turn_radius, 3.0);
  EXPECT_EQ(b.safety_margin, 3.01);
  ASSERT_EQ(sc.zones.size(), 2u);
  ASSERT_EQ(sc.zone_ids, (std::vector<std::string>{"Z1", "R1"}));
  const auto& poly = std::get<PolygonZone>(sc.zones[0]);
  ASSERT_EQ(poly.vertices.size(), 4u);
  EXPECT_EQ(poly.vertices[0], Complex<double>(10, 6));
  EXPECT_EQ(poly.vertices[2], Complex<double>(16, 13));
  const auto& disc = std::get<DiscZone>(sc.zones[1]);
  EXPECT_EQ(disc.center, Complex<double>(22, 8));
  EXPECT_EQ(disc.radius, 2.0);
  EXPECT_EQ(sc.separation, 1.0);
  EXPECT_TRUE(sc.warnings.empty());
}

TEST(Scenario, EmbeddedDefaultIsThePlannerCopy) {
  std::ifstream in(kPlannerDir + "/default_scenario.json");
  std::stringstream buf;
  buf << in.rdbuf();
  EXPECT_EQ(std::string(default_scenario_json()), buf.str());
  const Scenario sc = parse_scenario(sample());
  EXPECT_EQ(sc.name, "two-uav-sample");
}

TEST(Scenario, DefaultsInheritance) {
  json doc = sample();
  doc["defaults"] = {{"min_turn_radius", 2.5}};
  doc["uavs"][0]["safety_margin"] = 4.0;       // UAV1: rho from defaults, d_s its own
  doc["uavs"][1]["min_turn_radius"] = 1.5;     // UAV2: both its own
  doc["uavs"][1]["safety_margin"] = 2.0;
  const Scenario sc = parse_scenario(doc);
  EXPECT_EQ(sc.uavs[0].min_turn_radius, 2.5);
  EXPECT_EQ(sc.uavs[0].safety_margin, 4.0);
  EXPECT_EQ(sc.uavs[1].min_turn_radius, 1.5);
  EXPECT_EQ(sc.uavs[1].safety_margin, 2.0);

  doc.erase("defaults");
  doc["uavs"][0]["min_turn_radius"] = 7.0;
  const Scenario own = parse_scenario(doc);
  EXPECT_EQ(own.uavs[0].min_turn_radius, 7.0);
}

TEST(Scenario, MissingInBothOwnAndDefaultsIsAnError) {
  json doc = sample();
  doc["defaults"].erase("min_turn_radius");
  expect_error(doc, "uavs[0].min_turn_radius", "missing");
  doc = sample();
  doc.erase("defaults");
  expect_error(doc, "uavs[0].min_turn_radius", "missing");
  doc = sample();
  doc["defaults"].erase("safety_margin");
  expect_error(doc, "uavs[0].safety_margin", "missing");
}

TEST(Scenario, OptionalTopLevelKeys) {
  json doc = sample();
  doc.erase("zones");
  doc.erase("separation");
  const Scenario sc = parse_scenario(doc);
  EXPECT_TRUE(sc.zones.empty());
  EXPECT_TRUE(sc.zone_ids.empty());
  EXPECT_EQ(sc.separation, 0.0);
  doc["zones"] = json::array();
  EXPECT_TRUE(parse_scenario(doc).zones.empty());
}

TEST(Scenario, WarnsWhenSafetyMarginDoesNotExceedTurnRadius) {
  json doc = sample();
  doc["uavs"][1]["safety_margin"] = 3.0;  // d_s == rho
  Scenario sc = parse_scenario(doc);
  ASSERT_EQ(sc.warnings.size(), 1u);
  EXPECT_NE(sc.warnings[0].find("UAV2"), std::string::npos) << sc.warnings[0];
  EXPECT_NE(sc.warnings[0].find("uavs[1]"), std::string::npos) << sc.warnings[0];
  EXPECT_NE(sc.warnings[0].find("eq. 18"), std::string::npos) << sc.warnings[0];
  doc["defaults"]["safety_margin"] = 0.5;  // UAV1 inherits d_s < rho
  sc = parse_scenario(doc);
  ASSERT_EQ(sc.warnings.size(), 2u);
  EXPECT_NE(sc.warnings[0].find("UAV1"), std::string::npos) << sc.warnings[0];
}

TEST(Scenario, HeadingsAreReducedToRadians) {
  json doc = sample();
  doc["uavs"][0]["start"]["heading_deg"] = 450.0;
  doc["uavs"][0]["goal"]["heading_deg"] = -90;
  doc["uavs"][1]["start"]["heading_deg"] = -180;
  doc["uavs"][1]["goal"]["heading_deg"] = 180;
  const Scenario sc = parse_scenario(doc);
  EXPECT_EQ(sc.uavs[0].start.heading, std::numbers::pi / 2);
  EXPECT_EQ(sc.uavs[0].start_heading_deg, 450.0);
  EXPECT_EQ(sc.uavs[0].goal.heading, -std::numbers::pi / 2);
  EXPECT_EQ(sc.uavs[1].start.heading, std::numbers::pi);
  EXPECT_EQ(sc.uavs[1].goal.heading, std::numbers::pi);
}

TEST(ScenarioErrors, Types) {
  json doc = sample();
  doc["uavs"][1]["goal"]["heading_deg"] = "north";
  expect_error(doc, "uavs[1].goal.heading_deg", "expected a finite number");
  doc = sample();
  doc["uavs"][0]["start"]["x"] = nullptr;
  expect_error(doc, "uavs[0].start.x", "expected a finite number");
  doc = sample();
  doc["uavs"][0]["start"]["y"] = true;
  expect_error(doc, "uavs[0].start.y", "expected a finite number");
  doc = sample();
  doc["name"] = 5;
  expect_error(doc, "name", "expected a string");
  doc = sample();
  doc["uavs"] = json::object();
  expect_error(doc, "uavs", "expected an array");
  doc = sample();
  doc["uavs"][0] = "UAV1";
  expect_error(doc, "uavs[0]", "expected an object");
  doc = sample();
  doc["uavs"][0]["start"] = json::array({0, 0, 90});
  expect_error(doc, "uavs[0].start", "expected an object");
  doc = sample();
  doc["uavs"][0]["id"] = 1;
  expect_error(doc, "uavs[0].id", "expected a string");
  doc = sample();
  doc["zones"] = json::object();
  expect_error(doc, "zones", "expected an array");
  doc = sample();
  doc["defaults"] = json::array();
  expect_error(doc, "defaults", "expected an object");
  expect_error(json::array(), "(root)", "expected an object");
}

TEST(ScenarioErrors, NonFiniteNumbers) {
  // 1e400 overflows binary64; nlohmann rejects it while parsing, we name the path.
  const std::string text = R"({"name": "s", "defaults": {"min_turn_radius": 3, "safety_margin": 4},
    "uavs": [{"id": "A", "start": {"x": 0, "y": 0, "heading_deg": 0},
                         "goal": {"x": 1, "y": 0, "heading_deg": 0}},
             {"id": "B", "start": {"x": 0, "y": 0, "heading_deg": 0},
                         "goal": {"x": 1, "y": 0, "heading_deg": 1e400}}]})";
  expect_text_error(text, "uavs[1].goal.heading_deg", "number overflow");
  json doc = sample();
  doc["uavs"][1]["goal"]["heading_deg"] = std::numeric_limits<double>::infinity();
  expect_error(doc, "uavs[1].goal.heading_deg", "expected a finite number");
  doc["uavs"][1]["goal"]["heading_deg"] = std::numeric_limits<double>::quiet_NaN();
  expect_error(doc, "uavs[1].goal.heading_deg", "expected a finite number");
}

TEST(ScenarioErrors, MissingRequiredKeys) {
  json doc = sample();
  doc.erase("name");
  expect_error(doc, "name", "missing required key");
  doc = sample();
  doc.erase("uavs");
  expect_error(doc, "uavs", "missing required key");
  doc = sample();
  doc["uavs"][1].erase("goal");
  expect_error(doc, "uavs[1].goal", "missing required key");
  doc = sample();
  doc["uavs"][1]["start"].erase("heading_deg");
  expect_error(doc, "uavs[1].start.heading_deg", "missing required key");
  doc = sample();
  doc["uavs"][0].erase("id");
  expect_error(doc, "uavs[0].id", "missing required key");
  doc = sample();
  doc["zones"][1].erase("id");
  expect_error(doc, "zones[1].id", "missing required key");
  doc = sample();
  doc["zones"][1]["circle"].erase("radius");
  expect_error(doc, "zones[1].circle.radius", "missing required key");
}

TEST(ScenarioErrors, UnknownKeysAtEveryLevel) {
  json doc = sample();
  doc["seperation"] = 1.0;
  expect_error(doc, "seperation", "unknown key");
  doc = sample();
  doc["defaults"]["typo"] = 1;
  expect_error(doc, "defaults.typo", "unknown key");
  doc = sample();
  doc["uavs"][1]["min_turn_raduis"] = 3;
  expect_error(doc, "uavs[1].min_turn_raduis", "unknown key");
  doc = sample();
  doc["uavs"][0]["start"]["heading"] = 90;
  expect_error(doc, "uavs[0].start.heading", "unknown key");
  doc = sample();
  doc["zones"][0]["kind"] = "sam";
  expect_error(doc, "zones[0].kind", "unknown key");
  doc = sample();
  doc["zones"][1]["circle"]["r"] = 2;
  expect_error(doc, "zones[1].circle.r", "unknown key");
  doc = sample();
  doc["a key"] = 1;
  expect_error(doc, "[\"a key\"]", "unknown key");
}

TEST(ScenarioErrors, Ranges) {
  json doc = sample();
  doc["uavs"][1]["min_turn_radius"] = 0.0;
  expect_error(doc, "uavs[1].min_turn_radius", "must be > 0");
  doc = sample();
  doc["uavs"][1]["safety_margin"] = -0.5;
  expect_error(doc, "uavs[1].safety_margin", "must be >= 0");
  doc = sample();
  doc["defaults"]["min_turn_radius"] = -1;
  expect_error(doc, "defaults.min_turn_radius", "must be > 0");
  doc = sample();
  doc["defaults"]["safety_margin"] = -1e-300;
  expect_error(doc, "defaults.safety_margin", "must be >= 0");
  doc = sample();
  doc["zones"][1]["circle"]["radius"] = 0;
  expect_error(doc, "zones[1].circle.radius", "must be > 0");
  doc = sample();
  doc["separation"] = -1.0;
  expect_error(doc, "separation", "must be >= 0");
  doc = sample();
  doc["uavs"] = json::array();
  expect_error(doc, "uavs", "at least one");
  doc = sample();
  doc["uavs"][0]["safety_margin"] = 0;  // allowed (with a warning)
  EXPECT_EQ(parse_scenario(doc).warnings.size(), 1u);
}

TEST(ScenarioErrors, Names) {
  json doc = sample();
  for (const char* bad : {"", "two uav", "a/b", "é", "x\n"}) {
    doc["name"] = bad;
    expect_error(doc, "name", "[A-Za-z0-9._-]+");
  }
  doc["name"] = "A-z_0.9";
  EXPECT_EQ(parse_scenario(doc).name, "A-z_0.9");
}

TEST(ScenarioErrors, DuplicateIds) {
  json doc = sample();
  doc["uavs"][1]["id"] = "UAV1";
  try {
    parse_scenario(doc);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "uavs[1].id: duplicate id \"UAV1\"");
  }
  doc = sample();
  doc["zones"][1]["id"] = "Z1";
  expect_error(doc, "zones[1].id", "duplicate id \"Z1\"");
  doc = sample();
  doc["uavs"][0]["id"] = "";
  expect_error(doc, "uavs[0].id", "empty");
  doc = sample();
  doc["zones"][0]["id"] = "UAV1";  // UAV and zone ids are separate namespaces
  EXPECT_NO_THROW(parse_scenario(doc));
}

TEST(ScenarioErrors, DuplicateJsonKeys) {
  const std::string text = R"({"name": "s", "uavs": [{"id": "A", "start": {"x": 0, "x": 1}}]})";
  try {
    parse_json_text(text, "dup.json");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.json_path(), "uavs[0].start.x") << e.what();
    EXPECT_NE(std::string(e.what()).find("duplicate key"), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), "dup.json");
  }
}

TEST(ScenarioErrors, ZoneShape) {
  json doc = sample();
  doc["zones"][0]["circle"] = {{"center", {0, 0}}, {"radius", 1}};
  expect_error(doc, "zones[0]", "exactly one of");
  doc = sample();
  doc["zones"][1].erase("circle");
  expect_error(doc, "zones[1]", "exactly one of");
  doc = sample();
  doc["zones"][1]["circle"]["center"] = {22, 8, 0};
  expect_error(doc, "zones[1].circle.center", "expected [x, y]");
  doc = sample();
  doc["zones"][1]["circle"]["center"] = {22, "8"};
  expect_error(doc, "zones[1].circle.center", "expected [x, y]");
  expect_error(with_polygon({{0, 0}, {1, 0}}), "zones[0].polygon", "at least 3 vertices");
  expect_error(with_polygon({{0, 0}, {1, 0, 2}, {1, 1}}), "zones[0].polygon[1]", "expected [x, y]");
  expect_error(with_polygon(json::object()), "zones[0].polygon", "expected an array");
}

TEST(ScenarioErrors, NonSimplePolygons) {
  json doc = with_polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}});  // bow-tie
  try {
    parse_scenario(doc);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "zones[0].polygon: not a simple polygon (edges 0 and 2 cross)");
  }
  expect_error(with_polygon({{0, 0}, {2, 0}, {2, 2}, {0, 0}}), "zones[0].polygon",
               "vertices 0 and 3 coincide; do not repeat the closing vertex");
  expect_error(with_polygon({{0, 0}, {2, 0}, {0, 0}, {0, 2}}), "zones[0].polygon", "vertices 0 and 2 coincide");
  expect_error(with_polygon({{0, 0}, {1, 1}, {2, 2}}), "zones[0].polygon", "zero area");
  expect_error(with_polygon({{0, 0}, {1, 1}, {3, 3}, {2, 2}}), "zones[0].polygon", "zero area");
  // Edge 1 folds back over edge 0.
  expect_error(with_polygon({{0, 0}, {4, 0}, {2, 0}, {2, 3}}), "zones[0].polygon", "edges 0 and 1 overlap");
  // Vertex 3 lies on edge 0.
  expect_error(with_polygon({{0, 0}, {6, 0}, {6, 6}, {3, 0}, {0, 6}}), "zones[0].polygon",
               "edges 0 and 2 touch");
  // A crossing far from the first edges, and one found only by exact predicates.
  expect_error(with_polygon({{0, 0}, {10, 0}, {10, 10}, {6, 10}, {6, -1}, {4, 10}, {0, 10}}),
               "zones[0].polygon", "not a simple polygon");
  expect_error(with_polygon({{0, 0}, {1, 0}, {1, 1}, {0.5, 1e-300}, {0.5, -1e-300}, {0, 1}}),
               "zones[0].polygon", "not a simple polygon");
}

TEST(Scenario, AcceptsSimplePolygonsOfEitherOrientation) {
  json doc = with_polygon({{10, 6}, {10, 13}, {16, 13}, {16, 6}});  // clockwise
  EXPECT_NO_THROW(parse_scenario(doc));
  doc = with_polygon({{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}});  // non-convex
  EXPECT_NO_THROW(parse_scenario(doc));
  doc = with_polygon({{0, 0}, {2, 0}, {4, 0}, {4, 4}});  // collinear consecutive vertices
  EXPECT_NO_THROW(parse_scenario(doc));
}

TEST(ScenarioFiles, MissingFileNamesTheFile) {
  const std::string path = "/nonexistent-dir/none.json";
  try {
    load_scenario(path);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), path);
  }
}

TEST(ScenarioFiles, SyntaxErrorNamesFileAndPosition) {
  const auto dir = std::filesystem::temp_directory_path() / "phplan_scenario_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "bad.json").string();
  {
    std::ofstream out(path);
    out << "{\n  \"name\": \"x\",\n  \"uavs\": [1,,2]\n}\n";
  }
  try {
    load_scenario(path);
    ADD_FAILURE();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find("line 3, column"), std::string::npos) << msg;
  }
  std::filesystem::remove_all(dir);
}

TEST(ScenarioFiles, SemanticErrorsKeepThePathMessageAndRecordTheFile) {
  const auto dir = std::filesystem::temp_directory_path() / "phplan_scenario_test2";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "typo.json").string();
  json doc = sample();
  doc["defaults"]["typo"] = 1;
  {
    std::ofstream out(path);
    out << doc.dump(2);
  }
  try {
    load_scenario(path);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "defaults.typo: unknown key");
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.with_file(), path + ": defaults.typo: unknown key");
  }
  try {
    load_scenario(dir.string());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("directory"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace phplan
