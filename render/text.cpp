#include "text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace phplan::render {
namespace {

constexpr int solid_block = 2;  // the fully covered texels at the atlas origin
constexpr int glyph_padding = 1;
constexpr char32_t replacement_character = 0xFFFD;

}  // namespace

std::u32string decode_utf8(std::string_view text) {
  std::u32string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const int length = lead < 0x80 ? 1 : (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xE ? 3
                                       : (lead >> 3) == 0x1E ? 4 : 0;
    if (length == 0 || i + length > text.size()) {
      out.push_back(replacement_character);
      ++i;
      continue;
    }
    char32_t code = length == 1 ? lead : lead & (0x7F >> length);
    bool valid = true;
    for (int k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      valid = valid && (next >> 6) == 0x2;
      code = (code << 6) | (next & 0x3F);
    }
    out.push_back(valid ? code : replacement_character);
    i += valid ? length : 1;
  }
  return out;
}

int text_pixel_size(double size_px) {
  if (!std::isfinite(size_px) || size_px <= 0)
    throw std::runtime_error("render: text size must be a positive number of pixels");
  return std::max(1, static_cast<int>(std::lround(size_px)));
}

GlyphAtlas::GlyphAtlas() : texels_(static_cast<std::size_t>(atlas_width) * solid_block, 0) {
  if (!std::filesystem::exists(font_path))
    throw std::runtime_error(std::string("render: font not found: ") + font_path +
                             " (install the package fonts-dejavu-core)");
  if (FT_Init_FreeType(&library_) != 0) throw std::runtime_error("render: FreeType failed to start");
  if (const FT_Error error = FT_New_Face(library_, font_path, 0, &face_); error != 0) {
    FT_Done_FreeType(library_);
    throw std::runtime_error(std::string("render: FreeType cannot load the font ") + font_path +
                             " (error " + std::to_string(error) + ")");
  }
  for (int y = 0; y < solid_block; ++y)
    for (int x = 0; x < solid_block; ++x) texels_[y * atlas_width + x] = 255;
  shelf_x_ = solid_block + glyph_padding;
  shelf_height_ = solid_block;
}

GlyphAtlas::~GlyphAtlas() {
  FT_Done_Face(face_);
  FT_Done_FreeType(library_);
}

void GlyphAtlas::select_size(int pixel_size) {
  if (pixel_size == selected_size_) return;
  if (FT_Set_Pixel_Sizes(face_, 0, static_cast<FT_UInt>(pixel_size)) != 0)
    throw std::runtime_error("render: FreeType cannot set a " + std::to_string(pixel_size) +
                             " px size for " + font_path);
  selected_size_ = pixel_size;
}

LineMetrics GlyphAtlas::metrics(int pixel_size) {
  select_size(pixel_size);
  const FT_Size_Metrics& size = face_->size->metrics;
  return {static_cast<int>((size.ascender + 63) / 64), static_cast<int>((-size.descender + 63) / 64)};
}

const Glyph& GlyphAtlas::glyph(char32_t code, int pixel_size) {
  const auto key = std::make_pair(pixel_size, code);
  if (auto found = glyphs_.find(key); found != glyphs_.end()) return found->second;
  select_size(pixel_size);
  if (const FT_Error error = FT_Load_Char(face_, code, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT);
      error != 0)
    throw std::runtime_error("render: FreeType cannot render U+" + std::to_string(code) +
                             " from " + font_path + " (error " + std::to_string(error) + ")");
  const FT_GlyphSlot slot = face_->glyph;
  Glyph glyph;
  glyph.width = static_cast<int>(slot->bitmap.width);
  glyph.rows = static_cast<int>(slot->bitmap.rows);
  glyph.left = slot->bitmap_left;
  glyph.top = slot->bitmap_top;
  glyph.advance = slot->advance.x;
  place(glyph, slot->bitmap.buffer, slot->bitmap.pitch);
  return glyphs_.emplace(key, glyph).first->second;
}

// Shelf packing in first-use order: deterministic, and glyphs never share texels.
void GlyphAtlas::place(Glyph& glyph, const std::uint8_t* bitmap, int pitch) {
  if (glyph.width == 0 || glyph.rows == 0) return;
  if (glyph.width + glyph_padding > atlas_width)
    throw std::runtime_error("render: text size too large for the glyph atlas");
  if (shelf_x_ + glyph.width > atlas_width) {
    shelf_y_ += shelf_height_ + glyph_padding;
    shelf_x_ = 0;
    shelf_height_ = 0;
  }
  glyph.atlas_x = shelf_x_;
  glyph.atlas_y = shelf_y_;
  shelf_x_ += glyph.width + glyph_padding;
  shelf_height_ = std::max(shelf_height_, glyph.rows);
  const auto rows_needed = static_cast<std::size_t>(shelf_y_ + shelf_height_);
  if (texels_.size() < rows_needed * atlas_width) texels_.resize(rows_needed * atlas_width, 0);
  for (int y = 0; y < glyph.rows; ++y) {
    const std::uint8_t* row = bitmap + static_cast<std::ptrdiff_t>(y) * pitch;
    std::copy(row, row + glyph.width,
              texels_.begin() + static_cast<std::ptrdiff_t>(glyph.atlas_y + y) * atlas_width +
                  glyph.atlas_x);
  }
}

int GlyphAtlas::text_width(std::string_view utf8, int pixel_size) {
  long pen = 0;
  for (char32_t code : decode_utf8(utf8)) pen += glyph(code, pixel_size).advance;
  return static_cast<int>((pen + 32) / 64);
}

void draw_text(Mesh& mesh, GlyphAtlas& atlas, Point origin, std::string_view text, int pixel_size,
               Rgba color, Anchor anchor, bool vertical) {
  const double width = atlas.text_width(text, pixel_size);
  const double shift = anchor == Anchor::left ? 0 : anchor == Anchor::center ? std::floor(width / 2) : width;
  // Whole-pixel origins keep glyph quads aligned with texels (exact coverage, no filtering).
  const double base_x = std::round(origin.x), base_y = std::round(origin.y);
  // Text-space (along the baseline, down from it) to figure pixels.
  auto place = [&](double along, double down) {
    return vertical ? Point{base_x + down, base_y - along} : Point{base_x + along, base_y + down};
  };
  long pen = 0;
  for (char32_t code : decode_utf8(text)) {
    const Glyph& glyph = atlas.glyph(code, pixel_size);
    const double x0 = static_cast<double>((pen + 32) / 64) - shift + glyph.left;
    pen += glyph.advance;
    if (glyph.width == 0 || glyph.rows == 0) continue;
    const double y0 = -glyph.top, x1 = x0 + glyph.width, y1 = y0 + glyph.rows;
    const double u0 = glyph.atlas_x, v0 = glyph.atlas_y;
    const double u1 = u0 + glyph.width, v1 = v0 + glyph.rows;
    mesh.begin_shape(color);
    mesh.textured_quad({place(x0, y0), place(x1, y0), place(x1, y1), place(x0, y1)},
                       {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}});
  }
}

}  // namespace phplan::render
