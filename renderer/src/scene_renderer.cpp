#include "calvaria/renderer/scene_renderer.hpp"

#include <algorithm>

namespace calvaria::render {

SceneRenderer::SceneRenderer(const GpuContext& context, const TargetFormat& format)
    : context_(context), format_(format), uniforms_(context), slices_(context, uniforms_, format),
      meshes_(context, uniforms_, format), overlays_(context, uniforms_, format) {}

void SceneRenderer::prepare(const Scene& scene, std::span<const CameraView> views, VkExtent2D extent, const ImDrawData* ui) {
  uniforms_.write(views, extent, scene.section);
  slices_.prepare(scene);
  meshes_.prepare(scene);
  overlays_.prepare(scene);
  ui_ = ui;
  clipFromPanel_.reset();
  if (ui_ && scene.panelInWorld) {
    std::array<glm::mat4, 2> placed{};
    for (std::size_t v = 0; v < 2; ++v) {
      const CameraView& view = views[std::min(v, views.size() - 1)];
      placed[v] = view.projection * view.view * *scene.panelInWorld;
    }
    clipFromPanel_ = placed;
  }
  if (ui_) {
    if (!imgui_) imgui_ = std::make_unique<ImGuiPass>(context_, format_);
    imgui_->prepare(*ui_);
  }
}

void SceneRenderer::record(VkCommandBuffer commands, const Scene& scene) const {
  const VkExtent2D extent = uniforms_.extent();
  // A viewport of negative height puts +y up, as in OpenGL, and keeps counter-clockwise faces front.
  const VkViewport viewport{0.0f, float(extent.height), float(extent.width), -float(extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(commands, 0, 1, &viewport);
  vkCmdSetScissor(commands, 0, 1, &scissor);
  // Slices first: opaque, they are under every see-through mesh drawn after them.
  slices_.record(commands, scene);
  uniforms_.bind(commands);
  meshes_.record(commands, scene);
  overlays_.recordPlanes(commands);
  overlays_.recordLinesAndText(commands);
  slices_.recordOnScreen(commands, scene);
  if (ui_) imgui_->record(commands, *ui_, extent, clipFromPanel_ ? &*clipFromPanel_ : nullptr);
}

}  // namespace calvaria::render
