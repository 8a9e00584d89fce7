#include "calvaria/renderer/scene_uniforms.hpp"

#include <algorithm>
#include <cstring>

#include "calvaria/renderer/render_error.hpp"

namespace calvaria::render {
namespace {

// The uniform block of shaders/views.glsl.
struct ViewsBlock {
  glm::mat4 viewProjection[2];
  glm::mat4 viewRotation[2];
  glm::vec4 eye[2];
  glm::vec4 sectionInView[2];
  glm::vec4 viewport;
  glm::vec4 section;
  glm::vec4 sectionCap;
};

// The view matrix's rotation alone: a view may scale the world (a skull held larger in a headset),
// and the lighting wants unit normals.
glm::mat3 rotationOf(const glm::mat4& view) {
  const glm::mat3 linear(view);
  return glm::mat3(glm::normalize(linear[0]), glm::normalize(linear[1]), glm::normalize(linear[2]));
}

}  // namespace

SceneUniforms::SceneUniforms(const GpuContext& context)
    : layout_(context.device(), VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
              VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, sizeof(DrawConstants)),
      buffer_(context, sizeof(ViewsBlock), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
              VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) {
  layout_.writeBuffer(buffer_.handle(), sizeof(ViewsBlock));
}

void SceneUniforms::write(std::span<const CameraView> views, VkExtent2D extent, const std::optional<SectionPlane>& section) {
  if (views.empty() || views.size() > 2) throw RenderError("a frame draws one or two views");
  ViewsBlock block{};
  for (std::size_t k = 0; k < 2; ++k) {
    const CameraView& view = views[std::min(k, views.size() - 1)];
    viewProjection_[k] = block.viewProjection[k] = view.projection * view.view;
    block.eye[k] = glm::inverse(view.view) * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    eye_[k] = glm::vec3(block.eye[k]);
    block.viewRotation[k] = glm::mat4(rotationOf(view.view));
  }
  extent_ = extent;
  block.viewport = glm::vec4(float(extent.width), float(extent.height), 0.0f, 0.0f);
  if (section) {
    const glm::vec3 normal = glm::normalize(section->normal);
    block.section = glm::vec4(normal, glm::dot(normal, section->point));
    block.sectionCap = glm::vec4(section->capColour, 1.0f);
    for (std::size_t k = 0; k < 2; ++k) block.sectionInView[k] = glm::vec4(glm::mat3(block.viewRotation[k]) * normal, 0.0f);
  }
  std::memcpy(buffer_.mapped(), &block, sizeof block);
}

void SceneUniforms::bind(VkCommandBuffer commands) const { layout_.bind(commands); }

}  // namespace calvaria::render
