#pragma once
// Draws Scenes into a window's swapchain: the scene goes into the renderer's own images (the same as
// offscreen, so a window shows exactly what `calvaria render` writes) and is copied into the
// swapchain image, which is then presented. The swapchain is made again when the window's size
// changes or the driver says it is out of date; a minimised window (size 0) draws nothing. One frame
// is in flight: a frame's resources are reused or destroyed only after the GPU finished it.

#include <vulkan/vulkan.h>

#include <memory>
#include <optional>
#include <vector>

#include "calvaria/scene/scene.hpp"
#include "calvaria/renderer/gpu_context.hpp"
#include "calvaria/renderer/rgba_image.hpp"
#include "calvaria/renderer/scene_images.hpp"
#include "calvaria/renderer/scene_renderer.hpp"
#include "calvaria/renderer/vulkan_handle.hpp"

namespace calvaria::render {

class WindowTarget {
 public:
  // Takes ownership of `surface`. `vsync`: present at the display's rate (FIFO) rather than at once.
  WindowTarget(const GpuContext& context, VkSurfaceKHR surface, bool vsync = true);
  ~WindowTarget();
  WindowTarget(const WindowTarget&) = delete;
  WindowTarget& operator=(const WindowTarget&) = delete;

  // Draws and presents one frame at the window's framebuffer size; false when the window is
  // minimised and nothing was drawn.
  bool drawFrame(const Scene& scene, const CameraView& camera, VkExtent2D framebufferSize, const ImDrawData* ui = nullptr);
  // The last frame drawn, read back (what the window shows).
  RgbaImage screenshot() const;

  std::size_t swapchainsMade() const { return swapchainsMade_; }
  VkExtent2D extent() const { return extent_; }

 private:
  void makeSwapchain(VkExtent2D size);
  void releaseSwapchain();

  // Destroyed in reverse: the frame's objects, the swapchain, then the surface it was made on.
  const GpuContext& context_;
  OwnedSurface surface_;
  bool vsync_;
  OwnedSwapchain swapchain_;
  VkExtent2D extent_{0, 0};
  std::vector<VkImage> swapchainImages_;         // the swapchain's own
  std::vector<OwnedSemaphore> renderFinished_;  // one per swapchain image: presentation may still hold one
  OwnedSemaphore imageAcquired_;
  OwnedFence frameDone_;
  OwnedCommandPool pool_;
  OwnedCommandBuffer commands_;
  bool outOfDate_ = false;
  std::size_t swapchainsMade_ = 0;
  std::unique_ptr<SceneRenderer> renderer_;
  std::optional<SceneImages> images_;
};

}  // namespace calvaria::render
