#include "report.h"

#include "measures.h"
#include "ph_chain.h"
#include "spatial_chain.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

namespace phplan {

namespace {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

// ---------------------------------------------------------------------------------------------
// Writing

// The exact rational length, rounded to nearest (GMP's get_d truncates).
double exact_length(std::span<const PHQuintic<double>> segments) { return round_to_nearest(chain_length(segments)); }

template <class J>
J number(double x) {
  if (std::isfinite(x)) return J(x);
  if (std::isnan(x)) return J("NaN");
  return J(x > 0 ? "Infinity" : "-Infinity");
}
template <class J>
J point(const Complex<double>& z) {
  return J::array({number<J>(z.re), number<J>(z.im)});
}
template <class J>
J point(const Vec3<double>& p) {
  return J::array({number<J>(p.x), number<J>(p.y), number<J>(p.z)});
}
template <class J>
J quaternion(const Quaternion<double>& q) {
  return J::array({number<J>(q.a), number<J>(q.x), number<J>(q.y), number<J>(q.z)});
}

// The witness and the effort of a curvature or climb certificate, into j.
template <class J, class Certificate>
void proof_json(J& j, const Certificate& c) {
  if (c.witness_t) j["witness_t"] = number<J>(*c.witness_t);
  if (c.witness_exact) j["witness_t_exact"] = *c.witness_exact;
  if (c.cusp) j["cusp"] = true;
  if (c.segment) j["segment"] = *c.segment;
  j["nodes"] = c.nodes;
  j["exact_fallback"] = c.exact_fallback;
}

template <class J>
J curvature_json(const CurvatureCertificate& c) {
  J j = J::object();
  j["lower"] = number<J>(c.lower);
  j["upper"] = number<J>(c.upper);
  j["limit"] = number<J>(c.limit);
  j["certified"] = c.certified;
  proof_json(j, c);
  return j;
}

template <class J>
J clearance_json(const ClearanceCertificate& c, const std::optional<std::string>& nearest) {
  J j = J::object();
  j["lower"] = number<J>(c.lower);
  j["upper"] = number<J>(c.upper);
  j["required"] = number<J>(c.required);
  if (nearest) j["nearest_zone"] = *nearest;
  j["certified"] = c.certified;
  if (c.witness_t) j["witness_t"] = number<J>(*c.witness_t);
  if (c.witness_exact) j["witness_t_exact"] = *c.witness_exact;
  if (c.segment) j["segment"] = *c.segment;
  j["nodes"] = c.nodes;
  j["exact_fallback"] = c.exact_fallback;
  return j;
}

template <class J>
J climb_json(const ClimbCertificate& c) {
  J j = J::object();
  j["lower"] = number<J>(c.lower);
  j["upper"] = number<J>(c.upper);
  j["limits"] = J::array({number<J>(-c.max_descent_deg), number<J>(c.max_climb_deg)});
  j["certified"] = c.certified;
  j["lowest"] = number<J>(c.lowest);
  j["highest"] = number<J>(c.highest);
  proof_json(j, c);
  return j;
}

template <class J>
J separation_json(const SeparationCertificate& c, const std::optional<std::pair<std::string, std::string>>& pair) {
  J j = J::object();
  j["lower"] = number<J>(c.lower);
  j["upper"] = number<J>(c.upper);
  j["required"] = number<J>(c.required);
  if (pair) j["pair"] = J::array({pair->first, pair->second});
  j["certified"] = c.certified;
  if (c.witness_time) j["witness_time"] = number<J>(*c.witness_time);
  if (c.witness_s) j["witness_s"] = number<J>(*c.witness_s);
  j["nodes"] = c.nodes;
  j["exact_fallback"] = c.exact_fallback;
  return j;
}

template <class J>
J paper_offset_json(const PaperOffsetReport& p) {
  J j = J::object();
  j["offset"] = number<J>(p.offset);
  j["crosses"] = p.result.crosses;
  if (p.zone_id) j["zone"] = *p.zone_id;
  if (p.result.crosses) j["side"] = p.result.side;
  if (p.result.t) j["t"] = number<J>(*p.result.t);
  return j;
}

template <class J>
J search_json(const SearchReport& s) {
  J j = J::object();
  j["grid_points"] = s.grid_points;
  j["feasible_points"] = s.feasible_points;
  if (s.feasible_lengths)
    j["feasible_lengths"] = J::array({number<J>(s.feasible_lengths->first), number<J>(s.feasible_lengths->second)});
  return j;
}

// start, preimage, bezier and length of one curve, into j.
template <class J>
void curve_json(J& j, const PHQuintic<double>& curve) {
  j["start"] = point<J>(curve.start());
  const auto& w = curve.preimage();
  J pre = J::object();
  pre["w0"] = point<J>(w[0]);
  pre["w1"] = point<J>(w[1]);
  pre["w2"] = point<J>(w[2]);
  j["preimage"] = std::move(pre);
  J bez = J::array();
  for (const auto& p : curve.control_points()) bez.push_back(point<J>(p));
  j["bezier"] = std::move(bez);
  j["length"] = number<J>(exact_length(std::span(&curve, 1)));
}

// A spatial curve (report.md, "Spatial paths"): start [x, y, z], preimage {A0, A1, A2} as
// [a, ax, ay, az], and the derived 3D bezier and exact length.
template <class J>
void curve_json(J& j, const SpatialPHQuintic<double>& curve) {
  j["start"] = point<J>(curve.start());
  const auto& a = curve.preimage();
  J pre = J::object();
  pre["A0"] = quaternion<J>(a[0]);
  pre["A1"] = quaternion<J>(a[1]);
  pre["A2"] = quaternion<J>(a[2]);
  j["preimage"] = std::move(pre);
  J bez = J::array();
  for (const auto& p : curve.control_points()) bez.push_back(point<J>(p));
  j["bezier"] = std::move(bez);
  j["length"] = number<J>(round_to_nearest(curve.convert<Rational>().arc_length()));
}

// The path, single-quintic form or `segments`, planar or spatial alike.
template <class J, class Curve>
void path_json(J& j, const UavReport& u, std::span<const Curve> path, double length) {
  if (path.size() == 1) {
    curve_json(j, path.front());
    return;
  }
  j["start"] = point<J>(path.front().start());
  J segments = J::array();
  for (std::size_t k = 0; k < path.size(); ++k) {
    J seg = J::object();
    curve_json(seg, path[k]);
    if (k < u.segment_certificates.size()) {
      const SegmentReport& c = u.segment_certificates[k];
      if (c.curvature) seg["curvature"] = curvature_json<J>(*c.curvature);
      if (c.clearance) seg["clearance"] = clearance_json<J>(*c.clearance, c.nearest_zone_id);
      if (c.climb) seg["climb"] = climb_json<J>(*c.climb);
    }
    segments.push_back(std::move(seg));
  }
  j["segments"] = std::move(segments);
  j["length"] = number<J>(length);
}

template <class J>
J uav_json(const UavReport& u) {
  J j = J::object();
  j["id"] = u.id;
  if (u.status) j["status"] = *u.status;
  if (u.reason) j["reason"] = *u.reason;
  if (u.c0) j["c0"] = number<J>(*u.c0);
  if (u.c5) j["c5"] = number<J>(*u.c5);
  const bool spatial = !u.spatial_segments.empty();
  const double length = spatial ? round_to_nearest(spatial_chain_length(u.spatial_segments)) : exact_length(u.segments);
  if (spatial) path_json(j, u, std::span<const SpatialPHQuintic<double>>(u.spatial_segments), length);
  else path_json(j, u, std::span<const PHQuintic<double>>(u.segments), length);
  if (u.speed) j["speed"] = number<J>(*u.speed);
  if (u.arrival_time) j["arrival_time"] = number<J>(*u.arrival_time);
  if (u.end_error) j["end_error"] = number<J>(*u.end_error);
  if (u.dubins_length) {
    j["dubins_length"] = number<J>(*u.dubins_length);
    j["length_over_dubins"] = number<J>(length / *u.dubins_length);
  }
  if (u.length_bound) {
    j["length_bound"] = number<J>(*u.length_bound);
    j["length_over_bound"] = number<J>(length / *u.length_bound);
  }
  if (u.common_length_deviation) j["common_length_deviation"] = number<J>(*u.common_length_deviation);
  if (u.curvature) j["curvature"] = curvature_json<J>(*u.curvature);
  if (u.clearance) j["clearance"] = clearance_json<J>(*u.clearance, u.nearest_zone_id);
  if (u.climb) j["climb"] = climb_json<J>(*u.climb);
  if (u.paper_offset_test) j["paper_offset_test"] = paper_offset_json<J>(*u.paper_offset_test);
  if (u.search) j["search"] = search_json<J>(*u.search);
  return j;
}

template <class J>
J report_json(const PlanReport& r) {
  J j = J::object();
  j["scenario"] = r.scenario;
  if (r.mode) j["mode"] = *r.mode;
  j["status"] = r.status;
  if (r.reason) j["reason"] = *r.reason;
  if (r.common_length) j["common_length"] = number<J>(*r.common_length);
  if (r.arrival_time) j["arrival_time"] = number<J>(*r.arrival_time);
  J uavs = J::array();
  for (const auto& u : r.uavs) uavs.push_back(uav_json<J>(u));
  j["uavs"] = std::move(uavs);
  if (r.separation) j["separation"] = separation_json<J>(*r.separation, r.separation_pair);
  if (r.deconflicted_pairs) j["deconflicted_pairs"] = *r.deconflicted_pairs;
  J stages = J::array();
  for (const auto& s : r.stages) {
    J st = J::object();
    st["name"] = s.name;
    J su = J::array();
    for (const auto& u : s.uavs) su.push_back(uav_json<J>(u));
    st["uavs"] = std::move(su);
    stages.push_back(std::move(st));
  }
  j["stages"] = std::move(stages);
  return j;
}

// ---------------------------------------------------------------------------------------------
// Reading

using namespace jsonio;

// A number, or one of the strings "Infinity", "-Infinity", "NaN".
double real(const json& j, const std::string& path) {
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) {
    const std::string& s = j.get_ref<const std::string&>();
    if (s == "Infinity") return std::numeric_limits<double>::infinity();
    if (s == "-Infinity") return -std::numeric_limits<double>::infinity();
    if (s == "NaN") return std::numeric_limits<double>::quiet_NaN();
  }
  fail(path, "expected a number (or \"Infinity\", \"-Infinity\", \"NaN\")");
}

void keys(const json& j, const std::string& path, bool strict, std::initializer_list<std::string_view> allowed) {
  if (strict) only_keys(j, path, allowed);
}

// What proof_json writes.
template <class Certificate>
void parse_proof(const json& j, const std::string& p, Certificate& c) {
  if (const json* v = optional(j, "witness_t")) c.witness_t = real(*v, member(p, "witness_t"));
  if (const json* v = optional(j, "witness_t_exact")) c.witness_exact = string(*v, member(p, "witness_t_exact"));
  if (const json* v = optional(j, "cusp")) c.cusp = boolean(*v, member(p, "cusp"));
  if (const json* v = optional(j, "segment")) c.segment = static_cast<int>(integer(*v, member(p, "segment")));
  if (const json* v = optional(j, "nodes")) c.nodes = integer(*v, member(p, "nodes"));
  if (const json* v = optional(j, "exact_fallback")) c.exact_fallback = boolean(*v, member(p, "exact_fallback"));
}

CurvatureCertificate parse_curvature(const json& j, const std::string& p, bool strict) {
  object(j, p);
  keys(j, p, strict,
       {"lower", "upper", "limit", "certified", "witness_t", "witness_t_exact", "cusp", "segment", "nodes", "exact_fallback"});
  CurvatureCertificate c;
  c.lower = real(required(j, p, "lower"), member(p, "lower"));
  c.upper = real(required(j, p, "upper"), member(p, "upper"));
  c.limit = real(required(j, p, "limit"), member(p, "limit"));
  c.certified = boolean(required(j, p, "certified"), member(p, "certified"));
  parse_proof(j, p, c);
  return c;
}

ClearanceCertificate parse_clearance(const json& j, const std::string& p, bool strict,
                                     std::optional<std::string>& nearest) {
  object(j, p);
  keys(j, p, strict,
       {"lower", "upper", "required", "nearest_zone", "certified", "witness_t", "witness_t_exact", "segment", "nodes",
        "exact_fallback"});
  ClearanceCertificate c;
  c.lower = real(required(j, p, "lower"), member(p, "lower"));
  c.upper = real(required(j, p, "upper"), member(p, "upper"));
  c.required = real(required(j, p, "required"), member(p, "required"));
  c.certified = boolean(required(j, p, "certified"), member(p, "certified"));
  if (const json* v = optional(j, "nearest_zone"); v && !v->is_null())
    nearest = string(*v, member(p, "nearest_zone"));
  if (const json* v = optional(j, "witness_t")) c.witness_t = real(*v, member(p, "witness_t"));
  if (const json* v = optional(j, "witness_t_exact")) c.witness_exact = string(*v, member(p, "witness_t_exact"));
  if (const json* v = optional(j, "segment")) c.segment = static_cast<int>(integer(*v, member(p, "segment")));
  if (const json* v = optional(j, "nodes")) c.nodes = integer(*v, member(p, "nodes"));
  if (const json* v = optional(j, "exact_fallback")) c.exact_fallback = boolean(*v, member(p, "exact_fallback"));
  return c;  // nearest_zone (an index into the scenario's zones) is not in the report: -1
}

SeparationCertificate parse_separation(const json& j, const std::string& p,
                                       std::optional<std::pair<std::string, std::string>>& pair_out) {
  object(j, p);
  only_keys(j, p, {"lower", "upper", "required", "pair", "certified", "witness_time", "witness_s", "nodes", "exact_fallback"});
  SeparationCertificate c;
  c.lower = real(required(j, p, "lower"), member(p, "lower"));
  c.upper = real(required(j, p, "upper"), member(p, "upper"));
  c.required = real(required(j, p, "required"), member(p, "required"));
  c.certified = boolean(required(j, p, "certified"), member(p, "certified"));
  if (const json* v = optional(j, "pair")) {
    const std::string pp = member(p, "pair");
    if (!v->is_array() || v->size() != 2 || !(*v)[0].is_string() || !(*v)[1].is_string())
      fail(pp, "expected [id, id]");
    pair_out = std::make_pair((*v)[0].get<std::string>(), (*v)[1].get<std::string>());
  }
  if (const json* v = optional(j, "witness_time")) c.witness_time = real(*v, member(p, "witness_time"));
  if (const json* v = optional(j, "witness_s")) c.witness_s = real(*v, member(p, "witness_s"));
  if (const json* v = optional(j, "nodes")) c.nodes = integer(*v, member(p, "nodes"));
  if (const json* v = optional(j, "exact_fallback")) c.exact_fallback = boolean(*v, member(p, "exact_fallback"));
  return c;
}

// Control points of `dimension` coordinates ([x, y] or [x, y, z]): derived from the preimage, so
// shape checked only.
void check_bezier(const json& v, const std::string& bp, std::size_t dimension = 2) {
  const char* shape = dimension == 2 ? "[x, y]" : "[x, y, z]";
  if (!v.is_array() || v.size() != 6) fail(bp, std::string("expected 6 control points ") + shape);
  for (std::size_t i = 0; i < 6; ++i) {  // may overflow where the definition does not
    const json& q = v[i];
    const std::string qp = element(bp, i);
    if (!q.is_array() || q.size() != dimension) fail(qp, std::string("expected ") + shape);
    for (std::size_t c = 0; c < dimension; ++c) real(q[c], element(qp, c));
  }
}

// `n` finite numbers in an array, else "expected <shape>".
std::vector<double> finite_numbers(const json& j, const std::string& path, std::size_t n, const char* shape) {
  if (!j.is_array() || j.size() != n) fail(path, std::string("expected ") + shape);
  std::vector<double> v;
  for (std::size_t i = 0; i < n; ++i) {
    if (!j[i].is_number()) fail(path, std::string("expected ") + shape);
    v.push_back(finite_number(j[i], element(path, i)));
  }
  return v;
}
Vec3<double> triple(const json& j, const std::string& path) {
  const std::vector<double> v = finite_numbers(j, path, 3, "[x, y, z]");
  return {v[0], v[1], v[2]};
}
Quaternion<double> quaternion(const json& j, const std::string& path) {
  const std::vector<double> v = finite_numbers(j, path, 4, "[a, ax, ay, az]");
  return {v[0], v[1], v[2], v[3]};
}
// A spatial entry's start is [x, y, z]; a planar one's [x, y].
bool spatial_start(const json& start) { return start.is_array() && start.size() == 3; }

ClimbCertificate parse_climb(const json& j, const std::string& p, bool strict) {
  object(j, p);
  keys(j, p, strict,
       {"lower", "upper", "limits", "certified", "lowest", "highest", "witness_t", "witness_t_exact", "cusp", "segment",
        "nodes", "exact_fallback"});
  ClimbCertificate c;
  c.lower = real(required(j, p, "lower"), member(p, "lower"));
  c.upper = real(required(j, p, "upper"), member(p, "upper"));
  const std::vector<double> limits =
      finite_numbers(required(j, p, "limits"), member(p, "limits"), 2, "[-max_descent_deg, max_climb_deg]");
  c.max_descent_deg = limits[0] == 0 ? 0.0 : -limits[0];
  c.max_climb_deg = limits[1];
  c.certified = boolean(required(j, p, "certified"), member(p, "certified"));
  // The enclosure's inner ends; a foreign report may omit them (then the outer ones).
  c.lowest = optional(j, "lowest") ? real(*optional(j, "lowest"), member(p, "lowest")) : c.lower;
  c.highest = optional(j, "highest") ? real(*optional(j, "highest"), member(p, "highest")) : c.upper;
  parse_proof(j, p, c);
  return c;
}

// The curve of an entry with `preimage` (a UAV's single quintic, or one segment), starting at
// `start`.
PHQuintic<double> parse_curve(const json& j, const std::string& p, bool strict, const Complex<double>& start) {
  const std::string pp = member(p, "preimage");
  const json& pre = object(required(j, p, "preimage"), pp);
  keys(pre, pp, strict, {"w0", "w1", "w2"});
  const char* shape = "[re, im]";
  const Complex<double> w0 = pair(required(pre, pp, "w0"), member(pp, "w0"), shape);
  const Complex<double> w1 = pair(required(pre, pp, "w1"), member(pp, "w1"), shape);
  const Complex<double> w2 = pair(required(pre, pp, "w2"), member(pp, "w2"), shape);
  if (const json* v = optional(j, "bezier")) check_bezier(*v, member(p, "bezier"));
  if (const json* v = optional(j, "length")) real(*v, member(p, "length"));  // derived; checked only
  return PHQuintic<double>(start, w0, w1, w2);
}

// The spatial curve of an entry with `preimage` {A0, A1, A2}, starting at `start`.
SpatialPHQuintic<double> parse_spatial_curve(const json& j, const std::string& p, bool strict, const Vec3<double>& start) {
  const std::string pp = member(p, "preimage");
  const json& pre = object(required(j, p, "preimage"), pp);
  keys(pre, pp, strict, {"A0", "A1", "A2"});
  const Quaternion<double> a0 = quaternion(required(pre, pp, "A0"), member(pp, "A0"));
  const Quaternion<double> a1 = quaternion(required(pre, pp, "A1"), member(pp, "A1"));
  const Quaternion<double> a2 = quaternion(required(pre, pp, "A2"), member(pp, "A2"));
  if (const json* v = optional(j, "bezier")) check_bezier(*v, member(p, "bezier"), 3);
  if (const json* v = optional(j, "length")) real(*v, member(p, "length"));  // derived; checked only
  return SpatialPHQuintic<double>(start, a0, a1, a2);
}

// One curve of a UAV entry or segment: spatial when its start is [x, y, z].
void parse_any_curve(const json& j, const std::string& p, bool strict, UavReport& u) {
  const std::string sp = member(p, "start");
  const json& start = required(j, p, "start");
  if (spatial_start(start)) u.spatial_segments.push_back(parse_spatial_curve(j, p, strict, triple(start, sp)));
  else u.segments.push_back(parse_curve(j, p, strict, pair(start, sp)));
  if (!u.segments.empty() && !u.spatial_segments.empty())
    fail(sp, "a path's segments are all planar ([x, y]) or all spatial ([x, y, z])");
}

// segments[k]: {start, preimage, and optionally bezier, length, end_error, curvature, clearance}.
void parse_segments(const json& v, const std::string& sp, bool strict, UavReport& u) {
  array(v, sp);
  if (v.empty()) fail(sp, "expected at least one segment");
  for (std::size_t k = 0; k < v.size(); ++k) {
    const std::string kp = element(sp, k);
    const json& seg = object(v[k], kp);
    keys(seg, kp, strict, {"start", "preimage", "bezier", "length", "end_error", "curvature", "clearance", "climb"});
    parse_any_curve(seg, kp, strict, u);
    if (const json* e = optional(seg, "end_error")) real(*e, member(kp, "end_error"));  // derived; checked only
    SegmentReport c;
    if (const json* e = optional(seg, "curvature")) c.curvature = parse_curvature(*e, member(kp, "curvature"), strict);
    if (const json* e = optional(seg, "clearance"))
      c.clearance = parse_clearance(*e, member(kp, "clearance"), strict, c.nearest_zone_id);
    if (const json* e = optional(seg, "climb")) {
      if (u.spatial_segments.empty()) fail(member(kp, "climb"), "a planar path has no flight-path angle");
      c.climb = parse_climb(*e, member(kp, "climb"), strict);
    }
    u.segment_certificates.push_back(std::move(c));
  }
}

UavReport parse_uav(const json& j, const std::string& p, bool strict) {
  object(j, p);
  keys(j, p, strict,
       {"id", "status", "reason", "c0", "c5", "start", "preimage", "segments", "bezier", "length", "end_error",
        "dubins_length", "length_over_dubins", "common_length_deviation", "curvature", "clearance",
        "paper_offset_test", "search", "speed", "arrival_time", "climb", "length_bound", "length_over_bound"});
  UavReport u;
  u.id = string(required(j, p, "id"), member(p, "id"));
  if (const json* v = optional(j, "status")) u.status = string(*v, member(p, "status"));
  if (const json* v = optional(j, "reason")) u.reason = string(*v, member(p, "reason"));
  if (const json* v = optional(j, "c0")) u.c0 = finite_number(*v, member(p, "c0"));
  if (const json* v = optional(j, "c5")) u.c5 = finite_number(*v, member(p, "c5"));
  const json* segments = optional(j, "segments");
  if (segments && optional(j, "preimage")) fail(member(p, "segments"), "give either `preimage` or `segments`, not both");
  if (segments) {
    parse_segments(*segments, member(p, "segments"), strict, u);
    if (optional(j, "bezier")) fail(member(p, "bezier"), "a multi-segment path has bezier per segment");
    if (const json* v = optional(j, "length")) real(*v, member(p, "length"));  // derived; checked only
    if (const json* v = optional(j, "start")) {
      const bool same = u.spatial_segments.empty()
                            ? !spatial_start(*v) && pair(*v, member(p, "start")) == u.segments.front().start()
                            : spatial_start(*v) && triple(*v, member(p, "start")) == u.spatial_segments.front().start();
      if (!same) fail(member(p, "start"), "differs from segments[0].start");
    }
  } else {
    parse_any_curve(j, p, strict, u);
  }
  if (const json* v = optional(j, "speed")) u.speed = finite_number(*v, member(p, "speed"));
  if (const json* v = optional(j, "arrival_time")) u.arrival_time = finite_number(*v, member(p, "arrival_time"));
  if (const json* v = optional(j, "end_error")) u.end_error = real(*v, member(p, "end_error"));
  if (const json* v = optional(j, "dubins_length")) u.dubins_length = real(*v, member(p, "dubins_length"));
  if (const json* v = optional(j, "length_bound")) u.length_bound = real(*v, member(p, "length_bound"));
  for (const char* derived : {"length_over_dubins", "length_over_bound", "common_length_deviation"})
    if (const json* v = optional(j, derived)) real(*v, member(p, derived));
  // What the planner saw while searching: informative, not part of the curve's claims.
  for (const char* informative : {"paper_offset_test", "search"})
    if (const json* v = optional(j, informative)) object(*v, member(p, informative));
  if (const json* v = optional(j, "curvature")) u.curvature = parse_curvature(*v, member(p, "curvature"), strict);
  if (const json* v = optional(j, "clearance"))
    u.clearance = parse_clearance(*v, member(p, "clearance"), strict, u.nearest_zone_id);
  if (const json* v = optional(j, "climb")) {
    if (u.spatial_segments.empty()) fail(member(p, "climb"), "a planar path has no flight-path angle");
    u.climb = parse_climb(*v, member(p, "climb"), strict);
  }
  return u;
}

std::vector<UavReport> parse_uavs(const json& j, const std::string& p) {
  array(j, p);
  std::vector<UavReport> out;
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(parse_uav(j[i], element(p, i), true));
  return out;
}

// Stages are read leniently: unknown keys are ignored and `uavs` entries that are not objects
// (e.g. the spec's elided "...per-UAV objects as above..." string) are skipped; object entries must still be well-typed.
StageReport parse_stage(const json& j, const std::string& p) {
  object(j, p);
  StageReport s;
  if (const json* v = optional(j, "name")) s.name = string(*v, member(p, "name"));
  if (const json* v = optional(j, "uavs")) {
    const std::string up = member(p, "uavs");
    array(*v, up);
    for (std::size_t i = 0; i < v->size(); ++i)
      if ((*v)[i].is_object()) s.uavs.push_back(parse_uav((*v)[i], element(up, i), false));
  }
  return s;
}

// ---------------------------------------------------------------------------------------------
// Atomic output

std::string errno_text(int e) { return std::strerror(e); }

}  // namespace

