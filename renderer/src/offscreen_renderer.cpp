#include "calvaria/renderer/offscreen_renderer.hpp"

#include <chrono>

#include "calvaria/renderer/render_error.hpp"

namespace calvaria::render {

OffscreenRenderer::OffscreenRenderer(const GpuContext& context, bool multisample)
    : context_(context), samples_(multisample ? sceneSamples(context) : VK_SAMPLE_COUNT_1_BIT) {
  mono_ = std::make_unique<SceneRenderer>(context_, TargetFormat{kSceneColourFormat, kSceneDepthFormat, samples_, 0});
}

RgbaImage OffscreenRenderer::render(const Scene& scene, const CameraView& camera, int width, int height, const ImDrawData* ui) {
  drawFrame(scene, std::span(&camera, 1), width, height, ui);
  return std::move(readBack(context_, *images_).front());
}

std::array<RgbaImage, 2> OffscreenRenderer::renderStereo(const Scene& scene, const std::array<CameraView, 2>& eyes, int width, int height) {
  drawFrame(scene, eyes, width, height);
  std::vector<RgbaImage> pictures = readBack(context_, *images_);
  return {std::move(pictures[0]), std::move(pictures[1])};
}

SceneRenderer& OffscreenRenderer::rendererFor(std::size_t views) {
  if (views == 1) return *mono_;
  if (!stereo_) stereo_ = std::make_unique<SceneRenderer>(context_, TargetFormat{kSceneColourFormat, kSceneDepthFormat, samples_, 0b11});
  return *stereo_;
}

FrameTiming OffscreenRenderer::drawFrame(const Scene& scene, std::span<const CameraView> views, int width, int height,
                                         const ImDrawData* ui) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw RenderError("image size " + std::to_string(width) + "x" + std::to_string(height) + " is outside 1..16384");
  if (views.empty() || views.size() > 2) throw RenderError("a frame draws one or two views");
  const VkExtent2D extent{static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height)};
  const auto layers = static_cast<std::uint32_t>(views.size());
  if (!images_ || images_->extent().width != extent.width || images_->extent().height != extent.height || images_->layers() != layers)
    images_.emplace(context_, extent, layers, samples_);
  SceneRenderer& renderer = rendererFor(views.size());
  renderer.prepare(scene, views, extent, ui);
  FrameTiming timing;
  Clock::time_point submitted;
  context_.submitAndWait(
      [&](VkCommandBuffer commands) { images_->record(commands, renderer, scene); },
      [&] { submitted = Clock::now(); });
  const auto done = Clock::now();
  timing.cpuMilliseconds = std::chrono::duration<double, std::milli>(submitted - start).count();
  timing.gpuWaitMilliseconds = std::chrono::duration<double, std::milli>(done - submitted).count();
  return timing;
}

}  // namespace calvaria::render
