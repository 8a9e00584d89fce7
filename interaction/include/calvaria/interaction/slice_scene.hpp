#pragma once
// CT slices in a scene: the volume as the renderer's 3D image, a slice plane as a drawn slice, every
// mesh of the plan cut by the slice as curves in its own colour (so that an implant or a template is
// checked on the CT as the papers do), and the camera that looks at a slice as a radiologist does.

#include <memory>
#include <optional>
#include <vector>

#include "calvaria/planning/volume/volume.hpp"
#include "calvaria/planning/volume/volume_slice.hpp"
#include "calvaria/scene/scene.hpp"

namespace calvaria::interaction {

// The voxels as half floats (the volume's units) with the transform from world mm to texture
// coordinates. Memory: two bytes a voxel, as an int16 CT's own.
std::shared_ptr<render::VolumeImage> volumeImage(const Volume& volume);

// With `threshold`, the voxels above it are tinted: the bone a mesh would enclose, before meshing.
render::VolumeSlice sceneSlice(const SlicePlane& plane, const DisplayWindow& window, std::optional<double> threshold = std::nullopt);

// The colour the section of the scene's `index`-th mesh is drawn in: distinct and bright on grey.
glm::vec3 sectionColour(std::size_t index);

// Every visible mesh of `scene` (its transform applied) cut by the slice's plane, as polylines drawn
// on top, 2.5 pixels wide, in sectionColour of the mesh's index.
std::vector<render::Polyline> sliceSectionCurves(const render::Scene& scene, const SlicePlane& plane);

// Orthographic, from the side the radiological convention looks at the slice from (the picture's
// right and down are the plane's), the plane's whole extent fitting a picture of `aspect`.
render::CameraView sliceCamera(const SlicePlane& plane, float aspect);

// A 2D slice view: the plane's extent drawn in a rectangle of the screen (pixels x0, y0, x1, y1 from
// the top-left), the plane's right along the screen's right and its down along the screen's down.
glm::vec2 pixelOfPoint(const SlicePlane& plane, const glm::vec4& rectangle, const Eigen::Vector3d& point);
Eigen::Vector3d pointOfPixel(const SlicePlane& plane, const glm::vec4& rectangle, const glm::vec2& pixel);

// The patient direction nearest `direction` (LPS) as a radiologist labels a view's edge: R, L, A, P,
// S or I (L for +x, P for +y, S for +z).
char patientDirectionLetter(const Eigen::Vector3d& direction);

}  // namespace calvaria::interaction
