#include "common_length.h"

#include "deconfliction.h"
#include "measures.h"
#include "ph_chain.h"
#include "path_search.h"
#include "plan_stages.h"
#include "zone_index.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace phplan {
namespace {

// Solving a UAV to a length: anchors tried, rays followed from each (log steps doubling from
// kRayStep up to kRayReach), alternatives kept when this far apart in log (c0, c5).
constexpr int kAnchors = 12;
constexpr double kRayStep = 0.05, kRayReach = 4;
constexpr double kDistinct = 0.15;
// Alternatives kept per UAV for separation, samples per path when choosing among them.
constexpr int kAlternatives = 8;
constexpr int kSeparationSamples = 256;
// When the quintics alone deconflict nothing: chains of the same length (detours either side
// at different points along the path, wider turns, other routes) added for each UAV of a
// conflicting pair, whose different shapes reach a crossing at different times.
constexpr std::size_t kShapeAlternatives = 6;
// Raising the common length: steps, their ratio, bisections after the first success.
constexpr int kLengthenings = 6;
constexpr double kLengthening = 1.03;
constexpr int kRefinements = 4;

// Positions at equal time steps over the fleet's flight (the last arrival split in
// kSeparationSamples), while this UAV flies: only to choose among alternatives (the choice is
// then certified). `stretch` is the last arrival over this UAV's, so step k is at arc length
// L k / kSeparationSamples * stretch (exactly L k / kSeparationSamples when all arrive together).
std::vector<Complex<double>> sampled_positions(std::span<const PHQuintic<double>> path, double stretch) {
  const ChainArcLength along(path);
  std::vector<Complex<double>> out;
  for (int k = 0; k <= kSeparationSamples; ++k) {
    const double s = along.length() * k / kSeparationSamples * stretch;
    if (s > along.length() && k > 0) break;  // arrived
    const auto at = along.locate(std::min(along.length(), s));
    out.push_back(path[at.segment].point(at.t));
  }
  return out;
}

double sampled_distance(const std::vector<Complex<double>>& a, const std::vector<Complex<double>>& b) {
  double d = INFINITY;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) d = std::min(d, std::hypot(a[k].re - b[k].re, a[k].im - b[k].im));
  return d;
}

struct SeparatedChoice {
  std::vector<std::size_t> chosen;  // per UAV; empty when no conflict-free combination was found
  std::vector<std::pair<int, int>> deconflicted;  // pairs that needed it (some combination conflicts)
  std::pair<int, int> hardest{-1, -1};  // without a combination: the pair that blocked most
};

// One alternative per UAV such that every pair is certified apart at equal time
// (deconfliction.h): pairs whose alternatives' boxes all stay `required` apart are never
// tested; a sampled distance below `required` is a certain conflict (up to the rounding of the
// samples) and skips the certificate; the samples also order the alternatives tried (roomiest
// first, where "enough room is enough": beyond twice the requirement the caller's order stands).
// `stretch` as for sampled_positions, `speeds` the UAVs' (equal time, certify_separation).
SeparatedChoice choose_separated(const std::vector<std::vector<Candidate>>& alternatives, double required,
                                 const std::vector<double>& stretch, const std::vector<double>& speeds) {
  const std::size_t n = alternatives.size();
  std::vector<std::vector<std::array<double, 4>>> boxes(n);
  std::vector<std::array<double, 4>> hulls(n);
  for (std::size_t i = 0; i < n; ++i) {
    hulls[i] = {INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (const Candidate& c : alternatives[i]) {
      const auto b = path_box(c.segments());
      boxes[i].push_back(b);
      hulls[i] = {std::min(hulls[i][0], b[0]), std::min(hulls[i][1], b[1]), std::max(hulls[i][2], b[2]),
                  std::max(hulls[i][3], b[3])};
    }
  }
  DeconflictionProblem problem;
  problem.close_pairs = close_pairs(hulls, required);
  std::vector<std::vector<std::vector<Complex<double>>>> samples(n);
  for (const auto& [i, j] : problem.close_pairs)
    for (const std::size_t k : {static_cast<std::size_t>(i), static_cast<std::size_t>(j)})
      if (samples[k].empty())
        for (const Candidate& c : alternatives[k]) samples[k].push_back(sampled_positions(c.segments(), stretch[k]));
  for (const auto& a : alternatives) problem.alternatives.push_back(a.size());
  problem.room = [&](int i, std::size_t a, int j, std::size_t b) {
    return std::min(sampled_distance(samples[i][a], samples[j][b]), 2 * required);
  };
  problem.separated = [&](int i, std::size_t a, int j, std::size_t b) {
    const bool boxes_apart = close_pairs({boxes[i][a], boxes[j][b]}, required).empty();
    if (boxes_apart) return true;
    if (sampled_distance(samples[i][a], samples[j][b]) < required * (1 - 1e-9)) return false;
    // A decision only (infinite tolerance): the chosen paths are enclosed afterwards.
    return certify_separation(alternatives[i][a].segments(), alternatives[j][b].segments(), required, INFINITY,
                              SeparationSpeeds{speeds[i], speeds[j]})
        .certified;
  };
  const Deconfliction d = deconflict(problem);
  if (d.chosen) return {*d.chosen, d.deconflicted, {-1, -1}};
  // A failed search has failed some test, and only close pairs are tested: it blames one.
  return {{}, d.deconflicted, d.hardest};
}

}  // namespace

