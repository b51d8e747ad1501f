#include "e2e_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace phplan::e2e {

using oracle::Mp;
using oracle::MpC;
using oracle::OracleCurve;

// ---- running the binary -------------------------------------------------------------------
std::string RunResult::describe() const {
  std::ostringstream os;
  os << "\n  command: " << command << "\n  exit code: " << code << "\n  stderr:\n" << err;
  if (err.empty() || err.back() != '\n') os << "\n";
  return os.str();
}

RunResult run_phplan(const std::vector<std::string>& args, const fs::path& cwd) {
  RunResult r;
  r.command = "cd " + cwd.string() + " && " PHPLAN_BIN;
  for (const auto& a : args) r.command += " '" + a + "'";
  int out_pipe[2], err_pipe[2];
  if (pipe(out_pipe) != 0 || pipe(err_pipe) != 0) {
    r.err = "pipe() failed";
    return r;
  }
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(out_pipe[1], 1);
    dup2(err_pipe[1], 2);
    close(out_pipe[0]); close(out_pipe[1]); close(err_pipe[0]); close(err_pipe[1]);
    if (chdir(cwd.c_str()) != 0) _exit(126);
    std::vector<char*> argv;
    std::string bin = PHPLAN_BIN;
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  close(out_pipe[1]);
  close(err_pipe[1]);
  // Drain both pipes together so a chatty child cannot block on a full pipe.
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&r.out, &r.err};
  int open_fds = 2;
  char buf[65536];
  while (open_fds > 0) {
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = read(fds[i].fd, buf, sizeof buf);
      if (n > 0) {
        sinks[i]->append(buf, static_cast<std::size_t>(n));
      } else {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
      }
    }
  }
  int status = 0;
  waitpid(pid, &status, 0);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

