// Planted-feasible scenarios: a PH quintic built first with `phplan hermite` (random poses from a
// fixed seed, chord 15-40, end speeds in [0.5, 2] x chord, kept only when the MPFR oracle finds
// max |kappa| <= 0.9 / rho), then 2-4 zones (discs, small convex polygons) placed hugging it at
// an oracle clearance in [d_s + 0.07, d_s + 0.48] (inside the required [d_s + 0.05, d_s + 0.5]
// with margin). A solution is known to exist, so optimal mode must solve, certify, verify, and
// not be longer than the planted path by more than 1%. Two-UAV variants add the mirror image in
// the x axis (the base lies around y = 200, so the two never interact; the mirror is the
// conjugate curve, of the same length).
#include "e2e_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace phplan::e2e {
namespace {

using oracle::OracleCurve;

constexpr double kRho = 3;
constexpr int kSingle = 16;   // one-UAV scenarios
constexpr int kMirrored = 12; // two-UAV scenarios (path + mirror image)

double round3(double v) { return std::round(v * 1000) / 1000; }

struct Pose { double x, y, h; };

struct Planted {
  Pose from{}, to{};
  double c0 = 0, c5 = 0;
  double length = 0;
  json preimage;
  std::vector<Zone> zones;
  std::string hermite_command;
};

std::string pose_arg(const Pose& p) { return num(p.x) + "," + num(p.y) + "," + num(p.h); }

// The chosen Hermite branch for the pose pair: its preimage (JSON) and the exact oracle curve.
struct Branch {
  json preimage;
  OracleCurve curve;
};
Branch hermite_branch(const Pose& a, const Pose& b, double c0, double c5, const fs::path& dir, std::string& cmd) {
  // "--opt=value" so a leading minus sign is not read as an option.
  const RunResult r = run_phplan({"hermite", "--from=" + pose_arg(a), "--to=" + pose_arg(b), "--c0=" + num(c0),
                                  "--c5=" + num(c5)},
                                 dir);
  cmd = r.command;
  if (r.code != 0) throw std::runtime_error("phplan hermite failed" + r.describe());
  const json j = json::parse(r.out);
  const json& pre = j.at("branches").at(j.at("chosen").get<std::size_t>()).at("preimage");
  auto c = [&](const char* k) { return Complex<double>{pre.at(k).at(0).get<double>(), pre.at(k).at(1).get<double>()}; };
  return {pre, OracleCurve(Complex<double>{a.x, a.y}, c("w0"), c("w1"), c("w2"))};
}

// A zone hugging the path near r(t) on one side, kept only if its clearance (oracle) is in range.
bool place_zone(Rng& rng, const OracleCurve& curve, double ds, Zone& out) {
  const double t = rng.uniform(0.1, 0.9);
  const double side = rng.integer(0, 1) ? 1 : -1;
  const std::complex<double> p = curve.point_d(t), n = side * curve.unit_normal_d(t);
  const double gap = ds + rng.uniform(0.1, 0.4);
  if (rng.integer(0, 1) == 0) {
    const double radius = round3(rng.uniform(0.5, 3));
    const std::complex<double> c = p + n * (gap + radius);
    out = DiscZone{{round3(c.real()), round3(c.imag())}, radius};
  } else {
    // A regular m-gon with an edge facing the path.
    const int m = rng.integer(3, 5);
    const double circum = rng.uniform(1, 3);
    const std::complex<double> c = p + n * (gap + circum * std::cos(M_PI / m));
    const double facing = std::arg(-n);
    PolygonZone poly;
    for (int k = 0; k < m; ++k) {
      const std::complex<double> v = c + std::polar(circum, facing + M_PI / m + 2 * M_PI * k / m);
      poly.vertices.push_back({round3(v.real()), round3(v.imag())});
    }
    out = poly;
  }
  const double d = oracle::clearance(curve, out).value.to_double();
  return d >= ds + 0.07 && d <= ds + 0.48;
}

Planted make_planted(int index, double ds, const fs::path& dir) {
  Rng rng(0x9a7e5eedULL * (index + 1));
  Planted p;
  for (int attempt = 0;; ++attempt) {
    if (attempt == 500) throw std::runtime_error("no curvature-feasible planted path in 500 attempts");
    p.from = {round3(rng.uniform(-10, 10)), round3(200 + rng.uniform(-10, 10)), round3(rng.uniform(-180, 180))};
    const double chord = rng.uniform(15, 40), phi = rng.uniform(-M_PI, M_PI);
    p.to = {round3(p.from.x + chord * std::cos(phi)), round3(p.from.y + chord * std::sin(phi)),
            round3(rng.uniform(-180, 180))};
    const double actual = std::hypot(p.to.x - p.from.x, p.to.y - p.from.y);
    p.c0 = round3(rng.uniform(0.5, 2) * actual);
    p.c5 = round3(rng.uniform(0.5, 2) * actual);
    const Branch b = hermite_branch(p.from, p.to, p.c0, p.c5, dir, p.hermite_command);
    const OracleCurve& curve = b.curve;
    if (curve.max_abs_curvature().value.to_double() > 0.9 / kRho) continue;
    p.length = curve.arc_length().to_double();
    p.preimage = b.preimage;
    const int wanted = rng.integer(2, 4);
    for (int tries = 0; tries < 400 && static_cast<int>(p.zones.size()) < wanted; ++tries) {
      Zone z;
      if (place_zone(rng, curve, ds, z)) p.zones.push_back(z);
    }
    if (static_cast<int>(p.zones.size()) == wanted) return p;
    p.zones.clear();
  }
}

std::string zone_json(const std::string& id, const Zone& z, double ysign) {
  auto pt = [&](Complex<double> v) { return "[" + num(v.re) + ", " + num(0.0 + ysign * v.im) + "]"; };
  if (const auto* d = std::get_if<DiscZone>(&z))
    return "{ \"id\": \"" + id + "\", \"circle\": { \"center\": " + pt(d->center) + ", \"radius\": " +
           num(d->radius) + " } }";
  std::string s = "{ \"id\": \"" + id + "\", \"polygon\": [";
  const auto& v = std::get<PolygonZone>(z).vertices;
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + pt(v[k]);
  return s + "] }";
}

std::string uav_json(const std::string& id, const Pose& a, const Pose& b, double ysign, double ds) {
  auto pose = [&](const Pose& q) {
    return "{ \"x\": " + num(q.x) + ", \"y\": " + num(0.0 + ysign * q.y) + ", \"heading_deg\": " +
           num(0.0 + ysign * q.h) + " }";
  };
  return "    { \"id\": \"" + id + "\", \"min_turn_radius\": " + num(kRho) + ", \"safety_margin\": " + num(ds) +
         ",\n      \"start\": " + pose(a) + ",\n      \"goal\": " + pose(b) + " }";
}

std::string scenario_json(int index, const Planted& p, bool mirrored, double ds) {
  std::ostringstream os;
  os << "{\n  \"name\": \"planted-" << index << "\",\n  \"uavs\": [\n"
     << uav_json("P" + std::to_string(index), p.from, p.to, 1, ds);
  if (mirrored) os << ",\n" << uav_json("M" + std::to_string(index), p.from, p.to, -1, ds);
  os << "\n  ],\n  \"zones\": [\n";
  for (std::size_t k = 0; k < p.zones.size(); ++k) {
    os << (k ? ",\n" : "") << "    " << zone_json("Z" + std::to_string(k), p.zones[k], 1);
    if (mirrored) os << ",\n    " << zone_json("Z" + std::to_string(k) + "m", p.zones[k], -1);
  }
  os << "\n  ]";
  if (mirrored) os << ",\n  \"separation\": 1";
  os << "\n}\n";
  return os.str();
}

class PlanPlanted : public ::testing::TestWithParam<int> {};

TEST_P(PlanPlanted, OptimalSolvesWithinOnePercentOfThePlantedLength) {
  const int index = GetParam();
  const bool mirrored = index >= kSingle;
  const double ds = index % 2 ? 1.0 : 3.01;  // both sides of the paper's d_s > rho
  const fs::path dir = fresh_work_dir();
  const Planted p = make_planted(index, ds, dir);
  const std::string text = scenario_json(index, p, mirrored, ds);
  write_file(dir / "scenario.json", text);
  const std::string planted = "planted path: " + p.hermite_command + " (chosen branch), length " + num(p.length) +
                              "; scenario " + (dir / "scenario.json").string();

  // The planted solution as a foreign report (id, start, preimage): phplan verify must accept it,
  // or the scenario is not planted-feasible after all.
  json foreign = {{"uavs", json::array()}};
  foreign["uavs"].push_back({{"id", "P" + std::to_string(index)}, {"start", {p.from.x, p.from.y}}, {"preimage", p.preimage}});
  if (mirrored) {
    const Pose a{p.from.x, 0.0 - p.from.y, 0.0 - p.from.h}, b{p.to.x, 0.0 - p.to.y, 0.0 - p.to.h};
    std::string cmd;
    const Branch m = hermite_branch(a, b, p.c0, p.c5, dir, cmd);
    ASSERT_NEAR(m.curve.arc_length().to_double(), p.length, 1e-12 * p.length) << "mirror length differs: " << cmd;
    foreign["uavs"].push_back({{"id", "M" + std::to_string(index)}, {"start", {a.x, a.y}}, {"preimage", m.preimage}});
  }
  write_file(dir / "planted-report.json", foreign.dump(2));
  const RunResult v = run_phplan({"verify", "scenario.json", "planted-report.json"}, dir);
  ASSERT_EQ(v.code, 0) << "phplan verify rejects the planted solution; " << planted << v.describe() << v.out;

  const RunResult r = run_phplan({"plan", "scenario.json", "--output", "out", "--no-figures"}, dir);
  ASSERT_EQ(r.code, 0) << planted << r.describe();
  EXPECT_EQ(read_file(dir / "out" / "scenario.json"), text);
  expect_solved_plan(dir / "out", parse_scenario(json::parse(text)), planted + "\n  " + r.command);
  const json rep = json::parse(read_file(dir / "out" / "report.json"));
  const double common = report_number(rep.at("common_length"));
  EXPECT_LE(common, p.length * 1.01) << "common_length " << num(common) << " more than 1% above the "
                                     << planted;
}

INSTANTIATE_TEST_SUITE_P(Seeds, PlanPlanted, ::testing::Range(0, kSingle + kMirrored),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return (i.param >= kSingle ? "two_uav_mirror_" : "one_uav_") + std::to_string(i.param);
                         });

}  // namespace
}  // namespace phplan::e2e
