// phplan against OMPL (Debian's 1.5.2) on the UAVs of cluttered fleets, one UAV at a time, in
// one run: per UAV alone (all the case's zones), phplan's planner (planner/plan.h, optimal mode)
// and OMPL's BIT* and RRT* with Dubins steering of the UAV's turn radius, 2 s each, under the
// same rule: signed clearance >= d_s from every zone, which for OMPL is checked every 0.01 rho
// of Dubins arc length along each motion (a sampled check: OMPL's paths are not certified;
// phplan's are, and are re-verified here). Printed: one line per UAV and a markdown summary.
//
// Guards for OMPL 1.5.2: each OMPL plan runs in a forked child (its Dubins distance asserts with
// a fixed 2e-6 tolerance, and an abort then costs that run only, counted as a crash); motions
// are checked by Dubins arc length (its DiscreteMotionValidator steps by straight-line
// distance); no PathSimplifier (it can check a shortcut in reverse, another curve for a
// forward-only car). OMPL's random seed is fixed per run. Budgets and times are CPU seconds of
// the planning process (OMPL's child, phplan's own), so a machine shared with other work gives
// both what the numbers say.
//
//   bench_vs_ompl [CASES] [SEED] [SECONDS]     (defaults 10 cases from seed 1, 2 s)
#include "cluttered_fleet.h"
#include "cpu_time.h"
#include "plan.h"
#include "verify.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace phplan;
using bench::cpu_seconds;

namespace {

// Signed distance from q to a zone (scenario.md): distance outside, minus the depth inside.
double signed_distance(const Zone& zone, double x, double y) {
  if (const auto* d = std::get_if<DiscZone>(&zone)) return std::hypot(x - d->center.re, y - d->center.im) - d->radius;
  const auto& v = std::get<PolygonZone>(zone).vertices;
  double nearest = INFINITY;
  bool inside = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    const double ex = v[i].re - v[j].re, ey = v[i].im - v[j].im;
    const double t = std::clamp(((x - v[j].re) * ex + (y - v[j].im) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    nearest = std::min(nearest, std::hypot(x - v[j].re - t * ex, y - v[j].im - t * ey));
    if ((v[i].im > y) != (v[j].im > y) && x < v[j].re + (y - v[j].im) * ex / ey) inside = !inside;
  }
  return inside ? -nearest : nearest;
}

struct Clearance {
  const std::vector<Zone>* zones;
  double margin;
  bool operator()(double x, double y) const {
    for (const auto& z : *zones)
      if (signed_distance(z, x, y) < margin) return false;
    return true;
  }
};

// Every 0.01 rho of Dubins arc length (and the end state).
class DubinsArcValidator : public ob::MotionValidator {
 public:
  DubinsArcValidator(const ob::SpaceInformationPtr& si, double rho) : ob::MotionValidator(si), rho_(rho) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    std::pair<ob::State*, double> unused{nullptr, 0};
    return checkMotion(s1, s2, unused);
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    const auto* space = si_->getStateSpace()->as<ob::DubinsStateSpace>();
    ob::DubinsStateSpace::DubinsPath path = space->dubins(s1, s2);
    const double length = rho_ * path.length();
    bool first = false;  // path is already computed
    const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.01 * rho_))));
    ob::State* q = si_->allocState();
    bool ok = true;
    int k = 1;
    for (; k <= steps && ok; ++k) {
      space->interpolate(s1, s2, static_cast<double>(k) / steps, first, path, q);
      ok = si_->isValid(q);
    }
    if (!ok) {
      if (last_valid.first) space->interpolate(s1, s2, static_cast<double>(k - 2) / steps, first, path, last_valid.first);
      last_valid.second = static_cast<double>(k - 2) / steps;
      ++invalid_;
    } else {
      ++valid_;
    }
    si_->freeState(q);
    return ok;
  }

 private:
  double rho_;
};

struct OmplResult {
  int status = 0;  // 1 solved, 0 no path, -1 crashed
  double length = NAN, first_seconds = NAN;
};

