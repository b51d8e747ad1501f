#include "zone_index.h"

#include "curve_piece.h"

#include <CGAL/FPU.h>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

namespace phplan {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BoxPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using Box = bg::model::box<BoxPoint>;

struct ZoneIndex::Tree {
  bgi::rtree<std::pair<Box, int>, bgi::rstar<16>> rtree;
};

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::array<double, 4> zone_box(const Zone& zone) {
  if (const auto* d = std::get_if<DiscZone>(&zone))
    return {d->center.re - d->radius, d->center.im - d->radius, d->center.re + d->radius, d->center.im + d->radius};
  std::array<double, 4> b{kInf, kInf, -kInf, -kInf};
  for (const auto& v : std::get<PolygonZone>(zone).vertices) {
    b[0] = std::min(b[0], v.re); b[1] = std::min(b[1], v.im);
    b[2] = std::max(b[2], v.re); b[3] = std::max(b[3], v.im);
  }
  return b;
}

// Widened by `by` plus a relative margin that covers the rounding of every box computed here:
// queries return a superset of the zones they name, never a subset.
Box widened(const std::array<double, 4>& b, double by) {
  const double scale = std::max({std::abs(b[0]), std::abs(b[1]), std::abs(b[2]), std::abs(b[3]), 1.0});
  const double m = by * (1 + 1e-9) + 1e-12 * scale;
  return Box(BoxPoint(b[0] - m, b[1] - m), BoxPoint(b[2] + m, b[3] + m));
}

}  // namespace

ZoneIndex::ZoneIndex(std::span<const Zone> zones) : zones_(zones), tree_(std::make_unique<Tree>()) {
  std::vector<std::pair<Box, int>> entries;
  for (std::size_t k = 0; k < zones.size(); ++k) {
    boxes_.push_back(zone_box(zones[k]));
    entries.emplace_back(widened(boxes_.back(), 0), static_cast<int>(k));
  }
  tree_->rtree = decltype(tree_->rtree)(entries.begin(), entries.end());  // bulk loading
}
ZoneIndex::~ZoneIndex() = default;
ZoneIndex::ZoneIndex(ZoneIndex&&) noexcept = default;
ZoneIndex& ZoneIndex::operator=(ZoneIndex&&) noexcept = default;

std::vector<int> ZoneIndex::near(const std::array<double, 4>& box, double distance) const {
  std::vector<std::pair<Box, int>> hits;
  tree_->rtree.query(bgi::intersects(widened(box, distance)), std::back_inserter(hits));
  std::vector<int> out;
  for (const auto& h : hits) out.push_back(h.second);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<int> ZoneIndex::by_distance(const std::array<double, 4>& box, double limit) const {
  std::vector<int> candidates;
  if (std::isfinite(limit)) candidates = near(box, limit);
  else
    for (std::size_t k = 0; k < zones_.size(); ++k) candidates.push_back(static_cast<int>(k));
  std::vector<std::pair<double, int>> ranked;
  CGAL::Protect_FPU_rounding<true> upward;  // for box_distance
  for (int k : candidates) {
    const double d = box_distance(box, boxes_[k]);
    if (d < limit) ranked.emplace_back(d, k);
  }
  std::sort(ranked.begin(), ranked.end());
  std::vector<int> out;
  for (const auto& r : ranked) out.push_back(r.second);
  return out;
}

std::array<double, 4> curve_box(const PHQuintic<double>& curve) {
  CGAL::Protect_FPU_rounding<true> upward;
  return whole_curve_piece(curve).box();
}

namespace {

std::vector<Zone> subset(const ZoneIndex& index, const std::vector<int>& ids) {
  std::vector<Zone> out;
  for (int k : ids) out.push_back(index.zones()[k]);
  return out;
}

ClearanceCertificate finish(ClearanceCertificate cert, const std::vector<int>& ids) {
  if (cert.nearest_zone >= 0) cert.nearest_zone = ids[cert.nearest_zone];
  return cert;
}

}  // namespace

bool clearance_holds(const PHQuintic<double>& curve, const ZoneIndex& index, double required) {
  const std::vector<int> ids = index.near(curve_box(curve), required);
  if (ids.empty()) return true;  // every zone's box is farther than `required` from the curve's
  // The decision needs no tight enclosure: a coarse tolerance lets the search stop early.
  const std::vector<Zone> zones = subset(index, ids);
  return certify_clearance(curve, zones, required, std::max(1e-3, 0.05 * required)).certified;
}

ClearanceCertificate certify_clearance_indexed(const PHQuintic<double>& curve, const ZoneIndex& index,
                                               double required) {
  if (index.zones().empty()) return certify_clearance(curve, {}, required);
  const std::array<double, 4> box = curve_box(curve);
  std::vector<int> ids = index.near(box, required);
  if (ids.empty()) ids = {index.by_distance(box, kInf).front()};
  for (;;) {
    const std::vector<Zone> zones = subset(index, ids);
    ClearanceCertificate cert = certify_clearance(curve, zones, required);
    // A zone whose box is at least `upper` away cannot be nearer than the zone attaining it;
    // every zone whose box comes within `required` (so every one the curve may enter) is in.
    if (!(cert.upper > required)) return finish(cert, ids);
    std::vector<int> wanted = index.by_distance(box, cert.upper);
    std::sort(wanted.begin(), wanted.end());
    std::vector<int> merged;
    std::set_union(ids.begin(), ids.end(), wanted.begin(), wanted.end(), std::back_inserter(merged));
    if (merged.size() == ids.size()) return finish(cert, ids);
    ids = std::move(merged);
  }
}

}  // namespace phplan
