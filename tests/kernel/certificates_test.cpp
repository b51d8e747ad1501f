// Certificates on adversarial cases whose answers are known exactly.
#include "certificates.h"
#include "hermite.h"
#include "measures.h"
#include "offset.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

using namespace phplan;

namespace {

// w(t) = 1 + (i/4)(2t - t^2): kappa = (1 - t) / (1 + v^2)^2 with v = (2t - t^2)/4, so
// max |kappa| = 1 exactly, at t = 0.
const PHQuintic<double> kEndMax({0, 0}, {1, 0}, {1, 0.25}, {1, 0.25});

// r(t) = (3/4, 1) t: a straight path along a 3-4-5 direction; its control points are not
// binary64, so intervals cannot decide a tangency and the exact phase must.
const PHQuintic<double> kDiagonal({0, 0}, {1, 0.5}, {1, 0.5}, {1, 0.5});
// A quadrilateral whose near edge runs parallel to the path at distance exactly 1.25.
const PolygonZone kParallel{{{0.25, -1.75}, {4.25, -4.75}, {5.75, -2.75}, {1.75, 0.25}}};

// w(t) = 1 + (i/2)(1 - 2t): y(t) = t - t^2 (highest, 1/4, at t = 1/2) and
// x(t) = t - (1 - (1 - 2t)^3) / 24.
const PHQuintic<double> kArch({0, 0}, {1, 0.5}, {1, 0}, {1, -0.5});

// The clearance enclosure holds the exact minimum and meets the default 1e-9 width.
void expect_encloses(const ClearanceCertificate& c, const Rational& minimum) {
  EXPECT_LE(Rational(c.lower), minimum);
  EXPECT_GE(Rational(c.upper), minimum);
  EXPECT_LE(c.upper - c.lower, 1e-9);
}

// The exact point at a failed certificate's witness parameter.
Complex<Rational> witness_point(const PHQuintic<double>& curve, const ClearanceCertificate& c) {
  EXPECT_TRUE(c.witness_t);
  const Rational t = c.witness_exact ? Rational(*c.witness_exact) : Rational(c.witness_t.value_or(0));
  return curve.convert<Rational>().point(t);
}

// A path whose minimum signed distance is exactly 0: certified at d_s = 0, enclosing 0.
void expect_touching_certified(const PHQuintic<double>& curve, const std::vector<Zone>& zones) {
  const ClearanceCertificate c = certify_clearance(curve, zones, 0);
  EXPECT_TRUE(c.certified);
  expect_encloses(c, Rational(0));
}

}  // namespace

TEST(CurvatureCertificate, BoundMetWithEqualityIsCertifiedExactly) {
  const CurvatureCertificate c = certify_curvature(kEndMax, 1.0);
  EXPECT_TRUE(c.certified);
  EXPECT_LE(c.lower, 1.0);
  EXPECT_GE(c.upper, 1.0);
  EXPECT_LE(c.upper - c.lower, 1e-9);
  const CurvatureCertificate below = certify_curvature(kEndMax, std::nextafter(1.0, 0.0));
  EXPECT_FALSE(below.certified);
  ASSERT_TRUE(below.witness_t);
  EXPECT_GT(Rational(abs(kEndMax.convert<Rational>().curvature(Rational(*below.witness_t)))), Rational(std::nextafter(1.0, 0.0)));
}

TEST(CurvatureCertificate, EnclosureOfAnHermiteCurve) {
  const auto c = hermite_least_energy(pose_hermite({0, 0, std::numbers::pi / 2}, {30, 24, 0}, 40, 40));
  const CurvatureCertificate k = certify_curvature(c, 1.0 / 3.0);
  EXPECT_LE(k.upper - k.lower, 1e-9 * std::max(1.0, k.upper));
  // Every sampled |kappa| is below the certified upper bound; the lower bound is attained.
  double sampled = 0;
  for (int i = 0; i <= 4000; ++i) sampled = std::max(sampled, std::abs(c.convert<Rational>().curvature(Rational(i, 4000)).get_d()));
  EXPECT_LE(sampled, k.upper);
  EXPECT_EQ(k.certified, k.upper <= 1.0 / 3.0);
}

