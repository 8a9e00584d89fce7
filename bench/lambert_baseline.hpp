#pragma once
// The yardstick for the renderer's speed: a plain single-pass Lambert renderer of one mesh (one
// pipeline, one draw, no overlays, one sample per pixel) into an offscreen image, waited for. Two
// views are drawn either as one multiview pass into a two-layer image, as the renderer draws them,
// or as two passes into two images.

#include <glm/glm.hpp>
#include <span>

#include "calvaria/scene/scene.hpp"
#include "calvaria/renderer/gpu_context.hpp"
#include "calvaria/renderer/gpu_resources.hpp"
#include "calvaria/renderer/pipeline_builder.hpp"

namespace calvaria::bench {

class LambertBaseline {
 public:
  enum class Stereo { TwoPasses, Multiview };
  LambertBaseline(const render::GpuContext& context, const render::MeshData& mesh, VkExtent2D extent, std::uint32_t views,
                  Stereo stereo = Stereo::TwoPasses);
  ~LambertBaseline();
  // Draws every view, then waits for the GPU. Milliseconds.
  double drawFrame(std::span<const glm::mat4> viewProjections);

 private:
  const render::GpuContext& context_;
  VkExtent2D extent_;
  bool multiview_ = false;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  render::Pipeline pipeline_;
  render::GpuBuffer vertices_, indices_;
  std::uint32_t indexCount_ = 0;
  std::vector<render::GpuImage> colour_, depth_;
};

}  // namespace calvaria::bench
