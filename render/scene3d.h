// A 3D view drawn off-screen (docs/render.md, "3D views"): vertical prisms and cylinders between
// a floor and a ceiling (translucent), tubes along 3D polylines, markers, a ground grid and three
// axes with ticks, seen by a fixed oblique orthographic camera that frames everything added; text
// labels, a legend and a title drawn over it. As with Figure, everything is recorded first and
// drawn by render(), so the same calls give the same pixels.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "scene.h"

namespace phplan::render {

struct Point3 {
  double x = 0, y = 0, z = 0;
};

enum class Marker3 { sphere, cube };

class Scene3D {
 public:
  Scene3D(int width, int height, Rgba background = {255, 255, 255, 255});

  void set_title(std::string title);
  void set_labels(std::string xlabel, std::string ylabel, std::string zlabel);

  // The solid {footprint} x [floor, ceiling] in a translucent colour, with darker edges. An
  // infinite floor or ceiling (-inf, +inf) is cut at the scene's altitude range and drawn open:
  // no cap, the walls fading out towards that end.
  void prism(std::vector<Point> footprint, double floor, double ceiling, Rgba fill);
  void cylinder(Point center, double radius, double floor, double ceiling, Rgba fill);
  // A shaded tube of the given pixel radius along a polyline, its shadow on the ground.
  void tube(std::vector<Point3> points, Rgba color, double radius_px = 3);
  // A shaded marker, with a thin line down to the ground.
  void marker(Point3 position, Marker3 shape, Rgba color, double size_px = 12);
  // Text centred on a 3D point, drawn over the view.
  void label(Point3 position, std::string text, Rgba color, double size_px = 12);
  // A legend entry (a swatch of the colour, then the label), in a column right of the view.
  void legend(std::string label, Rgba color);

  // Fixes the camera, the altitude range and the legend without drawing.
  void layout();
  Image render();

  // After layout() or render():
  Point to_pixel(Point3 world) const;       // figure pixels, x right, y down
  double depth(Point3 world) const;         // larger is farther from the camera
  double vertical_exaggeration() const;     // z is drawn this many times longer than x and y
  std::array<double, 2> altitude_range() const;  // the ground and the top of the view
  Viewport plot_area() const;               // the box the scene is fitted into
  Viewport legend_box() const;              // empty without a legend

  int width() const;
  int height() const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

}  // namespace phplan::render