// Up to `count` feasible paths of length `target` (to kCommonLengthTolerance), spread over the
// feasible set (alternatives for separation conflicts). A chain is solved to the length first
// (chain_of_length). From feasible single-quintic anchors no longer than target (the shortest
// path first, then the grid's, longest first), rays in log (c0, c5) on the anchor's Hermite
// branch are followed until the length passes target, and the crossing is solved; each
// solution is re-decided. With none, and `chains`, a chain of that length (chain_of_length).
std::vector<Candidate> solve_to(const UavProblem& problem, const LengthAnchors& from, double target, int count,
                                bool chains) {
  std::vector<Candidate> out;
  if (from.shortest.length > target * (1 + kCommonLengthTolerance)) return out;
  const auto log_distance = [](const Candidate& a, const Candidate& b) {
    return std::hypot(std::log(a.c0 / b.c0), std::log(a.c5 / b.c5));
  };
  const auto distinct = [&](const Candidate& c) {
    for (const Candidate& o : out)
      if (!o.chain && log_distance(c, o) < kDistinct) return false;
    return true;
  };
  std::vector<Candidate> anchors;
  if (from.shortest.chain) {
    if (auto c = problem.chain_of_length(from.shortest, target)) out.push_back(std::move(*c));
  } else {
    anchors.push_back(from.shortest);
  }
  const std::size_t singles = anchors.size();
  for (const Candidate& c : from.feasible)
    if (c.length <= target) anchors.push_back(c);
  std::stable_sort(anchors.begin() + singles, anchors.end(), [](const Candidate& a, const Candidate& b) { return a.length > b.length; });
  // Both speeds up first (the paper's way of lengthening), then one, then against each other.
  static constexpr int kRays[8][2] = {{1, 1}, {1, 0}, {0, 1}, {1, -1}, {-1, 1}, {-1, 0}, {0, -1}, {-1, -1}};
  int anchors_tried = 0;
  for (const Candidate& a : anchors) {
    if (static_cast<int>(out.size()) >= count || anchors_tried++ >= kAnchors) break;
    if (std::abs(a.length - target) <= kCommonLengthTolerance * target) {
      if (distinct(a)) out.push_back(a);
      continue;
    }
    for (const auto& ray : kRays) {
      if (static_cast<int>(out.size()) >= count) break;
      std::optional<Candidate> far;
      for (double h = kRayStep; h <= kRayReach && !(far && far->length >= target); h *= 2)
        far = problem.build_on_branch(a.c0 * std::exp(h * ray[0]), a.c5 * std::exp(h * ray[1]), a.branch);
      if (!far || far->length < target) continue;
      const auto c = solve_length(problem, a, *far, target);
      if (c && distinct(*c) && problem.feasible(*c)) out.push_back(*c);
    }
  }
  // No single quintic of this length: a chain, when chains are allowed.
  if (out.empty() && chains && !from.shortest.chain)
    if (auto c = problem.chain_of_length(from.shortest, target)) out.push_back(std::move(*c));
  return out;
}

