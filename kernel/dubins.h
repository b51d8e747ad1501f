// Dubins shortest paths (Dubins 1957; Shkel & Lumelsky 2001). Between two poses, the shortest
// path whose curvature is at most 1/rho is one of six words of three pieces: arcs of radius rho
// turning left (L) or right (R) and straight segments (S). Its length L_Dubins is a lower bound
// on the length of every path with |kappa| <= 1/rho between the same poses, so phplan reports it
// beside a planned length L (L / L_Dubins); the path itself can serve as a skeleton of via poses.
#pragma once

#include "hermite.h"  // Pose

#include <array>
#include <optional>

namespace phplan {

// The k-th letter names the k-th piece: L (left arc), S (straight), R (right arc).
enum class DubinsWord { LSL, LSR, RSL, RSR, RLR, LRL };
const char* to_string(DubinsWord word);  // "LSL", ...
inline constexpr std::array kDubinsWords = {DubinsWord::LSL, DubinsWord::LSR, DubinsWord::RSL,
                                            DubinsWord::RSR, DubinsWord::RLR, DubinsWord::LRL};

struct DubinsPath {
  DubinsWord word = DubinsWord::LSL;
  std::array<double, 3> segment_lengths{};  // arc lengths of the three pieces (>= 0), in length
                                            // units (not normalised by rho)
  double rho = 1;                           // the arcs' radius
  double length() const;                    // sum of the three
};

// The shortest of the (up to six) words from `from` to `to` with turn radius rho; exact ties go
// to the word listed first in DubinsWord. Identical poses give length 0.
// Throws std::invalid_argument on rho <= 0, non-finite input, or a distance between the poses
// that overflows binary64 when measured in turn radii.
//
// Rounding near the boundaries of the construction is always resolved towards the shorter path:
// end circles within 1e-12 rho of touching count as touching (LSR, RSL with no straight; RLR,
// LRL with a middle arc of pi), a straight shorter than 1e-12 rho runs along the start heading,
// and an arc within 1e-12 radians of a full turn counts as no turn. The path returned then ends
// within about 1e-12 rho of the goal, and its length is never larger (beyond rounding) than the
// exact one, so the lower-bound property survives rounding.
DubinsPath dubins_shortest_path(const Pose& from, const Pose& to, double rho);

// One word, if it exists for these poses (LSL and RSR always do). For RLR and LRL there may be
// two solutions; this is the one whose middle arc is at least pi rho, the only one that can be
// shortest (Dubins 1957). Throws as dubins_shortest_path.
std::optional<DubinsPath> dubins_path(const Pose& from, const Pose& to, double rho, DubinsWord word);

// The pose reached after flying arc length s in [0, path.length()] along the path from `from`.
// Its heading is from.heading plus the signed turning so far (not reduced mod 2 pi).
// Throws std::invalid_argument for s outside [0, path.length()] or path.rho not finite and > 0.
Pose dubins_pose_at(const Pose& from, const DubinsPath& path, double s);

}  // namespace phplan
