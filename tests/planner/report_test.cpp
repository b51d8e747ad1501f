#include "report.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

namespace phplan {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr double kInf = std::numeric_limits<double>::infinity();

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }
void EXPECT_SAME_DOUBLE(double a, double b) { EXPECT_EQ(bits(a), bits(b)) << a << " vs " << b; }

void expect_same_curve(const PHQuintic<double>& a, const PHQuintic<double>& b) {
  EXPECT_SAME_DOUBLE(a.start().re, b.start().re);
  EXPECT_SAME_DOUBLE(a.start().im, b.start().im);
  for (int k = 0; k < 3; ++k) {
    EXPECT_SAME_DOUBLE(a.preimage()[k].re, b.preimage()[k].re);
    EXPECT_SAME_DOUBLE(a.preimage()[k].im, b.preimage()[k].im);
  }
  // The exact curves (dyadic data taken as rationals) coincide.
  const auto pa = a.convert<Rational>().control_points(), pb = b.convert<Rational>().control_points();
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(pa[i] == pb[i]);
}

// Values whose shortest decimal forms are hard: they must come back bit-identical.
const std::vector<double> kNasty = {0.1,
                                    1 / 3.,
                                    5e-324,
                                    1.7976931348623157e308,
                                    -0.0,
                                    2.2250738585072014e-308,
                                    2.225073858507201e-308,
                                    0.30000000000000004,
                                    std::nextafter(1.0, 2.0),
                                    std::nextafter(1.0, 0.0),
                                    -123456789.12345679,
                                    9007199254740993.0,
                                    1e23,
                                    4.9406564584124654e-324 * 3};

UavReport make_uav(const std::string& id, double a, double b, double c) {
  UavReport u;
  u.id = id;
  u.c0 = a;
  u.c5 = b;
  u.segments = {PHQuintic<double>({a, -b}, {b, c}, {c, 0.1}, {-a, 1 / 3.})};
  CurvatureCertificate k;
  k.certified = true;
  k.lower = 0.1;
  k.upper = std::nextafter(0.1, 1.0);
  k.limit = 1 / 3.;
  k.nodes = 12345;
  u.curvature = k;
  ClearanceCertificate cl;
  cl.lower = 3.0130000000000003;
  cl.upper = 3.0130000000000008;
  cl.required = 3.01;
  cl.nearest_zone = 0;
  cl.witness_t = 0.7;
  cl.witness_exact = "7000000000000000111/10000000000000000000";
  cl.nodes = 7;
  cl.exact_fallback = true;
  u.clearance = cl;
  u.nearest_zone_id = "Z1";
  u.end_error = 3.552713678800501e-15;
  return u;
}

PlanReport make_report() {
  PlanReport r;
  r.scenario = "two-uav-sample";
  r.status = "solved";
  r.common_length = 41.070000000000007;
  r.uavs.push_back(make_uav("UAV1", 0.1, 1 / 3., 5e-324));
  r.uavs.push_back(make_uav("UAV2", 1.7976931348623157e308, -0.0, 2.2250738585072014e-308));
  SeparationCertificate s;
  s.certified = true;
  s.lower = 1.9;
  s.upper = 1.9000000000000001;
  s.required = 1.0;
  s.witness_time = 6.25;  // at speed 2
  s.witness_s = 12.5;
  s.nodes = 99;
  s.exact_fallback = true;
  r.separation = s;
  r.separation_pair = {"UAV1", "UAV2"};
  r.stages.push_back({"initial", {make_uav("UAV1", 0.2, 0.3, 0.4)}});
  r.stages.push_back({"curvature", {}});
  return r;
}

