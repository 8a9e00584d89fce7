#pragma once
// Draws Dear ImGui's panels over a scene, inside the same dynamic-rendering scope (the ImGui 1.86
// Vulkan backend Debian ships needs render passes, so the project draws ImGui's draw data itself):
// one pipeline, the font atlas as a texture, ImGui's clip rectangles as scissors. The same pass draws
// panels offscreen (tested by golden images), into the desktop window, and later onto the headset's
// in-VR menu quad.

#include <vulkan/vulkan.h>

#include <array>

#include <glm/mat4x4.hpp>

#include "calvaria/renderer/gpu_context.hpp"
#include "calvaria/renderer/gpu_resources.hpp"
#include "calvaria/renderer/pass_layout.hpp"
#include "calvaria/renderer/pipeline_builder.hpp"

struct ImDrawData;

namespace calvaria::render {

class ImGuiPass {
 public:
  // Needs a current ImGui context: it uploads that context's font atlas.
  ImGuiPass(const GpuContext& context, const TargetFormat& format);
  ~ImGuiPass();
  ImGuiPass(const ImGuiPass&) = delete;
  ImGuiPass& operator=(const ImGuiPass&) = delete;

  // Copies the frame's vertices; the GPU must be done with the previous frame.
  void prepare(const ImDrawData& data);
  // Inside the dynamic-rendering scope of a picture `extent` in size: over the picture, or, with
  // `clipFromPanel` (per view: the panel's pixels to clip space), on a panel placed in the world,
  // drawn over the scene (clip rectangles are not applied there: a panel's window does not scroll).
  void record(VkCommandBuffer commands, const ImDrawData& data, VkExtent2D extent,
              const std::array<glm::mat4, 2>* clipFromPanel = nullptr) const;

 private:
  const GpuContext& context_;
  PassLayout layout_;
  OwnedSampler sampler_;
  GpuImage atlas_;
  Pipeline pipeline_, worldPipeline_;
  GpuBuffer vertices_, indices_;
};

}  // namespace calvaria::render
