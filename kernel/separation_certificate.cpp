// Separation certificate of planar paths: the shared branch and bound (separation_search.h)
// on PH quintics in the plane.
#include "certificates.h"
#include "separation_search.h"

namespace phplan {
namespace {

struct PlanarSeparationTraits {
  using Curve = PHQuintic<double>;
  using Vector = Complex<Interval>;
  static constexpr int kDimensions = 2;

  static Interval cross_norm(const Vector& e, const Vector& p) { return CGAL::abs(cross(e, p)); }
  static double curvature_bound(const PHQuintic<Interval>& c, const Interval& t) { return CGAL::abs(c.curvature(t)).sup(); }
  static double curvature_upper(const Curve& c) { return certify_curvature(c, 0, 1e-3).upper; }
  static bool same_preimage(const Curve& a, const Curve& b) {
    for (int j = 0; j < 3; ++j)
      if (a.preimage()[j].re != b.preimage()[j].re || a.preimage()[j].im != b.preimage()[j].im) return false;
    return true;
  }
  static Rational start_distance2(const Curve& a, const Curve& b) {
    const Rational dx = Rational(a.start().re) - Rational(b.start().re);
    const Rational dy = Rational(a.start().im) - Rational(b.start().im);
    return dx * dx + dy * dy;
  }
};

}  // namespace

SeparationCertificate certify_separation(const PHQuintic<double>& a, const PHQuintic<double>& b, double required,
                                         double tolerance, SeparationSpeeds speeds) {
  return certify_separation(std::span(&a, 1), std::span(&b, 1), required, tolerance, speeds);
}

SeparationCertificate certify_separation(std::span<const PHQuintic<double>> a, std::span<const PHQuintic<double>> b,
                                         double required, double tolerance, SeparationSpeeds speeds) {
  return separation_search::certify<PlanarSeparationTraits>(a, b, required, tolerance, speeds, "certify_separation");
}

}  // namespace phplan