CommonLength find_common_length(const std::vector<UavProblem>& problems, const std::vector<LengthAnchors>& anchors,
                                const ArrivalSchedule& schedule, double least, double separation,
                                const PlanOptions& options, const char* mode) {
  const std::size_t n = problems.size();
  const std::string searched = schedule.unit_equivalent() ? ": length " : ": arrival time ";
  const bool chains = options.mode == PlanMode::optimal && options.chains;
  // Building a chain costs more than solving a built one to another length (70-90 % of a
  // swarm's plan time went to building chains, the same detours again at each length tried), so
  // the chains an attempt builds are handed on: where no single quintic has the length, to the
  // next attempt; the widening chains the best length flies, to the refinements.
  struct Shapes {
    std::vector<std::optional<Candidate>> built;   // per UAV: a chain where no single quintic has the length
    std::vector<std::vector<Candidate>> widening;  // per UAV: the chains it was widened with
  };
  const auto solved_to = [&](std::size_t i, const std::vector<Candidate>& from, double length) {
    std::vector<Candidate> out;
    for (const Candidate& shape : from)
      if (auto c = problems[i].chain_solved_to(*shape.chain, length)) out.push_back(std::move(*c));
    return out;
  };
  // One arrival time tried: every UAV solved to its length, then separation chosen and certified.
  // `thorough`: lengthening (every round of widening, with chains built); else a refinement.
  const auto attempt = [&](double time, const Shapes& handed, Shapes& shapes, bool thorough) {
    CommonLength a;
    a.arrival_time = time;
    a.lengths = schedule.lengths(time);
    a.alternatives.resize(n);
    a.chosen.assign(n, 0);
    shapes = {std::vector<std::optional<Candidate>>(n), std::vector<std::vector<Candidate>>(n)};
    std::string ids;
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<Candidate> built;
      if (handed.built[i]) built = solved_to(i, {*handed.built[i]}, a.lengths[i]);
      auto& alternatives = a.alternatives[i];
      alternatives = solve_to(problems[i], anchors[i], a.lengths[i], separation > 0 ? kAlternatives : 1,
                              chains && built.empty());
      // solve_to builds a chain only where no single quintic has the length (the shortest
      // path's own chain it solves to every length itself).
      if (built.empty() && !anchors[i].shortest.chain && alternatives.size() == 1 && alternatives.front().chain)
        shapes.built[i] = alternatives.front();
      for (Candidate& c : built) {
        shapes.built[i] = c;
        alternatives.push_back(std::move(c));
      }
      if (alternatives.empty()) {
        a.short_of.push_back(i);
        ids += (ids.empty() ? "" : ", ") + problems[i].spec().id;
      }
    }
    if (!a.short_of.empty())
      progress(options, std::string(mode) + searched + std::to_string(time) + ": no feasible path of this length for " + ids);
    if (!a.short_of.empty() || !(separation > 0)) return a;
    std::vector<double> stretch;  // x / x is exactly 1: arriving last, a UAV samples its own length
    for (std::size_t i = 0; i < n; ++i) stretch.push_back((time + schedule.latest_offset()) / schedule.arrival(i, time));
    SeparatedChoice choice = choose_separated(a.alternatives, separation, stretch, schedule.speeds);
    // The pairs some search of this attempt found in conflict (a later round's may not repeat them).
    std::set<std::pair<int, int>> deconflicted(choice.deconflicted.begin(), choice.deconflicted.end());
    if (chains) {
      // Pairs that start closer than the separation conflict whatever their shapes.
      const auto apart_at_start = [&](int p, int q) {
        const Pose &from_p = problems[p].spec().start, &from_q = problems[q].spec().start;
        return std::hypot(from_p.x - from_q.x, from_p.y - from_q.y) >= separation;
      };
      // Each search that finds no combination names the pairs it found in conflict; their UAVs
      // not yet widened get the chains, until a combination is found or no UAV is left (the
      // backjumping search tests few pairs, so one round may not name them all). A refinement
      // widens in one round the UAVs whose chains are handed on, with those alone.
      std::vector<bool> widened(n, false);
      for (bool first_round = true; choice.chosen.empty() && (first_round || thorough); first_round = false) {
        std::vector<bool> widen(n, false);
        for (const auto& [p, q] : choice.deconflicted)
          if (apart_at_start(p, q)) widen[p] = widen[q] = true;
        bool more = false;
        for (std::size_t i = 0; i < n; ++i) {
          if (widened[i] || !(thorough ? widen[i] : !handed.widening[i].empty())) continue;
          widened[i] = true;
          std::vector<Candidate> found =
              thorough ? problems[i].chains_of_length(anchors[i].shortest, a.lengths[i], kShapeAlternatives)
                       : solved_to(i, handed.widening[i], a.lengths[i]);
          if (found.empty()) continue;
          shapes.widening[i] = found;
          for (Candidate& c : found) a.alternatives[i].push_back(std::move(c));
          more = true;
        }
        if (!more) break;
        choice = choose_separated(a.alternatives, separation, stretch, schedule.speeds);
        deconflicted.insert(choice.deconflicted.begin(), choice.deconflicted.end());
      }
    }
    a.deconflicted_pairs = deconflicted.size();
    if (!choice.chosen.empty()) a.chosen = choice.chosen;
    // Without a combination the first choices are reported: their failing pairs and minimum.
    std::vector<std::span<const PHQuintic<double>>> paths;
    for (std::size_t i = 0; i < n; ++i) paths.push_back(a.path(i).segments());
    a.separation = check_separation(paths, separation, schedule.speeds);
    if (choice.chosen.empty() && a.separation.failing.empty()) a.separation.failing = {choice.hardest};
    if (!a.separation.failing.empty()) {
      const auto [p, q] = a.separation.failing.front();
      progress(options, std::string(mode) + searched + std::to_string(time) + ": separation " +
                            problems[p].spec().id + "/" + problems[q].spec().id + " not certified");
    }
    return a;
  };

  // Lengthening steps the last arrival, T + max offset (> 0 whatever the offsets; T itself
  // when there are none).
  const double latest = schedule.latest_offset();
  // The shapes handed on: the last attempt's while none has worked, then the best one's flown.
  Shapes handed{std::vector<std::optional<Candidate>>(n), std::vector<std::vector<Candidate>>(n)}, shapes;
  const auto flown = [&](const CommonLength& at, const Shapes& from) {
    Shapes out{from.built, std::vector<std::vector<Candidate>>(n)};
    for (std::size_t i = 0; i < n; ++i)
      for (const Candidate& w : from.widening[i])
        if (w.chain == at.path(i).chain) out.widening[i] = {w};
    return out;
  };
  CommonLength best = attempt(least, handed, shapes, true);
  if (best.ok()) return best;
  double failed = least;
  for (int round = 1; round <= kLengthenings; ++round) {
    std::swap(handed, shapes);
    CommonLength next = attempt((least + latest) * std::pow(kLengthening, round) - latest, handed, shapes, true);
    const bool ok = next.ok();
    if (ok || round == kLengthenings) best = std::move(next);
    if (ok) break;
    failed = next.arrival_time;
  }
  if (best.ok()) handed = flown(best, shapes);
  for (int k = 0; best.ok() && k < kRefinements; ++k) {
    CommonLength mid = attempt(0.5 * (failed + best.arrival_time), handed, shapes, false);
    if (mid.ok()) {
      best = std::move(mid);
      handed = flown(best, shapes);
    } else {
      failed = mid.arrival_time;
    }
  }
  return best;
}

}  // namespace phplan