TEST(ClearanceCertificate, TangentToTheOffsetEdgeIsCertifiedExactly) {
  const std::vector<Zone> zones{kParallel};
  const ClearanceCertificate c = certify_clearance(kDiagonal, zones, 1.25);
  EXPECT_TRUE(c.certified);
  EXPECT_TRUE(c.exact_fallback);
  EXPECT_LE(c.lower, 1.25);
  EXPECT_GE(c.upper, 1.25);
  const ClearanceCertificate more = certify_clearance(kDiagonal, zones, std::nextafter(1.25, 2.0));
  EXPECT_FALSE(more.certified);
  EXPECT_EQ(more.nearest_zone, 0);
}

TEST(ClearanceCertificate, PathThroughAVertexAndAlongAnEdge) {
  // The path r(t) = (3/4, 1) t touches the convex vertex (3/8, 1/2) of a triangle from
  // outside at t = 1/2 (clearance exactly 0)...
  const std::vector<Zone> vertex{PolygonZone{{{0.375, 0.5}, {2, 0}, {2, 1}}}};
  const ClearanceCertificate v = certify_clearance(kDiagonal, vertex, 0.01);
  expect_encloses(v, Rational(0));
  EXPECT_FALSE(v.certified);
  ASSERT_TRUE(v.witness_t);
  expect_touching_certified(kDiagonal, vertex);
  // ...and runs along the edge (0,0)-(3/4,1) of another (clearance 0 all along).
  const std::vector<Zone> edge{PolygonZone{{{0, 0}, {2, 0}, {0.75, 1}}}};
  const ClearanceCertificate e = certify_clearance(kDiagonal, edge, 0.01);
  EXPECT_EQ(e.upper, 0);
  EXPECT_FALSE(e.certified);
  expect_touching_certified(kDiagonal, edge);
}

TEST(ClearanceCertificate, ZoneInsideTheOffsetBandIsCaughtWhereThePaperTestIsNot) {
  // A small disc on the path: both offsets at distance 1 pass around it without touching.
  const std::vector<Zone> zones{DiscZone{{0.375, 0.5}, 0.1}};
  const OffsetCrossing paper = paper_offset_test(kDiagonal, zones, 1.0);
  EXPECT_FALSE(paper.crosses);  // the paper would call this path safe
  const ClearanceCertificate c = certify_clearance(kDiagonal, zones, 1.0);
  EXPECT_FALSE(c.certified);
  expect_encloses(c, -Rational(0.1));  // through the centre: as deep as the radius
  // A disc that the right offset does cross is reported by both.
  const std::vector<Zone> crossing{DiscZone{{1.175, -0.1}, 0.2}};
  const OffsetCrossing hit = paper_offset_test(kDiagonal, crossing, 1.0);
  EXPECT_TRUE(hit.crosses);
  EXPECT_EQ(hit.side, +1);
  EXPECT_FALSE(certify_clearance(kDiagonal, crossing, 1.0).certified);
}

// Signed clearance: paths that enter zones are never certified, whatever the margin; at
// d_s = 0 touching a boundary from outside is allowed. References are exact rationals.

TEST(ClearanceCertificate, PathThroughASquareAtZeroMargin) {
  // Inside [1/4, 3/4]^2 the depth of (3t/4, t) is min(3t/4 - 1/4, 3/4 - t) (the other two sides
  // are farther), largest where they meet: t = 4/7, depth 5/28.
  const std::vector<Zone> square{PolygonZone{{{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.75}, {0.25, 0.75}}}};
  const ClearanceCertificate c = certify_clearance(kDiagonal, square, 0);
  EXPECT_FALSE(c.certified);
  expect_encloses(c, Rational(-5, 28));
  EXPECT_EQ(c.nearest_zone, 0);
  const Complex<Rational> w = witness_point(kDiagonal, c);
  EXPECT_TRUE(w.re > 0.25 && w.re < 0.75 && w.im > 0.25 && w.im < 0.75) << "witness not strictly inside";
}

TEST(ClearanceCertificate, PathThroughADiscAtZeroMargin) {
  // Through the centre: the depth is the radius. Off the centre by 5/16 (perpendicular to the
  // path's direction (3/5, 4/5)): 1/2 - 5/16 = 3/16.
  const std::vector<Zone> centred{DiscZone{{0.375, 0.5}, 0.25}};
  const ClearanceCertificate c = certify_clearance(kDiagonal, centred, 0);
  EXPECT_FALSE(c.certified);
  expect_encloses(c, Rational(-1, 4));
  const std::vector<Zone> off{DiscZone{{0.625, 0.3125}, 0.5}};
  const ClearanceCertificate o = certify_clearance(kDiagonal, off, 0);
  EXPECT_FALSE(o.certified);
  expect_encloses(o, Rational(-3, 16));
  const Complex<Rational> w = witness_point(kDiagonal, o);
  EXPECT_LT((w.re - 0.625) * (w.re - 0.625) + (w.im - 0.3125) * (w.im - 0.3125), Rational(1, 4));
}

