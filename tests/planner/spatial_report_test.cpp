// Spatial paths in reports and trajectories (/work/shared/spec/report.md, "Spatial paths"): a
// report written and read back names bit for bit the same exact curves; the 3D CSV's columns.
#include "report.h"
#include "spatial_chain.h"
#include "spatial_hermite.h"
#include "trajectory.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <sstream>

namespace phplan {
namespace {

using nlohmann::json;

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }
void expect_same_double(double a, double b) { EXPECT_EQ(bits(a), bits(b)) << a << " vs " << b; }

void expect_same_curve(const SpatialPHQuintic<double>& a, const SpatialPHQuintic<double>& b) {
  for (const auto& [p, q] : {std::pair{a.start().x, b.start().x}, {a.start().y, b.start().y}, {a.start().z, b.start().z}})
    expect_same_double(p, q);
  for (int k = 0; k < 3; ++k) {
    const auto &p = a.preimage()[k], &q = b.preimage()[k];
    for (const auto& [u, v] : {std::pair{p.a, q.a}, {p.x, q.x}, {p.y, q.y}, {p.z, q.z}}) expect_same_double(u, v);
  }
  // The exact curves coincide.
  const auto pa = a.convert<Rational>().control_points(), pb = b.convert<Rational>().control_points();
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(pa[i] == pb[i]);
}

void expect_same_climb(const ClimbCertificate& a, const ClimbCertificate& b) {
  expect_same_double(a.lower, b.lower);
  expect_same_double(a.lowest, b.lowest);
  expect_same_double(a.highest, b.highest);
  expect_same_double(a.upper, b.upper);
  expect_same_double(a.max_descent_deg, b.max_descent_deg);
  expect_same_double(a.max_climb_deg, b.max_climb_deg);
  EXPECT_EQ(a.certified, b.certified);
  EXPECT_EQ(a.witness_t, b.witness_t);
  EXPECT_EQ(a.witness_exact, b.witness_exact);
  EXPECT_EQ(a.cusp, b.cusp);
  EXPECT_EQ(a.segment, b.segment);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.exact_fallback, b.exact_fallback);
}

// A planar quintic (turning left) lifted at 7 degrees: a climbing helix-like curve.
SpatialPHQuintic<double> climbing() {
  return lifted_helix(PHQuintic<double>({0.5, -1}, {2, 0.5}, {1.5, 1}, {0.25, 1.75}), 30, 7 * std::numbers::pi / 180);
}
// A Hermite interpolant with a non-planar end tangent.
SpatialPHQuintic<double> hermite() {
  SpatialHermiteData d;
  d.p0 = {1, 2, 3};
  d.p5 = {20, 5, 1};
  d.d0 = {30, 0, 2};
  d.d5 = {10, 25, -3};
  return spatial_hermite(d, 0.3, -0.7);
}

ClimbCertificate climb_certificate(const SpatialPHQuintic<double>& c) { return certify_climb(c, 12, 15); }

UavReport spatial_uav(std::vector<SpatialPHQuintic<double>> path) {
  UavReport u;
  u.id = "UAV1";
  u.spatial_segments = std::move(path);
  std::vector<ClimbCertificate> climbs;
  for (const auto& c : u.spatial_segments) climbs.push_back(climb_certificate(c));
  u.climb = combine_climb(climbs);
  u.curvature = certify_spatial_chain_curvature(u.spatial_segments, 0.5).path;
  u.end_error = 1e-15;
  if (u.spatial_segments.size() > 1)
    for (const ClimbCertificate& c : climbs) u.segment_certificates.push_back({std::nullopt, std::nullopt, std::nullopt, c});
  return u;
}

PlanReport report_of(UavReport u) {
  PlanReport r;
  r.scenario = "spatial";
  r.status = "solved";
  r.uavs.push_back(std::move(u));
  return r;
}

TEST(SpatialReport, SingleCurveShapeAndExactRoundTrip) {
  const SpatialPHQuintic<double> c = hermite();
  const PlanReport r = report_of(spatial_uav({c}));
  const json j = to_json(r);
  const json& u = j["uavs"][0];
  EXPECT_EQ(u["start"], json::array({1, 2, 3}));
  ASSERT_TRUE(u["preimage"].contains("A0") && u["preimage"].contains("A2"));
  EXPECT_EQ(u["preimage"]["A1"].size(), 4u);
  EXPECT_FALSE(u.contains("segments"));
  // bezier and length: the derived values, the length the exact one rounded.
  const auto points = c.control_points();
  ASSERT_EQ(u["bezier"].size(), 6u);
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(u["bezier"][i], json::array({points[i].x, points[i].y, points[i].z})) << i;
  expect_same_double(u["length"].get<double>(), round_to_nearest(c.convert<Rational>().arc_length()));
  const json& climb = u["climb"];
  EXPECT_EQ(climb["limits"], json::array({-12.0, 15.0}));
  EXPECT_EQ(climb["certified"], r.uavs[0].climb->certified);
  EXPECT_LE(climb["lower"].get<double>(), climb["upper"].get<double>());

  for (const PlanReport& back : {parse_report(json::parse(j.dump())), parse_report(json::parse(to_ordered_json(r).dump(2)))}) {
    ASSERT_EQ(back.uavs[0].spatial_segments.size(), 1u);
    EXPECT_TRUE(back.uavs[0].segments.empty());
    expect_same_curve(c, back.uavs[0].spatial_segments[0]);
    ASSERT_TRUE(back.uavs[0].climb);
    expect_same_climb(*r.uavs[0].climb, *back.uavs[0].climb);
    expect_same_double(back.uavs[0].curvature->upper, r.uavs[0].curvature->upper);
  }
}

