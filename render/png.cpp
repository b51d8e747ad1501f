// PNG through libpng, in memory. libpng reports errors by longjmp, so each libpng call sequence
// runs in a function holding no C++ objects with destructors, and the caller throws.
#include <png.h>

#include <csetjmp>
#include <cstring>
#include <stdexcept>
#include <string>

#include "scene.h"

namespace phplan::render {
namespace {

constexpr int compression_level = 6;  // fixed, so the same image always gives the same bytes

struct ErrorMessage {
  char text[256] = "unknown libpng error";
};

void record_error(png_structp png, png_const_charp message) {
  auto* error = static_cast<ErrorMessage*>(png_get_error_ptr(png));
  std::strncpy(error->text, message, sizeof error->text - 1);
  png_longjmp(png, 1);
}

void ignore_warning(png_structp, png_const_charp) {}

void append_bytes(png_structp png, png_bytep data, png_size_t size) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), size);
}

void flush_nothing(png_structp) {}

struct MemoryReader {
  const std::string* bytes;
  std::size_t offset;
};

void read_bytes(png_structp png, png_bytep data, png_size_t size) {
  auto* reader = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (reader->bytes->size() - reader->offset < size) png_error(png, "the PNG data ends early");
  std::memcpy(data, reader->bytes->data() + reader->offset, size);
  reader->offset += size;
}

bool write_rgba(png_structp png, png_infop info, const Image& image, png_bytep* rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height),
               8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, compression_level);
  png_set_rows(png, info, rows);
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  return true;
}

bool read_header(png_structp png, png_infop info, png_uint_32* width, png_uint_32* height) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  // Whatever the stored format, hand back 8-bit RGBA.
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_filler(png, 0xFF, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  *width = png_get_image_width(png, info);
  *height = png_get_image_height(png, info);
  if (png_get_rowbytes(png, info) != static_cast<png_size_t>(*width) * 4)
    png_error(png, "unsupported PNG pixel format");
  return true;
}

bool read_rows(png_structp png, png_infop info, png_bytep* rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, info);
  return true;
}

std::vector<png_bytep> row_pointers(std::uint8_t* pixels, int width, int height) {
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) rows[y] = pixels + static_cast<std::size_t>(y) * width * 4;
  return rows;
}

}  // namespace

std::string encode_png(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw std::runtime_error("render: encode_png needs a non-empty image with width*height*4 bytes");
  ErrorMessage error;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, record_error, ignore_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("render: libpng cannot start a PNG writer");
  }
  std::string bytes;
  png_set_write_fn(png, &bytes, append_bytes, flush_nothing);
  // libpng only reads through the row pointers.
  std::vector<png_bytep> rows =
      row_pointers(const_cast<std::uint8_t*>(image.rgba.data()), image.width, image.height);
  const bool ok = write_rgba(png, info, image, rows.data());
  png_destroy_write_struct(&png, &info);
  if (!ok) throw std::runtime_error(std::string("render: PNG encoding failed: ") + error.text);
  return bytes;
}

Image decode_png(const std::string& bytes) {
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    throw std::runtime_error("render: decode_png: the data is not a PNG");
  ErrorMessage error;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, record_error, ignore_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw std::runtime_error("render: libpng cannot start a PNG reader");
  }
  MemoryReader reader{&bytes, 0};
  png_set_read_fn(png, &reader, read_bytes);
  png_uint_32 width = 0, height = 0;
  if (!read_header(png, info, &width, &height)) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(std::string("render: decode_png: ") + error.text);
  }
  Image image{static_cast<int>(width), static_cast<int>(height),
              std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 4)};
  std::vector<png_bytep> rows = row_pointers(image.rgba.data(), image.width, image.height);
  const bool ok = read_rows(png, info, rows.data());
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok) throw std::runtime_error(std::string("render: decode_png: ") + error.text);
  return image;
}

}  // namespace phplan::render
