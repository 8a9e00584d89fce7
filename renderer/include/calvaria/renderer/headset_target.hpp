#pragma once
// Draws both eyes of a frame in one multiview pass straight into the images of a headset's swapchain
// (two array layers, left eye first) and its depth into the depth swapchain's images, so that the
// compositor can reproject. It knows nothing of OpenXR: the xr layer hands it the VkImages and says
// which one each frame acquired.

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "calvaria/scene/scene.hpp"
#include "calvaria/renderer/gpu_context.hpp"
#include "calvaria/renderer/gpu_resources.hpp"
#include "calvaria/renderer/offscreen_renderer.hpp"
#include "calvaria/renderer/scene_renderer.hpp"

namespace calvaria::render {

class HeadsetTarget {
 public:
  // `colourImages` in an sRGB `colourFormat`, `depthImages` (may be empty) in kSceneDepthFormat, each
  // with two layers of `eyeExtent`; they stay owned by the swapchain.
  HeadsetTarget(const GpuContext& context, VkExtent2D eyeExtent, VkFormat colourFormat, std::span<const VkImage> colourImages,
                std::span<const VkImage> depthImages);

  // Draws into colour image `colour` (left in COLOR_ATTACHMENT_OPTIMAL, as the runtime expects it
  // back) and depth image `depth` (DEPTH_STENCIL_ATTACHMENT_OPTIMAL) and waits for the GPU.
  FrameTiming drawFrame(const Scene& scene, const std::array<CameraView, 2>& eyes, std::uint32_t colour,
                        std::optional<std::uint32_t> depth, const ImDrawData* ui = nullptr);

  VkExtent2D eyeExtent() const { return extent_; }

 private:
  const GpuContext& context_;
  VkExtent2D extent_;
  SceneRenderer renderer_;
  std::vector<VkImage> colourImages_, depthImages_;
  std::vector<ImageView> colourViews_, depthViews_;
  std::optional<GpuImage> ownDepth_;  // where depth goes when the runtime takes none
};

}  // namespace calvaria::render
