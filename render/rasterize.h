// The GPU pass: a finished mesh and its coverage atlas drawn off-screen, 4x multisampled, and
// read back as an Image (docs/render.md). Internal.
#pragma once

#include "mesh.h"
#include "scene.h"
#include "text.h"

namespace phplan::render {

Image rasterize(Mesh& mesh, const GlyphAtlas& atlas, int width, int height, Rgba background);

}  // namespace phplan::render
