// The Dubins construction in normalised coordinates (Shkel & Lumelsky 2001): the start at the
// origin with heading alpha, the goal at (d, 0) with heading beta, d = D / rho, radius 1. Each
// word follows from its two end circles; words starting with R are the mirror images (alpha,
// beta) -> (-alpha, -beta) of those starting with L, with the same segment lengths.
#include "dubins.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace phplan {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2 * std::numbers::pi;

// Normalised distance (in radii) or angle within which a boundary case is taken the way that
// gives the shorter path (see dubins.h).
constexpr double kBorderline = 1e-12;

// An arc's turning angle from its unreduced value: in [0, 2 pi), where a value just below 2 pi
// is the rounding residue of a zero turn.
double turning_angle(double angle) {
  double reduced = std::fmod(angle, kTwoPi);
  if (reduced < 0) reduced += kTwoPi;
  return reduced >= kTwoPi - kBorderline ? 0.0 : reduced;
}

// A heading reduced to about [-pi, pi], 2 pi split in two parts so that unreduced headings
// (many turns) keep their accuracy.
double reduced_heading(double heading) {
  constexpr double kTwoPiLow = 2.4492935982947064e-16;  // 2 pi - kTwoPi (kTwoPi is rounded)
  const double turns = std::nearbyint(heading / kTwoPi);
  return std::fma(-turns, kTwoPi, heading) - turns * kTwoPiLow;
}

struct Normalised {
  double d, alpha, beta;
};

void require_finite(const Pose& pose, const char* name) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.heading))
    throw std::invalid_argument(std::string(name) + ": expected finite x, y and heading");
}

Normalised normalise(const Pose& from, const Pose& to, double rho) {
  require_finite(from, "from");
  require_finite(to, "to");
  if (!std::isfinite(rho) || rho <= 0) throw std::invalid_argument("rho: expected a finite number > 0");
  const double dx = to.x - from.x, dy = to.y - from.y;
  const double d = std::hypot(dx, dy) / rho;
  if (!std::isfinite(d)) throw std::invalid_argument("to: the distance from `from` in turn radii overflows");
  const double theta = d == 0 ? 0.0 : std::atan2(dy, dx);
  return {d, reduced_heading(from.heading) - theta, reduced_heading(to.heading) - theta};
}

using Segments = std::array<double, 3>;  // normalised: radius 1

// Left circles of start and goal (centres (-sin a, cos a) and (d - sin b, cos b)); the straight
// is their outer tangent. Always exists.
Segments left_straight_left(double d, double a, double b) {
  const double dx = d + std::sin(a) - std::sin(b), dy = std::cos(b) - std::cos(a);
  const double straight = std::hypot(dx, dy);
  // A straight of (nearly) zero length has no direction: take the start heading, so the whole
  // turn is the last arc.
  const double direction = straight <= kBorderline ? a : std::atan2(dy, dx);
  return {turning_angle(direction - a), straight, turning_angle(b - direction)};
}

// Left circle of the start, right circle of the goal (centre (d + sin b, -cos b)); the straight
// is their inner tangent, which exists when the centres are at least 2 apart.
std::optional<Segments> left_straight_right(double d, double a, double b) {
  const double dx = d + std::sin(a) + std::sin(b), dy = -std::cos(a) - std::cos(b);
  const double centres = std::hypot(dx, dy);
  if (centres < 2 - kBorderline) return std::nullopt;
  // Near tangency the straight grows like the square root of the gap (1e-16 -> 2e-8) and turns
  // the last arc back by half of it, possibly into a full turn: within kBorderline the circles
  // touch. The length is unchanged to third order in the straight (or loses that full turn).
  const double straight = centres <= 2 + kBorderline ? 0.0 : std::sqrt(centres - 2) * std::sqrt(centres + 2);
  const double direction = std::atan2(dy, dx) + std::atan2(2.0, straight);
  return Segments{turning_angle(direction - a), straight, turning_angle(direction - b)};
}

