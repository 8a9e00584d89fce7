#include "calvaria/renderer/scene_uniforms.hpp"

#include <algorithm>
#include <cstring>

#include "calvaria/renderer/render_error.hpp"

namespace calvaria::render {
namespace {

// The uniform block of shaders/views.glsl.
struct ViewsBlock {
  glm::mat4 viewProjection[2];
  glm::vec4 eye[2];
  glm::vec4 keyLight[2];
  glm::vec4 toViewer[2];
  glm::vec4 viewport;
  glm::vec4 section;
  glm::vec4 sectionCap;
};

// The key light comes from the viewer's upper left, a little in front: a fixed direction in view space.
glm::vec3 keyLightDirection(const glm::mat4& view) {
  const glm::vec3 inView = glm::normalize(glm::vec3(-0.45f, 0.65f, 0.6f));
  return glm::normalize(glm::vec3(glm::inverse(view) * glm::vec4(inView, 0.0f)));
}

}  // namespace

SceneUniforms::SceneUniforms(const GpuContext& context) : device_(context.device()) {
  try {
    VkDescriptorSetLayoutBinding binding{};
    binding.binding = 0;
    binding.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    binding.descriptorCount = 1;
    binding.stageFlags = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.bindingCount = 1;
    setInfo.pBindings = &binding;
    CALVARIA_VK(vkCreateDescriptorSetLayout(device_, &setInfo, nullptr, &setLayout_));

    const VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(DrawConstants)};
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout_;
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &range;
    CALVARIA_VK(vkCreatePipelineLayout(device_, &layoutInfo, nullptr, &pipelineLayout_));

    const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &poolSize;
    CALVARIA_VK(vkCreateDescriptorPool(device_, &poolInfo, nullptr, &pool_));
    VkDescriptorSetAllocateInfo allocateInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    allocateInfo.descriptorPool = pool_;
    allocateInfo.descriptorSetCount = 1;
    allocateInfo.pSetLayouts = &setLayout_;
    CALVARIA_VK(vkAllocateDescriptorSets(device_, &allocateInfo, &set_));

    buffer_ = GpuBuffer(context, sizeof(ViewsBlock), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    const VkDescriptorBufferInfo bufferInfo{buffer_.handle(), 0, sizeof(ViewsBlock)};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set_;
    write.dstBinding = 0;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    write.pBufferInfo = &bufferInfo;
    vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
  } catch (...) {
    release();
    throw;
  }
}

SceneUniforms::~SceneUniforms() { release(); }

void SceneUniforms::release() {
  if (pool_) vkDestroyDescriptorPool(device_, pool_, nullptr);  // frees the set too
  if (pipelineLayout_) vkDestroyPipelineLayout(device_, pipelineLayout_, nullptr);
  if (setLayout_) vkDestroyDescriptorSetLayout(device_, setLayout_, nullptr);
  pool_ = VK_NULL_HANDLE, pipelineLayout_ = VK_NULL_HANDLE, setLayout_ = VK_NULL_HANDLE;
}

void SceneUniforms::write(std::span<const CameraView> views, VkExtent2D extent, const std::optional<SectionPlane>& section) {
  if (views.empty() || views.size() > 2) throw RenderError("a frame draws one or two views");
  ViewsBlock block{};
  for (std::size_t k = 0; k < 2; ++k) {
    const CameraView& view = views[std::min(k, views.size() - 1)];
    viewProjection_[k] = block.viewProjection[k] = view.projection * view.view;
    block.eye[k] = glm::inverse(view.view) * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    eye_[k] = glm::vec3(block.eye[k]);
    block.keyLight[k] = glm::vec4(keyLightDirection(view.view), 0.0f);
    block.toViewer[k] = glm::vec4(glm::normalize(glm::vec3(glm::inverse(view.view) * glm::vec4(0.0f, 0.0f, 1.0f, 0.0f))), 0.0f);
  }
  extent_ = extent;
  block.viewport = glm::vec4(float(extent.width), float(extent.height), 0.0f, 0.0f);
  if (section) {
    const glm::vec3 normal = glm::normalize(section->normal);
    block.section = glm::vec4(normal, glm::dot(normal, section->point));
    block.sectionCap = glm::vec4(section->capColour, 1.0f);
  }
  std::memcpy(buffer_.mapped(), &block, sizeof block);
}

void SceneUniforms::bind(VkCommandBuffer commands) const {
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 0, 1, &set_, 0, nullptr);
}

}  // namespace calvaria::render