void expect_same_report(const PlanReport& a, const PlanReport& b) {
  EXPECT_EQ(a.scenario, b.scenario);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.reason, b.reason);
  ASSERT_EQ(a.common_length.has_value(), b.common_length.has_value());
  if (a.common_length) EXPECT_SAME_DOUBLE(*a.common_length, *b.common_length);
  ASSERT_EQ(a.uavs.size(), b.uavs.size());
  auto same_uav = [](const UavReport& x, const UavReport& y) {
    EXPECT_EQ(x.id, y.id);
    ASSERT_EQ(x.c0.has_value(), y.c0.has_value());
    if (x.c0) EXPECT_SAME_DOUBLE(*x.c0, *y.c0);
    if (x.c5) EXPECT_SAME_DOUBLE(*x.c5, *y.c5);
    ASSERT_EQ(x.segments.size(), y.segments.size());
    for (std::size_t k = 0; k < x.segments.size(); ++k) expect_same_curve(x.segments[k], y.segments[k]);
    ASSERT_EQ(x.curvature.has_value(), y.curvature.has_value());
    if (x.curvature) {
      EXPECT_SAME_DOUBLE(x.curvature->lower, y.curvature->lower);
      EXPECT_SAME_DOUBLE(x.curvature->upper, y.curvature->upper);
      EXPECT_SAME_DOUBLE(x.curvature->limit, y.curvature->limit);
      EXPECT_EQ(x.curvature->certified, y.curvature->certified);
      EXPECT_EQ(x.curvature->witness_t, y.curvature->witness_t);
      EXPECT_EQ(x.curvature->cusp, y.curvature->cusp);
      EXPECT_EQ(x.curvature->nodes, y.curvature->nodes);
      EXPECT_EQ(x.curvature->exact_fallback, y.curvature->exact_fallback);
    }
    ASSERT_EQ(x.clearance.has_value(), y.clearance.has_value());
    if (x.clearance) {
      EXPECT_SAME_DOUBLE(x.clearance->lower, y.clearance->lower);
      EXPECT_SAME_DOUBLE(x.clearance->upper, y.clearance->upper);
      EXPECT_SAME_DOUBLE(x.clearance->required, y.clearance->required);
      EXPECT_EQ(x.clearance->certified, y.clearance->certified);
      EXPECT_EQ(x.clearance->witness_t, y.clearance->witness_t);
      EXPECT_EQ(x.clearance->witness_exact, y.clearance->witness_exact);
      EXPECT_EQ(x.clearance->nodes, y.clearance->nodes);
      EXPECT_EQ(x.clearance->exact_fallback, y.clearance->exact_fallback);
    }
    EXPECT_EQ(x.nearest_zone_id, y.nearest_zone_id);
    ASSERT_EQ(x.end_error.has_value(), y.end_error.has_value());
    if (x.end_error) EXPECT_SAME_DOUBLE(*x.end_error, *y.end_error);
  };
  for (std::size_t i = 0; i < a.uavs.size(); ++i) same_uav(a.uavs[i], b.uavs[i]);
  ASSERT_EQ(a.separation.has_value(), b.separation.has_value());
  if (a.separation) {
    EXPECT_SAME_DOUBLE(a.separation->lower, b.separation->lower);
    EXPECT_SAME_DOUBLE(a.separation->upper, b.separation->upper);
    EXPECT_SAME_DOUBLE(a.separation->required, b.separation->required);
    EXPECT_EQ(a.separation->certified, b.separation->certified);
    EXPECT_EQ(a.separation->witness_time, b.separation->witness_time);
    EXPECT_EQ(a.separation->witness_s, b.separation->witness_s);
    EXPECT_EQ(a.separation->nodes, b.separation->nodes);
    EXPECT_EQ(a.separation->exact_fallback, b.separation->exact_fallback);
  }
  EXPECT_EQ(a.separation_pair, b.separation_pair);
  ASSERT_EQ(a.stages.size(), b.stages.size());
  for (std::size_t s = 0; s < a.stages.size(); ++s) {
    EXPECT_EQ(a.stages[s].name, b.stages[s].name);
    ASSERT_EQ(a.stages[s].uavs.size(), b.stages[s].uavs.size());
    for (std::size_t i = 0; i < a.stages[s].uavs.size(); ++i) same_uav(a.stages[s].uavs[i], b.stages[s].uavs[i]);
  }
}

void expect_report_error(const json& doc, const std::string& path, const std::string& detail) {
  try {
    parse_report(doc);
    ADD_FAILURE() << "accepted; expected an error at " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.json_path(), path) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(detail), std::string::npos) << e.what();
  }
}

json minimal() {
  return json::parse(R"({"uavs": [{"id": "A", "start": [1, 2],
                          "preimage": {"w0": [1, 0], "w1": [1, 0], "w2": [1, 0]}}]})");
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (name + "." + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(ReportNumbers, NlohmannDumpRoundTripsBinary64) {
  for (double x : kNasty) {
    const double back = json::parse(json(x).dump()).get<double>();
    EXPECT_SAME_DOUBLE(x, back);
  }
  std::mt19937_64 rng(20240521);
  int checked = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = std::bit_cast<double>(rng());
    if (!std::isfinite(x)) continue;
    const double back = json::parse(json(x).dump()).get<double>();
    ASSERT_EQ(bits(x), bits(back)) << json(x).dump();
    ++checked;
  }
  EXPECT_GT(checked, 190000);
}

