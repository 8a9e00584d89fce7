#pragma once
// Everything that draws a Scene into a target of one format: the frame's uniforms, the mesh pass and
// the overlay pass, in their order. The offscreen target, the window and the headset's swapchain each
// hold one and begin and end the rendering around it.

#include <vulkan/vulkan.h>

#include <array>
#include <memory>
#include <optional>
#include <span>

#include "calvaria/scene/scene.hpp"
#include "calvaria/renderer/imgui_pass.hpp"
#include "calvaria/renderer/mesh_pass.hpp"
#include "calvaria/renderer/overlay_pass.hpp"
#include "calvaria/renderer/scene_uniforms.hpp"
#include "calvaria/renderer/slice_pass.hpp"

namespace calvaria::render {

class SceneRenderer {
 public:
  SceneRenderer(const GpuContext& context, const TargetFormat& format);

  // Before recording, with the GPU done with this renderer's previous frame: one view, or two for
  // multiview (the format's view mask then is 0b11). `ui`: ImGui panels drawn last, over everything
  // (it must stay valid until record()).
  void prepare(const Scene& scene, std::span<const CameraView> views, VkExtent2D extent, const ImDrawData* ui = nullptr);
  // Inside a dynamic-rendering scope of the prepared extent.
  void record(VkCommandBuffer commands, const Scene& scene) const;

  const MeshPass& meshPass() const { return meshes_; }

 private:
  const GpuContext& context_;
  TargetFormat format_;
  SceneUniforms uniforms_;
  SlicePass slices_;
  MeshPass meshes_;
  OverlayPass overlays_;
  std::unique_ptr<ImGuiPass> imgui_;  // made with the first frame that has panels
  const ImDrawData* ui_ = nullptr;
  std::optional<std::array<glm::mat4, 2>> clipFromPanel_;  // the panel in the world, per view
};

}  // namespace calvaria::render
