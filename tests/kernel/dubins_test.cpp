// Dubins shortest paths: published reference values, end poses, minimality against an
// independent brute-force construction, closed forms, symmetries, borderline rounding, and the
// lower-bound property on certified PH quintics.
#include "dubins.h"
#include "certificates.h"
#include "hermite.h"
#include "measures.h"

#include <gtest/gtest.h>
#include <quadmath.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

using namespace phplan;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr std::array kAllWords = {DubinsWord::LSL, DubinsWord::LSR, DubinsWord::RSL,
                                  DubinsWord::RSR, DubinsWord::RLR, DubinsWord::LRL};

double heading_error(double a, double b) { return std::fabs(std::remainder(a - b, 2 * kPi)); }

double scale_of(const Pose& from, const Pose& to, double rho) {
  return std::max({1.0, rho, std::fabs(from.x), std::fabs(from.y), std::fabs(to.x), std::fabs(to.y)});
}

// Flying the whole path from `from` ends at `to` (1e-9 relative in position, 1e-9 rad in heading).
void expect_reaches(const Pose& from, const DubinsPath& path, const Pose& to) {
  for (double l : path.segment_lengths) EXPECT_GE(l, 0);
  const Pose end = dubins_pose_at(from, path, path.length());
  EXPECT_LE(std::hypot(end.x - to.x, end.y - to.y), 1e-9 * scale_of(from, to, path.rho))
      << to_string(path.word) << " from (" << from.x << ", " << from.y << ", " << from.heading << ") to ("
      << to.x << ", " << to.y << ", " << to.heading << "), rho " << path.rho;
  EXPECT_LE(heading_error(end.heading, to.heading), 1e-9) << to_string(path.word);
}

DubinsWord mirrored(DubinsWord word) {
  switch (word) {
    case DubinsWord::LSL: return DubinsWord::RSR;
    case DubinsWord::LSR: return DubinsWord::RSL;
    case DubinsWord::RSL: return DubinsWord::LSR;
    case DubinsWord::RSR: return DubinsWord::LSL;
    case DubinsWord::RLR: return DubinsWord::LRL;
    case DubinsWord::LRL: return DubinsWord::RLR;
  }
  return word;
}

// ---------------------------------------------------------------------------------------------
// An independent reference, in world coordinates and without the normalised construction: fly
// the first arc for every turning angle t on a grid over [0, 2 pi], close the path with the
// word's remaining geometry, and refine every sign change of the closing condition by bisection.
// It finds every solution of a word, both CCC ones included.

// +1 turns left, -1 right, 0 goes straight.
std::array<int, 3> turn_signs(DubinsWord word) {
  switch (word) {
    case DubinsWord::LSL: return {1, 0, 1};
    case DubinsWord::LSR: return {1, 0, -1};
    case DubinsWord::RSL: return {-1, 0, 1};
    case DubinsWord::RSR: return {-1, 0, -1};
    case DubinsWord::RLR: return {-1, 1, -1};
    case DubinsWord::LRL: return {1, -1, 1};
  }
  return {0, 0, 0};
}

struct Point {
  double x, y;
};

Point circle_centre(const Pose& p, int sign, double rho) {
  return {p.x - sign * rho * std::sin(p.heading), p.y + sign * rho * std::cos(p.heading)};
}

Pose after_arc(const Pose& p, int sign, double angle, double rho) {
  const Point c = circle_centre(p, sign, rho);
  const double h = p.heading + sign * angle;
  return {c.x + sign * rho * std::sin(h), c.y - sign * rho * std::cos(h), h};
}

double turn_to(double from_heading, double to_heading, int sign) {  // in [0, 2 pi)
  const double a = std::fmod(sign * (to_heading - from_heading), 2 * kPi);
  return a < 0 ? a + 2 * kPi : a;
}

// For a first arc of angle t: the closing condition (zero at a solution) and, there, the path.
struct Closure {
  double condition;
  std::optional<double> length;  // when the candidate is a path (no negative straight)
  double middle_arc = 0;         // CCC: the middle arc's turning angle
};

