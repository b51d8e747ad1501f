// The shaded triangles of a 3D view, already projected to figure pixels with their depths and
// lit colours (docs/render.md, "3D views"). Internal.
//
// Opaque triangles are drawn first with depth writes; translucent ones after, farthest first
// and without depth writes, so each blends over everything behind it that is opaque and over
// the translucent faces sorted before it.
#pragma once

#include <cstdint>
#include <vector>

namespace phplan::render {

struct Vertex3 {
  float x, y, depth;  // figure pixels (y down); depth in normalized device coordinates, far = 1
  std::uint8_t rgba[4];
};

class Mesh3D {
 public:
  // Goes to the translucent list when any corner has alpha below 255.
  void triangle(const Vertex3& a, const Vertex3& b, const Vertex3& c);

  const std::vector<Vertex3>& opaque() const { return opaque_; }
  // The translucent triangles farthest first (by mean depth; ties in insertion order).
  std::vector<Vertex3> translucent_back_to_front() const;

 private:
  std::vector<Vertex3> opaque_, translucent_;
};

}  // namespace phplan::render
