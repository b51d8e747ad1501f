// A spatial index over the scenario's zones (Boost.Geometry R-tree of their bounding boxes), so
// that a clearance check looks only at the zones that can matter: planning cost grows with the
// zones near a path, not with all zones of the scenario.
#pragma once

#include "certificates.h"
#include "ph_quintic.h"
#include "zone.h"

#include <array>
#include <memory>
#include <span>
#include <vector>

namespace phplan {

class ZoneIndex {
 public:
  explicit ZoneIndex(std::span<const Zone> zones);
  ~ZoneIndex();
  ZoneIndex(ZoneIndex&&) noexcept;
  ZoneIndex& operator=(ZoneIndex&&) noexcept;

  std::span<const Zone> zones() const { return zones_; }
  // Indices (ascending) of the zones whose boxes come within `distance` of box {xmin, ymin,
  // xmax, ymax}: every zone that some point of the box is closer to than `distance`.
  std::vector<int> near(const std::array<double, 4>& box, double distance) const;
  // Indices of the zones in ascending order of box distance to `box`, up to the first whose box
  // distance reaches `limit` (exclusive); `limit` = +infinity lists them all.
  std::vector<int> by_distance(const std::array<double, 4>& box, double limit) const;

 private:
  struct Tree;
  std::span<const Zone> zones_;
  std::vector<std::array<double, 4>> boxes_;
  std::unique_ptr<Tree> tree_;
};

// A box that certainly contains the curve (its exact control polygon's, rounded outward).
std::array<double, 4> curve_box(const PHQuintic<double>& curve);

// Does min over t and all zones of the signed distance reach `required`? Proven either way
// (only zones whose boxes come within `required` of the curve's box can fail it); the
// certificate's enclosure is of the nearby zones only, so use it for the decision alone.
bool clearance_holds(const PHQuintic<double>& curve, const ZoneIndex& index, double required);

// The full clearance certificate over every zone, with the enclosure of certify_clearance:
// zones are taken nearest-box first until no remaining zone's box distance is below the
// enclosure's upper end (a zone farther than that cannot attain the minimum).
// nearest_zone indexes index.zones().
ClearanceCertificate certify_clearance_indexed(const PHQuintic<double>& curve, const ZoneIndex& index,
                                               double required);

}  // namespace phplan
