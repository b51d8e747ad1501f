// Scenario parsing and validation. CGAL is used here only for the exact polygon predicates
// (simplicity, collinearity, segment intersection, point in polygon); it stays confined to this
// translation unit. Start and goal clearances are decided in exact rational arithmetic (GMP),
// their distances rounded for messages with MPFR.
#include "scenario.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <mpfr.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <numbers>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_set>

namespace phplan {

// ---------------------------------------------------------------------------------------------
// InputError

namespace {
std::string compose(const std::string& path, const std::string& detail, const std::string& file) {
  if (!path.empty()) return path + ": " + detail;
  if (!file.empty()) return file + ": " + detail;
  return detail;
}
}  // namespace

InputError::InputError(std::string json_path, std::string detail, std::string file)
    : std::runtime_error(compose(json_path, detail, file)),
      path_(std::move(json_path)),
      detail_(std::move(detail)),
      file_(std::move(file)) {}

InputError::InputError(std::string message) : std::runtime_error(message), detail_(std::move(message)) {}

std::string InputError::with_file() const {
  if (file_.empty() || path_.empty()) return what();
  return file_ + ": " + what();
}

// ---------------------------------------------------------------------------------------------
// Strict JSON helpers

namespace {
// ASCII only: std::isalnum depends on the locale.
bool ascii_alnum(char c) { return (c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }
}  // namespace

namespace jsonio {

namespace {
bool is_identifier(std::string_view k) {
  if (k.empty()) return false;
  for (char c : k)
    if (!(ascii_alnum(c) || c == '_' || c == '-')) return false;
  return true;
}
const char* type_name(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}
std::string got(const json& j) { return std::string(" (got ") + type_name(j) + ")"; }
}  // namespace

std::string string_literal(std::string_view s) {
  // A document built in memory may hold invalid UTF-8, on which a strict dump() would throw.
  return json(std::string(s)).dump(-1, ' ', false, json::error_handler_t::replace);
}
std::string member(const std::string& parent, std::string_view key) {
  if (is_identifier(key)) return parent.empty() ? std::string(key) : parent + "." + std::string(key);
  return parent + "[" + string_literal(key) + "]";
}
std::string element(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}
std::string display(const std::string& path) { return path.empty() ? "(root)" : path; }

void fail(const std::string& path, const std::string& detail) { throw InputError(display(path), detail); }

const json& object(const json& j, const std::string& path) {
  if (!j.is_object()) fail(path, "expected an object" + got(j));
  return j;
}
const json& array(const json& j, const std::string& path) {
  if (!j.is_array()) fail(path, "expected an array" + got(j));
  return j;
}
void only_keys(const json& j, const std::string& path, std::initializer_list<std::string_view> allowed) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool ok = false;
    for (std::string_view a : allowed) ok = ok || it.key() == a;
    if (!ok) fail(member(path, it.key()), "unknown key");
  }
}
const json* optional(const json& j, std::string_view key) {
  auto it = j.find(std::string(key));
  return it == j.end() ? nullptr : &*it;
}
const json& required(const json& j, const std::string& path, std::string_view key) {
  const json* v = optional(j, key);
  if (!v) fail(member(path, key), "missing required key");
  return *v;
}
double finite_number(const json& j, const std::string& path) {
  if (!j.is_number()) fail(path, "expected a finite number" + got(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(path, "expected a finite number");
  return v;
}
std::string string(const json& j, const std::string& path) {
  if (!j.is_string()) fail(path, "expected a string" + got(j));
  return j.get<std::string>();
}
bool boolean(const json& j, const std::string& path) {
  if (!j.is_boolean()) fail(path, "expected true or false" + got(j));
  return j.get<bool>();
}
long integer(const json& j, const std::string& path) {
  if (j.is_number_integer() && j.get<long long>() >= std::numeric_limits<long>::min() &&
      j.get<long long>() <= std::numeric_limits<long>::max() &&
      (!j.is_number_unsigned() || j.get<unsigned long long>() <= static_cast<unsigned long long>(std::numeric_limits<long>::max())))
    return static_cast<long>(j.get<long long>());
  if (j.is_number_float()) {
    const double v = j.get<double>();
    if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 9.0e15) return static_cast<long>(v);
  }
  fail(path, "expected an integer" + (j.is_number() ? std::string() : got(j)));
}
Complex<double> pair(const json& j, const std::string& path, const char* what) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    fail(path, std::string("expected ") + what);
  return {finite_number(j[0], element(path, 0)), finite_number(j[1], element(path, 1))};
}

}  // namespace jsonio