fs::path fresh_work_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-') c = '_';
  const fs::path dir = fs::path(E2E_WORK_DIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path data_dir() { return fs::path(E2E_DATA_DIR); }

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

std::vector<std::string> list_dir(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string num(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

double report_number(const json& j) {
  if (j.is_number()) return j.get<double>();
  const std::string s = j.get<std::string>();
  if (s == "Infinity") return std::numeric_limits<double>::infinity();
  if (s == "-Infinity") return -std::numeric_limits<double>::infinity();
  if (s == "NaN") return std::numeric_limits<double>::quiet_NaN();
  throw std::runtime_error("not a report number: " + j.dump());
}

// ---- scenario -----------------------------------------------------------------------------
ScenarioSpec parse_scenario(const json& j) {
  ScenarioSpec sc;
  sc.name = j.at("name").get<std::string>();
  double rho = 0, ds = 0;
  if (j.contains("defaults")) {
    rho = j["defaults"].value("min_turn_radius", 0.0);
    ds = j["defaults"].value("safety_margin", 0.0);
  }
  for (const auto& u : j.at("uavs")) {
    UavSpec s;
    s.id = u.at("id").get<std::string>();
    s.sx = u.at("start").at("x").get<double>();
    s.sy = u.at("start").at("y").get<double>();
    s.sh = u.at("start").at("heading_deg").get<double>();
    s.gx = u.at("goal").at("x").get<double>();
    s.gy = u.at("goal").at("y").get<double>();
    s.gh = u.at("goal").at("heading_deg").get<double>();
    s.rho = u.value("min_turn_radius", rho);
    s.ds = u.value("safety_margin", ds);
    sc.uavs.push_back(s);
  }
  if (j.contains("zones")) {
    for (const auto& z : j["zones"]) {
      sc.zone_ids.push_back(z.at("id").get<std::string>());
      if (z.contains("polygon")) {
        PolygonZone p;
        for (const auto& v : z["polygon"]) p.vertices.push_back({v.at(0).get<double>(), v.at(1).get<double>()});
        sc.zones.emplace_back(p);
      } else {
        const auto& c = z.at("circle");
        sc.zones.emplace_back(DiscZone{{c.at("center").at(0).get<double>(), c.at("center").at(1).get<double>()},
                                       c.at("radius").get<double>()});
      }
    }
  }
  sc.separation = j.value("separation", 0.0);
  return sc;
}

// ---- path model ---------------------------------------------------------------------------
namespace {

Complex<double> pair(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>()}; }

OracleCurve curve_from(const json& start, const json& pre) {
  return OracleCurve(pair(start), pair(pre.at("w0")), pair(pre.at("w1")), pair(pre.at("w2")));
}

}  // namespace

PathModel path_from_report(const json& uav) {
  PathModel p;
  if (uav.contains("segments")) {
    for (const auto& s : uav["segments"]) p.segments.push_back(curve_from(s.at("start"), s.at("preimage")));
  } else {
    p.segments.push_back(curve_from(uav.at("start"), uav.at("preimage")));
  }
  for (const auto& c : p.segments) {
    p.cumulative.push_back(p.length);
    p.length += c.arc_length();
  }
  return p;
}

std::pair<std::size_t, Mp> PathModel::locate(const Mp& s) const {
  std::size_t k = 0;
  while (k + 1 < segments.size() && s >= cumulative[k + 1]) ++k;
  const Mp local = s - cumulative[k];
  const Mp t = segments[k].parameter_at_arc_length(
      local, segments[k].parameter_at_arc_length_d(local.to_double()));
  return {k, t};
}

std::complex<double> PathModel::point_d(double s) const {
  std::size_t k = 0;
  while (k + 1 < segments.size() && s >= cumulative[k + 1].to_double()) ++k;
  const auto& c = segments[k];
  return c.point_d(c.parameter_at_arc_length_d(s - cumulative[k].to_double()));
}

double PathModel::scale() const {
  double m = 1;
  for (const auto& c : segments)
    for (const auto& q : c.control_points())
      m = std::max({m, std::abs(q.re.to_double()), std::abs(q.im.to_double())});
  return m;
}

double angle_diff_deg(double a, double b) {
  double d = std::fmod(a - b, 360.0);
  if (d > 180) d -= 360;
  if (d <= -180) d += 360;
  return d;
}

double heading_deg(const OracleCurve& c, const Mp& t) {
  const MpC d = c.derivative(t);
  return (oracle::atan2(d.im, d.re) * Mp(180) / oracle::pi()).to_double();
}

// ---- checks -------------------------------------------------------------------------------
namespace {

json load_json(const fs::path& p) { return json::parse(read_file(p)); }

// Signed minimum clearance of a path from the zones (oracle; >= 0 unless a zone is entered).
double oracle_clearance(const PathModel& p, const ScenarioSpec& sc) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& c : p.segments) {
    if (sc.zones.empty()) break;
    best = std::min(best, oracle::min_clearance(c, sc.zones).value.to_double());
  }
  return best;
}

double oracle_max_curvature(const PathModel& p) {
  double best = 0;
  for (const auto& c : p.segments) best = std::max(best, c.max_abs_curvature().value.to_double());
  return best;
}

// Sampled minimum distance at equal arc length (a falsification check: sampling can only
// overestimate the true minimum; the certificate is what proves it).
double sampled_separation(const PathModel& a, const PathModel& b) {
  const double l = std::min(a.length.to_double(), b.length.to_double());
  double best = std::numeric_limits<double>::infinity();
  const int n = 4000;
  for (int i = 0; i <= n; ++i) {
    const double s = l * i / n;
    best = std::min(best, std::abs(a.point_d(s) - b.point_d(s)));
  }
  return best;
}

}  // namespace

