#include "mesh.h"

#include <stdexcept>

namespace phplan::render {
namespace {

// Solid geometry samples texel (0, 0) of the coverage atlas, which is fully covered.
constexpr Point solid_texel{0.5, 0.5};
// Shape indices are stored in Vertex::depth until finish_vertices(); 24-bit depth buffers
// separate at most this many shapes.
constexpr std::uint32_t max_shapes = 1u << 22;

bool same_clip(const std::optional<Viewport>& a, const std::optional<Viewport>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->x == b->x && a->y == b->y && a->width == b->width && a->height == b->height);
}

}  // namespace

void Mesh::begin_shape(Rgba color) {
  if (++shape_count_ >= max_shapes) throw std::runtime_error("render: too many shapes in a figure");
  color_ = color;
}

void Mesh::set_clip(std::optional<Viewport> clip) { clip_ = clip; }

void Mesh::add_vertex(Point position, Point texel) {
  if (runs_.empty() || !same_clip(runs_.back().clip, clip_))
    runs_.push_back({vertices_.size(), 0, clip_});
  ++runs_.back().count;
  vertices_.push_back({static_cast<float>(position.x), static_cast<float>(position.y),
                       static_cast<float>(shape_count_), static_cast<float>(texel.x),
                       static_cast<float>(texel.y), {color_.r, color_.g, color_.b, color_.a}});
}

void Mesh::triangle(Point a, Point b, Point c) {
  add_vertex(a, solid_texel);
  add_vertex(b, solid_texel);
  add_vertex(c, solid_texel);
}

void Mesh::textured_quad(const Point (&corners)[4], const Point (&texels)[4]) {
  for (int i : {0, 1, 2, 0, 2, 3}) add_vertex(corners[i], texels[i]);
}

std::vector<Vertex> Mesh::finish_vertices() {
  // Shape k of n at depth 1 - 2k/(n+1): strictly decreasing, inside (-1, 1).
  const double scale = 2.0 / (static_cast<double>(shape_count_) + 1.0);
  for (Vertex& vertex : vertices_)
    vertex.depth = static_cast<float>(1.0 - scale * static_cast<double>(vertex.depth));
  return std::move(vertices_);
}

}  // namespace phplan::render