// ---------------------------------------------------------------------------------------------
// Reading JSON text and files

namespace {

using json = nlohmann::json;

// Tracks the JSON path during parsing so duplicate keys and out-of-range numbers can be named.
class PathTracker {
 public:
  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
        start_element();
        frames_.push_back(Frame{false, -1, {}, {}});
        break;
      case json::parse_event_t::array_start:
        start_element();
        frames_.push_back(Frame{true, -1, {}, {}});
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!frames_.empty()) frames_.pop_back();
        break;
      case json::parse_event_t::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second) jsonio::fail(path(false), "duplicate key");
        break;
      }
      case json::parse_event_t::value:
        start_element();
        break;
    }
    return true;
  }
  // The path of the value being parsed (`pending`: the next, not yet reported array element).
  std::string path(bool pending) const {
    std::string p;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      if (f.is_array) {
        const long idx = f.index + ((pending && i + 1 == frames_.size()) ? 1 : 0);
        p = jsonio::element(p, static_cast<std::size_t>(std::max(idx, 0L)));
      } else {
        if (f.keys.empty()) break;
        p = jsonio::member(p, f.key);
      }
    }
    return p;
  }

 private:
  struct Frame {
    bool is_array;
    long index;
    std::string key;
    std::set<std::string> keys;
  };
  void start_element() {
    if (!frames_.empty() && frames_.back().is_array) ++frames_.back().index;
  }
  std::vector<Frame> frames_;
};

std::string strip_exception_prefix(const char* what) {
  std::string s = what;
  // "[json.exception.parse_error.101] parse error at line 3, column 4: ..." -> "parse error ..."
  if (!s.empty() && s[0] == '[') {
    const auto close = s.find("] ");
    if (close != std::string::npos) s = s.substr(close + 2);
  }
  return s;
}

}  // namespace

json parse_json_text(std::string_view text, const std::string& source) {
  auto tracker = std::make_shared<PathTracker>();
  json::parser_callback_t cb = [tracker](int depth, json::parse_event_t event, json& parsed) {
    return (*tracker)(depth, event, parsed);
  };
  try {
    return json::parse(text.begin(), text.end(), cb, /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const InputError& e) {
    throw InputError(e.json_path(), e.detail(), source);
  } catch (const json::parse_error& e) {
    throw InputError({}, "invalid JSON: " + strip_exception_prefix(e.what()) + " (byte " +
                             std::to_string(e.byte) + ")", source);
  } catch (const json::exception& e) {
    // e.g. out_of_range.406 "number overflow parsing '1e400'", which carries no position.
    throw InputError(jsonio::display(tracker->path(true)),
                     "invalid JSON: " + strip_exception_prefix(e.what()), source);
  }
}

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError({}, "cannot read: is a directory", path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({}, std::string("cannot open: ") + std::strerror(errno), path);
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw InputError({}, "read error", path);
  return buf.str();
}

json read_json_file(const std::string& path) { return parse_json_text(read_text_file(path), path); }

// ---------------------------------------------------------------------------------------------
// Scenario

namespace {

using namespace jsonio;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;
using Segment = K::Segment_2;

std::string num(double v) { return json(v).dump(); }

// `name` and UAV ids become file names: a portable character set, and neither "." nor "..",
// which name directories.
void require_file_name(const std::string& s, const std::string& path, const std::string& use) {
  bool ok = !s.empty() && s != "." && s != "..";
  for (char c : s) ok = ok && (ascii_alnum(c) || c == '.' || c == '_' || c == '-');
  if (!ok)
    fail(path, "must match [A-Za-z0-9._-]+ and not be \".\" or \"..\" (" + use + "; got " + string_literal(s) + ")");
}

double radians_from_degrees(double deg) {
  double r = std::fmod(deg, 360.0);  // exact
  if (r > 180.0) r -= 360.0;         // exact (Sterbenz)
  else if (r <= -180.0) r += 360.0;
  return r / 180.0 * std::numbers::pi;  // exact for 0, +-90, 180, +-45, ...
}

// A start or goal: the planar pose, and in a spatial scenario its altitude and flight-path angle.
struct PoseInput {
  Pose pose;
  double heading_deg = 0;
  std::optional<double> z;
  double climb_deg = 0;
};

PoseInput parse_pose(const json& j, const std::string& path) {
  object(j, path);
  only_keys(j, path, {"x", "y", "z", "heading_deg", "climb_deg"});
  PoseInput in;
  in.pose.x = finite_number(required(j, path, "x"), member(path, "x"));
  in.pose.y = finite_number(required(j, path, "y"), member(path, "y"));
  in.heading_deg = finite_number(required(j, path, "heading_deg"), member(path, "heading_deg"));
  in.pose.heading = radians_from_degrees(in.heading_deg);
  if (const json* z = optional(j, "z")) in.z = finite_number(*z, member(path, "z"));
  if (const json* c = optional(j, "climb_deg")) {
    if (!in.z) fail(member(path, "climb_deg"), "a flight-path angle needs an altitude: give \"z\" too");
    in.climb_deg = finite_number(*c, member(path, "climb_deg"));
  }
  return in;
}

double positive(const json& j, const std::string& path) {
  const double v = finite_number(j, path);
  if (!(v > 0)) fail(path, "must be > 0 (got " + num(v) + ")");
  return v;
}
double non_negative(const json& j, const std::string& path) {
  const double v = finite_number(j, path);
  if (!(v >= 0)) fail(path, "must be >= 0 (got " + num(v) + ")");
  return v == 0 ? 0.0 : v;  // -0 would print as "-0.0" in messages and reports
}
// A flight-path angle bound (max_climb_deg, max_descent_deg): degrees in the open (0, 90).
double angle_bound(const json& j, const std::string& path) {
  const double v = finite_number(j, path);
  if (!(v > 0 && v < 90)) fail(path, "must be in (0, 90) degrees (got " + num(v) + ")");
  return v;
}

std::string id_of(const json& j, const std::string& path) {
  const std::string id = string(required(j, path, "id"), member(path, "id"));
  if (id.empty()) fail(member(path, "id"), "must not be empty");
  return id;
}

// The first pair a < b (in index order) of coinciding vertices; sorting keeps it O(n log n).
std::optional<std::pair<std::size_t, std::size_t>> first_coinciding(const std::vector<Complex<double>>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return v[a].re < v[b].re || (v[a].re == v[b].re && v[a].im < v[b].im);
  });
  std::optional<std::pair<std::size_t, std::size_t>> first;
  for (std::size_t k = 1; k < order.size(); ++k) {
    const std::pair<std::size_t, std::size_t> ab{order[k - 1], order[k]};  // a < b: the sort is stable
    if (v[ab.first] == v[ab.second] && (!first || ab < *first)) first = ab;
  }
  return first;
}