void expect_solved_plan(const fs::path& dir, const ScenarioSpec& sc, const std::string& context) {
  SCOPED_TRACE(context);
  ASSERT_TRUE(fs::exists(dir / "report.json")) << "no report.json in " << dir;
  const json rep = load_json(dir / "report.json");
  ASSERT_EQ(rep.value("status", ""), "solved") << rep.value("reason", "(no reason)");
  EXPECT_EQ(rep.value("scenario", ""), sc.name);
  ASSERT_TRUE(rep.contains("common_length"));
  const double common = report_number(rep["common_length"]);
  ASSERT_TRUE(std::isfinite(common) && common > 0) << common;
  ASSERT_EQ(rep.at("uavs").size(), sc.uavs.size());

  std::vector<PathModel> paths;
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) {
    const UavSpec& u = sc.uavs[i];
    const json& ru = rep["uavs"][i];
    SCOPED_TRACE("UAV " + u.id);
    ASSERT_EQ(ru.value("id", ""), u.id);
    EXPECT_TRUE(ru.at("curvature").at("certified").get<bool>()) << ru["curvature"].dump();
    EXPECT_TRUE(ru.at("clearance").at("certified").get<bool>()) << ru["clearance"].dump();
    EXPECT_NEAR(report_number(ru["curvature"]["limit"]), 1 / u.rho, 1e-15 / u.rho);
    EXPECT_EQ(report_number(ru["clearance"]["required"]), u.ds);

    paths.push_back(path_from_report(ru));
    const PathModel& p = paths.back();
    // The start exactly, the goal and both headings to rounding (report.md, scenario.md).
    const auto& first = p.segments.front();
    const auto& last = p.segments.back();
    EXPECT_EQ(first.p0().re.to_double(), u.sx);
    EXPECT_EQ(first.p0().im.to_double(), u.sy);
    const MpC end = last.point(Mp(1));
    const double tol = 1e-9 * p.scale();
    EXPECT_NEAR(end.re.to_double(), u.gx, tol);
    EXPECT_NEAR(end.im.to_double(), u.gy, tol);
    EXPECT_NEAR(angle_diff_deg(heading_deg(first, Mp(0)), u.sh), 0, 1e-9 * 180 / M_PI);
    EXPECT_NEAR(angle_diff_deg(heading_deg(last, Mp(1)), u.gh), 0, 1e-9 * 180 / M_PI);

    // Exact length (MPFR) against the report's length and common_length.
    const double exact = p.length.to_double();
    EXPECT_NEAR(report_number(ru.at("length")), exact, 1e-14 * exact);
    EXPECT_LE(std::abs(exact - common), 1e-12 * common)
        << "exact length " << num(exact) << " vs common_length " << num(common);

    // Independent bounds: the oracle's values must satisfy the claims and lie in the enclosures.
    const double kmax = oracle_max_curvature(p);
    EXPECT_LE(kmax, (1 / u.rho) * (1 + 1e-12)) << "oracle max |kappa| " << num(kmax);
    EXPECT_GE(kmax, report_number(ru["curvature"]["lower"]) - 1e-12 * std::max(1.0, kmax));
    EXPECT_LE(kmax, report_number(ru["curvature"]["upper"]) + 1e-12 * std::max(1.0, kmax));
    if (!sc.zones.empty()) {
      const double clr = oracle_clearance(p, sc);
      EXPECT_GE(clr, u.ds - 1e-12 * std::max(1.0, u.ds)) << "oracle clearance " << num(clr);
      EXPECT_GE(clr, report_number(ru["clearance"]["lower"]) - 1e-12 * std::max(1.0, clr));
      EXPECT_LE(clr, report_number(ru["clearance"]["upper"]) + 1e-12 * std::max(1.0, clr));
    }
  }

  if (sc.separation > 0 && sc.uavs.size() >= 2) {
    ASSERT_TRUE(rep.contains("separation")) << "scenario asks for separation " << sc.separation;
    const json& sep = rep["separation"];
    EXPECT_TRUE(sep.at("certified").get<bool>()) << sep.dump();
    EXPECT_EQ(report_number(sep.at("required")), sc.separation);
    for (std::size_t a = 0; a < paths.size(); ++a)
      for (std::size_t b = a + 1; b < paths.size(); ++b)
        EXPECT_GE(sampled_separation(paths[a], paths[b]), sc.separation)
            << sc.uavs[a].id << "/" << sc.uavs[b].id << " come closer than the separation";
  }

  const RunResult v = run_phplan({"verify", (dir / "scenario.json").string(), (dir / "report.json").string()}, dir);
  EXPECT_EQ(v.code, 0) << "phplan verify rejects the plan" << v.describe() << "  stdout:\n" << v.out;
}

