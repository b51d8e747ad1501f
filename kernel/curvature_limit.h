// The last step the planar and the spatial curvature certificates share: with max kappa
// enclosed in [c.lower, c.upper], decide the stated limit. Private to the kernel.
#pragma once

#include "certificates.h"

#include <algorithm>

namespace phplan {

// decide(K) proves max kappa <= K either way (fields holds, witness_t, witness_exact, nodes,
// exact). A limit inside the enclosure is decided as stated (exactly if need be); a failure
// brings a proven witness.
template <class Decide>
void settle_curvature_limit(CurvatureCertificate& c, double kappa_max, const Decide& decide) {
  if (kappa_max >= c.upper) {
    c.certified = true;
    return;
  }
  const auto d = decide(kappa_max);
  c.nodes += d.nodes;
  c.exact_fallback = c.exact_fallback || d.exact;
  c.certified = d.holds;
  if (d.holds) {
    c.upper = kappa_max;
  } else {
    c.lower = std::max(c.lower, kappa_max);
    c.witness_t = d.witness_t;
    c.witness_exact = d.witness_exact;
  }
}

}  // namespace phplan
