#include "calvaria/renderer/scene_images.hpp"

#include <cstring>

namespace calvaria::render {

VkSampleCountFlagBits sceneSamples(const GpuContext& context) {
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(context.physicalDevice(), &properties);
  const VkSampleCountFlags both = properties.limits.framebufferColorSampleCounts & properties.limits.framebufferDepthSampleCounts;
  return (both & VK_SAMPLE_COUNT_4_BIT) ? VK_SAMPLE_COUNT_4_BIT : VK_SAMPLE_COUNT_1_BIT;
}

SceneImages::SceneImages(const GpuContext& context, VkExtent2D extent, std::uint32_t layers, VkSampleCountFlagBits samples)
    : extent_(extent), layers_(layers), samples_(samples) {
  // With several samples the resolved image is the result, else the colour attachment itself.
  const bool multisampled = samples_ != VK_SAMPLE_COUNT_1_BIT;
  const VkImageUsageFlags readable = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  colour_ = GpuImage(context, {extent.width, extent.height, layers, kSceneColourFormat,
                               multisampled ? VkImageUsageFlags(VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT) : readable, samples_,
                               VK_IMAGE_ASPECT_COLOR_BIT});
  if (multisampled)
    resolved_ = GpuImage(context, {extent.width, extent.height, layers, kSceneColourFormat, readable, VK_SAMPLE_COUNT_1_BIT,
                                   VK_IMAGE_ASPECT_COLOR_BIT});
  depth_ = GpuImage(context, {extent.width, extent.height, layers, kSceneDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                              samples_, VK_IMAGE_ASPECT_DEPTH_BIT});
}

VkImage SceneImages::result() const { return samples_ != VK_SAMPLE_COUNT_1_BIT ? resolved_.handle() : colour_.handle(); }

void recordSceneDraw(VkCommandBuffer commands, const SceneAttachments& target, const SceneRenderer& renderer, const Scene& scene) {
  const bool multisampled = target.resolve != VK_NULL_HANDLE;
  const VkPipelineStageFlags2 colourStage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  const VkPipelineStageFlags2 depthStages = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  // From UNDEFINED: the previous frame's contents are not needed. The source stages wait for the
  // previous frame's copy out of the result before it is overwritten.
  transitionImage(commands, target.colour, VK_IMAGE_ASPECT_COLOR_BIT, target.layers, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | colourStage, 0, colourStage,
                  VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  if (multisampled)
    transitionImage(commands, target.resolve, VK_IMAGE_ASPECT_COLOR_BIT, target.layers, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | colourStage, 0, colourStage,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  transitionImage(commands, target.depth, VK_IMAGE_ASPECT_DEPTH_BIT, target.layers, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, depthStages, 0, depthStages,
                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);

  VkRenderingAttachmentInfo colour{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  colour.imageView = target.colourView;
  colour.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  colour.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  colour.storeOp = multisampled ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
  colour.clearValue.color = {{scene.background.r, scene.background.g, scene.background.b, 1.0f}};
  if (multisampled) {
    colour.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
    colour.resolveImageView = target.resolveView;
    colour.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  }
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = target.depthView;
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = target.keepDepth ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, target.extent};
  rendering.layerCount = 1;                        // with multiview the view mask selects the layers instead
  rendering.viewMask = target.layers > 1 ? 0b11 : 0;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &colour;
  rendering.pDepthAttachment = &depth;
  vkCmdBeginRendering(commands, &rendering);
  renderer.record(commands, scene);
  vkCmdEndRendering(commands);
  if (target.keepDepth)
    transitionImage(commands, target.depth, VK_IMAGE_ASPECT_DEPTH_BIT, target.layers, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                    VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, depthStages, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0);
}

void SceneImages::record(VkCommandBuffer commands, const SceneRenderer& renderer, const Scene& scene) const {
  const bool multisampled = samples_ != VK_SAMPLE_COUNT_1_BIT;
  recordSceneDraw(commands,
                  {colour_.handle(), multisampled ? resolved_.handle() : VK_NULL_HANDLE, depth_.handle(), colour_.view(),
                   multisampled ? resolved_.view() : VK_NULL_HANDLE, depth_.view(), extent_, layers_, false},
                  renderer, scene);
  transitionImage(commands, result(), VK_IMAGE_ASPECT_COLOR_BIT, layers_, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                  VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
}

std::vector<RgbaImage> readBack(const GpuContext& context, const SceneImages& images) {
  const VkExtent2D extent = images.extent();
  const VkDeviceSize layerBytes = VkDeviceSize(extent.width) * extent.height * 4;
  GpuBuffer buffer(context, layerBytes * images.layers(), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                   VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  context.submitAndWait([&](VkCommandBuffer commands) {
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, images.layers()};
    copy.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyImageToBuffer(commands, images.result(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer.handle(), 1, &copy);
    VkMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    toHost.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.memoryBarrierCount = 1;
    dependency.pMemoryBarriers = &toHost;
    vkCmdPipelineBarrier2(commands, &dependency);
  });
  std::vector<RgbaImage> pictures(images.layers());
  for (std::uint32_t layer = 0; layer < images.layers(); ++layer) {
    RgbaImage& picture = pictures[layer];
    picture.width = int(extent.width), picture.height = int(extent.height);
    picture.pixels.resize(static_cast<std::size_t>(layerBytes));
    std::memcpy(picture.pixels.data(), static_cast<const std::uint8_t*>(buffer.mapped()) + layer * layerBytes, picture.pixels.size());
  }
  return pictures;
}

}  // namespace calvaria::render
