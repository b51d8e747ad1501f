// Shared helpers for the oracle tests: deterministic random generation, case builders and a
// failure log that prints complete reproducers (seed, index, exact curve data as %.17g and hex).
#pragma once

#include "certificates.h"
#include "mp_oracle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <complex>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <type_traits>

namespace phplan::oracle::testing {

// Number of random curves per certificate family: PHPLAN_ORACLE_CURVES (default 1000). A
// longer documented run: PHPLAN_ORACLE_CURVES=100000 ./oracle_tests
inline int curve_count(int fallback = 1000) {
  if (const char* e = std::getenv("PHPLAN_ORACLE_CURVES")) {
    const long v = std::strtol(e, nullptr, 10);
    if (v > 0) return static_cast<int>(v);
  }
  return fallback;
}
// A smaller count for the measure tests and the non-certificate families (scaled with the
// environment count so a long run also runs these longer).
inline int scaled_count(int base) {
  const long n = static_cast<long>(base) * curve_count() / 1000;
  return static_cast<int>(std::max(1L, n));
}
// The share `weight` of a certificate family's curve_count() given to one of its sub-families
// (the weights of a family sum to 1, so each certificate family sees curve_count() curves).
inline int family_count(double weight) {
  return std::max(1, static_cast<int>(std::lround(weight * curve_count())));
}
// Base seed: PHPLAN_ORACLE_SEED (default fixed) XOR a per-test constant.
inline std::uint64_t base_seed(std::uint64_t test_id) {
  std::uint64_t s = 0x9e3779b97f4a7c15ULL;
  if (const char* e = std::getenv("PHPLAN_ORACLE_SEED")) s = std::strtoull(e, nullptr, 0);
  return s ^ (test_id * 0xbf58476d1ce4e5b9ULL);
}

// splitmix64: deterministic and platform-independent (std distributions are not).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  int integer(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1)); }
  bool coin(double p = 0.5) { return uniform() < p; }
  Complex<double> in_box(double h) { return {uniform(-h, h), uniform(-h, h)}; }
  Complex<double> polar(double r) {
    const double a = uniform(0, 2 * M_PI);
    return {r * std::cos(a), r * std::sin(a)};
  }

 private:
  std::uint64_t s_;
};
inline std::uint64_t case_seed(std::uint64_t base, int index) {
  return base + 0x632be59bd9b4e019ULL * static_cast<std::uint64_t>(index + 1);
}

inline std::string fmt(double x) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}
inline std::string case_tag(std::uint64_t seed, int i) {
  std::ostringstream os;
  os << "seed=0x" << std::hex << seed << std::dec << " index=" << i;
  return os.str();
}
// A value that can be used as the bound, rounded to binary64 (from the oracle value times a factor).
inline double scaled(const Mp& v, double f) { return (v * Mp(f)).to_double(); }
inline std::string fmtc(const Complex<double>& z) { return "(" + fmt(z.re) + ", " + fmt(z.im) + ")"; }
inline std::string describe(const PHQuintic<double>& c) { return OracleCurve(c).describe(); }
inline std::string describe_zones(std::span<const Zone> zones) {
  std::string s;
  for (std::size_t k = 0; k < zones.size(); ++k) s += "[" + std::to_string(k) + "] " + describe_zone(zones[k]) + " ";
  return s;
}
inline double ulp(double x) {
  x = std::abs(x);
  if (!std::isfinite(x)) return 0;
  return std::nextafter(x, INFINITY) - x;
}

// Collects failures by kind; prints the first few reproducers in full and a summary.
class FailureLog {
 public:
  explicit FailureLog(std::string name) : name_(std::move(name)), start_(std::chrono::steady_clock::now()) {}
  void add(const std::string& kind, const std::string& message) {
    ++count_;
    ++by_kind_[kind];
    if (count_ <= kPrintLimit) ADD_FAILURE() << "[" << name_ << "] " << kind << ": " << message;
  }
  int count() const { return count_; }
  void checked() { ++checked_; }
  // Call at the end of the test.
  void finish() {
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::ostringstream os;
    os << "[" << name_ << "] checked " << checked_ << " cases in " << secs << " s; failures " << count_;
    for (const auto& [k, n] : by_kind_) os << "  " << k << "=" << n;
    std::printf("%s\n", os.str().c_str());
    EXPECT_EQ(count_, 0) << os.str();
  }

