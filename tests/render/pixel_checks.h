// Pixel comparisons shared by the render and figure tests.
#pragma once

#include "scene.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace phplan::render::pixel_checks {

inline bool near_colour(Rgba a, Rgba b, int tolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance && std::abs(a.b - b.b) <= tolerance;
}
// `over` blended onto an opaque `under` with over's alpha.
inline Rgba blend(Rgba over, Rgba under) {
  const auto mix = [&](int o, int u) { return static_cast<std::uint8_t>(std::lround(u + (o - u) * over.a / 255.0)); };
  return {mix(over.r, under.r), mix(over.g, under.g), mix(over.b, under.b), 255};
}
inline Rgba pixel_at(const Image& image, Point p) {
  return image.pixel(static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)));
}
// `colour` under some lighting: every channel scaled by one shade (light changes brightness,
// not hue).
inline bool shade_of(Rgba pixel, Rgba colour, int tolerance) {
  const double s = double(pixel.r + pixel.g + pixel.b) / (colour.r + colour.g + colour.b);
  return std::abs(pixel.r - s * colour.r) <= tolerance && std::abs(pixel.g - s * colour.g) <= tolerance &&
         std::abs(pixel.b - s * colour.b) <= tolerance;
}

}  // namespace phplan::render::pixel_checks