Closure close_path(const Pose& from, const Pose& to, double rho, DubinsWord word, double t) {
  const auto sign = turn_signs(word);
  const Pose p1 = after_arc(from, sign[0], t, rho);
  if (sign[1] == 0) {
    // The straight leaves p1 along its heading and must meet the last circle tangentially; on a
    // circle of turn sign s the point of heading h is centre + s rho (sin h, -cos h).
    const Point c2 = circle_centre(to, sign[2], rho);
    const Point tangent{c2.x + sign[2] * rho * std::sin(p1.heading), c2.y - sign[2] * rho * std::cos(p1.heading)};
    const double ux = std::cos(p1.heading), uy = std::sin(p1.heading);
    const double wx = tangent.x - p1.x, wy = tangent.y - p1.y;
    const double straight = ux * wx + uy * wy;
    Closure c{ux * wy - uy * wx, std::nullopt};
    if (straight >= 0) c.length = rho * t + straight + rho * turn_to(p1.heading, to.heading, sign[2]);
    return c;
  }
  // The middle circle must touch the last one: centres 2 rho apart.
  const Point c3 = circle_centre(p1, sign[1], rho), c2 = circle_centre(to, sign[2], rho);
  Closure c{std::hypot(c3.x - c2.x, c3.y - c2.y) - 2 * rho, std::nullopt};
  const Point touch{(c3.x + c2.x) / 2, (c3.y + c2.y) / 2};
  const double h_touch = std::atan2((touch.x - c3.x) * sign[1], -(touch.y - c3.y) * sign[1]);
  c.middle_arc = turn_to(p1.heading, h_touch, sign[1]);
  c.length = rho * (t + c.middle_arc + turn_to(h_touch, to.heading, sign[2]));
  return c;
}

struct Candidate {
  double length, middle_arc;
};

std::vector<Candidate> reference_candidates(const Pose& from, const Pose& to, double rho, DubinsWord word) {
  constexpr int kGrid = 2048;
  const auto condition = [&](double t) { return close_path(from, to, rho, word, t).condition; };
  std::vector<Candidate> found;
  double t0 = 0, f0 = condition(t0);
  for (int i = 1; i <= kGrid; ++i) {
    const double t1 = 2 * kPi * i / kGrid, f1 = condition(t1);
    if ((f0 < 0) != (f1 < 0)) {
      double lo = t0, hi = t1;
      const bool negative_at_lo = f0 < 0;
      for (int k = 0; k < 80; ++k) {
        const double mid = (lo + hi) / 2;
        ((condition(mid) < 0) == negative_at_lo ? lo : hi) = mid;
      }
      const Closure c = close_path(from, to, rho, word, (lo + hi) / 2);
      if (c.length) found.push_back({*c.length, c.middle_arc});
    }
    t0 = t1;
    f0 = f1;
  }
  return found;
}

// dubins_path and dubins_shortest_path against the reference on one pose pair; returns the
// shortest word.
DubinsWord compare_with_reference(const Pose& from, const Pose& to, double rho) {
  SCOPED_TRACE(testing::Message() << "from (" << from.x << ", " << from.y << ", " << from.heading << ") to ("
                                  << to.x << ", " << to.y << ", " << to.heading << "), rho " << rho);
  const double tolerance = 1e-10 * scale_of(from, to, rho);
  double shortest_of_words = std::numeric_limits<double>::infinity();
  double shortest_candidate = std::numeric_limits<double>::infinity();
  for (DubinsWord word : kAllWords) {
    const auto path = dubins_path(from, to, rho, word);
    const auto candidates = reference_candidates(from, to, rho, word);
    for (const Candidate& c : candidates) shortest_candidate = std::min(shortest_candidate, c.length);
    EXPECT_EQ(path.has_value(), !candidates.empty()) << to_string(word);
    if (!path) continue;
    EXPECT_EQ(path->word, word);
    shortest_of_words = std::min(shortest_of_words, path->length());
    // A CSC word has one solution; of the two CCC ones ours has the middle arc >= pi.
    const bool ccc = word == DubinsWord::RLR || word == DubinsWord::LRL;
    const bool matched = std::any_of(candidates.begin(), candidates.end(), [&](const Candidate& c) {
      return std::fabs(c.length - path->length()) <= tolerance && (!ccc || c.middle_arc >= kPi - 1e-9);
    });
    EXPECT_TRUE(matched) << to_string(word) << " length " << path->length();
  }
  const DubinsPath shortest = dubins_shortest_path(from, to, rho);
  EXPECT_EQ(shortest.length(), shortest_of_words);
  // No candidate of any word (either CCC solution included) is shorter, and one is as short.
  EXPECT_GE(shortest_candidate, shortest.length() - tolerance);
  EXPECT_LE(shortest_candidate, shortest.length() + tolerance);
  return shortest.word;
}

Pose random_pose(std::mt19937& rng, double extent) {
  std::uniform_real_distribution<double> position(-extent, extent), heading(-kPi, kPi);
  return {position(rng), position(rng), heading(rng)};
}

