#include "lambert_baseline.hpp"

#include <chrono>
#include <vector>

#include "calvaria/renderer/render_error.hpp"

namespace calvaria::bench {
namespace {

constexpr std::uint32_t kVertexShader[] = {
#include "lambert.vert.spv.inc"
};
constexpr std::uint32_t kMultiviewVertexShader[] = {
#include "lambert_multiview.vert.spv.inc"
};
constexpr std::uint32_t kFragmentShader[] = {
#include "lambert.frag.spv.inc"
};

}  // namespace

LambertBaseline::LambertBaseline(const render::GpuContext& context, const render::MeshData& mesh, VkExtent2D extent, std::uint32_t views,
                                 Stereo stereo)
    : context_(context), extent_(extent), multiview_(views == 2 && stereo == Stereo::Multiview) {
  const VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT, 0, static_cast<std::uint32_t>((multiview_ ? 2 : 1) * sizeof(glm::mat4))};
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.pushConstantRangeCount = 1;
  layoutInfo.pPushConstantRanges = &range;
  CALVARIA_VK(vkCreatePipelineLayout(context_.device(), &layoutInfo, nullptr, &layout_));
  render::PipelineSpec spec{multiview_ ? std::span<const std::uint32_t>(kMultiviewVertexShader) : std::span<const std::uint32_t>(kVertexShader),
                            kFragmentShader,
                            {{0, 2 * sizeof(glm::vec3), VK_VERTEX_INPUT_RATE_VERTEX}},
                            {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}, {1, 0, VK_FORMAT_R32G32B32_SFLOAT, sizeof(glm::vec3)}}};
  render::TargetFormat target;
  target.viewMask = multiview_ ? 0b11 : 0;
  pipeline_ = render::buildPipeline(context_, layout_, target, spec);
  std::vector<glm::vec3> interleaved;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) interleaved.insert(interleaved.end(), {mesh.positions[v], mesh.normals[v]});
  vertices_ = render::uploadBuffer(context_, interleaved.data(), interleaved.size() * sizeof(glm::vec3), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  indices_ = render::uploadBuffer(context_, mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  indexCount_ = static_cast<std::uint32_t>(mesh.indices.size());
  const std::uint32_t images = multiview_ ? 1 : views, layers = multiview_ ? 2 : 1;
  for (std::uint32_t v = 0; v < images; ++v) {
    colour_.emplace_back(context_, render::GpuImageSpec{extent.width, extent.height, layers, VK_FORMAT_R8G8B8A8_SRGB,
                                                        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT});
    depth_.emplace_back(context_, render::GpuImageSpec{extent.width, extent.height, layers, VK_FORMAT_D32_SFLOAT,
                                                       VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_SAMPLE_COUNT_1_BIT,
                                                       VK_IMAGE_ASPECT_DEPTH_BIT});
  }
}

LambertBaseline::~LambertBaseline() {
  pipeline_ = render::Pipeline();
  vkDestroyPipelineLayout(context_.device(), layout_, nullptr);
}

double LambertBaseline::drawFrame(std::span<const glm::mat4> viewProjections) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t passes = multiview_ ? 1 : viewProjections.size();
  const std::uint32_t layers = multiview_ ? 2 : 1;
  context_.submitAndWait([&](VkCommandBuffer commands) {
    for (std::size_t v = 0; v < passes; ++v) {
      render::transitionImage(commands, colour_[v].handle(), VK_IMAGE_ASPECT_COLOR_BIT, layers, VK_IMAGE_LAYOUT_UNDEFINED,
                              VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, 0,
                              VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
      render::transitionImage(commands, depth_[v].handle(), VK_IMAGE_ASPECT_DEPTH_BIT, layers, VK_IMAGE_LAYOUT_UNDEFINED,
                              VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT, 0,
                              VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);
      VkRenderingAttachmentInfo colour{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
      colour.imageView = colour_[v].view();
      colour.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
      colour.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      colour.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
      VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
      depth.imageView = depth_[v].view();
      depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
      depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
      depth.clearValue.depthStencil = {1.0f, 0};
      VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
      rendering.renderArea = {{0, 0}, extent_};
      rendering.layerCount = 1;
      rendering.viewMask = multiview_ ? 0b11 : 0;
      rendering.colorAttachmentCount = 1;
      rendering.pColorAttachments = &colour;
      rendering.pDepthAttachment = &depth;
      vkCmdBeginRendering(commands, &rendering);
      const VkViewport viewport{0.0f, float(extent_.height), float(extent_.width), -float(extent_.height), 0.0f, 1.0f};
      const VkRect2D scissor{{0, 0}, extent_};
      vkCmdSetViewport(commands, 0, 1, &viewport);
      vkCmdSetScissor(commands, 0, 1, &scissor);
      vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
      vkCmdPushConstants(commands, layout_, VK_SHADER_STAGE_VERTEX_BIT, 0, static_cast<std::uint32_t>(layers * sizeof(glm::mat4)),
                         &viewProjections[v]);
      const VkDeviceSize offset = 0;
      const VkBuffer buffer = vertices_.handle();
      vkCmdBindVertexBuffers(commands, 0, 1, &buffer, &offset);
      vkCmdBindIndexBuffer(commands, indices_.handle(), 0, VK_INDEX_TYPE_UINT32);
      vkCmdDrawIndexed(commands, indexCount_, 1, 0, 0, 0);
      vkCmdEndRendering(commands);
    }
  });
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace calvaria::bench
