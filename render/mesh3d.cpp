#include "mesh3d.h"

#include <algorithm>
#include <numeric>

namespace phplan::render {

void Mesh3D::triangle(const Vertex3& a, const Vertex3& b, const Vertex3& c) {
  std::vector<Vertex3>& list = (a.rgba[3] < 255 || b.rgba[3] < 255 || c.rgba[3] < 255) ? translucent_ : opaque_;
  list.insert(list.end(), {a, b, c});
}

std::vector<Vertex3> Mesh3D::translucent_back_to_front() const {
  const std::size_t n = translucent_.size() / 3;
  std::vector<double> depth(n);
  for (std::size_t k = 0; k < n; ++k)
    depth[k] = (double(translucent_[3 * k].depth) + translucent_[3 * k + 1].depth + translucent_[3 * k + 2].depth) / 3;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return depth[i] > depth[j]; });
  std::vector<Vertex3> out;
  out.reserve(translucent_.size());
  for (std::size_t k : order) out.insert(out.end(), translucent_.begin() + 3 * k, translucent_.begin() + 3 * k + 3);
  return out;
}

}  // namespace phplan::render
