#pragma once
// An 8-bit RGBA picture in memory (rows top to bottom, sRGB), as the offscreen target reads it back,
// and its PNG encoding for screenshots and golden images.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace calvaria::render {

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4

  const std::uint8_t* at(int x, int y) const { return pixels.data() + 4 * (static_cast<std::size_t>(y) * width + x); }
};

std::string encodePng(const RgbaImage& image);
// Throws RenderError when `bytes` is not a PNG.
RgbaImage decodePng(std::string_view bytes);

}  // namespace calvaria::render