 private:
  static constexpr int kPrintLimit = 12;
  std::string name_;
  int count_ = 0;
  long checked_ = 0;
  std::map<std::string, int> by_kind_;
  std::chrono::steady_clock::time_point start_;
};

// ---- running a kernel call in a child process with a time limit ----------------------------
// A non-terminating or crashing kernel call must not take the whole suite down: each guarded
// call runs in a forked child that sends its (trivially copyable) result back through a pipe.
// Per-call limit: PHPLAN_ORACLE_CALL_TIMEOUT seconds (default 10; every correct answer in these
// families takes well under a second, so a timeout is reported as a failure: the call either
// does not terminate or is pathologically slow on that input).
template <class R>
struct Guarded {
  enum Status { kOk, kException, kTimeout, kCrash } status = kOk;
  R value{};
  std::string error;
  bool ok() const { return status == kOk; }
  std::string describe() const {
    switch (status) {
      case kOk: return "ok";
      case kException: return "exception: " + error;
      case kTimeout: return "timeout: " + error;
      default: return "crash: " + error;
    }
  }
};

inline double call_timeout(double fallback = 10) {
  if (const char* e = std::getenv("PHPLAN_ORACLE_CALL_TIMEOUT")) {
    const double v = std::strtod(e, nullptr);
    if (v > 0) return v;
  }
  return fallback;
}

// Results cross the pipe as bytes: trivially copyable ones as they are, certificates with a
// string member field by field.
template <class R>
std::string encode(const R& r) {
  static_assert(std::is_trivially_copyable_v<R>, "result must be trivially copyable or have an encode overload");
  return std::string(reinterpret_cast<const char*>(&r), sizeof r);
}
template <class R>
bool decode(const std::string& bytes, R& r) {
  if (bytes.size() != sizeof(R)) return false;
  std::memcpy(&r, bytes.data(), sizeof(R));
  return true;
}
// The fields every certificate shares, through a trivially copyable mirror, then the string.
struct CertificateMirror {
  bool certified;
  double lower, upper;
  std::optional<double> witness_t;
  long nodes;
  bool exact_fallback;
};
template <class Cert>
std::string encode_with_exact_witness(const Cert& c) {
  const CertificateMirror m{c.certified, c.lower, c.upper, c.witness_t, c.nodes, c.exact_fallback};
  return std::string(reinterpret_cast<const char*>(&m), sizeof m) + c.witness_exact.value_or("");
}
template <class Cert>
bool decode_with_exact_witness(const std::string& bytes, Cert& c) {
  CertificateMirror m;
  if (bytes.size() < sizeof m) return false;
  std::memcpy(&m, bytes.data(), sizeof m);
  c.certified = m.certified;
  c.lower = m.lower;
  c.upper = m.upper;
  c.witness_t = m.witness_t;
  c.nodes = m.nodes;
  c.exact_fallback = m.exact_fallback;
  if (bytes.size() > sizeof m) c.witness_exact = bytes.substr(sizeof m);
  return true;
}
// The fields not in the mirror (limit, required, nearest_zone, cusp) travel separately.
inline std::string encode(const CurvatureCertificate& c) {
  return encode_with_exact_witness(c) + std::string(reinterpret_cast<const char*>(&c.limit), sizeof c.limit) +
         std::string(1, c.cusp ? 1 : 0);
}
inline bool decode(const std::string& bytes, CurvatureCertificate& c) {
  if (bytes.size() < sizeof(double) + 1) return false;
  const std::size_t tail = sizeof(double) + 1;
  std::memcpy(&c.limit, bytes.data() + bytes.size() - tail, sizeof(double));
  c.cusp = bytes.back() != 0;
  return decode_with_exact_witness(bytes.substr(0, bytes.size() - tail), c);
}
inline std::string encode(const ClearanceCertificate& c) {
  return encode_with_exact_witness(c) + std::string(reinterpret_cast<const char*>(&c.required), sizeof c.required) +
         std::string(reinterpret_cast<const char*>(&c.nearest_zone), sizeof c.nearest_zone);
}
inline bool decode(const std::string& bytes, ClearanceCertificate& c) {
  const std::size_t tail = sizeof(double) + sizeof(int);
  if (bytes.size() < tail) return false;
  std::memcpy(&c.required, bytes.data() + bytes.size() - tail, sizeof(double));
  std::memcpy(&c.nearest_zone, bytes.data() + bytes.size() - sizeof(int), sizeof(int));
  return decode_with_exact_witness(bytes.substr(0, bytes.size() - tail), c);
}

