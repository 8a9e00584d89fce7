#pragma once
// Draws a Scene into an image of any size and reads it back: `calvaria render`, the README pictures
// and every golden-image test. With two camera views it draws both eyes at once with multiview into
// a two-layer image, as the headset does.

#include <array>
#include <memory>
#include <optional>

#include "calvaria/scene/scene.hpp"
#include "calvaria/renderer/gpu_context.hpp"
#include "calvaria/renderer/rgba_image.hpp"
#include "calvaria/renderer/scene_images.hpp"
#include "calvaria/renderer/scene_renderer.hpp"

namespace calvaria::render {

// Where a frame's time went: on the CPU (the scene walk, uploads, recording) and waiting for the GPU.
struct FrameTiming {
  double cpuMilliseconds = 0.0;
  double gpuWaitMilliseconds = 0.0;
};

class OffscreenRenderer {
 public:
  // `multisample`: four samples per pixel where the device has them (smooth edges), else one.
  explicit OffscreenRenderer(const GpuContext& context, bool multisample = true);

  // Draws one or two views and waits for the GPU, without reading the picture back (benchmarks).
  // `ui`: ImGui panels drawn over the scene.
  FrameTiming drawFrame(const Scene& scene, std::span<const CameraView> views, int width, int height, const ImDrawData* ui = nullptr);

  RgbaImage render(const Scene& scene, const CameraView& camera, int width, int height, const ImDrawData* ui = nullptr);
  // Both eyes in one multiview pass; element k is layer k (left eye first).
  std::array<RgbaImage, 2> renderStereo(const Scene& scene, const std::array<CameraView, 2>& eyes, int width, int height);

  const MeshPass& monoPass() const { return mono_->meshPass(); }

 private:
  SceneRenderer& rendererFor(std::size_t views);

  const GpuContext& context_;
  VkSampleCountFlagBits samples_;
  std::unique_ptr<SceneRenderer> mono_, stereo_;
  std::optional<SceneImages> images_;
};

}  // namespace calvaria::render