// AndrewWalker/Dubins-Curves, tests/test-input.txt -> tests/test-output.txt (from its program
// tests/test.c): from (0, 0, alpha) to (d, 0, beta) with rho = 1, each word's three segment
// lengths to 6 decimals ("inf" where the word does not exist) and the shortest word.
struct WalkerBlock {
  double alpha, beta, d;
  DubinsWord shortest;
  std::array<std::optional<std::array<double, 3>>, 6> words;  // in DubinsWord order
};

}  // namespace

// ---------------------------------------------------------------------------------------------
// Published values.

// One block with each word shortest (two of them with d = 0: coincident positions), and blocks
// where all six words exist.
TEST(DubinsReference, AndrewWalkerTestOutput) {
  const auto none = std::nullopt;
  using S = std::array<double, 3>;
  const std::vector<WalkerBlock> blocks = {
      {-2.748894, -3.141593, 0.4, DubinsWord::LSL,
       {S{1.401781, 0.078065, 4.488705}, none, S{6.016373, 0.560273, 5.623674}, S{3.437341, 0.786376, 3.238544},
        S{0.097865, 5.887419, 6.182253}, S{4.523856, 6.244150, 1.327595}}},
      {2.356194, 3.141593, 0.4, DubinsWord::LSR,
       {S{3.668359, 1.145196, 3.400225}, S{0.025180, 0.374029, 5.522966}, none, S{6.259499, 0.424384, 5.521472},
        S{3.011611, 6.070593, 2.273584}, S{0.236405, 5.702462, 6.251456}}},
      {-2.356194, -3.141593, 0.4, DubinsWord::RSL,
       {S{6.259499, 0.424384, 5.521472}, none, S{0.025180, 0.374029, 5.522966}, S{3.668359, 1.145196, 3.400225},
        S{0.236405, 5.702462, 6.251456}, S{3.011611, 6.070593, 2.273584}}},
      {-3.141593, -2.748894, 0.4, DubinsWord::RSR,
       {S{3.238544, 0.786376, 3.437341}, none, S{5.623674, 0.560273, 6.016373}, S{4.488705, 0.078065, 1.401781},
        S{1.327595, 6.244150, 4.523856}, S{6.182253, 5.887419, 0.097865}}},
      {-2.748894, -3.141593, 0.0, DubinsWord::RLR,
       {S{6.086836, 0.390181, 6.086836}, none, none, S{3.337942, 0.390181, 3.337942},
        S{0.098649, 6.087784, 0.098649}, S{2.847543, 6.087784, 2.847543}}},
      {-3.141593, -2.748894, 0.0, DubinsWord::LRL,
       {S{3.337942, 0.390181, 3.337942}, none, none, S{6.086836, 0.390181, 6.086836},
        S{2.847543, 6.087784, 2.847543}, S{0.098649, 6.087784, 0.098649}}},
      {-2.748894, -3.141593, 1.2, DubinsWord::LSL,
       {S{2.656027, 0.820854, 3.234459}, S{5.193769, 0.607718, 5.586468}, S{5.348694, 1.485327, 4.955995},
        S{3.486233, 1.584513, 3.189652}, S{6.220529, 5.468593, 5.923948}, S{5.590938, 5.869822, 6.169370}}},
      {2.356194, 3.141593, 2.0, DubinsWord::RSR,
       {S{3.819216, 2.722906, 3.249368}, S{5.164637, 2.498527, 4.379238}, S{4.484103, 0.765366, 5.269502},
        S{2.133413, 1.325654, 3.364373}, S{4.937204, 5.607583, 6.168165}, S{6.212055, 4.785677, 5.642207}}},
      {1.963495, 3.141593, 4.8, DubinsWord::RSR,
       {S{4.212256, 5.757072, 3.249027}, S{4.903252, 5.538466, 3.725154}, S{2.813632, 3.596682, 3.991730},
        S{1.805560, 3.924970, 3.299527}, S{3.570349, 3.529578, 5.064316}, none}},
      // Headings +-3.141593, not quite pi apart from a full turn: LRL just exists, RLR does not.
      {3.141593, -3.141593, 4.0, DubinsWord::LSL,
       {S{3.141592, 3.999999, 3.141592}, S{4.068888, 4.000000, 4.068888}, S{4.068888, 4.000000, 4.068888},
        S{3.141593, 4.000001, 3.141593}, none, S{4.712977, 3.142770, 4.712977}}},
  };
  for (const WalkerBlock& b : blocks) {
    const Pose from{0, 0, b.alpha}, to{b.d, 0, b.beta};
    SCOPED_TRACE(testing::Message() << "alpha " << b.alpha << " beta " << b.beta << " d " << b.d);
    EXPECT_EQ(dubins_shortest_path(from, to, 1).word, b.shortest);
    for (std::size_t k = 0; k < kAllWords.size(); ++k) {
      const auto path = dubins_path(from, to, 1, kAllWords[k]);
      ASSERT_EQ(path.has_value(), b.words[k].has_value()) << to_string(kAllWords[k]);
      if (!path) continue;
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(path->segment_lengths[i], (*b.words[k])[i], 1e-6) << to_string(kAllWords[k]);
    }
  }
}