// Adjacent edges (p, q), (q, r) overlap beyond their common vertex q.
bool folds_back(const Point& p, const Point& q, const Point& r) {
  return CGAL::collinear(p, q, r) && !CGAL::collinear_are_strictly_ordered_along_line(p, q, r);
}

// Naming the offending edges of a non-simple polygon tries every pair of edges; past this many
// vertices the message names none rather than take quadratic time.
constexpr std::size_t kMaxVerticesToNameEdges = 2048;

PolygonZone parse_polygon(const json& j, const std::string& path) {
  array(j, path);
  if (j.size() < 3) fail(path, "a polygon needs at least 3 vertices (got " + std::to_string(j.size()) + ")");
  PolygonZone zone;
  std::vector<Point> pts;
  for (std::size_t i = 0; i < j.size(); ++i) {
    zone.vertices.push_back(pair(j[i], element(path, i)));
    pts.emplace_back(zone.vertices.back().re, zone.vertices.back().im);
  }
  const std::size_t n = pts.size();
  if (const auto ab = first_coinciding(zone.vertices)) {
    const auto [a, b] = *ab;
    std::string msg = "not a simple polygon (vertices " + std::to_string(a) + " and " + std::to_string(b) + " coincide";
    if (a == 0 && b == n - 1) msg += "; do not repeat the closing vertex";
    fail(path, msg + ")");
  }
  bool all_collinear = true;
  for (std::size_t k = 2; k < n && all_collinear; ++k) all_collinear = CGAL::collinear(pts[0], pts[1], pts[k]);
  if (all_collinear) fail(path, "not a simple polygon (zero area: all vertices are collinear)");

  const CGAL::Polygon_2<K> poly(pts.begin(), pts.end());
  if (poly.is_simple()) return zone;
  if (n > kMaxVerticesToNameEdges) fail(path, "not a simple polygon");
  // Name a pair of offending edges; edge k joins vertices k and k+1 (mod n).
  auto edge = [&](std::size_t k) { return Segment(pts[k], pts[(k + 1) % n]); };
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      const std::string which = "edges " + std::to_string(a) + " and " + std::to_string(b);
      if (b == a + 1 || (a == 0 && b == n - 1)) {
        const std::size_t first = (b == a + 1) ? a : b;  // edges first, first+1 share a vertex
        if (folds_back(pts[first], pts[(first + 1) % n], pts[(first + 2) % n]))
          fail(path, "not a simple polygon (" + which + " overlap)");
        continue;
      }
      const Segment s = edge(a), t = edge(b);
      if (!CGAL::do_intersect(s, t)) continue;
      const auto o1 = CGAL::orientation(s.source(), s.target(), t.source());
      const auto o2 = CGAL::orientation(s.source(), s.target(), t.target());
      const auto o3 = CGAL::orientation(t.source(), t.target(), s.source());
      const auto o4 = CGAL::orientation(t.source(), t.target(), s.target());
      const bool proper = o1 != CGAL::COLLINEAR && o2 != CGAL::COLLINEAR && o3 != CGAL::COLLINEAR &&
                          o4 != CGAL::COLLINEAR && o1 != o2 && o3 != o4;
      fail(path, "not a simple polygon (" + which + (proper ? " cross)" : " touch)"));
    }
  fail(path, "not a simple polygon");
}