TEST(ClearanceCertificate, TangentToAnEdgeFromOutsideAndFromInside) {
  // kArch: y(t) = t - t^2 <= 1/4, with equality only at t = 1/2; x(t) in [0, 11/12].
  const std::vector<Zone> above{PolygonZone{{{0, 0.25}, {1, 0.25}, {1, 1}, {0, 1}}}};
  const ClearanceCertificate out = certify_clearance(kArch, above, 0);
  EXPECT_TRUE(out.certified);
  EXPECT_TRUE(out.exact_fallback);
  expect_encloses(out, Rational(0));
  // Any positive margin fails: the touching point is at distance 0.
  const ClearanceCertificate tiny = certify_clearance(kArch, above, 1e-300);
  EXPECT_FALSE(tiny.certified);
  ASSERT_TRUE(tiny.witness_t);
  // The same line as the top edge of a zone holding the whole arch: touching from within,
  // deepest (1/4 below the top edge) at both ends.
  const std::vector<Zone> below{PolygonZone{{{-1, -1}, {2, -1}, {2, 0.25}, {-1, 0.25}}}};
  const ClearanceCertificate in = certify_clearance(kArch, below, 0);
  EXPECT_FALSE(in.certified);
  expect_encloses(in, Rational(-1, 4));
  EXPECT_LT(witness_point(kArch, in).im, Rational(1, 4));
}

TEST(ClearanceCertificate, EntriesNarrowerThanRoundingAtZeroMargin) {
  // w(t) = 1 + (3i/4)(1 - 3t): y(t) = eps + (3/2)(t - 3t^2/2), highest (1/4 + eps) at t = 1/3,
  // and above 1/4 only for |t - 1/3| < sqrt(2 eps) / 3, far less than binary64 spacing there.
  const double eps = std::ldexp(1.0, -120);
  const PHQuintic<double> arch({0, eps}, {1, 0.75}, {1, -0.375}, {1, -1.5});
  const std::vector<Zone> above{PolygonZone{{{0, 0.25}, {1, 0.25}, {1, 1}, {0, 1}}}};
  const ClearanceCertificate c = certify_clearance(arch, above, 0);
  EXPECT_FALSE(c.certified);
  EXPECT_TRUE(c.exact_fallback);
  EXPECT_TRUE(c.witness_exact) << "no binary64 parameter is inside";
  expect_encloses(c, Rational(-eps));
  EXPECT_GT(witness_point(arch, c).im, Rational(1, 4));
  // kDiagonal moved right by 2^-100 cuts the tip (3/8, 1/2) of a triangle: inside only where
  // both of the tip's edges have it on their inner side.
  const PHQuintic<double> shifted({std::ldexp(1.0, -100), 0}, {1, 0.5}, {1, 0.5}, {1, 0.5});
  const std::vector<Zone> tip{PolygonZone{{{0.375, 0.5}, {2, 0}, {2, 1}}}};
  const ClearanceCertificate t = certify_clearance(shifted, tip, 0);
  EXPECT_FALSE(t.certified);
  EXPECT_TRUE(t.exact_fallback);
  const Complex<Rational> w = witness_point(shifted, t) - Complex<Rational>(Rational(0.375), Rational(0.5));
  // Strictly inside the wedge at the tip: the direction lies between (13, -4) and (13, 4).
  EXPECT_TRUE(Rational(13 * w.im - 4 * w.re) < 0 && Rational(13 * w.im + 4 * w.re) > 0);
}

TEST(ClearanceCertificate, TouchingAConvexVertexBetweenHalvings) {
  // r(t) = (0, 2t) touches the tip (0, 0.2) of a triangle lying in x >= 0 at t = 0.1 (the
  // double), which no halving of [0, 1] down to binary64 spacing reaches: on the piece around
  // it each of the tip's edges has the path on its inner side somewhere, and only the order of
  // their sign changes shows that it never is on both inner sides at once.
  const PHQuintic<double> vertical({0, 0}, {1, 1}, {1, 1}, {1, 1});
  const std::vector<Zone> tip{PolygonZone{{{0, 0.2}, {1, -0.1}, {1, 0.5}}}};
  expect_touching_certified(vertical, tip);
  EXPECT_FALSE(certify_clearance(vertical, tip, 1e-300).certified);
}