TEST(Report, SpecShape) {
  const PlanReport r = make_report();
  const json j = to_json(r);
  for (const char* k : {"scenario", "status", "common_length", "uavs", "separation", "stages"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_FALSE(j.contains("reason"));
  const json& u = j["uavs"][0];
  for (const char* k : {"id", "c0", "c5", "start", "preimage", "bezier", "length", "end_error", "curvature", "clearance"})
    EXPECT_TRUE(u.contains(k)) << k;
  EXPECT_EQ(u["id"], "UAV1");
  EXPECT_EQ(u["start"], json::array({0.1, -1 / 3.}));
  EXPECT_EQ(u["preimage"]["w1"], json::array({5e-324, 0.1}));
  const auto cps = r.uavs[0].segments.front().control_points();
  ASSERT_EQ(u["bezier"].size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(u["bezier"][i], json::array({cps[i].re, cps[i].im}));
  // The exact rational length, rounded to nearest: within half an ulp of it.
  const Rational exact = r.uavs[0].segments.front().convert<Rational>().arc_length();
  const double written = u["length"].get<double>();
  EXPECT_LE(abs(Rational(Rational(written) - exact)), abs(Rational(Rational(std::nextafter(written, 0.0)) - exact)));
  EXPECT_LE(abs(Rational(Rational(written) - exact)), abs(Rational(Rational(std::nextafter(written, 1e300)) - exact)));
  for (const char* k : {"lower", "upper", "limit", "certified", "nodes"}) EXPECT_TRUE(u["curvature"].contains(k)) << k;
  EXPECT_FALSE(u["curvature"].contains("witness_t"));  // only when present
  for (const char* k : {"lower", "upper", "required", "nearest_zone", "certified", "witness_t", "nodes"})
    EXPECT_TRUE(u["clearance"].contains(k)) << k;
  EXPECT_EQ(u["clearance"]["nearest_zone"], "Z1");
  EXPECT_EQ(j["separation"]["pair"], json::array({"UAV1", "UAV2"}));
  EXPECT_EQ(j["separation"]["witness_s"], 12.5);
  EXPECT_EQ(j["separation"]["witness_time"], 6.25);
  EXPECT_EQ(j["separation"]["exact_fallback"], true);
  EXPECT_EQ(j["stages"][0]["name"], "initial");
  EXPECT_EQ(j["stages"][0]["uavs"][0]["id"], "UAV1");

  const nlohmann::ordered_json o = to_ordered_json(r);
  EXPECT_EQ(o.begin().key(), "scenario");
  EXPECT_EQ(o["uavs"][0].begin().key(), "id");
  EXPECT_EQ(json::parse(o.dump()), j);  // same content, only the key order differs
}

TEST(Report, RoundTripIsBitIdentical) {
  const PlanReport r = make_report();
  expect_same_report(r, parse_report(json::parse(to_json(r).dump())));
  expect_same_report(r, parse_report(json::parse(to_ordered_json(r).dump(2))));
  for (double x : kNasty) {
    PlanReport q = make_report();
    q.uavs[0].segments = {PHQuintic<double>({x, x}, {x, -x}, {1, x}, {x, 2})};
    q.uavs[0].end_error = x;
    q.uavs[0].curvature->upper = x;
    q.common_length = x;
    expect_same_report(q, parse_report(json::parse(to_json(q).dump())));
  }
}

TEST(Report, FileRoundTrip) {
  const fs::path dir = fresh_dir("phplan_report_rt");
  const std::string path = (dir / "plan.json").string();
  PlanReport r = make_report();
  r.status = "infeasible";
  r.reason = "UAV2: curvature bound 1/3 cannot be met";
  write_report(path, r);
  expect_same_report(r, load_report(path));
  EXPECT_EQ(entries(dir), 1u);  // no temporary left behind
  fs::remove_all(dir);
}

TEST(Report, NonFiniteValuesAreEncodedAsStrings) {
  PlanReport r = make_report();
  r.uavs[0].clearance->lower = kInf;  // no zones: clearance is +infinity
  r.uavs[0].clearance->upper = kInf;
  r.uavs[0].clearance->nearest_zone = -1;
  r.uavs[0].nearest_zone_id.reset();
  r.uavs[0].curvature->upper = kInf;  // e.g. a cusp
  r.uavs[1].end_error = std::numeric_limits<double>::quiet_NaN();
  r.separation->lower = -kInf;
  const json j = to_json(r);
  const json& cl = j["uavs"][0]["clearance"];
  EXPECT_EQ(cl["lower"], "Infinity");
  EXPECT_EQ(cl["upper"], "Infinity");
  EXPECT_FALSE(cl.contains("nearest_zone"));
  EXPECT_EQ(j["uavs"][0]["curvature"]["upper"], "Infinity");
  EXPECT_EQ(j["uavs"][1]["end_error"], "NaN");
  EXPECT_EQ(j["separation"]["lower"], "-Infinity");
  EXPECT_EQ(j.dump().find("null"), std::string::npos);  // never a silent null
  const PlanReport back = parse_report(json::parse(j.dump()));
  EXPECT_EQ(back.uavs[0].clearance->lower, kInf);
  EXPECT_EQ(back.uavs[0].clearance->upper, kInf);
  EXPECT_FALSE(back.uavs[0].nearest_zone_id.has_value());
  EXPECT_EQ(back.uavs[0].curvature->upper, kInf);
  EXPECT_TRUE(std::isnan(*back.uavs[1].end_error));
  EXPECT_EQ(back.separation->lower, -kInf);
}

TEST(Report, ForeignMinimalReportParses) {
  const PlanReport r = parse_report(minimal());
  ASSERT_EQ(r.uavs.size(), 1u);
  const UavReport& u = r.uavs[0];
  EXPECT_EQ(u.id, "A");
  EXPECT_EQ(u.segments.front().start(), Complex<double>(1, 2));
  EXPECT_EQ(u.segments.front().preimage()[1], Complex<double>(1, 0));
  // r' = 1: the unit segment from (1, 2) to (2, 2), exactly.
  EXPECT_TRUE(u.segments.front().convert<Rational>().end() == Complex<Rational>(Rational(2), Rational(2)));
  EXPECT_FALSE(u.c0 || u.c5 || u.curvature || u.clearance || u.end_error || u.nearest_zone_id);
  EXPECT_TRUE(r.scenario.empty());
  EXPECT_TRUE(r.stages.empty());
  EXPECT_FALSE(r.separation.has_value());
}

TEST(Report, SpecExampleParses) {
  // The example in report.md, its elided stage entry included.
  const json doc = json::parse(R"({
  "scenario": "two-uav-sample",
  "status": "solved",
  "common_length": 41.07,
  "uavs": [
    { "id": "UAV1",
      "c0": 31.2, "c5": 28.9,
      "start": [0.0, 0.0],
      "preimage": { "w0": [3.9, 3.9], "w1": [4.1, 0.2], "w2": [5.3, 0.0] },
      "bezier": [[0,0], [0,6.2], [3.1,11.0], [12.5,19.8], [24.2,24.0], [30,24]],
      "length": 41.07,
      "end_error": 3.5e-15,
      "curvature": { "lower": 0.3297, "upper": 0.3297, "limit": 0.33333, "certified": true },
      "clearance": { "lower": 3.013, "upper": 3.013, "required": 3.01,
                     "nearest_zone": "Z1", "certified": true } }
  ],
  "separation": { "lower": 1.9, "upper": 1.9, "required": 1.0, "pair": ["UAV1","UAV2"], "certified": true },
  "stages": [ { "name": "initial", "uavs": [ "...per-UAV objects as above..." ] } ]
})");
  const PlanReport r = parse_report(doc);
  EXPECT_EQ(r.scenario, "two-uav-sample");
  EXPECT_EQ(*r.common_length, 41.07);
  EXPECT_EQ(r.uavs[0].segments.front().preimage()[0], Complex<double>(3.9, 3.9));
  EXPECT_EQ(*r.uavs[0].c5, 28.9);
  EXPECT_EQ(r.uavs[0].curvature->limit, 0.33333);
  EXPECT_EQ(*r.uavs[0].nearest_zone_id, "Z1");
  EXPECT_EQ(r.separation_pair->second, "UAV2");
  ASSERT_EQ(r.stages.size(), 1u);
  EXPECT_EQ(r.stages[0].name, "initial");
  EXPECT_TRUE(r.stages[0].uavs.empty());
}

// A three-segment path: written as `segments` (report.md, "Multi-segment paths"), read back
// bit for bit with its per-segment certificates.
TEST(Report, MultiSegmentPathRoundTrips) {
  PlanReport r;
  r.scenario = "chain";
  r.status = "solved";
  UavReport u = make_uav("UAV1", 0.1, 1 / 3., 5e-324);
  u.segments = {PHQuintic<double>({1, 2}, {1, 0.5}, {1.5, 0}, {1, -0.25}),
                PHQuintic<double>({3, 4}, {2, -0.5}, {0.1, 1e-300}, {1, 1}),
                PHQuintic<double>({-5, 0.3}, {0.7, 0}, {1, 2}, {3, 1 / 3.})};
  u.curvature->segment = 1;
  u.clearance->segment = 2;
  for (int k = 0; k < 3; ++k) u.segment_certificates.push_back({u.curvature, u.clearance, "Z" + std::to_string(k)});
  r.uavs.push_back(u);
  const json j = to_json(r);
  const json& uj = j["uavs"][0];
  EXPECT_FALSE(uj.contains("preimage"));
  EXPECT_FALSE(uj.contains("bezier"));
  ASSERT_EQ(uj["segments"].size(), 3u);
  EXPECT_EQ(uj["start"], json::array({1, 2}));
  EXPECT_EQ(uj["curvature"]["segment"], 1);
  Rational sum(0);
  for (int k = 0; k < 3; ++k) {
    const json& seg = uj["segments"][k];
    for (const char* key : {"start", "preimage", "bezier", "length", "curvature", "clearance"}) EXPECT_TRUE(seg.contains(key)) << key;
    EXPECT_EQ(seg["clearance"]["nearest_zone"], "Z" + std::to_string(k));
    const Rational length = u.segments[k].convert<Rational>().arc_length();
    EXPECT_SAME_DOUBLE(seg["length"].get<double>(), round_to_nearest(length));
    sum += length;
  }
  EXPECT_SAME_DOUBLE(uj["length"].get<double>(), round_to_nearest(sum));  // the exact sum, rounded once

  const PlanReport back = parse_report(j);
  expect_same_report(r, back);
  const UavReport& b = back.uavs[0];
  ASSERT_EQ(b.segment_certificates.size(), 3u);
  EXPECT_EQ(b.curvature->segment, 1);
  EXPECT_EQ(b.clearance->segment, 2);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(b.segment_certificates[k].nearest_zone_id, "Z" + std::to_string(k));
    EXPECT_SAME_DOUBLE(b.segment_certificates[k].curvature->upper, u.curvature->upper);
  }
  // A one-segment path is written in the single-quintic form.
  r.uavs[0].segments.resize(1);
  EXPECT_TRUE(to_json(r)["uavs"][0].contains("preimage"));
  EXPECT_FALSE(to_json(r)["uavs"][0].contains("segments"));
}

TEST(Report, ForeignChainNeedsOnlyStartAndPreimagePerSegment) {
  const PlanReport r = parse_report(json::parse(R"({"uavs": [{"id": "A", "segments": [
      {"start": [0, 0], "preimage": {"w0": [1, 0], "w1": [1, 0], "w2": [1, 0]}},
      {"start": [1, 0], "preimage": {"w0": [1, 0], "w1": [1, 0], "w2": [1, 0]}}]}]})"));
  ASSERT_EQ(r.uavs[0].segments.size(), 2u);
  EXPECT_EQ(r.uavs[0].segments[1].start(), Complex<double>(1, 0));
  EXPECT_TRUE(r.uavs[0].segments[0].convert<Rational>().end() == Complex<Rational>(Rational(1), Rational(0)));
}

