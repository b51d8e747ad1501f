#include "scenario.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

namespace phplan {
namespace {

using nlohmann::json;

const std::string kPlannerDir = std::string(PHPLAN_SOURCE_DIR) + "/planner/io";

// The example of the spec (/work/shared/spec/scenario.md), which the tests mutate; kept here,
// not taken from planner/io/default_scenario.json, which may change.
const std::string kSpecExample = R"({
  "name": "two-uav-sample",
  "defaults": { "min_turn_radius": 3.0, "safety_margin": 3.01 },
  "uavs": [
    { "id": "UAV1",
      "start": { "x": 0.0,  "y": 0.0,  "heading_deg": 90.0 },
      "goal":  { "x": 30.0, "y": 24.0, "heading_deg": 0.0 } },
    { "id": "UAV2",
      "start": { "x": 4.0,  "y": 0.0,  "heading_deg": 90.0 },
      "goal":  { "x": 30.0, "y": 18.0, "heading_deg": 0.0 },
      "min_turn_radius": 3.0, "safety_margin": 3.01 }
  ],
  "zones": [
    { "id": "Z1", "polygon": [[10, 6], [16, 6], [16, 13], [10, 13]] },
    { "id": "R1", "circle": { "center": [22, 8], "radius": 2.0 } }
  ],
  "separation": 1.0
})";

json sample() { return parse_json_text(kSpecExample, "spec-example"); }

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

TEST(Scenario, SpecExampleLoadsWithTheRightValues) {
  const auto dir = std::filesystem::temp_directory_path() / "phplan_scenario_test_example";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "two-uav-sample.json").string();
  std::ofstream(path) << kSpecExample;
  const Scenario sc = load_scenario(path);
  std::filesystem::remove_all(dir);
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
  EXPECT_EQ(parse_scenario(parse_json_text(default_scenario_json(), "default")).name,
            load_scenario(kPlannerDir + "/default_scenario.json").name);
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

TEST(Scenario, NoSafetyMarginWarningWithoutZones) {
  json doc = sample();
  doc["uavs"][1]["safety_margin"] = 3.0;  // d_s == rho, but nothing to keep clear of
  doc.erase("zones");
  EXPECT_TRUE(parse_scenario(doc).warnings.empty());
  doc["zones"] = json::array();
  EXPECT_TRUE(parse_scenario(doc).warnings.empty());
}

TEST(Scenario, UnsafeEndsAreAcceptedOnlyWhenAsked) {
  json doc = sample();
  doc["uavs"][0]["start"] = {{"x", 12}, {"y", 8}, {"heading_deg", 0}};  // inside Z1
  EXPECT_THROW(parse_scenario(doc), InputError);
  const Scenario sc = parse_scenario(doc, UnsafeEnds::accept);
  EXPECT_EQ(sc.uavs[0].start.x, 12);
  EXPECT_EQ(sc.uavs.size(), 2u);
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
  doc["zones"][1]["circle"]["radius"] = -2;
  expect_error(doc, "zones[1].circle.radius", "must be > 0 (got -2.0)");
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

// Names that are not one safe file-name component ("." and ".." name directories).
const char* const kBadFileNames[] = {"", ".", "..", "two uav", "a/b", "a\\b", "a:b", "é", "x\n", "\xff"};

TEST(ScenarioErrors, Names) {
  json doc = sample();
  for (const char* bad : kBadFileNames) {
    doc["name"] = bad;  // "\xff" is invalid UTF-8: the message must still be built, not throw
    expect_error(doc, "name", "must match [A-Za-z0-9._-]+ and not be \".\" or \"..\"");
  }
  for (const char* good : {"A-z_0.9", "...", ".hidden", "-", "_"}) {
    doc["name"] = good;
    EXPECT_EQ(parse_scenario(doc).name, good);
  }
}

TEST(ScenarioErrors, UavIdsAreFileNames) {
  json doc = sample();
  for (const char* bad : kBadFileNames) {
    doc["uavs"][1]["id"] = bad;
    expect_error(doc, "uavs[1].id", "it names the trajectory file <id>.csv");
  }
  doc["uavs"][1]["id"] = "..";
  try {
    parse_scenario(doc);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "uavs[1].id: must match [A-Za-z0-9._-]+ and not be \".\" or \"..\" "
                           "(it names the trajectory file <id>.csv; got \"..\")");
  }
  for (const char* good : {"A-z_0.9", "...", ".a"}) {
    doc["uavs"][1]["id"] = good;
    EXPECT_EQ(parse_scenario(doc).uavs[1].id, good);
  }
}

