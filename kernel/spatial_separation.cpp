// Separation certificate of spatial paths: the planar certificate's branch and bound and exact
// fallback (separation_search.h) on spatial PH quintics, distances in 3D.
#include "spatial_separation.h"

#include "separation_search.h"
#include "spatial_certificates.h"

namespace phplan {
namespace {

struct SpatialSeparationTraits {
  using Curve = SpatialPHQuintic<double>;
  using Vector = Vec3<Interval>;
  static constexpr int kDimensions = 3;

  static Interval cross_norm(const Vector& e, const Vector& p) { return CGAL::sqrt(norm2(cross(e, p))); }
  static double curvature_bound(const SpatialPHQuintic<Interval>& c, const Interval& t) {
    const Interval k2 = c.curvature_squared(t);
    return k2.sup() < 0 ? 0.0 : CGAL::sqrt(Interval(std::max(0.0, k2.sup()))).sup();
  }
  static double curvature_upper(const Curve& c) { return certify_spatial_curvature(c, 0, 1e-3).upper; }
  static bool same_preimage(const Curve& a, const Curve& b) { return a.preimage() == b.preimage(); }
  static Rational start_distance2(const Curve& a, const Curve& b) {
    return norm2(a.convert<Rational>().start() - b.convert<Rational>().start());
  }
};

}  // namespace

SeparationCertificate certify_spatial_separation(std::span<const SpatialPHQuintic<double>> a,
                                                 std::span<const SpatialPHQuintic<double>> b, double required,
                                                 double tolerance, SeparationSpeeds speeds) {
  return separation_search::certify<SpatialSeparationTraits>(a, b, required, tolerance, speeds,
                                                             "certify_spatial_separation");
}

}  // namespace phplan