TEST(ReportErrors, MultiSegmentShapeErrorsNameThePath) {
  const auto chain = [](const std::string& extra, const std::string& second) {
    return json::parse(R"({"uavs": [{"id": "A", )" + extra + R"("segments": [
        {"start": [0, 0], "preimage": {"w0": [1, 0], "w1": [1, 0], "w2": [1, 0]}}, )" + second + "]}]}");
  };
  const std::string good = R"({"start": [1, 0], "preimage": {"w0": [1, 0], "w1": [1, 0], "w2": [1, 0]}})";
  expect_report_error(chain(R"("preimage": {"w0": [1, 0], "w1": [1, 0], "w2": [1, 0]}, )", good), "uavs[0].segments",
                      "not both");
  expect_report_error(chain(R"("start": [0, 1], )", good), "uavs[0].start", "segments[0].start");
  expect_report_error(chain("", R"({"start": [1, 0], "preimage": {"w0": [1, 0], "w1": [1, "x"], "w2": [1, 0]}})"),
                      "uavs[0].segments[1].preimage.w1", "[re, im]");
  expect_report_error(chain("", R"({"preimage": {"w0": [1, 0], "w1": [1, 0], "w2": [1, 0]}})"), "uavs[0].segments[1].start",
                      "missing");
  expect_report_error(chain("", R"({"start": [1, 0], "preimage": {"w0": [1, 0], "w1": [1, 0], "w2": [1, 0]}, "w3": 1})"),
                      "uavs[0].segments[1].w3", "unknown key");
  expect_report_error(json::parse(R"({"uavs": [{"id": "A", "segments": []}]})"), "uavs[0].segments", "at least one");
}