// Left circles of start and goal joined by a right circle touching both: its centre is at
// distance 2 from theirs, which needs the centres at most 4 apart. Of the two such circles this
// is the one giving a middle arc of pi + 2 * half_angle >= pi.
std::optional<Segments> left_right_left(double d, double a, double b) {
  const double dx = d + std::sin(a) - std::sin(b), dy = std::cos(b) - std::cos(a);
  const double centres = std::hypot(dx, dy);
  if (centres > 4 + kBorderline) return std::nullopt;
  // The angle at a goal-circle centre between the centre line and the middle circle's centre.
  const double half_angle = std::acos(std::min(1.0, centres / 4));
  const double direction = std::atan2(dy, dx);
  return Segments{turning_angle(direction - a + kPi / 2 + half_angle), kPi + 2 * half_angle,
                  turning_angle(b - direction + kPi / 2 + half_angle)};
}

std::optional<Segments> normalised_word(const Normalised& n, DubinsWord word) {
  switch (word) {
    case DubinsWord::LSL: return left_straight_left(n.d, n.alpha, n.beta);
    case DubinsWord::RSR: return left_straight_left(n.d, -n.alpha, -n.beta);
    case DubinsWord::LSR: return left_straight_right(n.d, n.alpha, n.beta);
    case DubinsWord::RSL: return left_straight_right(n.d, -n.alpha, -n.beta);
    case DubinsWord::LRL: return left_right_left(n.d, n.alpha, n.beta);
    case DubinsWord::RLR: return left_right_left(n.d, -n.alpha, -n.beta);
  }
  throw std::invalid_argument("word: not a DubinsWord");
}

std::optional<DubinsPath> scaled(const std::optional<Segments>& segments, DubinsWord word, double rho) {
  if (!segments) return std::nullopt;
  return DubinsPath{word, {(*segments)[0] * rho, (*segments)[1] * rho, (*segments)[2] * rho}, rho};
}

// The pose after one piece of length `length`: 'S' straight, 'L' / 'R' an arc of radius rho.
Pose advance(const Pose& pose, char piece, double length, double rho) {
  if (piece == 'S') return {pose.x + length * std::cos(pose.heading), pose.y + length * std::sin(pose.heading), pose.heading};
  const double turn = (piece == 'L' ? 1.0 : -1.0) * length / rho;
  // Along the chord: accurate for short arcs, where centre-based formulas cancel.
  const double chord = 2 * rho * std::sin(length / (2 * rho));
  const double chord_direction = pose.heading + turn / 2;
  return {pose.x + chord * std::cos(chord_direction), pose.y + chord * std::sin(chord_direction), pose.heading + turn};
}

}  // namespace

const char* to_string(DubinsWord word) {
  switch (word) {
    case DubinsWord::LSL: return "LSL";
    case DubinsWord::LSR: return "LSR";
    case DubinsWord::RSL: return "RSL";
    case DubinsWord::RSR: return "RSR";
    case DubinsWord::RLR: return "RLR";
    case DubinsWord::LRL: return "LRL";
  }
  throw std::invalid_argument("word: not a DubinsWord");
}

double DubinsPath::length() const { return segment_lengths[0] + segment_lengths[1] + segment_lengths[2]; }

std::optional<DubinsPath> dubins_path(const Pose& from, const Pose& to, double rho, DubinsWord word) {
  return scaled(normalised_word(normalise(from, to, rho), word), word, rho);
}

DubinsPath dubins_shortest_path(const Pose& from, const Pose& to, double rho) {
  const Normalised n = normalise(from, to, rho);
  std::optional<DubinsPath> best;
  for (DubinsWord word : kDubinsWords) {
    const auto path = scaled(normalised_word(n, word), word, rho);
    if (path && (!best || path->length() < best->length())) best = path;
  }
  return *best;  // LSL always exists
}

Pose dubins_pose_at(const Pose& from, const DubinsPath& path, double s) {
  if (!std::isfinite(path.rho) || path.rho <= 0) throw std::invalid_argument("path.rho: expected a finite number > 0");
  if (!(s >= 0 && s <= path.length())) throw std::invalid_argument("s: expected a number in [0, path.length()]");
  const char* pieces = to_string(path.word);
  Pose pose = from;
  // Pieces end at the partial sums of length(), so s = length() flies every piece in full even
  // where a short arc is below the rounding of a long straight.
  double start = 0;
  for (int k = 0; k < 3; ++k) {
    const double end = start + path.segment_lengths[k];
    if (s < end) return advance(pose, pieces[k], s - start, path.rho);
    pose = advance(pose, pieces[k], path.segment_lengths[k], path.rho);
    start = end;
  }
  return pose;
}

}  // namespace phplan