TEST(ClearanceCertificate, PathWhollyInsideAZone) {
  // kArch stays within [0, 11/12] x [0, 1/4]; its start (0, 0) is the deepest point of both.
  for (const Zone& z : {Zone{PolygonZone{{{-10, -10}, {10, -10}, {10, 10}, {-10, 10}}}}, Zone{DiscZone{{0, 0}, 10}}}) {
    const std::vector<Zone> zones{z};
    const ClearanceCertificate c = certify_clearance(kArch, zones, 0);
    EXPECT_FALSE(c.certified);
    expect_encloses(c, Rational(-10));
    EXPECT_FALSE(certify_clearance(kArch, zones, 5).certified);
  }
}

TEST(ClearanceCertificate, ReflexVertexOfANonConvexZone) {
  // An L: the square [-1, 2]^2 without its lower-left part [-1, 3/4] x [-1, 1]; reflex vertex
  // v = (3/4, 1). kDiagonal ends at v coming through the missing part: clearance 0 at t = 1.
  const std::vector<Zone> ell{PolygonZone{{{0.75, -1}, {2, -1}, {2, 2}, {-1, 2}, {-1, 1}, {0.75, 1}}}};
  expect_touching_certified(kDiagonal, ell);
  EXPECT_FALSE(certify_clearance(kDiagonal, ell, 1e-12).certified);
  // r(t) = (3t, 4t) goes on through v into the L (t in (1/4, 1/2)). There the depth is
  // min(|r - v| = 5 (t - 1/4), 2 - 4t) (the nearest edges lie beyond v or on the top side),
  // largest at t = 13/36: 5/9.
  const PHQuintic<double> through({0, 0}, {2, 1}, {2, 1}, {2, 1});
  const ClearanceCertificate c = certify_clearance(through, ell, 0);
  EXPECT_FALSE(c.certified);
  expect_encloses(c, Rational(-5, 9));
  const Complex<Rational> w = witness_point(through, c);
  EXPECT_TRUE((w.re > 0.75 || w.im > 1) && w.re < 2 && w.im < 2) << "witness not strictly inside";
}

TEST(ClearanceCertificate, NegativeMarginIsAnInputError) {
  const std::vector<Zone> zones{DiscZone{{0, 0}, 1}};
  EXPECT_THROW(certify_clearance(kDiagonal, zones, -1e-3), std::invalid_argument);
  EXPECT_THROW(certify_clearance(kDiagonal, zones, std::nan("")), std::invalid_argument);
}

TEST(PaperOffsetTest, InnerOffsetHasCuspsWhenTheMarginExceedsTheTurnRadius) {
  // kEndMax turns left with radius of curvature 1 at t = 0; the left offset r - d N at d = 3
  // runs backwards there (its speed sigma (1 - d kappa) changes sign): a cusp.
  const auto o = offset_curve(kEndMax.convert<Rational>(), Rational(-3));
  const auto ox = o.x, ow = o.w;
  const auto speed_sign = [&](const Rational& t) {
    // d/dt (x / w) has the sign of x' w - x w'.
    return sgn(ox.derivative()(t) * ow(t) - ox(t) * ow.derivative()(t));
  };
  EXPECT_NE(speed_sign(Rational(0)), speed_sign(Rational(1)));
}

TEST(SeparationCertificate, ParallelPathsAtKnownDistance) {
  // Two copies of the diagonal path, one shifted by (4, -3) * 0.25 (distance 1.25).
  const PHQuintic<double> shifted({1, -0.75}, {1, 0.5}, {1, 0.5}, {1, 0.5});
  const SeparationCertificate s = certify_separation(kDiagonal, shifted, 1.0);
  EXPECT_TRUE(s.certified);
  EXPECT_LE(s.lower, 1.25);
  EXPECT_GE(s.upper, 1.25);
  EXPECT_LE(s.upper - s.lower, 1e-9);
  EXPECT_FALSE(certify_separation(kDiagonal, shifted, 1.3).certified);
}