TEST(SpatialReport, HardNumbersComeBackBitIdentical) {
  for (double x : {0.1, 1 / 3., 5e-324, -0.0, 2.2250738585072014e-308, 9007199254740993.0, 1e23, -123456789.12345679}) {
    const SpatialPHQuintic<double> c({x, -x, 1 / 3.}, {x, 1, -x, 0.5}, {1, x, x, -x}, {x, 0, 1e-300, 2});
    UavReport u;
    u.id = "A";
    u.spatial_segments = {c};
    const PlanReport back = parse_report(json::parse(to_json(report_of(u)).dump()));
    expect_same_curve(c, back.uavs[0].spatial_segments.at(0));
  }
}

TEST(SpatialReport, ChainsRoundTripWithSegmentClimbs) {
  const SpatialPHQuintic<double> a = climbing(), b = hermite();
  const PlanReport r = report_of(spatial_uav({a, b}));
  const json j = to_json(r);
  const json& u = j["uavs"][0];
  EXPECT_FALSE(u.contains("preimage"));
  ASSERT_EQ(u["segments"].size(), 2u);
  EXPECT_EQ(u["start"], u["segments"][0]["start"]);
  EXPECT_TRUE(u["segments"][1].contains("climb"));
  const std::vector<SpatialPHQuintic<double>> chain{a, b};
  expect_same_double(u["length"].get<double>(), round_to_nearest(spatial_chain_length(chain)));  // rounded once

  const PlanReport back = parse_report(j);
  const UavReport& v = back.uavs[0];
  ASSERT_EQ(v.spatial_segments.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    expect_same_curve(chain[k], v.spatial_segments[k]);
    ASSERT_TRUE(v.segment_certificates.at(k).climb);
    expect_same_climb(*r.uavs[0].segment_certificates[k].climb, *v.segment_certificates[k].climb);
  }
  // Written again, the same text.
  EXPECT_EQ(to_ordered_json(back).dump(2), to_ordered_json(r).dump(2));
}

TEST(SpatialReport, ForeignReportsNeedOnlyStartAndPreimage) {
  const PlanReport r = parse_report(json::parse(R"({"uavs": [
      {"id": "A", "start": [0, 0, 5], "preimage": {"A0": [1, 0, 0, 0], "A1": [1, 0, 0, 0], "A2": [1, 0, 0, 0]}},
      {"id": "B", "segments": [
        {"start": [0, 0, 0], "preimage": {"A0": [1, 0, 0, 0], "A1": [1, 0, 0, 0], "A2": [1, 0, 0, 0]}},
        {"start": [1, 0, 0], "preimage": {"A0": [1, 0, 0, 0], "A1": [1, 0, 0, 0], "A2": [1, 0, 0, 0]}}],
       "climb": {"lower": 0, "upper": 0, "limits": [-15, 15], "certified": true}}]})"));
  ASSERT_EQ(r.uavs[0].spatial_segments.size(), 1u);
  // A = 1: r' = i, the unit segment along x at z = 5.
  EXPECT_TRUE(r.uavs[0].spatial_segments[0].convert<Rational>().end() == Vec3<Rational>(Rational(1), Rational(0), Rational(5)));
  ASSERT_EQ(r.uavs[1].spatial_segments.size(), 2u);
  EXPECT_EQ(r.uavs[1].climb->max_descent_deg, 15);
  EXPECT_EQ(r.uavs[1].climb->lowest, 0);  // absent: the enclosure's outer end
}

void expect_report_error(const std::string& uav, const std::string& path, const std::string& detail) {
  try {
    parse_report(json::parse(R"({"uavs": [)" + uav + "]}"));
    ADD_FAILURE() << "accepted; expected an error at " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.json_path(), path) << e.what();
    EXPECT_NE(std::string(e.what()).find(detail), std::string::npos) << e.what();
  }
}