DiscZone parse_circle(const json& j, const std::string& path) {
  object(j, path);
  only_keys(j, path, {"center", "radius"});
  DiscZone d;
  d.center = pair(required(j, path, "center"), member(path, "center"));
  d.radius = positive(required(j, path, "radius"), member(path, "radius"));
  return d;
}

// ---- Start and goal clearance, decided exactly
//
// Every binary64 input is an exact dyadic rational, so squared distances are exact rationals and
// "distance < d_s" is decided without rounding; only the distance printed is rounded.

// How a point violates a zone's safety margin.
struct Encroachment {
  enum class Kind { inside, on_boundary, closer } kind;
  double distance = 0;  // closer: the exact distance rounded down, so it prints below the margin
};

// An MPFR number holding q rounded towards rnd. Intermediates get 128 bits, so that a distance
// that is a double (its square has at most 106 bits) comes out exactly.
struct BigFloat {
  mpfr_t v;
  BigFloat(const Rational& q, mpfr_rnd_t rnd) {
    mpfr_init2(v, 128);
    mpfr_set_q(v, q.get_mpq_t(), rnd);
  }
  ~BigFloat() { mpfr_clear(v); }
  BigFloat(const BigFloat&) = delete;
  BigFloat& operator=(const BigFloat&) = delete;
};

double sqrt_down(const Rational& q) {
  BigFloat r(q, MPFR_RNDD);
  mpfr_sqrt(r.v, r.v, MPFR_RNDD);
  return mpfr_get_d(r.v, MPFR_RNDD);
}

// sqrt(d2) - radius for d2 > radius^2, rounded down; computed as (d2 - radius^2) / (sqrt(d2) +
// radius), which does not cancel when the point is near the circle.
double distance_beyond_radius_down(const Rational& d2, double radius) {
  const Rational r(radius);
  BigFloat excess(d2 - r * r, MPFR_RNDD), denominator(d2, MPFR_RNDU);
  mpfr_sqrt(denominator.v, denominator.v, MPFR_RNDU);
  mpfr_add_d(denominator.v, denominator.v, radius, MPFR_RNDU);
  mpfr_div(excess.v, excess.v, denominator.v, MPFR_RNDD);
  return mpfr_get_d(excess.v, MPFR_RNDD);
}

Rational squared_distance_to_segment(const Complex<Rational>& p, const Complex<Rational>& a,
                                     const Complex<Rational>& b) {
  const Complex<Rational> e = b - a, v = p - a;
  const Rational along = dot(v, e), length2 = norm2(e);
  if (along <= 0) return norm2(v);
  if (along >= length2) return norm2(p - b);
  const Rational c = cross(e, v);
  return c * c / length2;
}

// True only when the box [lo, hi] is certainly farther than margin from p along an axis; exact
// though computed in doubles: rounding is monotone, so fl(u - w) > m (a double) implies u - w > m.
bool box_beyond(const Complex<double>& p, const Complex<double>& lo, const Complex<double>& hi, double margin) {
  return lo.re - p.re > margin || p.re - hi.re > margin || lo.im - p.im > margin || p.im - hi.im > margin;
}

