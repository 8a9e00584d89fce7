#include "calvaria/renderer/imgui_pass.hpp"

#include <imgui.h>

#include <cstring>

#include "calvaria/renderer/render_error.hpp"
#include "shader_code.hpp"

namespace calvaria::render {

ImGuiPass::ImGuiPass(const GpuContext& context, const TargetFormat& format)
    : context_(context),
      layout_(context.device(), VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT, VK_SHADER_STAGE_VERTEX_BIT,
              2 * sizeof(glm::mat4)) {  // the screen's scale and offset, or the world panel's two matrices
  const VkDevice device = context_.device();
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  atlas_ = uploadImage(context_, pixels, static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height));

  createLinearSampler(device, sampler_);

  layout_.writeImage(sampler_.get(), atlas_.view());

  PipelineSpec spec{shader_code::imguiVertex(), shader_code::imguiFragment(),
                    {{0, sizeof(ImDrawVert), VK_VERTEX_INPUT_RATE_VERTEX}},
                    {{0, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(ImDrawVert, pos)},
                     {1, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(ImDrawVert, uv)},
                     {2, 0, VK_FORMAT_R8G8B8A8_UNORM, offsetof(ImDrawVert, col)}}};
  spec.depthTest = false;
  spec.depthWrite = false;
  spec.blend = true;
  pipeline_ = buildPipeline(context_, layout_.pipelineLayout(), format, spec);
  spec.vertexShader = shader_code::imguiWorldVertex();
  worldPipeline_ = buildPipeline(context_, layout_.pipelineLayout(), format, spec);
}

ImGuiPass::~ImGuiPass() = default;

void ImGuiPass::prepare(const ImDrawData& data) {
  const auto vertexBytes = VkDeviceSize(std::max(data.TotalVtxCount, 1)) * sizeof(ImDrawVert);
  const auto indexBytes = VkDeviceSize(std::max(data.TotalIdxCount, 1)) * sizeof(ImDrawIdx);
  const VkMemoryPropertyFlags hostVisible = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  if (vertices_.size() < vertexBytes) vertices_ = GpuBuffer(context_, vertexBytes * 3 / 2, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, hostVisible);
  if (indices_.size() < indexBytes) indices_ = GpuBuffer(context_, indexBytes * 3 / 2, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, hostVisible);
  auto* vertex = static_cast<ImDrawVert*>(vertices_.mapped());
  auto* index = static_cast<ImDrawIdx*>(indices_.mapped());
  for (int list = 0; list < data.CmdListsCount; ++list) {
    const ImDrawList& drawList = *data.CmdLists[list];
    std::memcpy(vertex, drawList.VtxBuffer.Data, drawList.VtxBuffer.Size * sizeof(ImDrawVert));
    std::memcpy(index, drawList.IdxBuffer.Data, drawList.IdxBuffer.Size * sizeof(ImDrawIdx));
    vertex += drawList.VtxBuffer.Size;
    index += drawList.IdxBuffer.Size;
  }
}

void ImGuiPass::record(VkCommandBuffer commands, const ImDrawData& data, VkExtent2D extent,
                       const std::array<glm::mat4, 2>* clipFromPanel) const {
  if (data.TotalVtxCount == 0) return;
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, (clipFromPanel ? worldPipeline_ : pipeline_).handle());
  layout_.bind(commands);
  const VkDeviceSize offset = 0;
  const VkBuffer vertexBuffer = vertices_.handle();
  vkCmdBindVertexBuffers(commands, 0, 1, &vertexBuffer, &offset);
  vkCmdBindIndexBuffer(commands, indices_.handle(), 0, sizeof(ImDrawIdx) == 2 ? VK_INDEX_TYPE_UINT16 : VK_INDEX_TYPE_UINT32);
  // ImGui's pixels (y down from DisplayPos) to clip space; the renderer's viewport is flipped, +y up.
  const float ui[4] = {2.0f / data.DisplaySize.x, -2.0f / data.DisplaySize.y, -1.0f - data.DisplayPos.x * 2.0f / data.DisplaySize.x,
                       1.0f + data.DisplayPos.y * 2.0f / data.DisplaySize.y};
  if (clipFromPanel) vkCmdPushConstants(commands, layout_.pipelineLayout(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(*clipFromPanel), clipFromPanel->data());
  else vkCmdPushConstants(commands, layout_.pipelineLayout(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof ui, ui);
  const VkRect2D whole{{0, 0}, extent};
  int vertexOffset = 0, indexOffset = 0;
  for (int list = 0; list < data.CmdListsCount; ++list) {
    const ImDrawList& drawList = *data.CmdLists[list];
    for (const ImDrawCmd& command : drawList.CmdBuffer) {
      if (clipFromPanel) {  // on a panel in the world: no scissors
        vkCmdDrawIndexed(commands, command.ElemCount, 1, indexOffset + int(command.IdxOffset), vertexOffset + int(command.VtxOffset), 0);
        continue;
      }
      // Scissors are in framebuffer pixels from the top-left, like ImGui's clip rectangles.
      const float x0 = std::max(command.ClipRect.x - data.DisplayPos.x, 0.0f), y0 = std::max(command.ClipRect.y - data.DisplayPos.y, 0.0f);
      const float x1 = std::min(command.ClipRect.z - data.DisplayPos.x, float(extent.width));
      const float y1 = std::min(command.ClipRect.w - data.DisplayPos.y, float(extent.height));
      if (x1 <= x0 || y1 <= y0) continue;
      const VkRect2D scissor{{int(x0), int(y0)}, {std::uint32_t(x1 - x0), std::uint32_t(y1 - y0)}};
      vkCmdSetScissor(commands, 0, 1, &scissor);
      vkCmdDrawIndexed(commands, command.ElemCount, 1, indexOffset + int(command.IdxOffset), vertexOffset + int(command.VtxOffset), 0);
    }
    vertexOffset += drawList.VtxBuffer.Size;
    indexOffset += drawList.IdxBuffer.Size;
  }
  vkCmdSetScissor(commands, 0, 1, &whole);
}

}  // namespace calvaria::render
