#include "calvaria/interaction/pointer_ray.hpp"

#include <glm/glm.hpp>

namespace calvaria::interaction {

Ray rayThroughPixel(const render::CameraView& camera, double x, double y, int width, int height) {
  // Clip space has depth 0 (near) to 1 (far) and y up; the picture's rows run down.
  const glm::dmat4 toWorld = glm::inverse(glm::dmat4(camera.projection) * glm::dmat4(camera.view));
  const double ndcX = 2.0 * x / double(width) - 1.0, ndcY = 1.0 - 2.0 * y / double(height);
  const glm::dvec4 nearPoint = toWorld * glm::dvec4(ndcX, ndcY, 0.0, 1.0), farPoint = toWorld * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
  const glm::dvec3 from = glm::dvec3(nearPoint) / nearPoint.w, to = glm::dvec3(farPoint) / farPoint.w;
  Ray ray;
  ray.origin = Eigen::Vector3d(from.x, from.y, from.z);
  ray.direction = Eigen::Vector3d(to.x - from.x, to.y - from.y, to.z - from.z).normalized();
  return ray;
}

}  // namespace calvaria::interaction
