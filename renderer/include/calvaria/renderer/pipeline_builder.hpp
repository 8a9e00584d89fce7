#pragma once
// Graphics pipelines for dynamic rendering, described by the few things that differ between passes.

#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "calvaria/renderer/vulkan_handle.hpp"
#include "calvaria/renderer/gpu_context.hpp"

namespace calvaria::render {

struct TargetFormat {
  VkFormat colour = VK_FORMAT_R8G8B8A8_SRGB;
  VkFormat depth = VK_FORMAT_D32_SFLOAT;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  std::uint32_t viewMask = 0;  // 0b11 draws two views at once (multiview), one per image layer
};

struct PipelineSpec {
  std::span<const std::uint32_t> vertexShader, fragmentShader;
  std::vector<VkVertexInputBindingDescription> bindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
  VkCullModeFlags cull = VK_CULL_MODE_NONE;
  bool depthTest = true;
  bool depthWrite = true;
  bool blend = false;  // straight alpha blending
  std::vector<std::int32_t> fragmentConstants;  // values of the fragment shader's constant_id 0, 1, …
};

// A graphics pipeline, owned.
class Pipeline {
 public:
  Pipeline() = default;
  Pipeline(VkDevice device, VkPipeline pipeline) : pipeline_(device, pipeline) {}
  VkPipeline handle() const { return pipeline_.get(); }

 private:
  OwnedPipeline pipeline_;
};

// Counter-clockwise faces are front: with the renderer's flipped viewport, as in OpenGL.
Pipeline buildPipeline(const GpuContext& context, VkPipelineLayout layout, const TargetFormat& format, const PipelineSpec& spec);

}  // namespace calvaria::render
