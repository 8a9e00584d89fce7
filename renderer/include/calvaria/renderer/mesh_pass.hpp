#pragma once
// The pass that draws a Scene's meshes and markers: opaque meshes first, then the markers (one small
// sphere, instanced), then the see-through meshes sorted far to near by their centres, each drawn back
// faces first and front faces second. Per-object sorting (rather than order-independent
// transparency) because a plan shows a handful of large, nested shells: a template inside a skull, a
// skull around an implant. Sorting them by centre and splitting each into its back and front half
// orders them right in those cases, at no memory cost, which matters on lavapipe and in a headset.
//
// With a section plane the meshes are drawn by the fragment shader's SECTION_VIEW variant, which cuts
// them and caps closed ones. The pass records into any target of its format; the target begins and
// ends rendering.

#include <vulkan/vulkan.h>

#include <map>
#include <memory>

#include "calvaria/scene/scene.hpp"
#include "calvaria/renderer/gpu_context.hpp"
#include "calvaria/renderer/gpu_resources.hpp"
#include "calvaria/renderer/pipeline_builder.hpp"
#include "calvaria/renderer/scene_uniforms.hpp"

namespace calvaria::render {

class MeshPass {
 public:
  MeshPass(const GpuContext& context, const SceneUniforms& uniforms, const TargetFormat& format);

  // Before recording: uploads the meshes the pass has not seen (or whose revision changed), drops
  // those no longer in the scene, and fills the marker instances. The GPU must be done with the
  // previous frame of this pass.
  void prepare(const Scene& scene);
  void record(VkCommandBuffer commands, const Scene& scene) const;

  std::size_t meshesOnGpu() const { return meshes_.size(); }

 private:
  struct GpuMesh {
    std::shared_ptr<const MeshData> source;  // kept alive so the key (its address) is never reused
    std::uint64_t revision = 0;
    GpuBuffer vertices, indices;
    std::uint32_t indexCount = 0;
    glm::vec3 centre{0.0f};  // of the bounding box, object coordinates: orders see-through meshes
  };
  enum Faces { Both, Back, Front };
  // What a mesh pipeline is made for: section view or not, which faces (see-through meshes draw
  // back then front), and the colour map and highlight it is specialised for.
  struct MeshLook {
    int section, faces, colourMap, highlight;
    std::uint32_t key() const;
  };
  static MeshLook lookOf(const SceneMesh& object, int section, int faces);
  void makeMeshPipeline(const MeshLook& look);
  GpuMesh upload(const std::shared_ptr<const MeshData>& data, const std::string& name) const;
  void draw(VkCommandBuffer commands, const SceneMesh& object, int section, int faces) const;

  const GpuContext& context_;
  const SceneUniforms& uniforms_;
  const TargetFormat format_;
  std::map<std::uint32_t, Pipeline> meshPipelines_;  // by MeshLook::key
  Pipeline markerPipelines_[2];   // [section view]
  std::map<const MeshData*, GpuMesh> meshes_;
  GpuMesh markerSphere_;
  GpuBuffer markerInstances_;
  std::uint32_t markerCount_ = 0;
};

}  // namespace calvaria::render
