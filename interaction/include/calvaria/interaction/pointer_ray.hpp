#pragma once
// The desktop's pointer: the ray through a pixel of a picture a camera draws, in world mm, for the
// tools' PointerEvent (the headset makes its ray from a controller pose instead).

#include <Eigen/Core>

#include "calvaria/scene/scene.hpp"

namespace calvaria::interaction {

struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // on the camera's near plane
  Eigen::Vector3d direction = -Eigen::Vector3d::UnitZ();  // unit, into the picture
};

// `x`, `y` in pixels from the picture's top-left corner (a pixel's centre is at +0.5); perspective
// and orthographic cameras alike.
Ray rayThroughPixel(const render::CameraView& camera, double x, double y, int width, int height);

}  // namespace calvaria::interaction
