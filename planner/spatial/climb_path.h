// Paths for a UAV that changes altitude between level ends (docs/planner.md, "Spatial planning"):
// a climb (or descent) in the vertical plane of one end's heading, joined G2 to a level planar
// chain lifted to the other end's altitude; the planar chain is what stretches the path to a
// prescribed length and goes around the zones in its way. docs/math.md, "Vertical climbs".
#pragma once

#include "chain_path.h"
#include "scenario.h"
#include "spatial_ph_quintic.h"
#include "uav_problem.h"

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace phplan {

using SpatialPath = std::vector<SpatialPHQuintic<double>>;

// The planar curve c of the (horizontal distance, altitude) plane placed in the vertical plane
// of heading `heading` through `origin`: its preimage u + i v becomes R (u - v j), R the rotation
// by `heading` about z (R = cos(heading/2) + sin(heading/2) k), so r' = (h' cos, h' sin, z').
SpatialPHQuintic<double> in_vertical_plane(const PHQuintic<double>& c, const Vec3<double>& origin, double heading);

// A climb of `rise` (negative: a descent) over the horizontal distance the profile needs, level
// and of curvature 0 at both ends, from `from` (heading `heading`, altitude from.z): three G2
// Hermite PH quintics of the vertical plane through knots of a reference profile whose slope
// rises smoothly to `slope` (with the sign of rise) and back (docs/math.md). Its curvature is
// about 0.7 kappa_max at most. nullopt when a segment has no fit.
std::optional<SpatialPath> vertical_climb(const Vec3<double>& from, double heading, double rise, double slope,
                                          double kappa_max);

// The same path flown backwards: r(1 - t), preimage A_{2-k} j (A j i (A j)* = -A i A*).
SpatialPath reversed(std::span<const SpatialPHQuintic<double>> path);

// The climb-then-level and level-then-descend paths of one UAV (level ends, start_z != goal_z),
// and the same after a level lead that turns the climb off the end's heading.
// `zones_at(z)` are the planar zones in its way at altitude z; `accepts` is the caller's
// certified decision on a whole path (segments and joints).
class ClimbAndLevel {
 public:
  using ZonesAt = std::function<std::vector<Zone>(double z)>;
  using Accepts = std::function<bool(const SpatialPath&)>;
  ClimbAndLevel(const UavSpec& spec, ZonesAt zones_at, Accepts accepts);
  ~ClimbAndLevel();

  // The shortest accepted path's length: of the climbs from an end, and, while none is at most
  // `good_enough`, of the climbs after a level lead.
  std::optional<double> least_length(double good_enough) const;
  // Up to `count` accepted paths of 3D length `length` (kCommonLengthTolerance): from the climbs
  // from an end, and, with_leads when they give none, from climbs after a level lead that turns
  // first (built on first use: each costs a few chain refinements).
  std::vector<SpatialPath> paths_of_length(double length, int count, bool with_leads) const;

 private:
  struct Variant;
  std::unique_ptr<Variant> build(bool backwards, std::optional<double> lead_turn, std::size_t anchors) const;
  // The k-th lead variant (k < kLeadVariants), built on first use; null where it has none.
  const Variant* lead_variant(std::size_t k) const;

  UavSpec spec_;
  ZonesAt zones_at_;
  Accepts accepts_;
  std::vector<std::unique_ptr<Variant>> variants_;
  mutable std::vector<std::unique_ptr<Variant>> lead_variants_;  // built so far, null where none
};

}  // namespace phplan