// Where a point lies against a zone's footprint (its horizontal projection against the planar
// zone). Outside, the horizontal distance is sqrt(q) - r: for a disc q is the squared distance to
// the centre and r the radius, for a polygon q the squared distance to the nearest edge and r = 0;
// q is absent when the point is certainly farther than the margin.
struct Horizontal {
  enum class Side { interior, boundary, outside } side;
  std::optional<Rational> q;
  double r = 0;
};
Horizontal on_side(Horizontal::Side side) { return {side, std::nullopt, 0.0}; }

Horizontal horizontal(const Complex<double>& p, const DiscZone& disc, double /*margin*/) {
  Rational d2 = norm2(convert<Rational>(p) - convert<Rational>(disc.center));
  const Rational radius(disc.radius);
  const int side = cmp(d2, radius * radius);
  if (side < 0) return on_side(Horizontal::Side::interior);
  if (side == 0) return on_side(Horizontal::Side::boundary);
  return {Horizontal::Side::outside, std::move(d2), disc.radius};
}

Horizontal horizontal(const Complex<double>& p, const PolygonZone& zone, double margin) {
  const auto& v = zone.vertices;
  Complex<double> lo = v[0], hi = v[0];
  for (const auto& q : v) {
    lo = {std::min(lo.re, q.re), std::min(lo.im, q.im)};
    hi = {std::max(hi.re, q.re), std::max(hi.im, q.im)};
  }
  if (box_beyond(p, lo, hi, margin)) return on_side(Horizontal::Side::outside);

  std::vector<Point> pts;
  for (const auto& q : v) pts.emplace_back(q.re, q.im);
  switch (CGAL::bounded_side_2(pts.begin(), pts.end(), Point(p.re, p.im), K())) {
    case CGAL::ON_BOUNDED_SIDE: return on_side(Horizontal::Side::interior);
    case CGAL::ON_BOUNDARY: return on_side(Horizontal::Side::boundary);
    case CGAL::ON_UNBOUNDED_SIDE: break;
  }
  const Complex<Rational> exact_p = convert<Rational>(p);
  std::optional<Rational> nearest2;  // over the edges that may be within the margin
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Complex<double>& a = v[k];
    const Complex<double>& b = v[(k + 1) % v.size()];
    const Complex<double> edge_lo{std::min(a.re, b.re), std::min(a.im, b.im)};
    const Complex<double> edge_hi{std::max(a.re, b.re), std::max(a.im, b.im)};
    if (box_beyond(p, edge_lo, edge_hi, margin)) continue;
    Rational d2 = squared_distance_to_segment(exact_p, convert<Rational>(a), convert<Rational>(b));
    if (!nearest2 || d2 < *nearest2) nearest2 = std::move(d2);
  }
  return {Horizontal::Side::outside, std::move(nearest2), 0.0};
}

// (sqrt(q) - r)^2 < bound2, for sqrt(q) > r >= 0 and bound2 > 0, decided exactly: sqrt(q) < r +
// sqrt(bound2) iff q - r^2 - bound2 < 2 r sqrt(bound2).
bool horizontal_within(const Rational& q, double r, const Rational& bound2) {
  const Rational radius(r), excess = q - radius * radius - bound2;
  if (excess < 0) return true;
  return r > 0 && excess * excess < 4 * radius * radius * bound2;
}

double rational_down(const Rational& q) {
  BigFloat v(q, MPFR_RNDD);
  return mpfr_get_d(v.v, MPFR_RNDD);
}

// sqrt(h^2 + v^2) rounded down, for h >= 0 rounded down and v exact.
double hypot_down(double h, const Rational& v) {
  BigFloat sum(v * v, MPFR_RNDD), h2(Rational(h), MPFR_RNDD);
  mpfr_sqr(h2.v, h2.v, MPFR_RNDD);
  mpfr_add(sum.v, sum.v, h2.v, MPFR_RNDD);
  mpfr_sqrt(sum.v, sum.v, MPFR_RNDD);
  return mpfr_get_d(sum.v, MPFR_RNDD);
}

