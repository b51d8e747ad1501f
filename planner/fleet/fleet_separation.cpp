#include "fleet_separation.h"

#include "curve_piece.h"
#include "zone_index.h"

#include <CGAL/FPU.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

namespace phplan {

std::vector<std::pair<int, int>> close_pairs(const std::vector<std::array<double, 4>>& boxes, double threshold) {
  std::vector<int> order(boxes.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return boxes[a][0] < boxes[b][0]; });
  std::vector<std::pair<int, int>> out;
  CGAL::Protect_FPU_rounding<true> upward;  // for box_distance
  for (std::size_t p = 0; p < order.size(); ++p) {
    const int i = order[p];
    for (std::size_t q = p + 1; q < order.size(); ++q) {
      const int j = order[q];
      if (boxes[j][0] - boxes[i][2] > threshold * (1 + 1e-9)) break;  // and so are all later ones
      if (box_distance(boxes[i], boxes[j]) < threshold) out.emplace_back(std::min(i, j), std::max(i, j));
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::array<double, 4> path_box(std::span<const PHQuintic<double>> path) {
  std::array<double, 4> box{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (const auto& segment : path) {
    const auto b = curve_box(segment);
    box = {std::min(box[0], b[0]), std::min(box[1], b[1]), std::max(box[2], b[2]), std::max(box[3], b[3])};
  }
  return box;
}

FleetSeparation check_separation(const std::vector<std::span<const PHQuintic<double>>>& paths, double required,
                                 std::span<const double> speeds) {
  if (!speeds.empty() && speeds.size() != paths.size())
    throw std::invalid_argument("check_separation: one speed per path");
  FleetSeparation out;
  if (paths.size() < 2) return out;
  const auto speed = [&](int i) { return speeds.empty() ? 1.0 : speeds[i]; };
  std::vector<std::array<double, 4>> boxes;
  for (const auto& p : paths) boxes.push_back(path_box(p));

  std::map<std::pair<int, int>, SeparationCertificate> certified;
  const auto check = [&](const std::pair<int, int>& pr) {
    if (certified.count(pr)) return;
    certified.emplace(pr, certify_separation(paths[pr.first], paths[pr.second], required, 1e-9,
                                                 SeparationSpeeds{speed(pr.first), speed(pr.second)}));
    ++out.exact_pairs;
  };
  for (const auto& pr : close_pairs(boxes, required)) check(pr);
  for (const auto& [pr, cert] : certified)
    if (!cert.certified) out.failing.push_back(pr);

  // The fleet's minimum: if no pair came within `required`, find the nearest boxes first.
  double threshold = required;
  while (certified.empty()) {
    threshold = threshold > 0 ? 2 * threshold : 1;
    for (const auto& pr : close_pairs(boxes, threshold)) check(pr);
  }
  // Then every pair whose boxes are closer than the best upper bound so far.
  for (;;) {
    const auto best = std::min_element(certified.begin(), certified.end(),
                                       [](const auto& a, const auto& b) { return a.second.upper < b.second.upper; });
    const std::size_t before = certified.size();
    for (const auto& pr : close_pairs(boxes, best->second.upper)) check(pr);
    if (certified.size() == before) {
      // The enclosure of the minimum over all pairs: the least lower bound among the pairs
      // that could attain it, the least upper bound.
      SeparationCertificate tight = best->second;
      for (const auto& [pr, cert] : certified) tight.lower = std::min(tight.lower, cert.lower);
      tight.certified = out.failing.empty();
      out.tightest = tight;
      out.tightest_pair = best->first;
      return out;
    }
  }
}

}  // namespace phplan