TEST(ScenarioErrors, ZoneIdsAreAnyNonEmptyString) {
  json doc = sample();
  for (const char* good : {"Zone 1 / é", ".", "..", "\t"}) {
    doc["zones"][0]["id"] = good;
    EXPECT_EQ(parse_scenario(doc).zone_ids[0], good);
  }
  doc["zones"][0]["id"] = "";
  expect_error(doc, "zones[0].id", "must not be empty");
  doc["zones"][0]["id"] = 7;
  expect_error(doc, "zones[0].id", "expected a string");
}

TEST(ScenarioErrors, InvalidUtf8KeyBuiltInMemoryIsAnInputError) {
  json doc = sample();
  doc["\xff"] = 1;  // parse_json_text rejects this; a document built in code may hold it
  EXPECT_THROW(parse_scenario(doc), InputError);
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
  // Away from the sample's UAVs, whose starts and goals must keep their safety margin.
  json doc = with_polygon({{10, 6}, {10, 13}, {16, 13}, {16, 6}});  // clockwise
  EXPECT_NO_THROW(parse_scenario(doc));
  doc = with_polygon({{100, 0}, {104, 0}, {104, 4}, {102, 1}, {100, 4}});  // non-convex
  EXPECT_NO_THROW(parse_scenario(doc));
  doc = with_polygon({{100, 0}, {102, 0}, {104, 0}, {104, 4}});  // collinear consecutive vertices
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

// ---------------------------------------------------------------------------------------------
// Malformed JSON and numbers: errors about the text, named by file and position.

void expect_json_error(const std::string& text, const std::string& detail) {
  try {
    parse_json_text(text, "inline.json");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.json_path(), "") << e.what();
    EXPECT_EQ(e.file(), "inline.json") << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("inline.json: invalid JSON: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(detail), std::string::npos) << e.what();
  }
}

TEST(ScenarioErrors, MalformedJson) {
  expect_json_error("", "parse error at line 1, column 1");
  expect_json_error("{", "parse error");
  expect_json_error(R"({"name": })", "line 1, column 10");
  expect_json_error(R"({"name": "s",})", "parse error");
  expect_json_error(R"({"uavs": [1, 2,]})", "parse error");
  expect_json_error(R"({"name": 's'})", "parse error");
  expect_json_error(R"({name: "s"})", "parse error");
  expect_json_error("{} {}", "parse error");  // one document only
  expect_json_error("{} x", "parse error");
  expect_json_error("{\"name\": \"a\nb\"}", "control character");
  expect_json_error("{\"name\": \"\xff\"}", "UTF-8");
  expect_json_error("{\"name\": \"\\ud800\"}", "surrogate");
  // Strict JSON: no comments, no NaN or Infinity literals.
  expect_json_error("{\"name\": \"s\" // comment\n}", "parse error");
  expect_json_error(R"({/* comment */ "name": "s"})", "parse error");
  for (const char* literal : {"NaN", "nan", "Infinity", "-Infinity", "inf", "+1", "01", "1.", ".5", "0x10"})
    expect_json_error(std::string(R"({"separation": )") + literal + "}", "parse error");
}

// A valid scenario with `value` in place of the separation, as text.
std::string with_separation_text(const std::string& value) {
  return R"({"name": "s", "defaults": {"min_turn_radius": 3, "safety_margin": 4},
    "uavs": [{"id": "A", "start": {"x": 0, "y": 0, "heading_deg": 0},
                         "goal": {"x": 1, "y": 0, "heading_deg": 0}}],
    "separation": )" + value + "}";
}

TEST(ScenarioErrors, OverflowingNumbersNameTheirPath) {
  for (const std::string& big : {std::string("1e400"), std::string("-1e400"), std::string("1.8e308"), std::string(400, '9')})
    expect_text_error(with_separation_text(big), "separation", "number overflow");
  // Underflow is rounding, as for every decimal: 1e-400 reads as 0.
  EXPECT_EQ(parse_scenario(parse_json_text(with_separation_text("1e-400"), "t")).separation, 0.0);
  EXPECT_EQ(parse_scenario(parse_json_text(with_separation_text("-0.0"), "t")).separation, 0.0);
  EXPECT_FALSE(std::signbit(parse_scenario(parse_json_text(with_separation_text("-0.0"), "t")).separation));
  EXPECT_EQ(parse_scenario(parse_json_text(with_separation_text("18446744073709551616"), "t")).separation,
            18446744073709551616.0);
}