// personalrobotics/aikido, tests/distance/test_Dubins.cpp: Dubins distances with rho = 1 between
// (x, y, yaw) poses, the first six exact, the others given to 4 decimals.
TEST(DubinsReference, AikidoDistanceVectors) {
  struct Vector {
    Pose from, to;
    double length, precision;
  };
  const Vector vectors[] = {
      {{0, 0, kPi / 2}, {2, 0, -kPi / 2}, kPi, 1e-12},
      {{0, 0, kPi / 2}, {3, 0, -kPi / 2}, kPi + 1, 1e-12},
      {{0, 0, kPi / 2}, {3, 2, kPi / 2}, kPi + 1, 1e-12},
      {{0, 0, kPi / 2}, {-2, 0, -kPi / 2}, kPi, 1e-12},
      {{0, 0, kPi / 2}, {-3, 0, -kPi / 2}, kPi + 1, 1e-12},
      {{0, 0, kPi / 2}, {-3, 2, kPi / 2}, kPi + 1, 1e-12},
      {{4.0579, 2.6552, 5.5396}, {3.6489, 2.7603, 0.5892}, 5.9110, 1e-4},
      {{3.6489, 2.7603, 0.5892}, {3.9223, 1.1900, 2.6511}, 4.4585, 1e-4},
      {{3.9223, 1.1900, 2.6511}, {3.1338, 1.8687, 2.7337}, 1.0529, 1e-4},
      {{3.1338, 1.8687, 2.7337}, {1.1574, 1.8527, 2.8227}, 2.0023, 1e-4},
      {{1.1574, 1.8527, 2.8227}, {0.2346, 1.9660, 3.47468}, 0.9582, 1e-4},
      {{0.2346, 1.9660, 3.47468}, {0.3445, 3.5166, 0.5435}, 5.5117, 1e-4},
      {{0.3445, 3.5166, 0.5435}, {0.9754, 4.4559, 0.8874}, 1.1556, 1e-4},
      {{0.9754, 4.4559, 0.8874}, {2.5774, 4.4722, 5.5635}, 1.8043, 1e-4},
      {{2.5774, 4.4722, 5.5635}, {3.5949, 3.5127, 5.3026}, 1.4007, 1e-4},
  };
  for (const Vector& v : vectors) {
    const DubinsPath path = dubins_shortest_path(v.from, v.to, 1);
    EXPECT_NEAR(path.length(), v.length, v.precision) << "to (" << v.to.x << ", " << v.to.y << ", " << v.to.heading << ")";
    expect_reaches(v.from, path, v.to);
  }
}

// AndrewWalker/pydubins, tests/test_dubins.py; AndrewWalker/Dubins-Curves, Tests/TestAPI.cpp;
// kaarthiksundar/Dubins.jl, test/test1.jl.
TEST(DubinsReference, PydubinsDubinsCurvesAndDubinsJlCases) {
  EXPECT_NEAR(dubins_shortest_path({0, 0, 0}, {10, 0, 0}, 1).length(), 10, 1e-12);
  EXPECT_NEAR(dubins_shortest_path({0, 0, 0}, {10, 0, 0}, 2).length(), 10, 1e-12);
  EXPECT_NEAR(dubins_shortest_path({0, 0, 0}, {0, -0.1, 0}, 2).length(), 2 * kPi * 2 + 0.1, 1e-12);  // almost a loop
  EXPECT_EQ(dubins_shortest_path({0, 0, kPi / 2}, {1, 0, -kPi / 2}, 1).word, DubinsWord::LRL);
  EXPECT_NEAR(dubins_shortest_path({0, 0, 0}, {0, 2, -kPi}, 1).length(), kPi, 1e-12);  // half a loop
  EXPECT_GT(dubins_shortest_path({0, 0, 0}, {10, 10, kPi / 4}, 2).length(),
            dubins_shortest_path({0, 0, 0}, {10, 10, kPi / 4}, 1).length());
  // Dubins-Curves: LSL from (0, 0, 0) to (4, 0, 0) is (0, 4, 0); LRL to (10, 0, 0) does not exist.
  const auto lsl = dubins_path({0, 0, 0}, {4, 0, 0}, 1, DubinsWord::LSL);
  ASSERT_TRUE(lsl);
  EXPECT_EQ(lsl->segment_lengths, (std::array<double, 3>{0, 4, 0}));
  EXPECT_FALSE(dubins_path({0, 0, 0}, {10, 0, 0}, 1, DubinsWord::LRL));
  // Dubins.jl: (0, 0, 0) to (5, 0, 3 rad) with rho 1 is 8.2725 (to 1e-3).
  EXPECT_NEAR(dubins_shortest_path({0, 0, 0}, {5, 0, 3}, 1).length(), 8.2725, 1e-3);
}

