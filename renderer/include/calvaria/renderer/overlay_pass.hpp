#pragma once
// The pass that draws a Scene's overlays (see overlay_geometry.hpp): plane squares among the
// see-through meshes, then the lines and points hidden by the bone, those drawn over it, and last the
// labels and the legend in pixels.

#include <vulkan/vulkan.h>

#include "calvaria/scene/scene.hpp"
#include "calvaria/renderer/gpu_context.hpp"
#include "calvaria/renderer/gpu_resources.hpp"
#include "calvaria/renderer/overlay_geometry.hpp"
#include "calvaria/renderer/pipeline_builder.hpp"
#include "calvaria/renderer/scene_uniforms.hpp"

namespace calvaria::render {

class OverlayPass {
 public:
  OverlayPass(const GpuContext& context, const SceneUniforms& uniforms, const TargetFormat& format);

  // After the uniforms are written for the frame; the GPU must be done with the previous frame.
  void prepare(const Scene& scene);
  void recordPlanes(VkCommandBuffer commands) const;
  void recordLinesAndText(VkCommandBuffer commands) const;

 private:
  // A host-visible vertex buffer that grows to what a frame needs.
  struct Stream {
    GpuBuffer buffer;
    std::uint32_t count = 0;
  };
  void fill(Stream& stream, const void* data, std::size_t count, std::size_t stride);
  void drawLines(VkCommandBuffer commands, const Pipeline& pipeline, const Stream& stream) const;

  const GpuContext& context_;
  const SceneUniforms& uniforms_;
  Pipeline planes_, lines_, linesOnTop_, screen_;
  Stream planeTriangles_, lineSegments_, lineSegmentsOnTop_, screenTriangles_;
};

}  // namespace calvaria::render