TEST(SeparationCertificate, UnequalSpeedsOnStraightPaths) {
  // a flies +x from the origin, b -x from (30, 1); both are 16 long (w constant: r' = w^2).
  const PHQuintic<double> a({0, 0}, {4, 0}, {4, 0}, {4, 0});
  const PHQuintic<double> b({30, 1}, {0, 4}, {0, 4}, {0, 4});
  // At unit speeds they pass at tau = 15 (x = 15), 1 apart.
  const SeparationCertificate same = certify_separation(a, b, 0.5);
  EXPECT_TRUE(same.certified);
  EXPECT_LE(same.lower, 1.0);
  EXPECT_GE(same.upper, 1.0);
  EXPECT_LE(same.upper - same.lower, 1e-9);
  // At speeds (2, 1) a arrives at tau = 8, at (16, 0), while b is at (22, 1): sqrt(37) apart,
  // and a's arrival ends the comparison.
  const SeparationCertificate fast = certify_separation(a, b, 6.0, 1e-9, {2, 1});
  EXPECT_TRUE(fast.certified);
  EXPECT_LE(fast.lower, std::sqrt(37.0));
  EXPECT_GE(fast.upper, std::sqrt(37.0));
  EXPECT_LE(fast.upper - fast.lower, 1e-9);
  const SeparationCertificate refuted = certify_separation(a, b, 6.1, 1e-9, {2, 1});
  EXPECT_FALSE(refuted.certified);
  ASSERT_TRUE(refuted.witness_time && refuted.witness_s);
  EXPECT_NEAR(*refuted.witness_time, 8.0, 1e-6);
  EXPECT_EQ(*refuted.witness_s, 2 * *refuted.witness_time);
  // Speeds (1, 2): b arrives first, at tau = 8 at (14, 1), a at (8, 0); they have not met.
  const SeparationCertificate slow = certify_separation(a, b, 6.0, 1e-9, {1, 2});
  EXPECT_LE(slow.lower, std::sqrt(37.0));
  EXPECT_GE(slow.upper, std::sqrt(37.0));
  EXPECT_THROW(certify_separation(a, b, 1.0, 1e-9, {0, 1}), std::invalid_argument);
  EXPECT_THROW(certify_separation(a, b, 1.0, 1e-9, {1, std::numeric_limits<double>::infinity()}), std::invalid_argument);
}

// Translated copies at one speed keep the constant offset p0_a - p0_b: the minimum is exact
// (no subdivision), for single curves and for chains segment by segment.
TEST(SeparationCertificate, TranslatedCopiesAreExact) {
  const PHQuintic<double> bend({0, 0}, {1, 0.5}, {0.25, 1}, {-0.5, 1.25});
  const PHQuintic<double> lane({3, 4}, bend.preimage()[0], bend.preimage()[1], bend.preimage()[2]);
  const SeparationCertificate at_five = certify_separation(bend, lane, 5.0, 1e-9, {2, 2});
  EXPECT_TRUE(at_five.certified);  // exactly 5 apart: ">= 5" holds
  EXPECT_EQ(at_five.nodes, 0);
  EXPECT_LE(at_five.lower, 5.0);
  EXPECT_GE(at_five.upper, 5.0);
  EXPECT_LE(at_five.upper - at_five.lower, 4 * std::numeric_limits<double>::epsilon() * 5);
  const SeparationCertificate above = certify_separation(bend, lane, std::nextafter(5.0, 6.0));
  EXPECT_FALSE(above.certified);
  ASSERT_TRUE(above.witness_time);
  EXPECT_EQ(*above.witness_time, 0.0);
  // Unequal speeds are not translations in time: the general search decides them.
  EXPECT_GT(certify_separation(bend, lane, 4.0, 1e-9, {1, 2}).nodes, 0);

  // Chains: segment 2 of b is shifted a little further, 3 - 2^-20 in x instead of 3.
  const PHQuintic<double> second({1, 1}, {0.5, 0.5}, {0.5, 0.25}, {0.75, 0});
  const std::vector<PHQuintic<double>> a{bend, second};
  const std::vector<PHQuintic<double>> b{lane, PHQuintic<double>({1 + 3 - 0x1p-20, 1 + 4}, second.preimage()[0],
                                                                 second.preimage()[1], second.preimage()[2])};
  const double nearer = std::hypot(3 - 0x1p-20, 4.0);
  const SeparationCertificate chain = certify_separation(std::span(a), std::span(b), 4.9);
  EXPECT_TRUE(chain.certified);
  EXPECT_LE(chain.lower, nearer);
  EXPECT_GE(chain.upper, nearer);
  EXPECT_LT(chain.upper, 5.0);
  const SeparationCertificate refuted = certify_separation(std::span(a), std::span(b), 5.0);
  EXPECT_FALSE(refuted.certified);
  ASSERT_TRUE(refuted.witness_time);
  // The witness lies on the second segment's time range.
  const double first_length = exact_arc_length(bend);
  EXPECT_GT(*refuted.witness_time, first_length);
  EXPECT_LT(*refuted.witness_time, first_length + exact_arc_length(second));
}