// ---------------------------------------------------------------------------------------------
// Geometry and minimality.

TEST(DubinsPath, EveryWordEndsAtTheGoal) {
  std::mt19937 rng(51);
  std::uniform_real_distribution<double> log_extent(-3, 3), log_ratio(-1.5, 1.5), offset(-1e6, 1e6);
  for (int i = 0; i < 2000; ++i) {
    const double extent = std::pow(10.0, log_extent(rng)), rho = extent * std::pow(10.0, log_ratio(rng));
    Pose from = random_pose(rng, extent), to = random_pose(rng, extent);
    if (i % 4 == 3) {  // far from the origin
      const double ox = offset(rng), oy = offset(rng);
      from = {from.x + ox, from.y + oy, from.heading};
      to = {to.x + ox, to.y + oy, to.heading};
    }
    expect_reaches(from, dubins_shortest_path(from, to, rho), to);
    for (DubinsWord word : kAllWords) {
      if (const auto path = dubins_path(from, to, rho, word)) expect_reaches(from, *path, to);
    }
  }
}

TEST(DubinsPath, ShortestAgreesWithBruteForceReference) {
  std::mt19937 rng(52);
  std::uniform_real_distribution<double> radius(0.5, 2);
  std::map<DubinsWord, int> shortest_words;
  for (int i = 0; i < 300; ++i) {
    const double rho = radius(rng);
    const Pose from = random_pose(rng, 3 * rho), to = random_pose(rng, 3 * rho);
    ++shortest_words[compare_with_reference(from, to, rho)];
  }
  // Coincident positions with different headings (d = 0).
  for (int i = 0; i < 30; ++i) {
    const Pose from = random_pose(rng, 2);
    ++shortest_words[compare_with_reference(from, {from.x, from.y, random_pose(rng, 1).heading}, 1.3)];
  }
  for (DubinsWord word : kAllWords) EXPECT_GE(shortest_words[word], 3) << to_string(word) << " is rarely shortest";
}

// ---------------------------------------------------------------------------------------------
// Closed forms and symmetries.

TEST(DubinsPath, StraightAheadIsTheDistance) {
  for (double heading : {0.0, 0.7, -2.9, kPi, 7.5}) {
    const Pose from{1.5, -2, heading};
    const Pose to{from.x + 10 * std::cos(heading), from.y + 10 * std::sin(heading), heading};
    const double distance = std::hypot(to.x - from.x, to.y - from.y);
    for (double rho : {0.1, 1.0, 25.0})
      EXPECT_NEAR(dubins_shortest_path(from, to, rho).length(), distance, 1e-12 * distance) << heading << ", " << rho;
  }
}

TEST(DubinsPath, UTurnIsHalfACircle) {
  for (double rho : {0.25, 1.0, 3.0}) {
    const Pose from{0, 0, 0}, to{0, 2 * rho, kPi};
    const DubinsPath path = dubins_shortest_path(from, to, rho);
    EXPECT_NEAR(path.length(), kPi * rho, 1e-14 * rho);
    const Pose quarter = dubins_pose_at(from, path, kPi * rho / 2);
    EXPECT_NEAR(quarter.x, rho, 1e-14 * rho);
    EXPECT_NEAR(quarter.y, rho, 1e-14 * rho);
    EXPECT_NEAR(quarter.heading, kPi / 2, 1e-14);
  }
}

