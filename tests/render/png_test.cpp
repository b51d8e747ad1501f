#include <gtest/gtest.h>

#include <stdexcept>

#include "scene.h"

namespace phplan::render {
namespace {

Image gradient(int width, int height) {
  Image image{width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 4)};
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = static_cast<std::uint8_t>(i * 7 % 251);
  return image;
}

TEST(RenderPng, EncodeDecodeRoundTrip) {
  const Image image = gradient(37, 19);
  const std::string bytes = encode_png(image);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  const Image back = decode_png(bytes);
  EXPECT_EQ(back.width, image.width);
  EXPECT_EQ(back.height, image.height);
  EXPECT_EQ(back.rgba, image.rgba);
}

TEST(RenderPng, RenderedFigureRoundTrips) {
  Figure figure(64, 48, {10, 20, 30, 255});
  Axes& axes = figure.add_axes({0, 0, 64, 48});
  axes.set_limits(0, 1, 0, 1);
  const Image image = figure.render();
  EXPECT_EQ(decode_png(encode_png(image)).rgba, image.rgba);
}

TEST(RenderPng, SameImageSameBytesWithoutTimeChunk) {
  const Image image = gradient(16, 16);
  const std::string bytes = encode_png(image);
  EXPECT_EQ(bytes, encode_png(image));
  EXPECT_EQ(bytes.find("tIME"), std::string::npos);
}

TEST(RenderPng, BadInputIsAClearError) {
  EXPECT_THROW(decode_png("not a png at all"), std::runtime_error);
  std::string truncated = encode_png(gradient(8, 8));
  truncated.resize(truncated.size() / 2);
  EXPECT_THROW(decode_png(truncated), std::runtime_error);
  EXPECT_THROW(encode_png(Image{2, 2, std::vector<std::uint8_t>(3)}), std::runtime_error);
}

}  // namespace
}  // namespace phplan::render
