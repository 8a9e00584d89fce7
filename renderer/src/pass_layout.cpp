#include "calvaria/renderer/pass_layout.hpp"

#include "calvaria/renderer/render_error.hpp"

namespace calvaria::render {

PassLayout::PassLayout(VkDevice device, VkDescriptorType resource, VkShaderStageFlags resourceStages, VkShaderStageFlags pushStages,
                       std::uint32_t pushBytes, VkDescriptorSetLayout below)
    : device_(device), resource_(resource), setIndex_(below ? 1 : 0) {
  VkDescriptorSetLayoutBinding binding{};
  binding.binding = 0;
  binding.descriptorType = resource;
  binding.descriptorCount = 1;
  binding.stageFlags = resourceStages;
  VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  setInfo.bindingCount = 1;
  setInfo.pBindings = &binding;
  CALVARIA_VK(vkCreateDescriptorSetLayout(device_, &setInfo, nullptr, setLayout_.create(device_)));

  const VkPushConstantRange range{pushStages, 0, pushBytes};
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  const VkDescriptorSetLayout both[2] = {below, setLayout_.get()};
  layoutInfo.setLayoutCount = below ? 2 : 1;
  layoutInfo.pSetLayouts = below ? both : setLayout_.address();
  layoutInfo.pushConstantRangeCount = 1;
  layoutInfo.pPushConstantRanges = &range;
  CALVARIA_VK(vkCreatePipelineLayout(device_, &layoutInfo, nullptr, pipelineLayout_.create(device_)));

  const VkDescriptorPoolSize poolSize{resource, 1};
  VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.maxSets = 1;
  poolInfo.poolSizeCount = 1;
  poolInfo.pPoolSizes = &poolSize;
  CALVARIA_VK(vkCreateDescriptorPool(device_, &poolInfo, nullptr, pool_.create(device_)));
  VkDescriptorSetAllocateInfo allocateInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  allocateInfo.descriptorPool = pool_.get();
  allocateInfo.descriptorSetCount = 1;
  allocateInfo.pSetLayouts = setLayout_.address();
  CALVARIA_VK(vkAllocateDescriptorSets(device_, &allocateInfo, &set_));
}

void PassLayout::writeBuffer(VkBuffer buffer, VkDeviceSize bytes) const {
  const VkDescriptorBufferInfo bufferInfo{buffer, 0, bytes};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set_;
  write.descriptorCount = 1;
  write.descriptorType = resource_;
  write.pBufferInfo = &bufferInfo;
  vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
}

void PassLayout::writeImage(VkSampler sampler, VkImageView view) const {
  const VkDescriptorImageInfo imageInfo{sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set_;
  write.descriptorCount = 1;
  write.descriptorType = resource_;
  write.pImageInfo = &imageInfo;
  vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
}

void PassLayout::bindBelow(VkCommandBuffer commands, VkPipelineLayout layout) const {
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set_, 0, nullptr);
}

void PassLayout::bind(VkCommandBuffer commands) const {
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_.get(), setIndex_, 1, &set_, 0, nullptr);
}

}  // namespace calvaria::render