nlohmann::json to_json(const PlanReport& report) { return report_json<json>(report); }
nlohmann::ordered_json to_ordered_json(const PlanReport& report) { return report_json<ojson>(report); }
nlohmann::ordered_json to_ordered_json(const UavReport& uav) { return uav_json<ojson>(uav); }

PlanReport parse_report(const nlohmann::json& doc) {
  const std::string root;
  object(doc, root);
  only_keys(doc, root, {"scenario", "mode", "status", "reason", "common_length", "arrival_time", "uavs",
                        "separation", "deconflicted_pairs", "stages"});
  PlanReport r;
  if (const json* v = optional(doc, "scenario")) r.scenario = string(*v, "scenario");
  if (const json* v = optional(doc, "mode")) r.mode = string(*v, "mode");
  if (const json* v = optional(doc, "status")) {
    r.status = string(*v, "status");
    if (r.status != "solved" && r.status != "infeasible")
      fail("status", "expected \"solved\" or \"infeasible\" (got " + json(r.status).dump() + ")");
  }
  if (const json* v = optional(doc, "reason")) r.reason = string(*v, "reason");
  if (const json* v = optional(doc, "common_length")) r.common_length = real(*v, "common_length");
  if (const json* v = optional(doc, "arrival_time")) r.arrival_time = finite_number(*v, "arrival_time");
  r.uavs = parse_uavs(required(doc, root, "uavs"), "uavs");
  if (const json* v = optional(doc, "separation")) r.separation = parse_separation(*v, "separation", r.separation_pair);
  if (const json* v = optional(doc, "deconflicted_pairs")) {
    const long pairs = integer(*v, "deconflicted_pairs");
    if (pairs < 0 || pairs > std::numeric_limits<int>::max()) fail("deconflicted_pairs", "expected a count >= 0");
    r.deconflicted_pairs = static_cast<int>(pairs);
  }
  if (const json* v = optional(doc, "stages")) {
    array(*v, "stages");
    for (std::size_t i = 0; i < v->size(); ++i) r.stages.push_back(parse_stage((*v)[i], element("stages", i)));
  }
  return r;
}

