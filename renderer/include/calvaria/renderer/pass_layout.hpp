#pragma once
// The layout of a pass with one resource (a uniform buffer or a texture) and push constants: the
// descriptor set layout, its one descriptor set, and the pipeline layout over both.

#include <vulkan/vulkan.h>

#include <cstdint>

namespace calvaria::render {

class PassLayout {
 public:
  PassLayout(VkDevice device, VkDescriptorType resource, VkShaderStageFlags resourceStages, VkShaderStageFlags pushStages,
             std::uint32_t pushBytes);
  ~PassLayout();
  PassLayout(const PassLayout&) = delete;
  PassLayout& operator=(const PassLayout&) = delete;

  void writeBuffer(VkBuffer buffer, VkDeviceSize bytes) const;
  void writeImage(VkSampler sampler, VkImageView view) const;  // sampled in SHADER_READ_ONLY_OPTIMAL
  void bind(VkCommandBuffer commands) const;

  VkPipelineLayout pipelineLayout() const { return pipelineLayout_; }

 private:
  void release();
  VkDevice device_;
  VkDescriptorType resource_;
  VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  VkPipelineLayout pipelineLayout_ = VK_NULL_HANDLE;
};

}  // namespace calvaria::render
