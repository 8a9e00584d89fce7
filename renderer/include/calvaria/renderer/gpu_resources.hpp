#pragma once
// Move-only owners of Vulkan buffers and images with their memory; every other Vulkan object is held
// by a handle of vulkan_handle.hpp. No vkDestroy* or vkFree* is called outside these two.

#include <vulkan/vulkan.h>

#include <cstddef>
#include <utility>

#include "calvaria/renderer/gpu_context.hpp"
#include "calvaria/renderer/vulkan_handle.hpp"

namespace calvaria::render {

class GpuBuffer {
 public:
  GpuBuffer() = default;
  // `memory` host-visible buffers are mapped for their lifetime (mapped()).
  GpuBuffer(const GpuContext& context, VkDeviceSize size, VkBufferUsageFlags usage, VkMemoryPropertyFlags memory);
  ~GpuBuffer() { release(); }
  GpuBuffer(GpuBuffer&& other) noexcept { *this = std::move(other); }
  GpuBuffer& operator=(GpuBuffer&& other) noexcept;

  VkBuffer handle() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  void* mapped() const { return mapped_; }

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
};

// A device-local buffer filled with `bytes` through a staging buffer.
GpuBuffer uploadBuffer(const GpuContext& context, const void* bytes, VkDeviceSize size, VkBufferUsageFlags usage);

struct GpuImageSpec {
  std::uint32_t width = 1, height = 1, layers = 1;  // two layers for the two eyes of multiview
  VkFormat format = VK_FORMAT_R8G8B8A8_SRGB;
  VkImageUsageFlags usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
  std::uint32_t depth = 1;  // > 1: a 3D image (a CT's voxels), one layer
};

// A 2D image (array), or a 3D image when spec.depth > 1, in device memory with a view over all of it.
class GpuImage {
 public:
  GpuImage() = default;
  GpuImage(const GpuContext& context, const GpuImageSpec& spec);
  ~GpuImage() { release(); }
  GpuImage(GpuImage&& other) noexcept { *this = std::move(other); }
  GpuImage& operator=(GpuImage&& other) noexcept;

  VkImage handle() const { return image_; }
  VkImageView view() const { return view_; }
  const GpuImageSpec& spec() const { return spec_; }

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkImage image_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  GpuImageSpec spec_;
};

// A view over all layers of an image someone else owns (a headset swapchain's image).
class ImageView {
 public:
  ImageView(const GpuContext& context, VkImage image, VkFormat format, VkImageAspectFlags aspect, std::uint32_t layers);
  ~ImageView();
  ImageView(ImageView&& other) noexcept : device_(other.device_), view_(other.view_) { other.view_ = VK_NULL_HANDLE; }
  ImageView& operator=(ImageView&&) = delete;
  ImageView(const ImageView&) = delete;
  ImageView& operator=(const ImageView&) = delete;

  VkImageView handle() const { return view_; }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
};

// An RGBA8 texture filled with `rgba` (width * height * 4 bytes) through a staging buffer, ready to be
// sampled (SHADER_READ_ONLY_OPTIMAL).
GpuImage uploadImage(const GpuContext& context, const std::uint8_t* rgba, std::uint32_t width, std::uint32_t height);

// A 3D R16_SFLOAT texture of `width` × `height` × `depth` half floats (x fastest), through a staging
// buffer, ready to be sampled: a volume's voxels for the slices.
GpuImage uploadVolumeImage(const GpuContext& context, const std::uint16_t* halves, std::uint32_t width, std::uint32_t height,
                           std::uint32_t depth);

// A sampler that filters linearly and clamps to the edge (the font atlas, a CT's voxels), into `sampler`.
void createLinearSampler(VkDevice device, OwnedSampler& sampler);

// An image layout transition (synchronization2) over all of an image's layers.
void transitionImage(VkCommandBuffer commands, VkImage image, VkImageAspectFlags aspect, std::uint32_t layers, VkImageLayout from,
                     VkImageLayout to, VkPipelineStageFlags2 sourceStage, VkAccessFlags2 sourceAccess,
                     VkPipelineStageFlags2 destinationStage, VkAccessFlags2 destinationAccess);

}  // namespace calvaria::render