TEST(DubinsPath, IdenticalPosesHaveLengthZeroNotAFullCircle) {
  for (const Pose p : {Pose{0, 0, 0}, Pose{3, -4, 1}, Pose{-2, 5, -3}, Pose{1e12, -1e12, 2}, Pose{7, 8, 1e6}}) {
    for (double rho : {0.01, 1.0, 100.0}) EXPECT_EQ(dubins_shortest_path(p, p, rho).length(), 0);
  }
  // The same heading given with other numbers of turns. (Not for headings like 1e6: there
  // adding 2 pi k in binary64 really turns the heading by about 1e-10, and the path must loop.)
  for (const Pose p : {Pose{0, 0, 0}, Pose{3, -4, 1}, Pose{-2, 5, -3}, Pose{1e12, -1e12, 2}}) {
    for (double rho : {0.01, 1.0, 100.0}) {
      for (int turns : {-3, -1, 1, 2}) {
        const Pose q{p.x, p.y, p.heading + 2 * kPi * turns};
        EXPECT_LE(dubins_shortest_path(p, q, rho).length(), 1e-12 * rho) << p.heading << " + " << turns << " turns";
      }
    }
  }
}

TEST(DubinsPath, ReversingInPlaceIsSevenThirdsPi) {
  // d = 0 with headings pi apart: RLR and LRL with arcs pi/3, 5 pi/3, pi/3 tie.
  for (double rho : {0.5, 2.0}) {
    const DubinsPath path = dubins_shortest_path({1, 2, 0.3}, {1, 2, 0.3 + kPi}, rho);
    EXPECT_NEAR(path.length(), 7 * kPi / 3 * rho, 1e-13 * rho);
    EXPECT_TRUE(path.word == DubinsWord::RLR || path.word == DubinsWord::LRL) << to_string(path.word);
  }
}

TEST(DubinsPath, LengthsScaleWithRadiusAndCoordinates) {
  std::mt19937 rng(53);
  for (int i = 0; i < 500; ++i) {
    const Pose from = random_pose(rng, 5), to = random_pose(rng, 5);
    const DubinsPath base = dubins_shortest_path(from, to, 1);
    for (double factor : {1e-3, 0.37, 8.0, 2.9e4}) {
      const auto scaled = [factor](const Pose& p) { return Pose{p.x * factor, p.y * factor, p.heading}; };
      const DubinsPath path = dubins_shortest_path(scaled(from), scaled(to), factor);
      EXPECT_NEAR(path.length(), factor * base.length(), 1e-12 * factor * base.length());
      if (factor == 8.0) {
        EXPECT_EQ(path.word, base.word);  // a power of two: the same rounding
      }
    }
  }
}

TEST(DubinsPath, MirrorImageSwapsLeftAndRight) {
  std::mt19937 rng(54);
  const auto mirror = [](const Pose& p) { return Pose{p.x, -p.y, -p.heading}; };
  for (int i = 0; i < 1000; ++i) {
    const Pose from = random_pose(rng, 4), to = random_pose(rng, 4);
    const DubinsPath path = dubins_shortest_path(from, to, 1);
    const DubinsPath image = dubins_shortest_path(mirror(from), mirror(to), 1);
    EXPECT_NEAR(image.length(), path.length(), 1e-12 * path.length());
    EXPECT_EQ(image.word, mirrored(path.word));
  }
}

TEST(DubinsPath, UnreducedHeadingsGiveTheSamePath) {
  std::mt19937 rng(55);
  for (int i = 0; i < 200; ++i) {
    const Pose from = random_pose(rng, 4), to = random_pose(rng, 4);
    const double length = dubins_shortest_path(from, to, 1).length();
    for (int turns : {-5, -1, 1, 3}) {
      const Pose turned_from{from.x, from.y, from.heading + 2 * kPi * turns};
      const Pose turned_to{to.x, to.y, to.heading - 2 * kPi * turns};
      EXPECT_NEAR(dubins_shortest_path(turned_from, turned_to, 1).length(), length, 1e-12 * length);
    }
  }
  // Headings of many turns against their reduction in binary128: the same pose (length about 0,
  // where a heading off by 1e-11 would need a loop of 2 pi rho) and the same straight line.
  for (double heading : {1e6, -3.3e7, 1e9, 123456789.123}) {
    const __float128 two_pi = strtoflt128("6.2831853071795864769252867665590057683943", nullptr), h = heading;
    const double reduced = static_cast<double>(h - roundq(h / two_pi) * two_pi);
    EXPECT_LE(dubins_shortest_path({1, 2, heading}, {1, 2, reduced}, 1).length(), 1e-12) << heading;
    const Pose ahead{10 * std::cos(heading), 10 * std::sin(heading), reduced};
    EXPECT_NEAR(dubins_shortest_path({0, 0, heading}, ahead, 1).length(), 10, 1e-12) << heading;
  }
}

// ---------------------------------------------------------------------------------------------
// Borderline rounding and extreme inputs.