TEST(ScenarioErrors, MoreWrongTypes) {
  json doc = sample();
  doc["separation"] = "1";
  expect_error(doc, "separation", "expected a finite number (got a string)");
  doc = sample();
  doc["defaults"]["safety_margin"] = nullptr;
  expect_error(doc, "defaults.safety_margin", "expected a finite number (got null)");
  doc = sample();
  doc["uavs"][0]["min_turn_radius"] = json::array({3});
  expect_error(doc, "uavs[0].min_turn_radius", "expected a finite number (got an array)");
  doc = sample();
  doc["zones"][1]["circle"] = json::array();
  expect_error(doc, "zones[1].circle", "expected an object");
  doc = sample();
  doc["zones"][0] = nullptr;
  expect_error(doc, "zones[0]", "expected an object (got null)");
  doc = sample();
  doc["zones"] = nullptr;  // absent means none; null is not absent
  expect_error(doc, "zones", "expected an array (got null)");
  expect_error(with_polygon({{0, 0}, "1,0", {1, 1}}), "zones[0].polygon[1]", "expected [x, y]");
  expect_error(with_polygon({{0, 0}, {true, 0}, {1, 1}}), "zones[0].polygon[1]", "expected [x, y]");
  expect_error(with_polygon({{0, 0}, {1}, {1, 1}}), "zones[0].polygon[1]", "expected [x, y]");
}

TEST(ScenarioErrors, PolygonDegeneracies) {
  expect_error(with_polygon(json::array()), "zones[0].polygon", "at least 3 vertices (got 0)");
  expect_error(with_polygon({{100, 100}, {100, 100}, {101, 100}}), "zones[0].polygon", "vertices 0 and 1 coincide");
  // The first coinciding pair in index order, whatever the coordinates' order.
  expect_error(with_polygon({{105, 100}, {100, 101}, {100, 100}, {100, 101}, {105, 100}}), "zones[0].polygon",
               "vertices 0 and 4 coincide; do not repeat the closing vertex");
  expect_error(with_polygon({{100, 100}, {0.0, 0.0}, {101, 100}, {-0.0, -0.0}}), "zones[0].polygon",
               "vertices 1 and 3 coincide");
  expect_error(with_polygon({{100, 100}, {102, 100}, {101, 100}}), "zones[0].polygon", "zero area");
}

TEST(Scenario, GoalPoseEqualToStartIsAClosedLoop) {
  json doc = sample();
  doc["uavs"][0]["goal"] = doc["uavs"][0]["start"];
  const Scenario sc = parse_scenario(doc);
  EXPECT_EQ(sc.uavs[0].goal.x, sc.uavs[0].start.x);
  EXPECT_EQ(sc.uavs[0].goal.heading, sc.uavs[0].start.heading);
}

// Every coordinate of the sample scaled and shifted: the reader must neither fail nor slow down
// on large magnitudes.
json scaled_sample(double scale, double shift) {
  json doc = sample();
  auto map = [&](json& v) { v = v.get<double>() * scale + shift; };
  for (json& u : doc["uavs"])
    for (const char* end : {"start", "goal"}) {
      map(u[end]["x"]);
      map(u[end]["y"]);
    }
  for (json& q : doc["zones"][0]["polygon"]) {
    map(q[0]);
    map(q[1]);
  }
  map(doc["zones"][1]["circle"]["center"][0]);
  map(doc["zones"][1]["circle"]["center"][1]);
  doc["zones"][1]["circle"]["radius"] = 2.0 * scale;
  return doc;
}

TEST(Scenario, HugeAndTinyCoordinatesAreAccepted) {
  for (const auto& [scale, shift] : {std::pair{1.0, 1e12}, {1.0, -1e12}, {1e12, 0.0}, {1e12, 1e12}, {1e300, 0.0}}) {
    const Scenario sc = parse_scenario(scaled_sample(scale, shift));
    EXPECT_EQ(sc.uavs[1].goal.x, 30.0 * scale + shift);
    EXPECT_EQ(std::get<DiscZone>(sc.zones[1]).radius, 2.0 * scale);
  }
  // At 1e12 the margin is tiny in comparison, but still decided exactly.
  json doc = scaled_sample(1.0, 1e12);
  doc["defaults"]["safety_margin"] = 0.5;
  doc["uavs"].erase(1);
  doc["uavs"][0]["start"]["x"] = 1e12 + 9.5;  // 0.5 left of Z1
  doc["uavs"][0]["start"]["y"] = 1e12 + 8;
  EXPECT_NO_THROW(parse_scenario(doc));
  doc["uavs"][0]["start"]["x"] = std::nextafter(1e12 + 9.5, 2e12);  // one ulp (2^-13) closer
  expect_error(doc, "uavs[0].start", "start is 0.499878 from zone \"Z1\", closer than its safety_margin 0.5");
  // A zone of 1e-300 size right beside UAV1's start.
  doc = sample();
  doc["zones"][0]["polygon"] = {{1e-300, 0}, {2e-300, 0}, {1e-300, 1e-300}};
  expect_error(doc, "uavs[0].start", "UAV \"UAV1\" start is 1e-300 from zone \"Z1\"");
}

