#pragma once
// What every draw of a frame shares: the cameras, the lights, the picture size and the section plane,
// in one uniform buffer, with the descriptor set and the pipeline layout (that set plus the push
// constants of one draw) that the scene's passes use.

#include <vulkan/vulkan.h>

#include <glm/glm.hpp>
#include <span>

#include "calvaria/scene/scene.hpp"
#include "calvaria/renderer/gpu_context.hpp"
#include "calvaria/renderer/gpu_resources.hpp"
#include "calvaria/renderer/pass_layout.hpp"

namespace calvaria::render {

// The push constants of one lit draw (see shaders/draw.glsl).
struct DrawConstants {
  glm::mat4 model{1.0f};
  glm::vec4 colour{1.0f};
  glm::vec4 backColour{0.0f};  // w: a closed solid
  glm::vec4 scalars{0.0f};     // colour map, min, max, highlight
};

class SceneUniforms {
 public:
  explicit SceneUniforms(const GpuContext& context);

  // One view, or two (the eyes) for multiview. The GPU must be done with the previous frame.
  void write(std::span<const CameraView> views, VkExtent2D extent, const std::optional<SectionPlane>& section);
  void bind(VkCommandBuffer commands) const;
  // For a pass whose layout has the uniforms as its set 0 but push constants of its own (those make
  // the layouts incompatible, so the set is bound again with the pass's layout).
  void bindFor(VkCommandBuffer commands, VkPipelineLayout layout) const { layout_.bindBelow(commands, layout); }

  VkPipelineLayout layout() const { return layout_.pipelineLayout(); }
  VkDescriptorSetLayout setLayout() const { return layout_.setLayout(); }  // for passes that add a set of their own
  const glm::mat4& viewProjection(std::size_t view) const { return viewProjection_[view]; }
  const glm::vec3& eye(std::size_t view) const { return eye_[view]; }
  VkExtent2D extent() const { return extent_; }

 private:
  PassLayout layout_;
  GpuBuffer buffer_;
  glm::mat4 viewProjection_[2]{};
  glm::vec3 eye_[2]{};
  VkExtent2D extent_{1, 1};
};

}  // namespace calvaria::render