// One OMPL plan in this process (called in the forked child).
OmplResult ompl_plan(const UavSpec& u, const std::vector<Zone>& zones, bool bit_star, double seconds) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(20261217);
  auto space = std::make_shared<ob::DubinsStateSpace>(u.min_turn_radius);
  const double pad = 0.8 * std::hypot(u.goal.x - u.start.x, u.goal.y - u.start.y) + 15;
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, std::min(u.start.x, u.goal.x) - pad);
  bounds.setHigh(0, std::max(u.start.x, u.goal.x) + pad);
  bounds.setLow(1, std::min(u.start.y, u.goal.y) - pad);
  bounds.setHigh(1, std::max(u.start.y, u.goal.y) + pad);
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  const auto si = ss.getSpaceInformation();
  const Clearance clear{&zones, u.safety_margin};
  ss.setStateValidityChecker([clear, si](const ob::State* s) {
    const auto* st = s->as<ob::SE2StateSpace::StateType>();
    return si->satisfiesBounds(s) && clear(st->getX(), st->getY());
  });
  si->setMotionValidator(std::make_shared<DubinsArcValidator>(si, u.min_turn_radius));
  ob::ScopedState<ob::SE2StateSpace> from(space), to(space);
  from->setXY(u.start.x, u.start.y);
  from->setYaw(u.start.heading);
  to->setXY(u.goal.x, u.goal.y);
  to->setYaw(u.goal.heading);
  ss.setStartAndGoalStates(from, to, 1e-6);
  ss.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  if (bit_star) ss.setPlanner(std::make_shared<og::BITstar>(si));
  else ss.setPlanner(std::make_shared<og::RRTstar>(si));
  OmplResult out;
  const double start = cpu_seconds();
  ss.getProblemDefinition()->setIntermediateSolutionCallback(
      [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost&) {
        if (std::isnan(out.first_seconds)) out.first_seconds = cpu_seconds() - start;
      });
  const ob::PlannerStatus status = ss.solve(ob::PlannerTerminationCondition([&] { return cpu_seconds() - start >= seconds; }));
  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    auto& path = ss.getSolutionPath();
    // Re-check the whole path at 0.01 rho (the validator's rule) before counting it.
    bool ok = true;
    for (std::size_t k = 0; k + 1 < path.getStateCount() && ok; ++k) ok = si->checkMotion(path.getState(k), path.getState(k + 1));
    if (ok) {
      out.status = 1;
      out.length = path.length();
      if (std::isnan(out.first_seconds)) out.first_seconds = cpu_seconds() - start;
    }
  }
  return out;
}

// ompl_plan in a forked child; a child that dies (an OMPL assert) is a crash.
OmplResult forked_ompl_plan(const UavSpec& u, const std::vector<Zone>& zones, bool bit_star, double seconds) {
  int fds[2];
  if (pipe(fds) != 0) return {-1};
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    const OmplResult r = ompl_plan(u, zones, bit_star, seconds);
    const ssize_t written = write(fds[1], &r, sizeof r);
    _exit(written == sizeof r ? 0 : 1);
  }
  close(fds[1]);
  OmplResult r{-1};
  OmplResult got;
  if (pid > 0 && read(fds[0], &got, sizeof got) == sizeof got) r = got;
  close(fds[0]);
  if (pid > 0) waitpid(pid, nullptr, 0);
  return r;
}

double quantile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

const char* outcome(const OmplResult& r) { return r.status > 0 ? "solved" : r.status == 0 ? "no path" : "crashed"; }

}  // namespace