TEST(SpatialReportErrors, ShapesNameThePath) {
  const std::string q = R"({"A0": [1, 0, 0, 0], "A1": [1, 0, 0, 0], "A2": [1, 0, 0, 0]})";
  expect_report_error(R"({"id": "A", "start": [0, 0, 0], "preimage": {"w0": [1, 0], "w1": [1, 0], "w2": [1, 0]}})",
                      "uavs[0].preimage.w0", "unknown key");
  expect_report_error(R"({"id": "A", "start": [0, 0, 0], "preimage": {"A0": [1, 0, 0], "A1": [1, 0, 0, 0], "A2": [1, 0, 0, 0]}})",
                      "uavs[0].preimage.A0", "expected [a, ax, ay, az]");
  expect_report_error(R"({"id": "A", "start": [0, 0, "z"], "preimage": )" + q + "}", "uavs[0].start", "expected [x, y, z]");
  expect_report_error(R"({"id": "A", "start": [0, 0, 0], "preimage": )" + q + R"(, "bezier": [[0, 0], [0, 0], [0, 0], [0, 0], [0, 0], [0, 0]]})",
                      "uavs[0].bezier[0]", "expected [x, y, z]");
  expect_report_error(R"({"id": "A", "segments": [{"start": [0, 0, 0], "preimage": )" + q +
                          R"(}, {"start": [1, 0], "preimage": {"w0": [1, 0], "w1": [1, 0], "w2": [1, 0]}}]})",
                      "uavs[0].segments[1].start", "all planar ([x, y]) or all spatial ([x, y, z])");
  expect_report_error(R"({"id": "A", "start": [0, 0], "segments": [{"start": [0, 0, 0], "preimage": )" + q + "}]}",
                      "uavs[0].start", "differs from segments[0].start");
  expect_report_error(R"({"id": "A", "start": [0, 0], "preimage": {"w0": [1, 0], "w1": [1, 0], "w2": [1, 0]},
                          "climb": {"lower": 0, "upper": 0, "limits": [-15, 15], "certified": true}})",
                      "uavs[0].climb", "a planar path has no flight-path angle");
  expect_report_error(R"({"id": "A", "start": [0, 0, 0], "preimage": )" + q +
                          R"(, "climb": {"lower": 0, "upper": 0, "limits": [15], "certified": true}})",
                      "uavs[0].climb.limits", "expected [-max_descent_deg, max_climb_deg]");
  expect_report_error(R"({"id": "A", "start": [0, 0, 0], "preimage": )" + q +
                          R"(, "climb": {"lower": 0, "upper": 0, "limits": [-15, 15], "certified": true, "steep": 1}})",
                      "uavs[0].climb.steep", "unknown key");
}

std::vector<std::vector<double>> csv_rows(const std::string& csv, std::string& header) {
  std::istringstream in(csv);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST(SpatialTrajectory, ColumnsOfAClimbingPath) {
  const PHQuintic<double> planar({0.5, -1}, {2, 0.5}, {1.5, 1}, {0.25, 1.75});
  const double gamma = 7 * std::numbers::pi / 180;
  const SpatialPHQuintic<double> c = lifted_helix(planar, 30, gamma);
  std::string header;
  const auto rows = csv_rows(trajectory_csv(std::span(&c, 1), 2.0, 0.25), header);
  EXPECT_EQ(header, "time,s,x,y,z,heading_deg,climb_deg,curvature");
  ASSERT_GE(rows.size(), 3u);
  const double length = round_to_nearest(c.convert<Rational>().arc_length());
  EXPECT_EQ(rows.back()[1], length);  // the arrival row, at s = L
  EXPECT_EQ(rows.back()[0], length / 2.0);
  const Vec3<double> end = c.end();
  EXPECT_NEAR(rows.back()[2], end.x, 1e-12);
  EXPECT_NEAR(rows.back()[4], end.z, 1e-12);
  EXPECT_EQ(rows.front()[4], 30);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& row = rows[k];
    ASSERT_EQ(row.size(), 8u);
    if (k + 1 < rows.size()) EXPECT_DOUBLE_EQ(row[1], 2.0 * 0.25 * static_cast<double>(k));
    // The lifted curve climbs at gamma throughout, z = 30 + tan(gamma) s_planar = 30 + sin(gamma) s.
    EXPECT_NEAR(row[6], 7.0, 1e-9);
    EXPECT_NEAR(row[4], 30 + std::sin(gamma) * row[1], 1e-9);
    // Its heading is the planar curve's at the same planar arc length s cos(gamma), and its
    // curvature the planar one times cos^2(gamma).
    const double t = ArcLengthInverse(planar)(std::min(row[1] * std::cos(gamma), ArcLengthInverse(planar).length()));
    const Complex<double> d = planar.hodograph_at(t);
    EXPECT_NEAR(row[5], std::atan2(d.im, d.re) * 180 / std::numbers::pi, 1e-7);
    EXPECT_NEAR(row[7], planar.curvature(t) * std::cos(gamma) * std::cos(gamma), 1e-7);
  }
}

}  // namespace
}  // namespace phplan
