// Geometry to triangles, in figure pixels (docs/render.md). The core profile has no wide lines,
// so strokes (butt caps, round joins, dashes) and fills are triangulated here. Internal.
#pragma once

#include <array>
#include <vector>

#include "mesh.h"
#include "scene.h"

namespace phplan::render {

// Sides for a circle of this pixel radius whose chords stay within a tenth of a pixel of it.
int circle_sides(double radius_px);

// The triangles of a simple polygon of either orientation (ear clipping; concave is fine);
// none for fewer than three distinct points or a zero area.
std::vector<std::array<Point, 3>> triangulate_polygon(const std::vector<Point>& vertices);

// A simple polygon of either orientation (ear clipping; concave is fine) as one shape.
void fill_polygon(Mesh& mesh, std::vector<Point> vertices, Rgba color);

// An axis-aligned rectangle (x0, y0) to (x1, y1) as one shape.
void fill_rect(Mesh& mesh, double x0, double y0, double x1, double y1, Rgba color);
// A box filled, then framed by a one-pixel border inside its edge (legends).
void framed_box(Mesh& mesh, const Viewport& box, Rgba fill, Rgba border);

// A polyline of `width` pixels as one shape. `dash` is {on, off, ...} in pixels along the line
// (empty: solid); `closed` joins the last point back to the first.
void stroke_polyline(Mesh& mesh, const std::vector<Point>& points, bool closed, double width,
                     const std::vector<double>& dash, Rgba color);

}  // namespace phplan::render