int main(int argc, char** argv) {
  const int cases = argc > 1 ? std::atoi(argv[1]) : 10;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atoi(argv[2])) : 1;
  const double seconds = argc > 3 ? std::atof(argv[3]) : 2;
  int uavs = 0, phplan_solved = 0, bit_solved = 0, rrt_solved = 0, crashes = 0, unsound = 0;
  std::vector<double> over_bit, over_rrt, phplan_seconds, bit_first, bit_length_over_dubins;
  std::vector<std::string> exceptions;  // UAVs OMPL solves and phplan does not
  std::printf("%-18s %9s %10s %8s | %-8s %10s %8s | %-8s %10s | %s\n", "uav", "phplan", "length", "time", "BIT*", "length",
              "first", "RRT*", "length", "phplan / BIT*");
  for (int k = 0; k < cases; ++k) {
    const bench::ClutteredCase c = bench::cluttered_fleet(seed + static_cast<unsigned>(k));
    for (const UavSpec& u : c.scenario.uavs) {
      ++uavs;
      Scenario alone = c.scenario;
      alone.uavs = {u};
      alone.separation = 0;
      const double start = cpu_seconds();
      const PlanReport plan = plan_scenario(alone, {});
      const double plan_seconds = cpu_seconds() - start;
      phplan_seconds.push_back(plan_seconds);
      bool solved = plan.status == "solved";
      if (solved && !verify_report(alone, plan).ok()) {
        solved = false;
        ++unsound;
      }
      phplan_solved += solved;
      const OmplResult bit = forked_ompl_plan(u, alone.zones, true, seconds);
      const OmplResult rrt = forked_ompl_plan(u, alone.zones, false, seconds);
      crashes += (bit.status < 0) + (rrt.status < 0);
      bit_solved += bit.status > 0;
      rrt_solved += rrt.status > 0;
      const std::string name = c.scenario.name + "/" + u.id;
      if (bit.status > 0) bit_first.push_back(bit.first_seconds);
      if (solved && bit.status > 0) over_bit.push_back(*plan.common_length / bit.length);
      if (solved && rrt.status > 0) over_rrt.push_back(*plan.common_length / rrt.length);
      if (!solved && (bit.status > 0 || rrt.status > 0)) exceptions.push_back(name + " (" + plan.reason.value_or("unsound").substr(0, 120) + ")");
      std::printf("%-18s %9s %10.4f %7.2fs | %-8s %10.4f %7.3fs | %-8s %10.4f | %.4f\n", name.c_str(), solved ? "solved" : "no path",
                  solved ? *plan.common_length : NAN, plan_seconds, outcome(bit), bit.length, bit.first_seconds, outcome(rrt),
                  rrt.length, solved && bit.status > 0 ? *plan.common_length / bit.length : NAN);
      std::fflush(stdout);
    }
  }
  std::printf("\n| %d UAVs alone (%d cluttered fleets, seeds %u-%u), OMPL %g CPU s each | solved | length / BIT*'s median | p90 | CPU time per UAV median |\n",
              uavs, cases, seed, seed + static_cast<unsigned>(cases) - 1, seconds);
  std::printf("|---|---|---|---|---|\n");
  std::printf("| phplan (certified) | %d / %d | %.4f | %.4f | %.3f s |\n", phplan_solved, uavs, quantile(over_bit, 0.5),
              quantile(over_bit, 0.9), quantile(phplan_seconds, 0.5));
  std::printf("| OMPL BIT* (sampled check every 0.01 rho) | %d / %d | 1 | 1 | %.3f s to its first path |\n", bit_solved, uavs,
              quantile(bit_first, 0.5));
  std::printf("| OMPL RRT* (same check) | %d / %d | phplan / RRT*'s: %.4f | %.4f | |\n", rrt_solved, uavs, quantile(over_rrt, 0.5),
              quantile(over_rrt, 0.9));
  std::printf("\nOMPL runs that crashed (asserts): %d; phplan plans that did not verify: %d\n", crashes, unsound);
  std::printf("phplan solves every UAV OMPL solves: %s\n", exceptions.empty() ? "yes" : "no, except:");
  for (const auto& e : exceptions) std::printf("  %s\n", e.c_str());
  const bool met = exceptions.empty() && quantile(over_bit, 0.5) <= 1.02 && quantile(over_bit, 0.9) <= 1.05 &&
                   quantile(phplan_seconds, 0.5) <= 0.2;
  std::printf("targets (every OMPL-solved UAV, <= 1.02x BIT* median, <= 1.05x p90, <= 0.2 s median): %s\n", met ? "met" : "NOT met");
  return unsound == 0 ? 0 : 1;
}