PlanReport load_report(const std::string& path) { return load_json_file(path, parse_report); }

void write_text_file_atomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (target.filename().empty()) throw OutputError(path + ": not a file name");
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");

  // A fresh name next to the target; O_EXCL so an existing file is never reused.
  static std::atomic<unsigned long> counter{0};
  int fd = -1;
  fs::path tmp;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    const auto stamp = static_cast<unsigned long>(std::chrono::steady_clock::now().time_since_epoch().count());
    std::string name = ".";
    name.append(target.filename().string()).append(".tmp.").append(std::to_string(::getpid()));
    name.append(".").append(std::to_string(counter++)).append(".").append(std::to_string(stamp % 1000000));
    tmp = dir / name;
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);  // umask applies
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) throw OutputError(path + ": cannot create a temporary file in " + dir.string() + ": " + errno_text(errno));

  auto abandon = [&](const std::string& what, int err) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw OutputError(path + ": " + what + ": " + errno_text(err));
  };
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      abandon("write failed", errno);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) abandon("fsync failed", errno);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw OutputError(path + ": close failed: " + errno_text(err));
  }
  if (::rename(tmp.c_str(), target.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw OutputError(path + ": cannot rename the temporary file into place: " + errno_text(err));
  }
  // Make the rename durable (best effort).
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

void write_json_file_atomically(const std::string& path, const nlohmann::json& j) {
  std::string text;
  try {
    text = j.dump(2) + "\n";  // serialise first: a dump failure (invalid UTF-8) creates no file
  } catch (const nlohmann::json::exception& e) {
    throw OutputError(path + ": cannot serialise JSON: " + e.what());
  }
  write_text_file_atomically(path, text);
}

void write_json_file_atomically(const std::string& path, const nlohmann::ordered_json& j) {
  std::string text;
  try {
    text = j.dump(2) + "\n";
  } catch (const nlohmann::ordered_json::exception& e) {
    throw OutputError(path + ": cannot serialise JSON: " + e.what());
  }
  write_text_file_atomically(path, text);
}

void write_report(const std::string& path, const PlanReport& report) {
  write_json_file_atomically(path, to_ordered_json(report));
}

}  // namespace phplan
