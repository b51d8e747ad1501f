// The triangles of one figure, in figure pixels (x right, y down), ready for the GPU. Internal.
//
// Every primitive is one "shape" with one colour. Shapes are drawn in order with a depth test
// that lets a later shape cover an earlier one but never a shape cover itself, so the
// overlapping pieces of one translucent stroke (segment quads and joins) blend exactly once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "scene.h"

namespace phplan::render {

struct Vertex {
  float x, y, depth;    // pixels; depth in normalized device coordinates
  float texel_x, texel_y;  // coverage-atlas texel (solid geometry samples the full-coverage block)
  std::uint8_t rgba[4];
};

// Consecutive vertices drawn under one scissor rectangle (figure pixels), or unclipped.
struct DrawRun {
  std::size_t first = 0, count = 0;
  std::optional<Viewport> clip;
};

class Mesh {
 public:
  void begin_shape(Rgba color);
  // Clips what follows to a pixel rectangle (an axes' frame), or stops clipping.
  void set_clip(std::optional<Viewport> clip);
  void triangle(Point a, Point b, Point c);
  // A quad whose corners a, b, c, d (in order round it) sample the atlas texels ta..td.
  void textured_quad(const Point (&corners)[4], const Point (&texels)[4]);

  // Depths assigned (first shape deepest); the mesh is done after this.
  std::vector<Vertex> finish_vertices();
  const std::vector<DrawRun>& runs() const { return runs_; }

 private:
  void add_vertex(Point position, Point texel);

  std::vector<Vertex> vertices_;
  std::vector<DrawRun> runs_;
  std::optional<Viewport> clip_;
  Rgba color_;
  std::uint32_t shape_count_ = 0;
};

}  // namespace phplan::render
