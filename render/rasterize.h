// The GPU pass: a finished mesh and its coverage atlas drawn off-screen, 4x multisampled, and
// read back as an Image (docs/render.md), optionally over a 3D view's triangles. Internal.
#pragma once

#include "mesh.h"
#include "mesh3d.h"
#include "scene.h"
#include "text.h"

namespace phplan::render {

// `solids`, when given, is drawn first (a 3D view's shaded triangles); `mesh` goes over it.
Image rasterize(Mesh& mesh, const GlyphAtlas& atlas, int width, int height, Rgba background,
                const Mesh3D* solids = nullptr);

}  // namespace phplan::render
