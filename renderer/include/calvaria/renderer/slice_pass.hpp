#pragma once
// The pass that draws CT slices: the scene's volume as a 3D texture (R16_SFLOAT, uploaded once per
// volume), each slice a rectangle whose pixels sample it trilinearly and apply the window in the
// fragment shader. Slices are opaque and depth-tested, so meshes cross them where they cross in space;
// a 2D slice view is the same picture drawn flat in a rectangle of the screen.

#include <vulkan/vulkan.h>

#include <memory>

#include "calvaria/scene/scene.hpp"
#include "calvaria/renderer/gpu_context.hpp"
#include "calvaria/renderer/gpu_resources.hpp"
#include "calvaria/renderer/pass_layout.hpp"
#include "calvaria/renderer/pipeline_builder.hpp"
#include "calvaria/renderer/scene_uniforms.hpp"

namespace calvaria::render {

class SlicePass {
 public:
  SlicePass(const GpuContext& context, const SceneUniforms& uniforms, const TargetFormat& format);

  // Uploads the scene's volume when it is new (or its revision changed). The GPU must be done with
  // the previous frame.
  void prepare(const Scene& scene);
  // The slices in the world, first in the frame (opaque, depth-tested).
  void record(VkCommandBuffer commands, const Scene& scene) const;
  // The 2D slice views (those `onScreen`), over the scene and under the panels.
  void recordOnScreen(VkCommandBuffer commands, const Scene& scene) const;

 private:
  const GpuContext& context_;
  const SceneUniforms& uniforms_;
  PassLayout layout_;
  OwnedSampler sampler_;
  Pipeline pipeline_, screenPipeline_;
  std::shared_ptr<const VolumeImage> source_;  // kept alive so that its address is never reused
  std::uint64_t revision_ = 0;
  GpuImage texture_;
};

}  // namespace calvaria::render
