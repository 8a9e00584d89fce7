#include "calvaria/renderer/window_target.hpp"

#include <algorithm>

#include "calvaria/renderer/render_error.hpp"

namespace calvaria::render {
namespace {

VkSurfaceFormatKHR pickFormat(VkPhysicalDevice device, VkSurfaceKHR surface) {
  std::uint32_t count = 0;
  CALVARIA_VK(vkGetPhysicalDeviceSurfaceFormatsKHR(device, surface, &count, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(count);
  CALVARIA_VK(vkGetPhysicalDeviceSurfaceFormatsKHR(device, surface, &count, formats.data()));
  if (formats.empty()) throw RenderError("the window's surface offers no image formats");
  // sRGB formats: the copy from the scene's sRGB image keeps its bytes.
  for (const VkSurfaceFormatKHR& format : formats)
    if ((format.format == VK_FORMAT_B8G8R8A8_SRGB || format.format == VK_FORMAT_R8G8B8A8_SRGB) &&
        format.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR)
      return format;
  return formats.front();
}

VkPresentModeKHR pickPresentMode(VkPhysicalDevice device, VkSurfaceKHR surface, bool vsync) {
  if (vsync) return VK_PRESENT_MODE_FIFO_KHR;  // always there
  std::uint32_t count = 0;
  CALVARIA_VK(vkGetPhysicalDeviceSurfacePresentModesKHR(device, surface, &count, nullptr));
  std::vector<VkPresentModeKHR> modes(count);
  CALVARIA_VK(vkGetPhysicalDeviceSurfacePresentModesKHR(device, surface, &count, modes.data()));
  for (const VkPresentModeKHR wanted : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
    if (std::find(modes.begin(), modes.end(), wanted) != modes.end()) return wanted;
  return VK_PRESENT_MODE_FIFO_KHR;
}

}  // namespace

WindowTarget::WindowTarget(const GpuContext& context, VkSurfaceKHR surface, bool vsync)
    : context_(context), surface_(context.instance(), surface), vsync_(vsync) {
  const VkDevice device = context_.device();
  VkBool32 supported = VK_FALSE;
  CALVARIA_VK(vkGetPhysicalDeviceSurfaceSupportKHR(context_.physicalDevice(), context_.queueFamily(), surface_.get(), &supported));
  if (!supported) throw RenderError("the GPU's queue cannot present to this window");
  VkSemaphoreCreateInfo semaphoreInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  CALVARIA_VK(vkCreateSemaphore(device, &semaphoreInfo, nullptr, imageAcquired_.create(device)));
  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  fenceInfo.flags = VK_FENCE_CREATE_SIGNALED_BIT;  // no frame is in flight yet
  CALVARIA_VK(vkCreateFence(device, &fenceInfo, nullptr, frameDone_.create(device)));
  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  poolInfo.queueFamilyIndex = context_.queueFamily();
  CALVARIA_VK(vkCreateCommandPool(device, &poolInfo, nullptr, pool_.create(device)));
  commands_ = OwnedCommandBuffer(device, pool_.get());
  renderer_ = std::make_unique<SceneRenderer>(context_, TargetFormat{kSceneColourFormat, kSceneDepthFormat, sceneSamples(context_), 0});
}

WindowTarget::~WindowTarget() {
  vkDeviceWaitIdle(context_.device());  // the last frame may still be drawn or presented
}

void WindowTarget::releaseSwapchain() {
  renderFinished_.clear();
  swapchainImages_.clear();
  swapchain_.reset();
}

void WindowTarget::makeSwapchain(VkExtent2D size) {
  const VkDevice device = context_.device();
  vkDeviceWaitIdle(device);  // the old swapchain's images may still be in use
  VkSurfaceCapabilitiesKHR capabilities;
  CALVARIA_VK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context_.physicalDevice(), surface_.get(), &capabilities));
  if (!(capabilities.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT))
    throw RenderError("the window's swapchain images cannot be copied into");
  VkExtent2D extent = capabilities.currentExtent;
  if (extent.width == 0xFFFFFFFFu) extent = size;  // the surface takes the size the swapchain gives it
  extent.width = std::clamp(extent.width, capabilities.minImageExtent.width, capabilities.maxImageExtent.width);
  extent.height = std::clamp(extent.height, capabilities.minImageExtent.height, capabilities.maxImageExtent.height);
  const VkSurfaceFormatKHR format = pickFormat(context_.physicalDevice(), surface_.get());

  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = surface_.get();
  info.minImageCount = capabilities.maxImageCount == 0 ? capabilities.minImageCount + 1
                                                       : std::min(capabilities.minImageCount + 1, capabilities.maxImageCount);
  info.imageFormat = format.format;
  info.imageColorSpace = format.colorSpace;
  info.imageExtent = extent;
  info.imageArrayLayers = 1;
  info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = capabilities.currentTransform;
  info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  info.presentMode = pickPresentMode(context_.physicalDevice(), surface_.get(), vsync_);
  info.clipped = VK_TRUE;
  info.oldSwapchain = swapchain_.get();
  VkSwapchainKHR made = VK_NULL_HANDLE;
  CALVARIA_VK(vkCreateSwapchainKHR(device, &info, nullptr, &made));
  releaseSwapchain();
  swapchain_ = OwnedSwapchain(device, made);
  extent_ = extent;
  ++swapchainsMade_;

  std::uint32_t count = 0;
  CALVARIA_VK(vkGetSwapchainImagesKHR(device, swapchain_.get(), &count, nullptr));
  swapchainImages_.resize(count);
  CALVARIA_VK(vkGetSwapchainImagesKHR(device, swapchain_.get(), &count, swapchainImages_.data()));
  VkSemaphoreCreateInfo semaphoreInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  renderFinished_.resize(count);
  for (OwnedSemaphore& semaphore : renderFinished_) CALVARIA_VK(vkCreateSemaphore(device, &semaphoreInfo, nullptr, semaphore.create(device)));
  images_.emplace(context_, extent_, 1, sceneSamples(context_));
  outOfDate_ = false;
}

bool WindowTarget::drawFrame(const Scene& scene, const CameraView& camera, VkExtent2D framebufferSize, const ImDrawData* ui) {
  const VkDevice device = context_.device();
  // The previous frame must be done before its uniforms, overlays and meshes are touched again.
  CALVARIA_VK(vkWaitForFences(device, 1, frameDone_.address(), VK_TRUE, UINT64_MAX));
  if (framebufferSize.width == 0 || framebufferSize.height == 0) return false;  // minimised
  if (!swapchain_ || outOfDate_ || framebufferSize.width != extent_.width || framebufferSize.height != extent_.height)
    makeSwapchain(framebufferSize);

  std::uint32_t imageIndex = 0;
  VkResult acquired = vkAcquireNextImageKHR(device, swapchain_.get(), UINT64_MAX, imageAcquired_.get(), VK_NULL_HANDLE, &imageIndex);
  if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
    makeSwapchain(framebufferSize);
    acquired = vkAcquireNextImageKHR(device, swapchain_.get(), UINT64_MAX, imageAcquired_.get(), VK_NULL_HANDLE, &imageIndex);
  }
  if (acquired == VK_SUBOPTIMAL_KHR) outOfDate_ = true;  // draw this one, make a new swapchain next time
  else checkVulkan(acquired, "vkAcquireNextImageKHR");

