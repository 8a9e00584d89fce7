#include "calvaria/renderer/overlay_pass.hpp"

#include <cstring>

#include "shader_code.hpp"

namespace calvaria::render {

OverlayPass::OverlayPass(const GpuContext& context, const SceneUniforms& uniforms, const TargetFormat& format)
    : context_(context), uniforms_(uniforms) {
  PipelineSpec planes{shader_code::worldVertex(), shader_code::flatFragment(),
                      {{0, sizeof(WorldVertex), VK_VERTEX_INPUT_RATE_VERTEX}},
                      {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(WorldVertex, position)},
                       {1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(WorldVertex, colour)}}};
  planes.depthWrite = false;
  planes.blend = true;
  planes_ = buildPipeline(context_, uniforms_.layout(), format, planes);

  PipelineSpec lines{shader_code::lineVertex(), shader_code::flatFragment(),
                     {{0, sizeof(LineSegment), VK_VERTEX_INPUT_RATE_INSTANCE}},
                     {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(LineSegment, from)},
                      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(LineSegment, to)},
                      {2, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(LineSegment, colour)},
                      {3, 0, VK_FORMAT_R32_SFLOAT, offsetof(LineSegment, width)}}};
  lines.depthWrite = false;
  lines.blend = true;
  lines_ = buildPipeline(context_, uniforms_.layout(), format, lines);
  lines.depthTest = false;
  linesOnTop_ = buildPipeline(context_, uniforms_.layout(), format, lines);

  PipelineSpec screen{shader_code::screenVertex(), shader_code::flatFragment(),
                      {{0, sizeof(ScreenVertex), VK_VERTEX_INPUT_RATE_VERTEX}},
                      {{0, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(ScreenVertex, pixel)},
                       {1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(ScreenVertex, colour)},
                       {2, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(ScreenVertex, anchor)}}};
  screen.depthTest = false;
  screen.depthWrite = false;
  screen.blend = true;
  screen_ = buildPipeline(context_, uniforms_.layout(), format, screen);
}

void OverlayPass::fill(Stream& stream, const void* data, std::size_t count, std::size_t stride) {
  stream.count = static_cast<std::uint32_t>(count);
  if (count == 0) return;
  const VkDeviceSize bytes = count * stride;
  if (stream.buffer.size() < bytes)
    stream.buffer = GpuBuffer(context_, bytes * 3 / 2, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                              VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  std::memcpy(stream.buffer.mapped(), data, static_cast<std::size_t>(bytes));
}

void OverlayPass::prepare(const Scene& scene) {
  const VkExtent2D extent = uniforms_.extent();
  const OverlayGeometry geometry = overlayGeometry(scene, int(extent.width), int(extent.height));
  fill(planeTriangles_, geometry.planeTriangles.data(), geometry.planeTriangles.size(), sizeof(WorldVertex));
  fill(lineSegments_, geometry.lines.data(), geometry.lines.size(), sizeof(LineSegment));
  fill(lineSegmentsOnTop_, geometry.linesOnTop.data(), geometry.linesOnTop.size(), sizeof(LineSegment));
  fill(screenTriangles_, geometry.screenTriangles.data(), geometry.screenTriangles.size(), sizeof(ScreenVertex));
}

void OverlayPass::recordPlanes(VkCommandBuffer commands) const {
  if (planeTriangles_.count == 0) return;
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, planes_.handle());
  const VkDeviceSize offset = 0;
  const VkBuffer buffer = planeTriangles_.buffer.handle();
  vkCmdBindVertexBuffers(commands, 0, 1, &buffer, &offset);
  vkCmdDraw(commands, planeTriangles_.count, 1, 0, 0);
}

void OverlayPass::drawLines(VkCommandBuffer commands, const Pipeline& pipeline, const Stream& stream) const {
  if (stream.count == 0) return;
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.handle());
  const VkDeviceSize offset = 0;
  const VkBuffer buffer = stream.buffer.handle();
  vkCmdBindVertexBuffers(commands, 0, 1, &buffer, &offset);
  vkCmdDraw(commands, 6, stream.count, 0, 0);  // a quad per segment, made in line.vert
}

void OverlayPass::recordLinesAndText(VkCommandBuffer commands) const {
  drawLines(commands, lines_, lineSegments_);
  drawLines(commands, linesOnTop_, lineSegmentsOnTop_);
  if (screenTriangles_.count == 0) return;
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, screen_.handle());
  const VkDeviceSize offset = 0;
  const VkBuffer buffer = screenTriangles_.buffer.handle();
  vkCmdBindVertexBuffers(commands, 0, 1, &buffer, &offset);
  vkCmdDraw(commands, screenTriangles_.count, 1, 0, 0);
}

}  // namespace calvaria::render
