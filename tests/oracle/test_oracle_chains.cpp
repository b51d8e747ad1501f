// Oracle tests of chains of PH quintics (kernel/ph_chain.h): per-segment and combined curvature
// and clearance certificates, and separation along whole chains at equal arc length, against
// the MPFR oracle (the chain's extremes are the segments' oracle extremes combined; separation
// uses the oracle's own chain parametrisation, mp_oracle.h).
#include "ph_chain.h"
#include "oracle_test_util.h"

#include <gtest/gtest.h>

using namespace phplan;
using namespace phplan::oracle;
using namespace phplan::oracle::testing;

namespace {

constexpr double kTol = 1e-9;

// A random G2 chain of `segments` curves, built by the kernel's forward construction (the
// joints themselves are checked against exact references in tests/kernel/ph_chain_test.cpp).
std::vector<PHQuintic<double>> random_chain(Rng& g, int segments, Complex<double> start) {
  const auto w = [&] { return Complex<double>(1, 0) + g.in_box(0.4); };
  std::vector<PHQuintic<double>> chain{PHQuintic<double>(start, w(), w(), w())};
  while (static_cast<int>(chain.size()) < segments)
    chain.push_back(g2_successor(chain.back(), g.uniform(0.6, 1.6), g.uniform(0.6, 1.4), w()));
  return chain;
}

std::vector<OracleCurve> oracle_chain(const std::vector<PHQuintic<double>>& chain) {
  std::vector<OracleCurve> out;
  for (const auto& c : chain) out.emplace_back(c);
  return out;
}

// The oracle's extreme per segment: value(curve) for each.
template <class Value>
std::vector<Mp> per_segment(const std::vector<PHQuintic<double>>& chain, const Value& value) {
  std::vector<Mp> out;
  for (const OracleCurve& oc : oracle_chain(chain)) out.push_back(value(oc));
  return out;
}

// Per segment, the certificate's enclosure holds the oracle's value (its own error `err`).
template <class Certificate>
void check_segments(FailureLog& log, const std::string& ctx, const std::vector<Certificate>& certificates,
                    const std::vector<Mp>& truths, const Mp& err) {
  for (std::size_t k = 0; k < truths.size(); ++k)
    if (!(Mp(certificates[k].lower) <= truths[k] + err && Mp(certificates[k].upper) >= truths[k] - err))
      log.add("UNSOUND-SEGMENT", ctx + " segment " + std::to_string(k));
}

std::string describe_chain(const std::vector<PHQuintic<double>>& chain) {
  std::string out;
  for (const auto& c : chain) out += "[" + describe(c) + "] ";
  return out;
}

}  // namespace

TEST(OracleChains, CurvaturePerSegmentAndJoined) {
  const std::uint64_t seed = base_seed(401);
  FailureLog log("ChainCurvature");
  const int n = family_count(0.1);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const auto chain = random_chain(g, g.integer(2, 5), g.in_box(3));
    const std::vector<Mp> segment_truths = per_segment(chain, [](const OracleCurve& oc) { return oc.max_abs_curvature().value; });
    Mp truth(0);
    for (const Mp& v : segment_truths) truth = max(truth, v);
    // Bounds on either side of the true maximum, and one between two segments' maxima.
    const double kmax = scaled(truth, g.uniform(0.7, 1.3));
    const ChainCurvature c = certify_chain_curvature(chain, kmax);
    log.checked();
    const std::string ctx = case_tag(seed, i) + " chain " + describe_chain(chain) + " kappa_max=" + fmt(kmax) +
                            " | oracle max=" + truth.str(25);
    const Mp err = Mp(kValueTol) * max(Mp(1), truth);
    check_segments(log, ctx, c.segments, segment_truths, err);
    if (!(Mp(c.path.lower) <= truth + err && Mp(c.path.upper) >= truth - err)) log.add("UNSOUND-PATH", ctx);
    if (!(c.path.upper - c.path.lower <= kTol * std::max(1.0, truth.to_double()) + 4 * ulp(c.path.upper)))
      log.add("WIDTH", ctx);
    if (abs(truth - Mp(kmax)) > err && c.path.certified != (truth < Mp(kmax))) log.add("DECISION", ctx);
    if (!c.path.certified) {
      if (!c.path.segment || !c.path.witness_t) log.add("WITNESS-MISSING", ctx);
      else if (!(abs(OracleCurve(chain[*c.path.segment]).curvature(Mp(*c.path.witness_t))) > Mp(kmax)))
        log.add("WITNESS-NOT-VIOLATING", ctx);
    }
  }
  log.finish();
}

