// Offset curves r(t) + d N(t) of a PH quintic (d > 0 offsets to the right of the direction of
// travel, since N = (y', -x') / sigma). They are rational: X(t) / W(t) with degree-9 numerators
// and weights W = sigma elevated to degree 9.
#pragma once

#include "ph_quintic.h"

namespace phplan {

template <class T>
struct RationalBezier {
  Bernstein<T> x, y, w;  // homogeneous coordinates (x, y) / w
  Complex<T> point(const T& t) const {
    const T ww = w(t);
    return {T(x(t) / ww), T(y(t) / ww)};
  }
};

template <class T>
RationalBezier<T> offset_curve(const PHQuintic<T>& curve, const T& d) {
  const Bernstein<T> s = curve.sigma();  // degree 4
  const auto [x, y] = curve.coordinates();  // degree 5
  const auto [dx, dy] = curve.hodograph();  // degree 4
  return {x * s + (d * dy).elevate(5), y * s - (d * dx).elevate(5), s.elevate(5)};
}

}  // namespace phplan