// Goals reached through an exact tangency, computed in binary64: an S-curve of two arcs (LSR or
// RSL with no straight: end circles exactly 2 rho apart) and a CCC path with a middle arc of
// exactly pi (end circles exactly 4 rho apart). Rounding puts about half of them just outside
// existence.
TEST(DubinsBorderline, TangentCirclesStillGiveTheWord) {
  std::mt19937 rng(56);
  std::uniform_real_distribution<double> arc(0.2, 2.8), radius(0.1, 10);
  for (int i = 0; i < 400; ++i) {
    const double rho = radius(rng), first = arc(rng), last = arc(rng);
    const Pose from = random_pose(rng, 5 * rho);
    const int sign = i % 2 ? 1 : -1;  // left first, or right first
    const Pose s_curve_goal = after_arc(after_arc(from, sign, first, rho), -sign, last, rho);
    const auto s_curve = dubins_path(from, s_curve_goal, rho, sign > 0 ? DubinsWord::LSR : DubinsWord::RSL);
    ASSERT_TRUE(s_curve) << i;
    EXPECT_NEAR(s_curve->length(), rho * (first + last), 1e-12 * rho);
    expect_reaches(from, *s_curve, s_curve_goal);

    const Pose ccc_goal = after_arc(after_arc(after_arc(from, sign, first, rho), -sign, kPi, rho), sign, last, rho);
    const auto ccc = dubins_path(from, ccc_goal, rho, sign > 0 ? DubinsWord::LRL : DubinsWord::RLR);
    ASSERT_TRUE(ccc) << i;
    // At the tangency the CCC length depends on the data like a square root: 1e-16 -> 1e-8.
    EXPECT_NEAR(ccc->length(), rho * (first + kPi + last), 1e-6 * rho);
    expect_reaches(from, *ccc, ccc_goal);
  }
  // Clearly apart, they do not exist.
  EXPECT_FALSE(dubins_path({0, 0, 0}, {0, 0, kPi}, 1, DubinsWord::LSR));
  EXPECT_FALSE(dubins_path({0, 0, 0}, {4 + 1e-6, 0, 0}, 1, DubinsWord::LRL));
}

// Goals reached by an arc and a straight, a straight and an arc, or a single arc: the words that
// contain that path have a piece of exactly zero length, which rounding must not turn into a
// full turn (an extra 2 pi rho).
TEST(DubinsBorderline, ZeroLengthPiecesStayZero) {
  std::mt19937 rng(59);
  std::uniform_real_distribution<double> arc(0.2, 2.8), radius(0.1, 10), straight(0.1, 5);
  const auto ahead = [](const Pose& p, double s) { return Pose{p.x + s * std::cos(p.heading), p.y + s * std::sin(p.heading), p.heading}; };
  for (int i = 0; i < 400; ++i) {
    const double rho = radius(rng), turn = arc(rng), s = straight(rng) * rho;
    const Pose from = random_pose(rng, 5 * rho);
    const bool left = i % 2;
    const int sign = left ? 1 : -1;
    const DubinsWord same = left ? DubinsWord::LSL : DubinsWord::RSR;  // C S C, both turns `sign`
    const DubinsWord then_other = left ? DubinsWord::LSR : DubinsWord::RSL;
    const DubinsWord other_then = left ? DubinsWord::RSL : DubinsWord::LSR;
    const struct {
      Pose goal;
      double length;
      std::vector<DubinsWord> words;
    } cases[] = {
        {ahead(after_arc(from, sign, turn, rho), s), rho * turn + s, {same, then_other}},
        {after_arc(ahead(from, s), sign, turn, rho), s + rho * turn, {same, other_then}},
        {after_arc(from, sign, turn, rho), rho * turn, {same, then_other, other_then}},
    };
    for (const auto& c : cases) {
      for (DubinsWord word : c.words) {
        const auto path = dubins_path(from, c.goal, rho, word);
        ASSERT_TRUE(path) << to_string(word);
        EXPECT_NEAR(path->length(), c.length, 1e-12 * c.length) << to_string(word) << ", case " << i;
      }
      EXPECT_LE(dubins_shortest_path(from, c.goal, rho).length(), c.length * (1 + 1e-12));
    }
  }
}

