#include "calvaria/renderer/mesh_pass.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <set>
#include <vector>

#include "calvaria/renderer/render_error.hpp"
#include "shader_code.hpp"

namespace calvaria::render {
namespace {

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  float scalar;
};

struct MarkerInstance {
  glm::vec4 centreRadius;
  glm::vec4 colour;
};

// The unit sphere every marker is drawn with: 12 rings of 24 segments, enough at marker size.
std::shared_ptr<MeshData> unitSphere() {
  auto sphere = std::make_shared<MeshData>();
  constexpr int rings = 12, segments = 24;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= segments; ++j) {
      const float theta = std::numbers::pi_v<float> * float(i) / rings, phi = 2.0f * std::numbers::pi_v<float> * float(j) / segments;
      const glm::vec3 p(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      sphere->positions.push_back(p);
      sphere->normals.push_back(p);
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const std::uint32_t a = i * (segments + 1) + j, b = a + segments + 1;
      sphere->indices.insert(sphere->indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  return sphere;
}

// The fragment shader's specialisation constants for a mesh (see shaders/lit.frag).
std::int32_t colourMapCode(const SceneMesh& object) {
  if (!object.colouring || object.mesh->scalars.empty()) return 0;
  return object.colouring->map == ColourMap::Viridis ? 1 : 2;
}

std::int32_t highlightCode(const SceneMesh& object) {
  switch (object.highlight) {
    case Highlight::Hovered: return 1;
    case Highlight::Selected: return 2;
    default: return 0;
  }
}

}  // namespace

MeshPass::MeshPass(const GpuContext& context, const SceneUniforms& uniforms, const TargetFormat& format)
    : context_(context), uniforms_(uniforms), format_(format) {
  const std::vector<VkVertexInputBindingDescription> markerBindings{{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX},
                                                                     {1, sizeof(MarkerInstance), VK_VERTEX_INPUT_RATE_INSTANCE}};
  const std::vector<VkVertexInputAttributeDescription> markerAttributes{
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
      {2, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(MarkerInstance, centreRadius)},
      {3, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(MarkerInstance, colour)}};
  for (int section = 0; section < 2; ++section) {
    // The plain looks are made now; colour-mapped and highlighted ones when a scene first needs them.
    for (int faces = Both; faces <= Front; ++faces) makeMeshPipeline(MeshLook{section, faces, 0, 0});
    PipelineSpec marker{shader_code::markerVertex(), section ? shader_code::litMarkerSectionFragment() : shader_code::litMarkerFragment(),
                        markerBindings, markerAttributes};
    marker.cull = VK_CULL_MODE_BACK_BIT;
    markerPipelines_[section] = buildPipeline(context_, uniforms_.layout(), format, marker);
  }
  markerSphere_ = upload(unitSphere(), "marker sphere");
}

std::uint32_t MeshPass::MeshLook::key() const {
  return std::uint32_t(section) | std::uint32_t(faces) << 1 | std::uint32_t(colourMap) << 3 | std::uint32_t(highlight) << 5;
}

void MeshPass::makeMeshPipeline(const MeshLook& look) {
  if (meshPipelines_.contains(look.key())) return;
  const std::vector<VkVertexInputBindingDescription> bindings{{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  const std::vector<VkVertexInputAttributeDescription> attributes{{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
                                                                  {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
                                                                  {2, 0, VK_FORMAT_R32_SFLOAT, offsetof(Vertex, scalar)}};
  PipelineSpec spec{shader_code::meshVertex(), look.section ? shader_code::litSectionFragment() : shader_code::litFragment(),
                    bindings, attributes};
  spec.cull = look.faces == Both ? VK_CULL_MODE_NONE : look.faces == Back ? VK_CULL_MODE_FRONT_BIT : VK_CULL_MODE_BACK_BIT;
  spec.blend = look.faces != Both;
  spec.depthWrite = look.faces == Both;  // see-through surfaces hide nothing behind them
  spec.fragmentConstants = {look.colourMap, look.highlight};
  meshPipelines_.emplace(look.key(), buildPipeline(context_, uniforms_.layout(), format_, spec));
}

MeshPass::MeshLook MeshPass::lookOf(const SceneMesh& object, int section, int faces) {
  return MeshLook{section, faces, colourMapCode(object), highlightCode(object)};
}

MeshPass::GpuMesh MeshPass::upload(const std::shared_ptr<const MeshData>& source, const std::string& name) const {
  const MeshData& data = *source;
  if (data.normals.size() != data.positions.size()) throw RenderError("mesh '" + name + "': one normal per vertex is needed");
  if (!data.scalars.empty() && data.scalars.size() != data.positions.size())
    throw RenderError("mesh '" + name + "': one scalar per vertex is needed for a colour map");
  for (const std::uint32_t index : data.indices)
    if (index >= data.positions.size()) throw RenderError("mesh '" + name + "': a triangle names a vertex it does not have");
  std::vector<Vertex> vertices(data.positions.size());
  for (std::size_t v = 0; v < vertices.size(); ++v)
    vertices[v] = {data.positions[v], data.normals[v], data.scalars.empty() ? 0.0f : data.scalars[v]};
  GpuMesh mesh;
  mesh.source = source;
  mesh.revision = data.revision;
  mesh.vertices = uploadBuffer(context_, vertices.data(), vertices.size() * sizeof(Vertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  mesh.indices = uploadBuffer(context_, data.indices.data(), data.indices.size() * sizeof(std::uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  mesh.indexCount = static_cast<std::uint32_t>(data.indices.size());
  glm::vec3 low(1e30f), high(-1e30f);
  for (const glm::vec3& p : data.positions) low = glm::min(low, p), high = glm::max(high, p);
  mesh.centre = 0.5f * (low + high);
  return mesh;
}

void MeshPass::prepare(const Scene& scene) {
  std::set<const MeshData*> present;
  for (const SceneMesh& object : scene.meshes) {
    if (!object.mesh || object.mesh->indices.empty()) continue;
    const MeshData* key = object.mesh.get();
    present.insert(key);
    const int section = scene.section ? 1 : 0;
    if (object.opacity < 1.0f) {
      makeMeshPipeline(lookOf(object, section, Back));
      makeMeshPipeline(lookOf(object, section, Front));
    } else {
      makeMeshPipeline(lookOf(object, section, Both));
    }
    const auto found = meshes_.find(key);
    if (found != meshes_.end() && found->second.revision == object.mesh->revision) continue;
    meshes_.insert_or_assign(key, upload(object.mesh, object.name));
  }
  std::erase_if(meshes_, [&](const auto& entry) { return !present.contains(entry.first); });

  markerCount_ = static_cast<std::uint32_t>(scene.markers.size());
  const VkDeviceSize bytes = std::max<VkDeviceSize>(1, markerCount_) * sizeof(MarkerInstance);
  if (markerInstances_.size() < bytes)
    markerInstances_ = GpuBuffer(context_, bytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                 VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  auto* instances = static_cast<MarkerInstance*>(markerInstances_.mapped());
  for (std::size_t k = 0; k < scene.markers.size(); ++k) {
    const Marker& marker = scene.markers[k];
    instances[k] = {glm::vec4(marker.position, marker.radius), glm::vec4(marker.colour, 1.0f)};
  }
}

void MeshPass::draw(VkCommandBuffer commands, const SceneMesh& object, int section, int faces) const {
  const GpuMesh& mesh = meshes_.at(object.mesh.get());
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, meshPipelines_.at(lookOf(object, section, faces).key()).handle());
  DrawConstants constants;
  constants.model = object.transform;
  constants.colour = glm::vec4(object.colour, object.opacity);
  constants.backColour = glm::vec4(object.backColour, object.closed ? 1.0f : 0.0f);
  if (object.colouring) constants.scalars = glm::vec4(object.colouring->min, object.colouring->max, 0.0f, 0.0f);
  vkCmdPushConstants(commands, uniforms_.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof constants, &constants);
  const VkDeviceSize offset = 0;
  const VkBuffer vertexBuffer = mesh.vertices.handle();
  vkCmdBindVertexBuffers(commands, 0, 1, &vertexBuffer, &offset);
  vkCmdBindIndexBuffer(commands, mesh.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(commands, mesh.indexCount, 1, 0, 0, 0);
}

void MeshPass::record(VkCommandBuffer commands, const Scene& scene) const {
  const int section = scene.section ? 1 : 0;
  const auto drawable = [&](const SceneMesh& object) { return object.visible && object.mesh && meshes_.contains(object.mesh.get()); };
  std::vector<const SceneMesh*> seeThrough;
  for (const SceneMesh& object : scene.meshes) {
    if (!drawable(object)) continue;
    if (object.opacity < 1.0f) {
      seeThrough.push_back(&object);
    } else {
      draw(commands, object, section, Both);
    }
  }

  if (markerCount_ > 0) {
    vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, markerPipelines_[section].handle());
    const DrawConstants constants;
    vkCmdPushConstants(commands, uniforms_.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof constants, &constants);
    const VkBuffer buffers[2] = {markerSphere_.vertices.handle(), markerInstances_.handle()};
    const VkDeviceSize offsets[2] = {0, 0};
    vkCmdBindVertexBuffers(commands, 0, 2, buffers, offsets);
    vkCmdBindIndexBuffer(commands, markerSphere_.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(commands, markerSphere_.indexCount, markerCount_, 0, 0, 0);
  }

  // Far to near by the centre of each mesh's bounding box, seen from the first view's eye.
  const auto distance = [&](const SceneMesh* object) {
    const glm::vec3 centre = meshes_.at(object->mesh.get()).centre;
    return glm::length(glm::vec3(object->transform * glm::vec4(centre, 1.0f)) - uniforms_.eye(0));
  };
  std::vector<std::pair<float, const SceneMesh*>> sorted;
  for (const SceneMesh* object : seeThrough) sorted.emplace_back(distance(object), object);
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [ignored, object] : sorted) {
    draw(commands, *object, section, Back);
    draw(commands, *object, section, Front);
  }
}

}  // namespace calvaria::render
