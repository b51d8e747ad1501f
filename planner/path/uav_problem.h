// One UAV's planning problem: its poses, bounds and the zones near it. Paths are the seed
// paper's family, the least-bending-energy PH quintic through the two poses with end speeds
// c0, c5, which the planner's modes search; and, in optimal mode, chains of G2 Hermite PH
// quintics (chain_path.h). Both are decided by the certified decisions here.
#pragma once

#include "chain_path.h"
#include "report.h"
#include "route_search.h"
#include "scenario.h"
#include "zone_index.h"

#include <memory>
#include <optional>
#include <span>

namespace phplan {

struct Candidate {
  double c0 = 0, c5 = 0;
  int branch = 0;  // the Hermite branch (hermite.h) the curve is
  PHQuintic<double> curve;
  double length = 0;  // the exact rational length, rounded to nearest
  // A multi-segment path instead of the single quintic (c0, c5, branch and curve then unused);
  // shared, since searches copy candidates freely.
  std::shared_ptr<const ChainCandidate> chain;
  std::span<const PHQuintic<double>> segments() const {
    return chain ? std::span<const PHQuintic<double>>(chain->segments) : std::span(&curve, 1);
  }
};

class UavProblem {
 public:
  // json_path names the UAV in messages, e.g. "uavs[1]".
  UavProblem(const UavSpec& spec, const ZoneIndex& zones, std::string json_path);

  const UavSpec& spec() const { return spec_; }
  const std::string& json_path() const { return json_path_; }
  const ZoneIndex& zones() const { return zones_; }
  double kappa_max() const { return 1.0 / spec_.min_turn_radius; }
  // The natural end speed: the start-goal distance (a straight path has c0 = c5 = distance),
  // or a few turn radii for a closed loop.
  double scale() const { return scale_; }

  // The least-energy PH quintic for (c0, c5); nullopt where the Hermite data have none
  // (a closed loop with c0 = c5) or the magnitudes overflow.
  std::optional<Candidate> build(double c0, double c5) const;
  // Hermite branch `branch` for (c0, c5): a branch varies continuously with the speeds, where
  // the least-energy choice may jump from one branch to another.
  std::optional<Candidate> build_on_branch(double c0, double c5, int branch) const;

  // Certified decisions, each proven for every t in [0, 1] of every segment; a chain's joints
  // are G2 within report.md's tolerances too (check_joints).
  bool curvature_holds(const Candidate& c) const;
  bool clearance_holds(const Candidate& c) const;
  bool feasible(const Candidate& c) const { return curvature_holds(c) && clearance_holds(c); }
  // A lower bound of the signed clearance, capped at the safety margin plus one (only zones that
  // can come nearer count) and accurate to 1e-3: a search objective, not a certificate.
  double clearance_estimate(const Candidate& c) const;
  double clearance_estimate(const PHQuintic<double>& curve) const;

  // The shortest certified-feasible chain found from skeletons of this UAV's poses
  // (docs/planner.md, "Chains"): `full` tries the skeletons on the routes around the zones (when
  // they block the straight line) and every Dubins skeleton, `quick` the first two Dubins
  // skeletons with shorter refinements (to see whether a chain beats a feasible single quintic
  // close to the Dubins bound); nullopt when none is found.
  enum class ChainSearch { quick, full };
  // The shortest routes of distinct classes around the zones near the start and goal
  // (route_search.h), pulled taut, or the zones that close the way (indices into zones()).
  RouteSearch routes_around_zones() const;
  std::optional<Candidate> shortest_chain(ChainSearch search = ChainSearch::full) const;
  // A certified-feasible chain of length `target` (kCommonLengthTolerance), by the stretching
  // primitives in turn (docs/planner.md, "Lengths"): `c`'s chain solved to it when `c` is a
  // chain; a detour through a via pose pushed out from `c`'s path; a Dubins skeleton with wider
  // turns; a chain on another route class around the zones.
  std::optional<Candidate> chain_of_length(const Candidate& c, double target) const;
  // Up to `count` such chains, from the primitives in the same order (each detour base and side,
  // each wider word, each route class gives at most one): alternatives of one length whose
  // shapes differ, for deconfliction.
  std::vector<Candidate> chains_of_length(const Candidate& c, double target, std::size_t count) const;
  // A certified `chain` solved to length `target` alone (the first primitive above; refined to
  // zero estimated excess first where its certificate held within the estimates' margin):
  // nullopt when it cannot be. Far cheaper than building a chain, e.g. for a shape found at a
  // nearby length.
  std::optional<Candidate> chain_solved_to(const ChainCandidate& chain, double target) const;

  // The report entry: certificates with their 1e-9 enclosures, end error, the Dubins length;
  // the paper's offset test too when asked. status/reason are the caller's.
  UavReport certify(const Candidate& c, const std::vector<std::string>& zone_ids, bool with_paper_test) const;

 private:
  // How far a chain segment is from the bounds (curvature estimate, clearance estimate): the
  // chain refinement's constraint, with a relative margin below the bounds.
  double segment_excess(const PHQuintic<double>& segment, double margin) const;
  std::optional<Candidate> certified_chain(ChainCandidate chain) const;

  UavSpec spec_;
  const ZoneIndex& zones_;
  std::string json_path_;
  double scale_;
};

// "solved" when both certificates hold, else "infeasible" with the reason naming the UAV, the
// failed constraint and the violation (for entries the planner could not make feasible).
bool certificates_hold(const UavReport& u);
std::string violation(const UavReport& u);

}  // namespace phplan
