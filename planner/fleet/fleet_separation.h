// Certified separation across a fleet flying at constant speeds: every pair must keep
// `required` apart at every instant while both fly. A broad phase over the paths' boxes
// (sort and sweep) leaves only the pairs whose boxes come that close to the exact certificate,
// so the cost grows with the pairs that are near, not with all N(N-1)/2.
#pragma once

#include "certificates.h"
#include "ph_quintic.h"

#include <array>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace phplan {

struct FleetSeparation {
  // Pairs (i < j) for which separation >= required is not certified.
  std::vector<std::pair<int, int>> failing;
  // The certificate of the pair attaining the fleet's minimum separation: its enclosure is of
  // the minimum over all pairs (every pair not certified individually has a box distance at
  // least its upper end).
  std::optional<SeparationCertificate> tightest;
  std::pair<int, int> tightest_pair{-1, -1};
  long exact_pairs = 0;  // pairs that needed the certificate (the rest: boxes far enough apart)
};

// Each path is one PH quintic or a chain of them flown in order; all leave together, path i at
// the constant speed speeds[i] (all 1 when `speeds` is empty), and a pair is compared while
// both fly.
FleetSeparation check_separation(const std::vector<std::span<const PHQuintic<double>>>& paths, double required,
                                 std::span<const double> speeds = {});

// A box {xmin, ymin, xmax, ymax} that certainly contains every segment of the path.
std::array<double, 4> path_box(std::span<const PHQuintic<double>> path);

// The broad phase: pairs (i < j) whose boxes {xmin, ymin, xmax, ymax} are less than
// `threshold` apart (a certain lower bound on the distance of what they hold), by sort and sweep.
std::vector<std::pair<int, int>> close_pairs(const std::vector<std::array<double, 4>>& boxes, double threshold);

}  // namespace phplan