void expect_trajectories(const fs::path& dir, const ScenarioSpec& sc, double speed, double dt,
                         const std::string& context) {
  SCOPED_TRACE(context);
  const json rep = load_json(dir / "report.json");
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) {
    const UavSpec& u = sc.uavs[i];
    const fs::path csv = dir / (u.id + ".csv");
    SCOPED_TRACE("trajectory " + csv.string());
    ASSERT_TRUE(fs::exists(csv));
    const PathModel p = path_from_report(rep.at("uavs").at(i));
    const double length = report_number(rep["uavs"][i].at("length"));
    const double scale = p.scale();

    std::istringstream in(read_file(csv));
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    ASSERT_EQ(line, "time,s,x,y,heading_deg,curvature");
    std::vector<std::array<double, 6>> rows;
    while (std::getline(in, line)) {
      std::array<double, 6> r{};
      const char* c = line.c_str();
      for (int k = 0; k < 6; ++k) {
        char* end = nullptr;
        r[k] = std::strtod(c, &end);
        ASSERT_NE(end, c) << "row " << rows.size() << ": " << line;
        ASSERT_EQ(*end, k < 5 ? ',' : '\0') << "row " << rows.size() << ": " << line;
        c = end + 1;
      }
      rows.push_back(r);
    }
    ASSERT_GE(rows.size(), 2u);
    const std::size_t n = rows.size();

    // Times: k dt to rounding, strictly increasing, the last step at most dt; s = speed * time.
    for (std::size_t k = 0; k < n; ++k) {
      const auto& r = rows[k];
      SCOPED_TRACE("row " + std::to_string(k) + ": " + num(r[0]) + "," + num(r[1]));
      if (k > 0) {
        ASSERT_GT(r[0], rows[k - 1][0]) << "time not strictly increasing";
      }
      if (k + 1 < n) {
        EXPECT_NEAR(r[0], k * dt, 1e-12 * std::max(dt, k * dt));
      }
      EXPECT_NEAR(r[1], speed * r[0], 1e-13 * std::max(speed * dt, std::abs(r[1])));
    }
    EXPECT_EQ(rows[0][0], 0.0);
    EXPECT_EQ(rows[0][1], 0.0);
    EXPECT_EQ(rows[n - 1][1], length) << "last row s " << num(rows[n - 1][1]) << " vs report length "
                                      << num(length);
    EXPECT_NEAR(rows[n - 1][0], length / speed, 1e-12 * length / speed);
    EXPECT_LE(rows[n - 1][0] - rows[n - 2][0], dt * (1 + 1e-9)) << "last step longer than dt";

    // Every row on the exact curve at arc length s.
    int bad = 0;
    for (std::size_t k = 0; k < n && bad < 5; ++k) {
      const auto& r = rows[k];
      const auto [seg, t] = p.locate(Mp(r[1]));
      const OracleCurve& c = p.segments[seg];
      const MpC q = c.point(t);
      const double dx = std::abs(q.re.to_double() - r[2]), dy = std::abs(q.im.to_double() - r[3]);
      const double dh = std::abs(angle_diff_deg(r[4], heading_deg(c, t)));
      const double kappa = c.curvature_preimage_form(t).to_double();
      const double dk = std::abs(r[5] - kappa);
      const bool ok = dx <= 1e-9 * scale && dy <= 1e-9 * scale && dh <= 1e-7 && dk <= 1e-9 * (1 + std::abs(kappa));
      if (!ok) {
        ++bad;
        ADD_FAILURE() << "row " << k << " (s = " << num(r[1]) << ") off the curve: x " << num(r[2]) << " vs "
                      << num(q.re.to_double()) << ", y " << num(r[3]) << " vs " << num(q.im.to_double())
                      << ", heading " << num(r[4]) << " vs " << num(heading_deg(c, t)) << ", curvature "
                      << num(r[5]) << " vs " << num(kappa);
      }
    }
    // The first row is the start pose, the last the goal pose.
    EXPECT_NEAR(rows[0][2], u.sx, 1e-9 * scale);
    EXPECT_NEAR(rows[0][3], u.sy, 1e-9 * scale);
    EXPECT_NEAR(angle_diff_deg(rows[0][4], u.sh), 0, 1e-7);
    EXPECT_NEAR(rows[n - 1][2], u.gx, 1e-9 * scale);
    EXPECT_NEAR(rows[n - 1][3], u.gy, 1e-9 * scale);
    EXPECT_NEAR(angle_diff_deg(rows[n - 1][4], u.gh), 0, 1e-7);
  }
}

// ---- Rng ----------------------------------------------------------------------------------
std::uint64_t Rng::next() {  // splitmix64
  std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
double Rng::uniform(double a, double b) { return a + (b - a) * static_cast<double>(next() >> 11) * 0x1.0p-53; }
int Rng::integer(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1)); }

}  // namespace phplan::e2e
