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
    // The drawn mesh in world coordinates: its transform (a moved segment) applied.
    const TriMesh mesh = triMesh(*object.mesh, object.transform);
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

glm::vec2 pixelOfPoint(const SlicePlane& plane, const glm::vec4& rectangle, const Eigen::Vector3d& point) {
  const Eigen::Vector3d offset = point - plane.centre;
  const double u = offset.dot(plane.right) / plane.halfWidthMm, v = offset.dot(plane.down) / plane.halfHeightMm;  // -1..1
  return {rectangle.x + 0.5f * float(u + 1.0) * (rectangle.z - rectangle.x), rectangle.y + 0.5f * float(v + 1.0) * (rectangle.w - rectangle.y)};
}

Eigen::Vector3d pointOfPixel(const SlicePlane& plane, const glm::vec4& rectangle, const glm::vec2& pixel) {
  const double u = 2.0 * (pixel.x - rectangle.x) / std::max(rectangle.z - rectangle.x, 1e-6f) - 1.0;
  const double v = 2.0 * (pixel.y - rectangle.y) / std::max(rectangle.w - rectangle.y, 1e-6f) - 1.0;
  return plane.point(u * plane.halfWidthMm, v * plane.halfHeightMm);
}

char patientDirectionLetter(const Eigen::Vector3d& direction) {
  Eigen::Index axis = 0;
  direction.cwiseAbs().maxCoeff(&axis);
  static constexpr char kPositive[] = "LPS", kNegative[] = "RAI";
  return direction[axis] >= 0.0 ? kPositive[axis] : kNegative[axis];
}

}  // namespace calvaria::interaction