// How the point (p, z) violates the margin of the closed prism over `zone` between the
// altitudes: its distance is the hypotenuse of the horizontal distance to the footprint and the
// vertical one to [floor, ceiling] (the prism is their product). A planar scenario is z = 0
// against unbounded altitudes: the planar distance.
template <class Footprint>
std::optional<Encroachment> encroachment(const Complex<double>& p, double z, const Footprint& zone,
                                         const AltitudeRange& altitude, double margin) {
  const Horizontal h = horizontal(p, zone, margin);
  const Rational vertical = z < altitude.floor     ? Rational(altitude.floor) - Rational(z)
                            : z > altitude.ceiling ? Rational(z) - Rational(altitude.ceiling)
                                                   : Rational(0);
  const Rational margin2 = Rational(margin) * Rational(margin);
  if (vertical == 0) {
    if (h.side == Horizontal::Side::interior && altitude.floor < z && z < altitude.ceiling)
      return Encroachment{Encroachment::Kind::inside};
    if (h.side != Horizontal::Side::outside)
      return margin > 0 ? std::optional(Encroachment{Encroachment::Kind::on_boundary}) : std::nullopt;
    if (!h.q || !horizontal_within(*h.q, h.r, margin2)) return std::nullopt;
    return Encroachment{Encroachment::Kind::closer,
                        h.r > 0 ? distance_beyond_radius_down(*h.q, h.r) : sqrt_down(*h.q)};
  }
  const Rational bound2 = margin2 - vertical * vertical;  // what the horizontal distance may use
  if (!(bound2 > 0)) return std::nullopt;
  if (h.side != Horizontal::Side::outside) return Encroachment{Encroachment::Kind::closer, rational_down(vertical)};
  if (!h.q || !horizontal_within(*h.q, h.r, bound2)) return std::nullopt;
  const double across = h.r > 0 ? distance_beyond_radius_down(*h.q, h.r) : sqrt_down(*h.q);
  return Encroachment{Encroachment::Kind::closer, hypot_down(across, vertical)};
}

// Six significant digits, or all of them when six would round up to the margin.
std::string distance_text(double distance, double margin) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, distance, std::chars_format::general, 6).ptr;
  double shown = 0;
  std::from_chars(buf, end, shown);
  return shown < margin ? std::string(buf, end) : num(distance);
}

// A start or goal inside a zone, or closer to it than d_s, makes every path unsafe: bad input.
void require_safe_ends(const Scenario& sc) {
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) {
    const UavSpec& u = sc.uavs[i];
    struct End {
      const char* which;
      Complex<double> point;
      double z;
    };
    for (const End& end : {End{"start", {u.start.x, u.start.y}, u.start_z}, End{"goal", {u.goal.x, u.goal.y}, u.goal_z}}) {
      const char* which = end.which;
      for (std::size_t j = 0; j < sc.zones.size(); ++j) {
        const AltitudeRange altitude = j < sc.zone_altitudes.size() ? sc.zone_altitudes[j] : AltitudeRange{};
        const auto e = std::visit(
            [&](const auto& zone) { return encroachment(end.point, end.z, zone, altitude, u.safety_margin); }, sc.zones[j]);
        if (!e) continue;
        const std::string zone = "zone " + string_literal(sc.zone_ids[j]);
        const std::string closer = ", closer than its safety_margin " + num(u.safety_margin);
        std::string where;
        switch (e->kind) {
          case Encroachment::Kind::inside: where = "inside " + zone; break;
          case Encroachment::Kind::on_boundary: where = "on the boundary of " + zone + closer; break;
          case Encroachment::Kind::closer:
            where = distance_text(e->distance, u.safety_margin) + " from " + zone + closer;
            break;
        }
        fail(member(element("uavs", i), which),
             "UAV " + string_literal(u.id) + " " + which + " is " + where + " (no path can be safe)");
      }
    }
  }
}

}  // namespace

ZoneList parse_zones(const nlohmann::json& zs) {
  array(zs, "zones");
  ZoneList list;
  std::unordered_set<std::string> zone_ids;
  for (std::size_t j = 0; j < zs.size(); ++j) {
    const std::string p = element("zones", j);
    const json& z = object(zs[j], p);
    only_keys(z, p, {"id", "polygon", "circle", "floor", "ceiling"});
    const std::string id = id_of(z, p);
    if (!zone_ids.insert(id).second) fail(member(p, "id"), "duplicate id " + string_literal(id));
    const json* poly = optional(z, "polygon");
    const json* circ = optional(z, "circle");
    if (poly && circ) fail(p, "a zone has exactly one of \"polygon\" and \"circle\" (got both)");
    if (!poly && !circ) fail(p, "a zone has exactly one of \"polygon\" and \"circle\" (got neither)");
    if (poly) list.zones.emplace_back(parse_polygon(*poly, member(p, "polygon")));
    else list.zones.emplace_back(parse_circle(*circ, member(p, "circle")));
    list.ids.push_back(id);
    AltitudeRange altitude;
    if (const json* f = optional(z, "floor")) altitude.floor = finite_number(*f, member(p, "floor"));
    if (const json* c = optional(z, "ceiling")) altitude.ceiling = finite_number(*c, member(p, "ceiling"));
    if (!(altitude.floor < altitude.ceiling))
      fail(member(p, "ceiling"), "must be above the floor " + num(altitude.floor) + " (got " + num(altitude.ceiling) + ")");
    list.altitudes.push_back(altitude);
  }
  return list;
}