TEST(Report, StagesAreFlexible) {
  json doc = minimal();
  doc["stages"] = json::parse(R"([{"name": "safety", "figure": 7, "uavs": ["elided",
      {"id": "A", "start": [0, 0], "preimage": {"w0": [1, 0], "w1": [1, 0], "w2": [1, 0]}, "note": "x"}]},
      {"note": "no name"}])");
  const PlanReport r = parse_report(doc);
  ASSERT_EQ(r.stages.size(), 2u);
  ASSERT_EQ(r.stages[0].uavs.size(), 1u);
  EXPECT_EQ(r.stages[0].uavs[0].id, "A");
  // Entries that are UAV objects must still be well-typed.
  doc["stages"][0]["uavs"][1]["preimage"]["w2"] = "bad";
  expect_report_error(doc, "stages[0].uavs[1].preimage.w2", "expected [re, im]");
  doc["stages"] = json::array({"not an object"});
  expect_report_error(doc, "stages[0]", "expected an object");
}

TEST(ReportErrors, WrongTypesNameThePath) {
  json doc = minimal();
  doc["uavs"][0]["preimage"]["w1"] = "x";
  expect_report_error(doc, "uavs[0].preimage.w1", "expected [re, im]");
  doc = minimal();
  doc["uavs"][0]["preimage"]["w1"] = {1, 2, 3};
  expect_report_error(doc, "uavs[0].preimage.w1", "expected [re, im]");
  doc = minimal();
  doc["uavs"][0]["preimage"]["w0"] = {1, "Infinity"};
  expect_report_error(doc, "uavs[0].preimage.w0", "expected [re, im]");
  doc = minimal();
  doc["uavs"][0]["start"] = {{"x", 1}, {"y", 2}};
  expect_report_error(doc, "uavs[0].start", "expected [x, y]");
  doc = minimal();
  doc["uavs"][0]["id"] = 3;
  expect_report_error(doc, "uavs[0].id", "expected a string");
  doc = minimal();
  doc["uavs"][0].erase("preimage");
  expect_report_error(doc, "uavs[0].preimage", "missing required key");
  doc = minimal();
  doc["uavs"][0]["preimage"].erase("w2");
  expect_report_error(doc, "uavs[0].preimage.w2", "missing required key");
  doc = minimal();
  doc["uavs"][0]["c0"] = "fast";
  expect_report_error(doc, "uavs[0].c0", "expected a finite number");
  doc = minimal();
  doc["uavs"][0]["curvature"] = {{"lower", 0}, {"upper", 1}, {"limit", 1}, {"certified", "yes"}};
  expect_report_error(doc, "uavs[0].curvature.certified", "expected true or false");
  doc = minimal();
  doc["uavs"][0]["curvature"] = {{"lower", 0}, {"upper", 1}, {"limit", 1}, {"certified", true}, {"nodes", 1.5}};
  expect_report_error(doc, "uavs[0].curvature.nodes", "expected an integer");
  doc = minimal();
  doc["uavs"][0]["clearance"] = {{"lower", "big"}, {"upper", 1}, {"required", 1}, {"certified", true}};
  expect_report_error(doc, "uavs[0].clearance.lower", "expected a number");
  doc = minimal();
  doc["uavs"][0]["clearance"] = {{"lower", 1}, {"upper", 1}, {"certified", true}};
  expect_report_error(doc, "uavs[0].clearance.required", "missing required key");
  doc = minimal();
  doc["uavs"][0]["bezier"] = json::array({{0, 0}});
  expect_report_error(doc, "uavs[0].bezier", "expected 6 control points");
  doc = minimal();
  doc["separation"] = {{"lower", 1}, {"upper", 1}, {"required", 1}, {"certified", true}, {"pair", {"A"}}};
  expect_report_error(doc, "separation.pair", "expected [id, id]");
  doc = minimal();
  doc["status"] = "done";
  expect_report_error(doc, "status", "\"solved\" or \"infeasible\"");
  doc = minimal();
  doc.erase("uavs");
  expect_report_error(doc, "uavs", "missing required key");
  expect_report_error(json::array(), "(root)", "expected an object");
}

