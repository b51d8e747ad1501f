// Text: DejaVu Sans rasterized by FreeType into an 8-bit coverage atlas that the GPU samples
// (docs/render.md). Glyph origins sit on whole pixels and the atlas is packed in first-use
// order, so the same strings give the same pixels. Internal.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mesh.h"
#include "scene.h"

struct FT_LibraryRec_;
struct FT_FaceRec_;

namespace phplan::render {

inline constexpr const char* font_path = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

struct Glyph {
  int width = 0, rows = 0;  // bitmap size in pixels
  int left = 0, top = 0;    // bitmap offset from the pen: right, and up from the baseline
  long advance = 0;         // pen advance, 1/64 pixel
  int atlas_x = 0, atlas_y = 0;
};

struct LineMetrics {
  int ascent = 0, descent = 0;  // pixels above and below the baseline
};

std::u32string decode_utf8(std::string_view text);  // invalid bytes become U+FFFD

class GlyphAtlas {
 public:
  GlyphAtlas();  // std::runtime_error naming font_path when the font cannot be loaded
  ~GlyphAtlas();
  GlyphAtlas(const GlyphAtlas&) = delete;
  GlyphAtlas& operator=(const GlyphAtlas&) = delete;

  const Glyph& glyph(char32_t code, int pixel_size);
  LineMetrics metrics(int pixel_size);
  int text_width(std::string_view utf8, int pixel_size);

  // One coverage byte per texel, atlas_width texels a row; texel (0, 0) is fully covered.
  static constexpr int atlas_width = 1024;
  int atlas_height() const { return static_cast<int>(texels_.size()) / atlas_width; }
  const std::vector<std::uint8_t>& texels() const { return texels_; }

 private:
  void select_size(int pixel_size);
  void place(Glyph& glyph, const std::uint8_t* bitmap, int pitch);

  FT_LibraryRec_* library_ = nullptr;
  FT_FaceRec_* face_ = nullptr;
  int selected_size_ = 0;
  std::map<std::pair<int, char32_t>, Glyph> glyphs_;
  std::vector<std::uint8_t> texels_;
  int shelf_x_ = 0, shelf_y_ = 0, shelf_height_ = 0;
};

// Pixel text size as the atlas uses it: whole pixels, at least 1.
int text_pixel_size(double size_px);

// A string's glyphs as textured quads, one shape per glyph. `origin` is the anchor point on the
// baseline (rounded to whole pixels); `vertical` turns the baseline to run upwards.
void draw_text(Mesh& mesh, GlyphAtlas& atlas, Point origin, std::string_view text, int pixel_size,
               Rgba color, Anchor anchor, bool vertical = false);

}  // namespace phplan::render