Scenario parse_scenario(const nlohmann::json& doc, UnsafeEnds ends) {
  const std::string root;
  object(doc, root);
  only_keys(doc, root, {"name", "defaults", "uavs", "zones", "separation"});
  Scenario sc;

  sc.name = string(required(doc, root, "name"), "name");
  require_file_name(sc.name, "name", "it names the output files");

  // Spatial when any pose has z or any zone a floor or ceiling (scenario.md); `spatial_because`
  // names the first such value, for the messages that need it.
  std::optional<std::string> spatial_because;
  const json* uavs_json = optional(doc, "uavs");
  if (uavs_json && uavs_json->is_array())
    for (std::size_t i = 0; i < uavs_json->size() && !spatial_because; ++i)
      for (const char* end : {"start", "goal"}) {
        const json& u = (*uavs_json)[i];
        const json* pose = u.is_object() ? optional(u, end) : nullptr;
        if (pose && pose->is_object() && optional(*pose, "z")) {
          spatial_because = member(member(element("uavs", i), end), "z");
          break;
        }
      }
  const json* zones_json = optional(doc, "zones");
  if (!spatial_because && zones_json && zones_json->is_array())
    for (std::size_t j = 0; j < zones_json->size() && !spatial_because; ++j)
      for (const char* key : {"floor", "ceiling"}) {
        const json& z = (*zones_json)[j];
        if (z.is_object() && optional(z, key)) {
          spatial_because = member(element("zones", j), key);
          break;
        }
      }
  sc.spatial = spatial_because.has_value();
  // The spatial keys of a UAV or of defaults, in a planar scenario: an error, not silently unused.
  const auto spatial_key = [&](const json& j, const std::string& path, std::string_view key) -> const json* {
    const json* v = optional(j, key);
    if (v && !sc.spatial)
      fail(member(path, key), "applies to spatial scenarios only (no pose has \"z\" and no zone a floor or ceiling)");
    return v;
  };

  std::optional<double> default_rho, default_ds, default_speed, default_climb, default_descent;
  if (const json* d = optional(doc, "defaults")) {
    object(*d, "defaults");
    only_keys(*d, "defaults", {"min_turn_radius", "safety_margin", "speed", "max_climb_deg", "max_descent_deg"});
    if (const json* v = optional(*d, "min_turn_radius")) default_rho = positive(*v, "defaults.min_turn_radius");
    if (const json* v = optional(*d, "safety_margin")) default_ds = non_negative(*v, "defaults.safety_margin");
    if (const json* v = optional(*d, "speed")) default_speed = positive(*v, "defaults.speed");
    if (const json* v = spatial_key(*d, "defaults", "max_climb_deg")) default_climb = angle_bound(*v, "defaults.max_climb_deg");
    if (const json* v = spatial_key(*d, "defaults", "max_descent_deg"))
      default_descent = angle_bound(*v, "defaults.max_descent_deg");
  }

  const json& uavs = array(required(doc, root, "uavs"), "uavs");
  if (uavs.empty()) fail("uavs", "needs at least one UAV");
  std::unordered_set<std::string> uav_ids;
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    const std::string p = element("uavs", i);
    const json& u = object(uavs[i], p);
    only_keys(u, p, {"id", "start", "goal", "min_turn_radius", "safety_margin", "speed", "arrival_offset", "max_climb_deg",
                     "max_descent_deg"});
    UavSpec spec;
    spec.id = string(required(u, p, "id"), member(p, "id"));
    require_file_name(spec.id, member(p, "id"), "it names the trajectory file <id>.csv");
    if (!uav_ids.insert(spec.id).second) fail(member(p, "id"), "duplicate id " + string_literal(spec.id));
    if (const json* v = spatial_key(u, p, "max_climb_deg")) spec.max_climb_deg = angle_bound(*v, member(p, "max_climb_deg"));
    else if (default_climb) spec.max_climb_deg = *default_climb;
    if (const json* v = spatial_key(u, p, "max_descent_deg"))
      spec.max_descent_deg = angle_bound(*v, member(p, "max_descent_deg"));
    else if (default_descent) spec.max_descent_deg = *default_descent;
    for (const char* end : {"start", "goal"}) {
      const std::string ep = member(p, end);
      const PoseInput in = parse_pose(required(u, p, end), ep);
      if (sc.spatial && !in.z) fail(member(ep, "z"), "missing: the scenario is spatial (" + *spatial_because + " is given)");
      if (in.climb_deg > spec.max_climb_deg || in.climb_deg < -spec.max_descent_deg)
        fail(member(ep, "climb_deg"), num(in.climb_deg) + " is outside the UAV's flight-path angle bounds [-" +
                                          num(spec.max_descent_deg) + ", " + num(spec.max_climb_deg) + "]");
      const bool is_start = end == std::string_view("start");
      (is_start ? spec.start : spec.goal) = in.pose;
      (is_start ? spec.start_heading_deg : spec.goal_heading_deg) = in.heading_deg;
      (is_start ? spec.start_z : spec.goal_z) = in.z.value_or(0.0) == 0 ? 0.0 : *in.z;
      (is_start ? spec.start_climb_deg : spec.goal_climb_deg) = in.climb_deg == 0 ? 0.0 : in.climb_deg;
    }
    if (const json* v = optional(u, "min_turn_radius")) spec.min_turn_radius = positive(*v, member(p, "min_turn_radius"));
    else if (default_rho) spec.min_turn_radius = *default_rho;
    else fail(member(p, "min_turn_radius"), "missing (and no defaults.min_turn_radius)");
    if (const json* v = optional(u, "safety_margin")) spec.safety_margin = non_negative(*v, member(p, "safety_margin"));
    else if (default_ds) spec.safety_margin = *default_ds;
    else fail(member(p, "safety_margin"), "missing (and no defaults.safety_margin)");
    if (const json* v = optional(u, "speed")) spec.speed = positive(*v, member(p, "speed"));
    else if (default_speed) spec.speed = *default_speed;
    spec.speed_given = optional(u, "speed") || default_speed;
    if (const json* v = optional(u, "arrival_offset")) {
      spec.arrival_offset = non_negative(*v, member(p, "arrival_offset"));
      spec.arrival_offset_given = true;
    }
    sc.uavs.push_back(std::move(spec));
  }

  if (zones_json) {
    ZoneList zones = parse_zones(*zones_json);
    sc.zones = std::move(zones.zones);
    sc.zone_ids = std::move(zones.ids);
    sc.zone_altitudes = std::move(zones.altitudes);
  }
  // The paper's d_s > rho is about passing zones; without any it says nothing.
  if (!sc.zones.empty())
    for (std::size_t i = 0; i < sc.uavs.size(); ++i) {
      const UavSpec& spec = sc.uavs[i];
      if (spec.safety_margin <= spec.min_turn_radius)
        sc.warnings.push_back(element("uavs", i) + " (" + string_literal(spec.id) + "): safety_margin " +
                              num(spec.safety_margin) + " <= min_turn_radius " + num(spec.min_turn_radius) +
                              "; the seed paper asks d_s > rho (its eq. 18)");
    }

  if (const json* s = optional(doc, "separation")) sc.separation = non_negative(*s, "separation");
  if (ends == UnsafeEnds::reject) require_safe_ends(sc);
  return sc;
}

std::vector<Prism> Scenario::prisms() const {
  std::vector<Prism> out;
  out.reserve(zones.size());
  for (std::size_t j = 0; j < zones.size(); ++j)
    out.push_back({zones[j], j < zone_altitudes.size() ? zone_altitudes[j] : AltitudeRange{}});
  return out;
}

bool Scenario::speeds_given() const {
  return std::any_of(uavs.begin(), uavs.end(), [](const UavSpec& u) { return u.speed_given; });
}

bool Scenario::has_arrival_schedule() const {
  return speeds_given() || std::any_of(uavs.begin(), uavs.end(), [](const UavSpec& u) { return u.arrival_offset_given; });
}

bool apply_speed_option(Scenario& scenario, double speed) {
  if (scenario.speeds_given()) return false;
  for (UavSpec& u : scenario.uavs) u.speed = speed;
  return true;
}

Scenario load_scenario(const std::string& path, UnsafeEnds ends) {
  return load_json_file(path, [ends](const nlohmann::json& doc) { return parse_scenario(doc, ends); });
}

}  // namespace phplan