template <class R, class F>
Guarded<R> call_guarded(F&& f, double seconds = call_timeout()) {
  Guarded<R> out;
  int fds[2];
  if (pipe(fds) != 0) { out.status = Guarded<R>::kCrash; out.error = "pipe failed"; return out; }
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) { out.status = Guarded<R>::kCrash; out.error = "fork failed"; return out; }
  if (pid == 0) {
    close(fds[0]);
    std::string buf;
    char tag = 0;
    R r{};
    try { r = f(); tag = 1; } catch (const std::exception& e) { tag = 2; buf = e.what(); } catch (...) { tag = 2; buf = "non-std exception"; }
    std::string msg(1, tag);
    if (tag == 1) msg += encode(r);
    else msg += buf;
    std::size_t off = 0;
    while (off < msg.size()) {
      const ssize_t k = write(fds[1], msg.data() + off, msg.size() - off);
      if (k <= 0) break;
      off += static_cast<std::size_t>(k);
    }
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  std::string data;
  const auto t0 = std::chrono::steady_clock::now();
  bool timed_out = false;
  for (;;) {
    const double left = seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (left <= 0) { timed_out = true; break; }
    pollfd p{fds[0], POLLIN, 0};
    const int pr = poll(&p, 1, static_cast<int>(std::min(left * 1000 + 1, 1e9)));
    if (pr < 0) { if (errno == EINTR) continue; break; }
    if (pr == 0) continue;
    char chunk[4096];
    const ssize_t k = read(fds[0], chunk, sizeof chunk);
    if (k <= 0) break;
    data.append(chunk, static_cast<std::size_t>(k));
  }
  close(fds[0]);
  if (timed_out) kill(pid, SIGKILL);
  int st = 0;
  waitpid(pid, &st, 0);
  if (timed_out) { out.status = Guarded<R>::kTimeout; out.error = "no result after " + std::to_string(seconds) + " s"; return out; }
  if (data.empty()) {
    out.status = Guarded<R>::kCrash;
    out.error = WIFSIGNALED(st) ? "killed by signal " + std::to_string(WTERMSIG(st)) : "no result";
    return out;
  }
  if (data[0] == 1 && decode(data.substr(1), out.value)) return out;
  out.status = data[0] == 2 ? Guarded<R>::kException : Guarded<R>::kCrash;
  out.error = data.substr(1);
  return out;
}

// ---- curve generators --------------------------------------------------------------------
inline PHQuintic<double> random_curve(Rng& g, double pbox = 3, double wbox = 2) {
  return PHQuintic<double>(g.in_box(pbox), g.in_box(wbox), g.in_box(wbox), g.in_box(wbox));
}

// A curve whose preimage nearly vanishes: w(t0) = eps * e^{i theta} with w'(t0) = D, so that
// |w| ~ eps around t0 (theta perpendicular to D unless `free_angle`, which lets the minimum of |w|
// drop well below eps). t0 may be an end point.
inline PHQuintic<double> near_degenerate_curve(Rng& g, double* eps_out = nullptr, double* t0_out = nullptr,
                                                double log_eps_lo = -3.5, double log_eps_hi = -2.0) {
  const int mode = g.integer(0, 9);
  const double t0 = mode == 0 ? 0.0 : mode == 1 ? 1.0 : g.uniform(0.05, 0.95);
  const double eps = std::pow(10.0, g.uniform(log_eps_lo, log_eps_hi));
  const std::complex<double> D(g.uniform(-3, 3), g.uniform(-3, 3));
  const double th = (mode == 9) ? g.uniform(0, 2 * M_PI) : std::arg(D) + M_PI / 2 + g.uniform(-0.2, 0.2);
  const std::complex<double> wt0 = std::polar(eps, th);
  const std::complex<double> c(g.uniform(-2, 2), g.uniform(-2, 2));  // w(t) = wt0 + D (t-t0) + c (t-t0)^2
  auto w = [&](double t) { return wt0 + D * (t - t0) + c * ((t - t0) * (t - t0)); };
  const std::complex<double> w0 = w(0), w2 = w(1), wh = w(0.5);
  const std::complex<double> w1 = 2.0 * wh - 0.5 * (w0 + w2);
  if (eps_out) *eps_out = eps;
  if (t0_out) *t0_out = t0;
  return PHQuintic<double>(g.in_box(3), {w0.real(), w0.imag()}, {w1.real(), w1.imag()}, {w2.real(), w2.imag()});
}

