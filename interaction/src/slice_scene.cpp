#include "calvaria/interaction/slice_scene.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/packing.hpp>

#include "calvaria/interaction/render_interop.hpp"
#include "calvaria/planning/cutting/plane_section.hpp"

namespace calvaria::interaction {

std::shared_ptr<render::VolumeImage> volumeImage(const Volume& volume) {
  auto image = std::make_shared<render::VolumeImage>();
  image->width = volume.size[0], image->height = volume.size[1], image->depth = volume.size[2];
  image->halfValues.resize(volume.voxelCount());
  for (std::size_t v = 0; v < volume.voxelCount(); ++v)
    image->halfValues[v] = glm::packHalf1x16(static_cast<float>(volume.value(v)));
  // Texture coordinates put voxel centres at (i + 0.5) / size: t = (M⁻¹ (p - origin) + 0.5) / size.
  const Eigen::Matrix3d inverse = volume.voxelToPatient().inverse();
  Eigen::Matrix4d textureFromWorld = Eigen::Matrix4d::Identity();
  for (int a = 0; a < 3; ++a) {
    const double scale = 1.0 / volume.size[a];
    textureFromWorld.block<1, 3>(a, 0) = scale * inverse.row(a);
    textureFromWorld(a, 3) = scale * (-inverse.row(a).dot(volume.origin) + 0.5);
  }
  for (int column = 0; column < 4; ++column)
    for (int row = 0; row < 4; ++row) image->textureFromWorld[column][row] = static_cast<float>(textureFromWorld(row, column));
  return image;
}

render::VolumeSlice sceneSlice(const SlicePlane& plane, const DisplayWindow& window, std::optional<double> threshold) {
  render::VolumeSlice slice;
  slice.centre = toGlm(plane.centre);
  slice.right = toGlm(plane.right);
  slice.down = toGlm(plane.down);
  slice.halfWidth = static_cast<float>(plane.halfWidthMm);
  slice.halfHeight = static_cast<float>(plane.halfHeightMm);
  slice.windowCentre = static_cast<float>(window.centre);
  slice.windowWidth = static_cast<float>(window.width);
  if (threshold) slice.threshold = static_cast<float>(*threshold);
  return slice;
}

glm::vec3 sectionColour(std::size_t index) {
  static const glm::vec3 kColours[] = {{1.00f, 0.85f, 0.10f}, {0.10f, 0.85f, 1.00f}, {1.00f, 0.30f, 0.85f},
                                       {0.35f, 1.00f, 0.35f}, {1.00f, 0.55f, 0.10f}, {0.65f, 0.55f, 1.00f}};
  return kColours[index % std::size(kColours)];
}

std::vector<render::Polyline> sliceSectionCurves(const render::Scene& scene, const SlicePlane& plane) {
  std::vector<render::Polyline> curves;
  const Plane cut{plane.centre, plane.normal()};
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const render::SceneMesh& object = scene.meshes[m];
    if (!object.visible || !object.mesh) continue;
    const render::MeshData& data = *object.mesh;
    // The drawn mesh in world coordinates: its transform (a moved segment) applied.
    TriMesh mesh;
    mesh.V.resize(static_cast<Eigen::Index>(data.positions.size()), 3);
    for (std::size_t v = 0; v < data.positions.size(); ++v)
      mesh.V.row(static_cast<Eigen::Index>(v)) = toEigen(glm::vec3(object.transform * glm::vec4(data.positions[v], 1.0f))).transpose();
    mesh.F.resize(static_cast<Eigen::Index>(data.indices.size() / 3), 3);
    for (std::size_t f = 0; f < data.indices.size() / 3; ++f)
      for (int k = 0; k < 3; ++k) mesh.F(static_cast<Eigen::Index>(f), k) = static_cast<int>(data.indices[3 * f + k]);
    for (render::Polyline& line : sectionPolylines(planeSection(mesh, cut), sectionColour(m))) {
      line.onTop = true;
      curves.push_back(std::move(line));
    }
  }
  return curves;
}

render::CameraView sliceCamera(const SlicePlane& plane, float aspect) {
  const glm::vec3 centre = toGlm(plane.centre), down = toGlm(plane.down);
  const glm::vec3 toEye = -toGlm(plane.normal());  // the view's +z: right × up with up = -down
  const float reach = static_cast<float>(std::max(plane.halfWidthMm, plane.halfHeightMm)) * 4.0f + 100.0f;
  render::CameraView camera;
  camera.view = glm::lookAtRH(centre + reach * toEye, centre, -down);
  float halfHeight = static_cast<float>(plane.halfHeightMm), halfWidth = static_cast<float>(plane.halfWidthMm);
  if (halfWidth / halfHeight > aspect) halfHeight = halfWidth / aspect;  // fit the wider side
  else halfWidth = halfHeight * aspect;
  camera.projection = glm::orthoRH_ZO(-halfWidth, halfWidth, -halfHeight, halfHeight, 1.0f, 2.0f * reach);
  return camera;
}

}  // namespace calvaria::interaction