TEST(Scenario, LargePolygonsAreReadInGoodTime) {
  // 20000 vertices: coinciding-vertex, simplicity and clearance checks must not be quadratic.
  const int n = 20000;
  json ring = json::array();
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    ring.push_back({1e4 + 1e3 * std::cos(a), 1e3 * std::sin(a)});
  }
  json doc = with_polygon(ring);
  for (int i = 0; i < 200; ++i) {  // many UAVs near the zone
    std::string id = "U";
    id += std::to_string(i);  // (not "U" + ...: a false -Wrestrict with g++ 12)
    doc["uavs"].push_back({{"id", id},
                           {"start", {{"x", 1e4 - 1010 - i}, {"y", 0}, {"heading_deg", 0}}},
                           {"goal", {{"x", 1e4 + 1010 + i}, {"y", 0}, {"heading_deg", 0}}}});
  }
  EXPECT_EQ(std::get<PolygonZone>(parse_scenario(doc).zones[0]).vertices.size(), std::size_t(n));
  std::swap(ring[0], ring[n / 2]);  // now two long edges cross: no edge pair named at this size
  expect_error(with_polygon(ring), "zones[0].polygon", "not a simple polygon");
}

// ---------------------------------------------------------------------------------------------
// A start or goal that no path can leave or reach safely is bad input.

// One UAV "A" starting at (x, y), heading east, with safety margin ds, goal far to the east;
// zones: square Z1 = [10, 16] x [6, 13], disc R1 at (22, 8) radius 2.
json one_uav(double x, double y, double ds) {
  json doc = sample();
  doc["defaults"] = {{"min_turn_radius", 1.0}, {"safety_margin", ds}};
  doc["uavs"] = json::array({{{"id", "A"},
                              {"start", {{"x", x}, {"y", y}, {"heading_deg", 0}}},
                              {"goal", {{"x", 100}, {"y", 100}, {"heading_deg", 0}}}}});
  return doc;
}

TEST(SafeEnds, TheSpecExampleMessage) {
  json doc = sample();
  doc["uavs"][1]["goal"]["x"] = 17.25;  // 1.25 right of Z1 (and 2.75 from R1, reported second)
  doc["uavs"][1]["goal"]["y"] = 8;
  try {
    parse_scenario(doc);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.json_path(), "uavs[1].goal");
    EXPECT_STREQ(e.what(), "uavs[1].goal: UAV \"UAV2\" goal is 1.25 from zone \"Z1\", closer than its "
                           "safety_margin 3.01 (no path can be safe)");
  }
}

