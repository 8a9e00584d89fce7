#pragma once
// The layout of a pass with one resource (a uniform buffer or a texture) and push constants: the
// descriptor set layout, its one descriptor set, and the pipeline layout over both. A pass that also
// reads the frame's uniforms names their set layout as `below`: it is set 0, the pass's own set 1.

#include <vulkan/vulkan.h>

#include <cstdint>

#include "calvaria/renderer/vulkan_handle.hpp"

namespace calvaria::render {

class PassLayout {
 public:
  PassLayout(VkDevice device, VkDescriptorType resource, VkShaderStageFlags resourceStages, VkShaderStageFlags pushStages,
             std::uint32_t pushBytes, VkDescriptorSetLayout below = VK_NULL_HANDLE);
  PassLayout(const PassLayout&) = delete;
  PassLayout& operator=(const PassLayout&) = delete;

  void writeBuffer(VkBuffer buffer, VkDeviceSize bytes) const;
  void writeImage(VkSampler sampler, VkImageView view) const;  // sampled in SHADER_READ_ONLY_OPTIMAL
  void bind(VkCommandBuffer commands) const;
  // This set as set 0 of another pass's layout (one made with this set layout as its `below`).
  void bindBelow(VkCommandBuffer commands, VkPipelineLayout layout) const;

  VkPipelineLayout pipelineLayout() const { return pipelineLayout_.get(); }
  VkDescriptorSetLayout setLayout() const { return setLayout_.get(); }

 private:
  VkDevice device_;
  VkDescriptorType resource_;
  OwnedDescriptorSetLayout setLayout_;
  OwnedDescriptorPool pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;  // the pool's: freed with it
  std::uint32_t setIndex_ = 0;            // 1 when a `below` set comes first
  OwnedPipelineLayout pipelineLayout_;
};

}  // namespace calvaria::render
