// Axis ticks at "nice" numbers: steps of 1, 2 or 5 times a power of ten. Internal.
#pragma once

#include <string>
#include <vector>

namespace phplan::render {

struct Ticks {
  std::vector<double> values;  // inside [lo, hi], ascending
  int decimals = 0;            // enough to tell neighbouring ticks apart
};

// About `target_count` ticks across [lo, hi] (lo < hi).
Ticks nice_ticks(double lo, double hi, int target_count);

// A tick value with `decimals` digits after the point, never "-0".
std::string tick_label(double value, int decimals);

}  // namespace phplan::render