TEST(SafeEnds, ExactlyAtTheMarginIsAcceptedAHairCloserIsNot) {
  EXPECT_NO_THROW(parse_scenario(one_uav(9.5, 8, 0.5)));  // 0.5 left of Z1
  try {
    parse_scenario(one_uav(std::nextafter(9.5, 10.0), 8, 0.5));
    ADD_FAILURE();
  } catch (const InputError& e) {
    // 0.5 - 2^-49, printed with every digit since six would show 0.5.
    EXPECT_STREQ(e.what(), "uavs[0].start: UAV \"A\" start is 0.4999999999999982 from zone \"Z1\", closer "
                           "than its safety_margin 0.5 (no path can be safe)");
  }
  // Disc R1 (radius 2): (25, 12) is 5 from its centre, 3 from the disc.
  EXPECT_NO_THROW(parse_scenario(one_uav(25, 12, 3)));
  expect_error(one_uav(25, std::nextafter(12.0, 0.0), 3), "uavs[0].start",
               "start is 2.9999999999999982 from zone \"R1\", closer than its safety_margin 3.0");
  // A disc of radius 2 about the origin and a point whose distance binary64 rounds up to the
  // margin 1: the exact decision is not fooled.
  json disc = one_uav(std::nextafter(3.0, 0.0), 1.5 * 0x1p-25, 1);
  disc["zones"] = json::array({{{"id", "D"}, {"circle", {{"center", {0, 0}}, {"radius", 2}}}}});
  const auto& start = disc["uavs"][0]["start"];
  ASSERT_EQ(std::hypot(start["x"].get<double>(), start["y"].get<double>()) - 2.0, 1.0);
  expect_error(disc, "uavs[0].start", "start is 0.9999999999999999 from zone \"D\"");
  // A diagonal edge: (7, 1) is exactly 5 from the edge (0, 0)-(6, 8).
  json doc = one_uav(7, 1, 5);
  doc["zones"] = json::array({{{"id", "T"}, {"polygon", {{0, 0}, {6, 8}, {-10, 8}}}}});
  EXPECT_NO_THROW(parse_scenario(doc));
  doc["uavs"][0]["start"]["y"] = std::nextafter(1.0, 2.0);
  expect_error(doc, "uavs[0].start", "start is 4.999999999999999 from zone \"T\", closer than its safety_margin 5.0 ");
}

TEST(SafeEnds, InsideAZoneIsRejectedWhateverTheMargin) {
  for (double ds : {0.0, 0.5}) {
    try {
      parse_scenario(one_uav(12, 8, ds));
      ADD_FAILURE();
    } catch (const InputError& e) {
      EXPECT_STREQ(e.what(), "uavs[0].start: UAV \"A\" start is inside zone \"Z1\" (no path can be safe)");
    }
    json doc = one_uav(0, 0, ds);
    doc["uavs"][0]["goal"] = {{"x", 22.5}, {"y", 9}, {"heading_deg", 0}};
    expect_error(doc, "uavs[0].goal", "UAV \"A\" goal is inside zone \"R1\" (no path can be safe)");
  }
}

TEST(SafeEnds, OnTheBoundaryIsAllowedOnlyWithoutMargin) {
  for (const auto& [x, y] : {std::pair{10.0, 8.0}, {16.0, 13.0}, {13.0, 6.0}, {24.0, 8.0}, {22.0, 6.0}}) {
    EXPECT_NO_THROW(parse_scenario(one_uav(x, y, 0))) << x << ", " << y;
    expect_error(one_uav(x, y, 1e-300), "uavs[0].start", "is on the boundary of zone");
  }
  EXPECT_NO_THROW(parse_scenario(one_uav(std::nextafter(10.0, 0.0), 8, 0)));
}

TEST(SafeEnds, NonConvexPolygonNearItsReflexVertex) {
  // The notch above the reflex vertex (5, 5): from (5, 7) the edges are 2/sqrt(2) = 1.414 away,
  // nearer than the vertex (2).
  json doc = one_uav(5, 7, 1.5);
  doc["zones"] = json::array({{{"id", "U"}, {"polygon", {{0, 0}, {10, 0}, {10, 10}, {5, 5}, {0, 10}}}}});
  expect_error(doc, "uavs[0].start", "start is 1.41421 from zone \"U\", closer than its safety_margin 1.5");
  doc["defaults"]["safety_margin"] = 1.4;
  EXPECT_NO_THROW(parse_scenario(doc));
  doc["defaults"]["safety_margin"] = std::sqrt(2.0);  // rounded up from sqrt(2): just too close
  expect_error(doc, "uavs[0].start", "start is 1.41421 from zone \"U\"");
  doc["uavs"][0]["start"]["y"] = 4;  // below the reflex vertex: inside
  expect_error(doc, "uavs[0].start", "inside zone \"U\"");
  doc["uavs"][0]["start"]["y"] = 5;  // the reflex vertex itself
  doc["defaults"]["safety_margin"] = 0;
  EXPECT_NO_THROW(parse_scenario(doc));
}

TEST(SafeEnds, EachUavUsesItsOwnMargin) {
  json doc = sample();
  doc["uavs"][1]["start"] = {{"x", 8}, {"y", 8}, {"heading_deg", 0}};  // 2 left of Z1
  expect_error(doc, "uavs[1].start", "UAV \"UAV2\" start is 2 from zone \"Z1\", closer than its safety_margin 3.01");
  doc["uavs"][1]["safety_margin"] = 2;
  EXPECT_NO_THROW(parse_scenario(doc));
}

}  // namespace
}  // namespace phplan
