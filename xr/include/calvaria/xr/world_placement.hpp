#pragma once
// Where the plan's skull is in the room, and the eyes' cameras onto it. The plan is in millimetres
// in LPS (x to the patient's left, y posterior, z superior); the headset's space in metres, y up, -z
// ahead of the user at the start.

#include <openxr/openxr.h>

#include <glm/mat4x4.hpp>

#include "calvaria/scene/camera.hpp"
#include "calvaria/scene/scene.hpp"

namespace calvaria::xr {

// Life size, the face toward the user, its centre this far ahead of the eyes and below them: where a
// surgeon holds a skull to look at it.
inline constexpr float kWorkingDistanceMetres = 0.45f;
inline constexpr float kWorkingDropMetres = 0.25f;
inline constexpr float kNearClipMetres = 0.05f, kFarClipMetres = 20.0f;

glm::mat4 toGlm(const XrPosef& pose);

// The transform from plan millimetres to the headset's space that puts `bounds` in front of a head
// at `stageFromHead` (only its position and heading count, not its tilt).
glm::mat4 placeInFrontOf(const glm::mat4& stageFromHead, const render::Bounds& bounds);

// One eye's camera: its pose and field of view from xrLocateViews, the plan placed by `stageFromPlan`.
render::CameraView eyeView(const glm::mat4& stageFromEye, const XrFovf& fov, const glm::mat4& stageFromPlan);

}  // namespace calvaria::xr
