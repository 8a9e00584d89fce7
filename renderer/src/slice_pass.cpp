#include "calvaria/renderer/slice_pass.hpp"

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

void SlicePass::record(VkCommandBuffer commands, const Scene& scene) const {
  if (!scene.volume || scene.slices.empty() || !source_) return;
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
  uniforms_.bindFor(commands, layout_.pipelineLayout());
  layout_.bind(commands);
  for (const VolumeSlice& slice : scene.slices) {
    SliceConstants constants{source_->textureFromWorld, glm::vec4(slice.centre, slice.halfWidth),
                             glm::vec4(slice.right, slice.halfHeight), glm::vec4(slice.down, slice.windowCentre),
                             glm::vec4(slice.windowWidth, std::isnan(slice.threshold) ? 0.0f : slice.threshold,
                                       std::isnan(slice.threshold) ? 0.0f : 1.0f, 0.0f)};
    vkCmdPushConstants(commands, layout_.pipelineLayout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof constants, &constants);
    vkCmdDraw(commands, 6, 1, 0, 0);
  }
}

}  // namespace calvaria::render
