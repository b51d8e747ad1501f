// What a chain's certificates combine alike, planar and spatial. Private to the kernel.
#pragma once

#include <cstddef>
#include <optional>
#include <span>

namespace phplan {

// What curvature, clearance and climb combine alike: certified when every segment is, nodes
// and the exact fallback summed, and the reported segment: the first with a proven violation,
// else the first failing, else `extreme` (its witness is the path's).
template <class Certificate>
Certificate combined(std::span<const Certificate> segments, std::size_t extreme) {
  Certificate out;
  out.certified = true;
  std::optional<std::size_t> failing;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const Certificate& s = segments[k];
    out.nodes += s.nodes;
    out.exact_fallback = out.exact_fallback || s.exact_fallback;
    if (!s.certified && (!failing || (s.witness_t && !segments[*failing].witness_t))) failing = k;
    out.certified = out.certified && s.certified;
  }
  out.segment = static_cast<int>(failing.value_or(extreme));
  if (failing) {
    out.witness_t = segments[*failing].witness_t;
    out.witness_exact = segments[*failing].witness_exact;
  }
  return out;
}

}  // namespace phplan