TEST(OracleChains, ClearancePerSegmentAndJoined) {
  const std::uint64_t seed = base_seed(402);
  FailureLog log("ChainClearance");
  const int n = family_count(0.1);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const auto chain = random_chain(g, g.integer(2, 4), g.in_box(3));
    // Zones near a random point of the chain (some entered, some clear).
    std::vector<Zone> zones;
    const auto& host = chain[g.integer(0, static_cast<int>(chain.size()) - 1)];
    for (int z = g.integer(1, 3); z > 0; --z)
      zones.push_back(random_zone(g, host.point(g.uniform()) + g.polar(g.uniform(0.5, 2.5)), g.uniform(0.2, 1.0)));
    const std::vector<Mp> segment_truths = per_segment(chain, [&](const OracleCurve& oc) { return min_clearance(oc, zones).value; });
    Mp truth = segment_truths.front();
    for (const Mp& v : segment_truths) truth = min(truth, v);
    const double required = std::max(0.0, scaled(truth, g.uniform(0.5, 1.5)));
    const ChainClearance c = certify_chain_clearance(chain, zones, required);
    log.checked();
    const std::string ctx = case_tag(seed, i) + " chain " + describe_chain(chain) + " zones " + describe_zones(zones) +
                            " required=" + fmt(required) + " | oracle min=" + truth.str(25);
    const Mp err = Mp(kValueTol) * max(Mp(1), abs(truth));
    check_segments(log, ctx, c.segments, segment_truths, err);
    if (!(Mp(c.path.lower) <= truth + err && Mp(c.path.upper) >= truth - err)) log.add("UNSOUND-PATH", ctx);
    if (!(c.path.upper - c.path.lower <= kTol + 4 * ulp(c.path.upper))) log.add("WIDTH", ctx);
    if (abs(truth - Mp(required)) > err) {
      const bool holds = truth > Mp(required) || (required == 0 && !(truth < Mp(0)));
      if (c.path.certified != holds) log.add("DECISION", ctx);
    }
    if (!c.path.certified && c.path.witness_t) {
      const Mp at = c.path.witness_exact ? Mp(mpq_class(*c.path.witness_exact)) : Mp(*c.path.witness_t);
      if (!(clearance_at(OracleCurve(chain[*c.path.segment]), at, zones) < Mp(required)))
        log.add("WITNESS-NOT-VIOLATING", ctx);
    }
  }
  log.finish();
}

TEST(OracleChains, SeparationAlongWholeChains) {
  const std::uint64_t seed = base_seed(403);
  FailureLog log("ChainSeparation");
  const int n = family_count(0.05);
  for (int i = 0; i < n; ++i) {
    Rng g(case_seed(seed, i));
    const auto a = random_chain(g, g.integer(1, 4), {0, 0});
    const auto b = random_chain(g, g.integer(1, 4), g.in_box(1.5));
    const auto oa = oracle_chain(a), ob = oracle_chain(b);
    const Extremum e = min_chain_separation(oa, ob);
    const double required = e.value > Mp(1e-6) ? scaled(e.value, g.uniform(0.5, 1.5)) : g.uniform(0, 0.5);
    const SeparationCertificate r = certify_separation(std::span(a), std::span(b), required);
    log.checked();
    const std::string ctx = case_tag(seed, i) + " a " + describe_chain(a) + " b " + describe_chain(b) + " required=" +
                            fmt(required) + " | oracle min=" + e.value.str(25) + " at s=" + e.where.str(20) +
                            " | got lower=" + fmt(r.lower) + " upper=" + fmt(r.upper) + " certified=" +
                            std::to_string(r.certified);
    const Mp& v = e.value;
    const Mp err = Mp(kValueTol) * max(Mp(1), v);
    if (!(Mp(r.lower) <= v + err)) log.add("UNSOUND-LOWER", ctx);
    if (!(Mp(r.upper) >= v - err)) log.add("UNSOUND-UPPER", ctx);
    if (!(r.upper - r.lower <= kTol + 4 * ulp(r.upper))) log.add("WIDTH", ctx);
    const Mp gap = v - Mp(required);
    if (abs(gap) > err) {  // complete: the exact fallback decides what intervals cannot
      if (r.certified != (gap > Mp(0))) log.add("DECISION", ctx);
    }
    if (r.witness_s) {
      const Mp lmin = min(chain_length(oa), chain_length(ob));
      const Mp dw = chain_separation_at(oa, ob, min(Mp(*r.witness_s), lmin));
      if (!(dw <= Mp(r.upper) + Mp(4 * ulp(lmin.to_double())) + err)) log.add("WITNESS-NOT-CLOSEST", ctx);
    }
  }
  log.finish();
}
