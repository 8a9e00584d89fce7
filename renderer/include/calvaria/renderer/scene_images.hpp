#pragma once
// The images a Scene is drawn into: a multisampled colour image (four samples where the device has
// them), its single-sampled resolve, and depth, with one layer per view. Records a whole scene draw
// into them, leaving the resolved image ready to be copied out (read back, or blitted to a window).

#include <vulkan/vulkan.h>

#include "calvaria/scene/scene.hpp"
#include "calvaria/renderer/gpu_context.hpp"
#include "calvaria/renderer/gpu_resources.hpp"
#include "calvaria/renderer/rgba_image.hpp"
#include "calvaria/renderer/scene_renderer.hpp"

namespace calvaria::render {

inline constexpr VkFormat kSceneColourFormat = VK_FORMAT_R8G8B8A8_SRGB;  // blending in linear light, bytes in sRGB
inline constexpr VkFormat kSceneDepthFormat = VK_FORMAT_D32_SFLOAT;

// Four samples if the device offers them for both colour and depth, else one.
VkSampleCountFlagBits sceneSamples(const GpuContext& context);

// The images one scene draw renders into: colour (resolved into `resolve` when multisampled, else
// `resolve` is null) and depth, each with a view over `layers` layers (two with multiview).
struct SceneAttachments {
  VkImage colour, resolve, depth;
  VkImageView colourView, resolveView, depthView;
  VkExtent2D extent;
  std::uint32_t layers;
  // Store the depth and leave it in DEPTH_STENCIL_ATTACHMENT_OPTIMAL (a headset's compositor reprojects
  // with it); else it is dropped after the draw.
  bool keepDepth;
};

// Clears, draws the prepared `renderer` and resolves; the colour result (the resolve image, or the
// colour image when single-sampled) is left in COLOR_ATTACHMENT_OPTIMAL with its writes done.
void recordSceneDraw(VkCommandBuffer commands, const SceneAttachments& attachments, const SceneRenderer& renderer, const Scene& scene);

class SceneImages {
 public:
  SceneImages(const GpuContext& context, VkExtent2D extent, std::uint32_t layers, VkSampleCountFlagBits samples);

  // Clears, draws the prepared `renderer` and resolves; afterwards `result()` is in TRANSFER_SRC_OPTIMAL
  // layout and its writes are visible to transfers.
  void record(VkCommandBuffer commands, const SceneRenderer& renderer, const Scene& scene) const;

  VkImage result() const;
  VkExtent2D extent() const { return extent_; }
  std::uint32_t layers() const { return layers_; }

 private:
  VkExtent2D extent_;
  std::uint32_t layers_;
  VkSampleCountFlagBits samples_;
  GpuImage colour_, resolved_, depth_;
};

// The result of the last draw recorded into `images`, copied to the CPU: one picture per layer. The
// GPU must be done with that draw.
std::vector<RgbaImage> readBack(const GpuContext& context, const SceneImages& images);

}  // namespace calvaria::render
