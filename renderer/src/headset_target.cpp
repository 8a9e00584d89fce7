#include "calvaria/renderer/headset_target.hpp"

#include <chrono>

#include "calvaria/renderer/render_error.hpp"
#include "calvaria/renderer/scene_images.hpp"

namespace calvaria::render {

// One sample per pixel: the compositor's lens distortion filters the image anyway, and a CPU device
// cannot afford four at headset resolution.
HeadsetTarget::HeadsetTarget(const GpuContext& context, VkExtent2D eyeExtent, VkFormat colourFormat, std::span<const VkImage> colourImages,
                             std::span<const VkImage> depthImages)
    : context_(context),
      extent_(eyeExtent),
      renderer_(context, TargetFormat{colourFormat, kSceneDepthFormat, VK_SAMPLE_COUNT_1_BIT, 0b11}),
      colourImages_(colourImages.begin(), colourImages.end()),
      depthImages_(depthImages.begin(), depthImages.end()) {
  if (colourImages_.empty()) throw RenderError("a headset swapchain without images");
  for (VkImage image : colourImages_) colourViews_.emplace_back(context, image, colourFormat, VK_IMAGE_ASPECT_COLOR_BIT, 2);
  for (VkImage image : depthImages_) depthViews_.emplace_back(context, image, kSceneDepthFormat, VK_IMAGE_ASPECT_DEPTH_BIT, 2);
  if (depthImages_.empty())
    ownDepth_.emplace(context, GpuImageSpec{eyeExtent.width, eyeExtent.height, 2, kSceneDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                                            VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_DEPTH_BIT});
}

FrameTiming HeadsetTarget::drawFrame(const Scene& scene, const std::array<CameraView, 2>& eyes, std::uint32_t colour,
                                     std::optional<std::uint32_t> depth, const ImDrawData* ui) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  if (colour >= colourImages_.size() || (depth && *depth >= depthImages_.size())) throw RenderError("no such headset swapchain image");
  renderer_.prepare(scene, eyes, extent_, ui);
  const SceneAttachments attachments{colourImages_[colour],
                                     VK_NULL_HANDLE,
                                     depth ? depthImages_[*depth] : ownDepth_->handle(),
                                     colourViews_[colour].handle(),
                                     VK_NULL_HANDLE,
                                     depth ? depthViews_[*depth].handle() : ownDepth_->view(),
                                     extent_,
                                     2,
                                     depth.has_value()};
  FrameTiming timing;
  Clock::time_point submitted;
  context_.submitAndWait([&](VkCommandBuffer commands) { recordSceneDraw(commands, attachments, renderer_, scene); },
                         [&] { submitted = Clock::now(); });
  timing.cpuMilliseconds = std::chrono::duration<double, std::milli>(submitted - start).count();
  timing.gpuWaitMilliseconds = std::chrono::duration<double, std::milli>(Clock::now() - submitted).count();
  return timing;
}

}  // namespace calvaria::render
