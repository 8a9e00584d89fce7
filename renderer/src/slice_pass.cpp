#include "calvaria/renderer/slice_pass.hpp"

#include <algorithm>
#include <cmath>

#include "calvaria/renderer/render_error.hpp"
#include "shader_code.hpp"

namespace calvaria::render {
namespace {

struct SliceConstants {
  glm::mat4 textureFromWorld;
  glm::vec4 centre, right, down, window;
};
static_assert(sizeof(SliceConstants) == 128, "the push constants every device offers");

}  // namespace

SlicePass::SlicePass(const GpuContext& context, const SceneUniforms& uniforms, const TargetFormat& format)
    : context_(context),
      uniforms_(uniforms),
      layout_(context.device(), VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT,
              VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, sizeof(SliceConstants), uniforms.setLayout()) {
  createLinearSampler(context_.device(), sampler_);

  PipelineSpec spec{shader_code::sliceVertex(), shader_code::sliceFragment(), {}, {}};
  pipeline_ = buildPipeline(context_, layout_.pipelineLayout(), format, spec);
  spec.vertexShader = shader_code::sliceScreenVertex();
  spec.depthTest = spec.depthWrite = false;  // a picture over the scene
  screenPipeline_ = buildPipeline(context_, layout_.pipelineLayout(), format, spec);
}

void SlicePass::prepare(const Scene& scene) {
  if (!scene.volume || scene.slices.empty()) return;
  if (scene.volume == source_ && scene.volume->revision == revision_) return;
  const VolumeImage& volume = *scene.volume;
  if (volume.width < 1 || volume.height < 1 || volume.depth < 1 ||
      volume.halfValues.size() != std::size_t(volume.width) * volume.height * volume.depth)
    throw RenderError("a volume image whose voxels do not match its size");
  texture_ = uploadVolumeImage(context_, volume.halfValues.data(), std::uint32_t(volume.width), std::uint32_t(volume.height),
                               std::uint32_t(volume.depth));
  layout_.writeImage(sampler_.get(), texture_.view());
  source_ = scene.volume;
  revision_ = volume.revision;
}

namespace {

glm::vec4 windowConstants(const VolumeSlice& slice) {
  const bool preview = !std::isnan(slice.threshold);
  return glm::vec4(slice.windowWidth, preview ? slice.threshold : 0.0f, preview ? 1.0f : 0.0f, 0.0f);
}

}  // namespace

void SlicePass::record(VkCommandBuffer commands, const Scene& scene) const {
  if (!scene.volume || !source_) return;
  bool bound = false;
  for (const VolumeSlice& slice : scene.slices) {
    if (slice.onScreen) continue;
    if (!bound) {
      vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
      uniforms_.bindFor(commands, layout_.pipelineLayout());
      layout_.bind(commands);
      bound = true;
    }
    SliceConstants constants{source_->textureFromWorld, glm::vec4(slice.centre, slice.halfWidth),
                             glm::vec4(slice.right, slice.halfHeight), glm::vec4(slice.down, slice.windowCentre),
                             windowConstants(slice)};
    vkCmdPushConstants(commands, layout_.pipelineLayout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof constants, &constants);
    vkCmdDraw(commands, 6, 1, 0, 0);
  }
}

void SlicePass::recordOnScreen(VkCommandBuffer commands, const Scene& scene) const {
  if (!scene.volume || !source_) return;
  const VkExtent2D extent = uniforms_.extent();
  const float wide = float(extent.width), high = float(extent.height);
  bool bound = false;
  for (const VolumeSlice& slice : scene.slices) {
    if (!slice.onScreen) continue;
    const glm::vec4 pixels = *slice.onScreen;
    const float x0 = std::clamp(pixels.x, 0.0f, wide), y0 = std::clamp(pixels.y, 0.0f, high);
    const float x1 = std::clamp(pixels.z, 0.0f, wide), y1 = std::clamp(pixels.w, 0.0f, high);
    if (x1 - x0 < 1.0f || y1 - y0 < 1.0f) continue;
    if (!bound) {
      vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, screenPipeline_.handle());
      uniforms_.bindFor(commands, layout_.pipelineLayout());
      layout_.bind(commands);
      bound = true;
    }
    // The picture's (u, v) in -1..1 (u right, v down) to the world, then to the texture.
    const glm::mat4 worldFromPicture(glm::vec4(slice.halfWidth * slice.right, 0.0f), glm::vec4(slice.halfHeight * slice.down, 0.0f),
                                     glm::vec4(0.0f), glm::vec4(slice.centre, 1.0f));
    // Pixels (y down) to clip space (y up: the viewport is flipped); v = -1 is the rectangle's top.
    const glm::vec4 clip(2.0f * pixels.x / wide - 1.0f, 1.0f - 2.0f * pixels.y / high, 2.0f * pixels.z / wide - 1.0f,
                         1.0f - 2.0f * pixels.w / high);
    SliceConstants constants{source_->textureFromWorld * worldFromPicture, clip, glm::vec4(0.0f),
                             glm::vec4(0.0f, 0.0f, 0.0f, slice.windowCentre), windowConstants(slice)};
    const VkRect2D scissor{{int(x0), int(y0)}, {std::uint32_t(x1 - x0), std::uint32_t(y1 - y0)}};
    vkCmdSetScissor(commands, 0, 1, &scissor);
    vkCmdPushConstants(commands, layout_.pipelineLayout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof constants, &constants);
    vkCmdDraw(commands, 6, 1, 0, 0);
  }
  if (bound) {
    const VkRect2D whole{{0, 0}, extent};
    vkCmdSetScissor(commands, 0, 1, &whole);
  }
}

}  // namespace calvaria::render
