#include "ticks.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace phplan::render {

Ticks nice_ticks(double lo, double hi, int target_count) {
  const double raw_step = (hi - lo) / std::max(1, target_count);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw_step)));
  const double fraction = raw_step / magnitude;
  const double multiple = fraction < 1.5 ? 1 : fraction < 3.5 ? 2 : fraction < 7.5 ? 5 : 10;
  const double step = multiple * magnitude;
  // A little slack so a limit that is itself a tick (up to rounding) keeps its tick.
  const double slack = 1e-9;
  Ticks ticks;
  for (double k = std::ceil(lo / step - slack); k <= std::floor(hi / step + slack); ++k)
    ticks.values.push_back(k * step);
  ticks.decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + slack)));
  return ticks;
}

std::string tick_label(double value, int decimals) {
  char buffer[512];  // room for any double in fixed notation
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  std::string label(buffer, result.ptr);
  if (label.find_first_not_of("-0.") == std::string::npos && label.front() == '-') label.erase(0, 1);
  return label;
}

}  // namespace phplan::render
