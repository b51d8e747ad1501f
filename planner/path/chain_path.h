// Multi-segment paths for one UAV (docs/planner.md, "Chains"). A chain is given by its knots:
// the start and goal poses and the joint poses between them, each with a signed curvature; every
// segment between consecutive knots is the G2 Hermite PH quintic of their poses and curvatures
// (hermite.h), so the chain is curvature-continuous to rounding. Knots start on a Dubins path of
// a slightly larger radius (the skeleton) and are then moved by a pattern search that shortens
// the chain under the path's constraints.
#pragma once

#include "dubins.h"
#include "hermite.h"

#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace phplan {

struct Knot {
  Pose pose;
  double kappa = 0;
};

// Where the skeleton's joints go: each arc of at least `min_arc` radians is cut into pieces of at
// most `arc_piece` radians with a joint in the middle of each; each straight longer than
// `min_straight` turn radii has a joint in its middle.
struct JointPattern {
  double arc_piece = 1.6;
  double min_arc = 0.25;
  double min_straight = 1;
};

// The knots on the `word` skeleton of radius `radius` (nullopt when the word does not exist for
// these poses). End curvatures are the skeleton's where it starts or ends on a joint-bearing arc,
// else 0.
std::optional<std::vector<Knot>> skeleton_knots(const Pose& from, const Pose& to, double radius, DubinsWord word,
                                                const JointPattern& pattern = {});

// The knots of the skeletons through `poses` (start, via poses, goal): each leg the shortest
// Dubins word of radius `radius` with its knots; a via pose is one knot, of the mean of the two
// legs' curvatures there.
std::optional<std::vector<Knot>> route_knots(std::span<const Pose> poses, double radius, const JointPattern& pattern = {});

// `poses` (start, via poses, goal) without the via poses nearer than radius / 2 to the pose kept
// before them, and with the via poses' headings chosen so that the Dubins legs of radius `radius`
// through them are shortest in all (a dynamic programme over each pose's own heading and 32 more):
// a route's corners round a zone smaller than the turn radius, headed along the route, make each
// leg a loop.
std::vector<Pose> turnable_poses(std::span<const Pose> poses, double radius);

struct ChainCandidate {
  std::vector<Knot> knots;
  std::vector<G2HermiteSegment> fits;  // one per segment (its speeds: the warm start of later fits)
  std::vector<PHQuintic<double>> segments;
  double length = 0;  // the exact length (a sum), rounded to nearest
};

// The chain through `knots`: each segment's G2 Hermite solution, Newton started from `warm`'s
// speeds and branch when given (same knot count), else from the knots' distance on every branch
// and a spread of speeds, keeping the one of least estimated max |kappa| (the shortest among
// those within kappa_limit). nullopt when a segment has no solution.
std::optional<ChainCandidate> fit_chain(std::vector<Knot> knots, double kappa_limit, const ChainCandidate* warm = nullptr);

// How far a segment is from its constraints (0: estimated within them; a floating estimate, the
// caller certifies the result).
using SegmentExcess = std::function<double(const PHQuintic<double>&)>;

// How far a refinement goes: steps (relative to the turn radius) halve from `step` to
// `min_step`, and at most `fits` chains are fitted (a search that cannot reach zero excess ends
// there).
struct RefineLimits {
  double step = 0.1, min_step = 1e-3;
  long fits = 1500;
  bool pin_start_curvature = false;  // the start knot's curvature is a requirement, not a guess
};

// Pattern search over the joint knots (position, heading, curvature) and the end curvatures:
// moves that lower the total excess are taken first, then, at zero excess, moves that shorten
// the chain (or, given a target length, bring its length closer to it).
ChainCandidate refine_chain(ChainCandidate chain, double kappa_limit, double radius, const SegmentExcess& excess,
                            std::optional<double> target_length = std::nullopt, const RefineLimits& limits = {});

// A chain of exactly `target` length (|L - target| <= tolerance * target, L the exact length
// rounded) at zero excess, from a chain at zero excess: the pattern search towards the target,
// then a safeguarded secant along the knot variable the length depends on most. nullopt when
// the length cannot be reached that way. pin_start_curvature keeps the start knot's curvature
// (a chain joined G2 to a piece before it).
std::optional<ChainCandidate> solve_chain_length(const ChainCandidate& chain, double target, double tolerance,
                                                 double kappa_limit, double radius, const SegmentExcess& excess,
                                                 bool pin_start_curvature = false);

}  // namespace phplan
