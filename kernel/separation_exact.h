// The exact fallback of the separation certificate (docs/math.md, "Separation decided
// exactly"): decides |r_a - r_b| >= d at every instant of a time window in exact rational
// arithmetic, where the interval branch and bound cannot (the minimum within rounding of d, or
// exactly d: a touch), for planar and spatial paths alike. Internal to the kernel.
#pragma once

#include "ph_quintic.h"
#include "real_roots.h"

#include <map>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace phplan {

// One segment of a path, exactly: its coordinate polynomials (two in the plane, three in
// space) and its arc length s(t), all in Bernstein form.
struct ExactSegment {
  std::vector<Bernstein<Rational>> position;
  Bernstein<Rational> arc_length;
};

// The exact segments of a path of PH quintics (PHQuintic<double> or SpatialPHQuintic<double>).
template <class Curve>
std::vector<ExactSegment> exact_segments(std::span<const Curve> path) {
  std::vector<ExactSegment> out;
  for (const Curve& c : path) {
    const auto exact = c.template convert<Rational>();
    const auto coordinates = exact.coordinates();
    out.push_back({std::vector<Bernstein<Rational>>(coordinates.begin(), coordinates.end()), exact.arc_length_polynomial()});
  }
  return out;
}

// decided: false only if the curve of simultaneous parameters and the circle |r_a - r_b| = d
// share a component other than equal parameters (never met so far; docs/math.md); the circle is
// the sphere |r_a - r_b| = d in 3D.
struct ExactSeparationVerdict {
  bool decided = true;
  std::optional<Rational> violation;  // an instant where the distance is < required, proven
};

class ExactSeparation {
 public:
  // The paths as chains flown in order at the constant speeds va, vb (binary64, so exact);
  // both paths of one dimension.
  ExactSeparation(const std::vector<ExactSegment>& a, const std::vector<ExactSegment>& b, double required, double va,
                  double vb);
  // Decides whether the distance is >= required at every instant of [tau0, tau1] while both
  // fly; if not, gives an instant of that window where it is < required.
  ExactSeparationVerdict violation(double tau0, double tau1);

 private:
  struct Segment {
    std::vector<RationalPolynomial> position;  // power basis in t
    RationalPolynomial s;                      // arc length, power basis in t
    Rational start, end;         // the times the segment is flown: [S_k / v, S_k+1 / v]
    Rational offset;             // S_k, the length flown before it
  };
  struct Flight {
    std::vector<Segment> segments;
    Rational speed;
  };
  ExactSeparationVerdict pair_violation(std::size_t ka, std::size_t kb, const Rational& w0, const Rational& w1);
  std::optional<Rational> same_parameter_violation(std::size_t ka, std::size_t kb);
  ExactSeparationVerdict eliminated_violation(bool along_a, std::size_t ka, std::size_t kb, const Rational& w0,
                                               const Rational& w1);

  Flight a_, b_;
  Rational required2_;
  // Segment pairs flown at the same parameter at every instant, decided once on all of [0, 1].
  std::map<std::pair<std::size_t, std::size_t>, std::optional<Rational>> same_parameter_;
};

}  // namespace phplan