// A touch at exactly the required distance counts as separated; intervals cannot show it (the
// distance has a double root there), the exact fallback does.
// `dip` (the U of y' = 2t - 1 through (0, 1)) is lowest at t = 1/2: (11/24, 3/4), heading +x;
// its mirror image in the x axis flies 2 y(t) >= 3/2 from it at equal times, 3/2 at t = 1/2.
const PHQuintic<double> kDip({0, 1}, {1, -0.5}, {1, 0}, {1, 0.5});

TEST(SeparationCertificate, MirroredTouchIsDecidedExactly) {
  const PHQuintic<double> mirror({0, -1}, {1, 0.5}, {1, 0}, {1, -0.5});
  const SeparationCertificate touch = certify_separation(kDip, mirror, 1.5);
  EXPECT_TRUE(touch.certified);
  EXPECT_TRUE(touch.exact_fallback);
  EXPECT_LE(touch.lower, 1.5);
  EXPECT_GE(touch.upper, 1.5);
  const SeparationCertificate closer = certify_separation(kDip, mirror, std::nextafter(1.5, 2.0));
  EXPECT_FALSE(closer.certified);
  ASSERT_TRUE(closer.witness_time);
  EXPECT_NEAR(*closer.witness_time, 13.0 / 24, 1e-6);  // s(1/2) = 1/2 + 1/24
  EXPECT_LE(closer.upper, std::nextafter(1.5, 2.0));
  EXPECT_TRUE(certify_separation(kDip, mirror, std::nextafter(1.5, 1.0)).certified);
}

// Unequal speeds and unequal parametrisations: a flies y = 0 at speed 11, kDip at speed 13;
// at tau = 1/24 a is at (11/24, 0), right below kDip's lowest point, both heading +x: the
// distance (x_a - x_b)^2 + y_b^2 >= (3/4)^2 touches 3/4 there. Decided on the resultant.
TEST(SeparationCertificate, TouchAtUnequalSpeedsIsDecidedExactly) {
  const PHQuintic<double> line({0, 0}, {1, 0}, {1, 0}, {1, 0});
  const SeparationSpeeds speeds{11, 13};
  const SeparationCertificate touch = certify_separation(line, kDip, 0.75, 1e-9, speeds);
  EXPECT_TRUE(touch.certified);
  EXPECT_TRUE(touch.exact_fallback);
  EXPECT_LE(touch.lower, 0.75);
  EXPECT_GE(touch.upper, 0.75);
  const SeparationCertificate closer = certify_separation(line, kDip, std::nextafter(0.75, 1.0), 1e-9, speeds);
  EXPECT_FALSE(closer.certified);
  ASSERT_TRUE(closer.witness_time);
  EXPECT_NEAR(*closer.witness_time, 1.0 / 24, 1e-6);
  EXPECT_EQ(*closer.witness_s, 11 * *closer.witness_time);
  // Chains: a flies a lead-in of length 1/4 first; the touch is on its second segment.
  const std::vector<PHQuintic<double>> chain{PHQuintic<double>({0, 0}, {0.5, 0}, {0.5, 0}, {0.5, 0}),
                                             PHQuintic<double>({0.25, 0}, {1, 0}, {1, 0}, {1, 0})};
  const std::vector<PHQuintic<double>> dip{kDip};
  EXPECT_TRUE(certify_separation(std::span(chain), std::span(dip), 0.75, 1e-9, speeds).certified);
  const SeparationCertificate chain_closer =
      certify_separation(std::span(chain), std::span(dip), std::nextafter(0.75, 1.0), 1e-9, speeds);
  EXPECT_FALSE(chain_closer.certified);
  ASSERT_TRUE(chain_closer.witness_time);
  EXPECT_NEAR(*chain_closer.witness_time, 1.0 / 24, 1e-6);
}