TEST(ReportErrors, UnknownKeys) {
  json doc = minimal();
  doc["extra"] = 1;
  expect_report_error(doc, "extra", "unknown key");
  doc = minimal();
  doc["uavs"][0]["colour"] = "red";
  expect_report_error(doc, "uavs[0].colour", "unknown key");
  doc = minimal();
  doc["uavs"][0]["preimage"]["w3"] = {0, 0};
  expect_report_error(doc, "uavs[0].preimage.w3", "unknown key");
  doc = minimal();
  doc["uavs"][0]["curvature"] = {{"lower", 0}, {"upper", 1}, {"limit", 1}, {"certified", true}, {"max", 1}};
  expect_report_error(doc, "uavs[0].curvature.max", "unknown key");
  doc = minimal();
  doc["separation"] = {{"lower", 1}, {"upper", 1}, {"required", 1}, {"certified", true}, {"min", 1}};
  expect_report_error(doc, "separation.min", "unknown key");
}

TEST(ReportFiles, LoadErrorsNameTheFile) {
  try {
    load_report("/nonexistent-dir/plan.json");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/plan.json"), std::string::npos);
  }
  const fs::path dir = fresh_dir("phplan_report_load");
  const std::string path = (dir / "plan.json").string();
  {
    std::ofstream out(path);
    out << minimal().dump().substr(0, 20);
  }
  try {
    load_report(path);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": invalid JSON", 0), 0u) << e.what();
  }
  fs::remove_all(dir);
}