  renderer_->prepare(scene, std::span(&camera, 1), extent_, ui);
  CALVARIA_VK(vkResetFences(device, 1, frameDone_.address()));
  const VkCommandBuffer commands = commands_.get();
  CALVARIA_VK(vkResetCommandBuffer(commands, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  CALVARIA_VK(vkBeginCommandBuffer(commands, &begin));
  images_->record(commands, *renderer_, scene);
  const VkImage target = swapchainImages_[imageIndex];
  transitionImage(commands, target, VK_IMAGE_ASPECT_COLOR_BIT, 1, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, 0, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  VkImageBlit region{};
  region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.srcOffsets[1] = {int(extent_.width), int(extent_.height), 1};
  region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.dstOffsets[1] = {int(extent_.width), int(extent_.height), 1};
  vkCmdBlitImage(commands, images_->result(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                 &region, VK_FILTER_NEAREST);
  transitionImage(commands, target, VK_IMAGE_ASPECT_COLOR_BIT, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                  VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, 0);
  CALVARIA_VK(vkEndCommandBuffer(commands));

  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = imageAcquired_.get();
  wait.stageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;  // only the copy into the swapchain image waits for it
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = renderFinished_[imageIndex].get();
  signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkCommandBufferSubmitInfo commandInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  commandInfo.commandBuffer = commands;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.waitSemaphoreInfoCount = 1;
  submit.pWaitSemaphoreInfos = &wait;
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &commandInfo;
  submit.signalSemaphoreInfoCount = 1;
  submit.pSignalSemaphoreInfos = &signal;
  CALVARIA_VK(vkQueueSubmit2(context_.queue(), 1, &submit, frameDone_.get()));

  VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  present.waitSemaphoreCount = 1;
  present.pWaitSemaphores = renderFinished_[imageIndex].address();
  present.swapchainCount = 1;
  present.pSwapchains = swapchain_.address();
  present.pImageIndices = &imageIndex;
  const VkResult presented = vkQueuePresentKHR(context_.queue(), &present);
  if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) outOfDate_ = true;
  else checkVulkan(presented, "vkQueuePresentKHR");
  return true;
}

RgbaImage WindowTarget::screenshot() const {
  if (!images_) throw RenderError("no frame has been drawn yet");
  CALVARIA_VK(vkWaitForFences(context_.device(), 1, frameDone_.address(), VK_TRUE, UINT64_MAX));
  return readBack(context_, *images_).front();
}

}  // namespace calvaria::render