// ---- zone generators ---------------------------------------------------------------------
inline PolygonZone maybe_reverse(Rng& g, PolygonZone p) {
  if (g.coin()) std::reverse(p.vertices.begin(), p.vertices.end());
  return p;
}
// Convex: vertices on a circle at sorted random angles (gaps < pi so the centre is inside).
inline PolygonZone convex_polygon(Rng& g, Complex<double> c, double R) {
  const int n = g.integer(3, 8);
  std::vector<double> ang;
  for (int k = 0; k < n; ++k) ang.push_back(2 * M_PI * (k + g.uniform(0.1, 0.9)) / n);
  PolygonZone p;
  const double rot = g.uniform(0, 2 * M_PI);
  for (double a : ang) p.vertices.push_back({c.re + R * std::cos(a + rot), c.im + R * std::sin(a + rot)});
  return maybe_reverse(g, p);
}
// Non-convex: star-shaped about c with alternating long and short radii.
inline PolygonZone star_polygon(Rng& g, Complex<double> c, double R) {
  const int n = 2 * g.integer(3, 6);
  PolygonZone p;
  const double rot = g.uniform(0, 2 * M_PI);
  for (int k = 0; k < n; ++k) {
    const double a = rot + 2 * M_PI * (k + g.uniform(-0.2, 0.2)) / n;
    const double r = (k % 2 == 0) ? R * g.uniform(0.8, 1.0) : R * g.uniform(0.25, 0.6);
    p.vertices.push_back({c.re + r * std::cos(a), c.im + r * std::sin(a)});
  }
  return maybe_reverse(g, p);
}
inline Zone random_zone(Rng& g, Complex<double> c, double R) {
  switch (g.integer(0, 2)) {
    case 0: return DiscZone{c, R};
    case 1: return convex_polygon(g, c, R);
    default: return star_polygon(g, c, R);
  }
}

// Roots in (0, 1) of c0 (1 - t)^2 + 2 c1 t (1 - t) + c2 t^2 (a quadratic in Bernstein form),
// solved in MPFR: the near-tangent separation families place their extremes with it.
inline std::vector<Mp> quadratic_roots_in_unit(double c0, double c1, double c2) {
  const Mp a = Mp(c0) - Mp(2) * Mp(c1) + Mp(c2), b = Mp(2) * (Mp(c1) - Mp(c0)), c(c0);
  std::vector<Mp> roots;
  if (a == Mp(0)) {
    if (!(b == Mp(0))) roots.push_back(-c / b);
  } else {
    const Mp disc = b * b - Mp(4) * a * c;
    if (disc >= Mp(0)) {
      const Mp s = sqrt(disc);
      roots.push_back((-b + s) / (Mp(2) * a));
      roots.push_back((-b - s) / (Mp(2) * a));
    }
  }
  std::vector<Mp> inside;
  for (const Mp& t : roots)
    if (t > Mp(0) && t < Mp(1)) inside.push_back(t);
  return inside;
}
// A gap of 1e-12 .. 1e-6 between a minimum and its requirement, either sign.
inline double random_gap(Rng& g, int i) { return (i % 2 == 0 ? 1 : -1) * std::pow(10.0, g.uniform(-12, -6)); }
inline Mp mp_from_rational(const mpq_class& q) { return Mp(q); }
inline bool rel_close(const Mp& got, const Mp& want, double rel, double abs_floor = 0) {
  return abs(got - want) <= Mp(rel) * abs(want) + Mp(abs_floor);
}

}  // namespace phplan::oracle::testing