TEST(AtomicWrite, WritesAndReplaces) {
  const fs::path dir = fresh_dir("phplan_atomic_ok");
  const std::string path = (dir / "out.json").string();
  write_json_file_atomically(path, json{{"a", 1}});
  write_json_file_atomically(path, json{{"a", 2}});
  std::ifstream in(path);
  EXPECT_EQ(json::parse(in)["a"], 2);
  EXPECT_EQ(entries(dir), 1u);
  fs::remove_all(dir);
}

TEST(AtomicWrite, NoFileOnFailure) {
  // Directory does not exist.
  const fs::path dir = fresh_dir("phplan_atomic_fail");
  EXPECT_THROW(write_json_file_atomically((dir / "missing" / "out.json").string(), json{{"a", 1}}), OutputError);
  EXPECT_EQ(entries(dir), 0u);
  // Parent is a regular file.
  { std::ofstream(dir / "file") << "x"; }
  EXPECT_THROW(write_json_file_atomically((dir / "file" / "out.json").string(), json{{"a", 1}}), OutputError);
  // Target is a non-empty directory: the rename fails, the temporary is removed.
  fs::create_directories(dir / "target" / "inner");
  EXPECT_THROW(write_json_file_atomically((dir / "target").string(), json{{"a", 1}}), OutputError);
  EXPECT_EQ(entries(dir), 2u);  // "file" and "target" only
  EXPECT_TRUE(fs::is_directory(dir / "target" / "inner"));
  // Serialisation failure (invalid UTF-8): an existing file is left untouched.
  const std::string path = (dir / "keep.json").string();
  write_json_file_atomically(path, json{{"a", 1}});
  EXPECT_THROW(write_json_file_atomically(path, json{{"a", std::string("\xff\xfe")}}), OutputError);
  std::ifstream in(path);
  EXPECT_EQ(json::parse(in)["a"], 1);
  EXPECT_EQ(entries(dir), 3u);
  fs::remove_all(dir);
}


}  // namespace
}  // namespace phplan