TEST(DubinsBorderline, LargeCoordinatesStayFinite) {
  // Integer offsets of 1e12 keep the differences exact: the same path as near the origin.
  std::mt19937 rng(57);
  std::uniform_int_distribution<int> small(-5, 5);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  for (int i = 0; i < 100; ++i) {
    const Pose from{double(small(rng)), double(small(rng)), heading(rng)};
    const Pose to{double(small(rng)), double(small(rng)), heading(rng)};
    const Pose far_from{from.x + 1e12, from.y - 1e12, from.heading}, far_to{to.x + 1e12, to.y - 1e12, to.heading};
    const DubinsPath far_path = dubins_shortest_path(far_from, far_to, 1.5);
    EXPECT_EQ(far_path.length(), dubins_shortest_path(from, to, 1.5).length());
    expect_reaches(far_from, far_path, far_to);
  }
  // Poses 1e12 apart, with small and large radii.
  for (double rho : {1e-3, 1.0, 1e9}) {
    const Pose from{-1e12, 3e11, 1}, to{1e12, -2e12, -2};
    const double distance = std::hypot(to.x - from.x, to.y - from.y);
    const DubinsPath path = dubins_shortest_path(from, to, rho);
    ASSERT_TRUE(std::isfinite(path.length()));
    EXPECT_GE(path.length(), distance * (1 - 1e-15));
    EXPECT_LE(path.length(), distance + (4 * kPi + 2) * rho);
    expect_reaches(from, path, to);
  }
}

TEST(DubinsPath, RejectsBadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const Pose a{0, 0, 0}, b{1, 2, 3};
  for (double rho : {0.0, -1.0, nan, inf}) EXPECT_THROW(dubins_shortest_path(a, b, rho), std::invalid_argument);
  EXPECT_THROW(dubins_shortest_path({nan, 0, 0}, b, 1), std::invalid_argument);
  EXPECT_THROW(dubins_shortest_path(a, {1, inf, 0}, 1), std::invalid_argument);
  EXPECT_THROW(dubins_path(a, {1, 2, nan}, 1, DubinsWord::LSL), std::invalid_argument);
  EXPECT_THROW(dubins_shortest_path({-1e308, 0, 0}, {1e308, 0, 0}, 1), std::invalid_argument);  // overflow
  const DubinsPath path = dubins_shortest_path(a, b, 1);
  EXPECT_THROW(dubins_pose_at(a, path, -1e-9), std::invalid_argument);
  EXPECT_THROW(dubins_pose_at(a, path, path.length() * (1 + 1e-9)), std::invalid_argument);
  EXPECT_THROW(dubins_pose_at(a, path, nan), std::invalid_argument);
  const Pose start = dubins_pose_at(a, path, 0);
  EXPECT_EQ(start.x, a.x);
  EXPECT_EQ(start.y, a.y);
  EXPECT_EQ(start.heading, a.heading);
}

TEST(DubinsPath, WordNames) {
  const char* names[] = {"LSL", "LSR", "RSL", "RSR", "RLR", "LRL"};
  for (std::size_t k = 0; k < kAllWords.size(); ++k) EXPECT_STREQ(to_string(kAllWords[k]), names[k]);
}

// ---------------------------------------------------------------------------------------------
// The lower bound phplan reports: a PH quintic whose curvature is certified <= 1/rho is (exactly)
// at least as long as the Dubins path for the same poses and rho. The radius is taken just below
// the curve's own smallest radius of curvature, where the bound is tightest.
TEST(DubinsLowerBound, CertifiedPHQuinticsAreNoShorter) {
  std::mt19937 rng(58);
  const std::array<std::array<double, 2>, 5> speed_factors = {{{1, 1}, {0.5, 0.5}, {2, 2}, {0.5, 2}, {2, 0.5}}};
  int certified = 0;
  double tightest_ratio = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 40; ++i) {
    const Pose from = random_pose(rng, 10), to = random_pose(rng, 10);
    const double distance = std::hypot(to.x - from.x, to.y - from.y);
    for (const auto& f : speed_factors) {
      const auto curve = hermite_least_energy(pose_hermite(from, to, f[0] * distance, f[1] * distance));
      const double kappa = max_abs_curvature_estimate(curve);
      for (double margin : {1e-6, 0.1}) {
        const double rho = 1 / (kappa * (1 + margin));
        if (!certify_curvature(curve, 1 / rho).certified) continue;
        ++certified;
        const Rational length = curve.convert<Rational>().arc_length();
        const double dubins = dubins_shortest_path(from, to, rho).length();
        EXPECT_GE(length, Rational(dubins * (1 - 1e-9))) << "pair " << i << ", rho " << rho;
        tightest_ratio = std::min(tightest_ratio, to_double(length) / dubins);
      }
    }
  }
  EXPECT_GE(certified, 100);
  RecordProperty("certified_cases", certified);
  RecordProperty("tightest_length_ratio", std::to_string(tightest_ratio));
}
