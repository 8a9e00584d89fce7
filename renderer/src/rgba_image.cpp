#include "calvaria/renderer/rgba_image.hpp"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <memory>

#include "calvaria/renderer/render_error.hpp"

namespace calvaria::render {

std::string encodePng(const RgbaImage& image) {
  std::string bytes;
  const auto append = [](void* context, void* data, int size) { static_cast<std::string*>(context)->append(static_cast<const char*>(data), size); };
  if (!stbi_write_png_to_func(append, &bytes, image.width, image.height, 4, image.pixels.data(), 4 * image.width))
    throw RenderError("PNG encoding failed");
  return bytes;
}

RgbaImage decodePng(std::string_view bytes) {
  int width = 0, height = 0, channels = 0;
  const std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
      stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), static_cast<int>(bytes.size()), &width, &height, &channels, 4),
      stbi_image_free);
  if (!pixels) throw RenderError(std::string("not a readable PNG: ") + stbi_failure_reason());
  RgbaImage image;
  image.width = width;
  image.height = height;
  image.pixels.assign(pixels.get(), pixels.get() + static_cast<std::size_t>(width) * height * 4);
  return image;
}

}  // namespace calvaria::render
