#pragma once
// The one place where planning's Eigen meshes become the renderer's GLM data.

#include <Eigen/Geometry>
#include <glm/glm.hpp>
#include <memory>

#include "calvaria/scene/scene.hpp"
#include "calvaria/planning/cutting/plane_section.hpp"
#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria::interaction {

inline glm::vec3 toGlm(const Eigen::Vector3d& v) { return {float(v.x()), float(v.y()), float(v.z())}; }
inline Eigen::Vector3d toEigen(const glm::vec3& v) { return {v.x, v.y, v.z}; }
inline glm::mat4 toGlm(const Eigen::Isometry3d& pose) {
  glm::mat4 m(1.0f);
  for (int column = 0; column < 4; ++column)
    for (int row = 0; row < 3; ++row) m[column][row] = static_cast<float>(pose.matrix()(row, column));
  return m;
}

// Where faces meet at more than this, the edge is drawn sharp: a saw cut's face, a box's edge. Bone's
// own folds stay well under it.
inline constexpr double kCreaseAngleDegrees = 50.0;

// Positions, normals and the triangles of `mesh`, as floats. Each face corner's normal is the
// area-weighted mean of the faces round its vertex that meet this face at less than the crease
// angle; corners of a vertex whose normals agree share one drawn vertex, so a smooth mesh keeps its
// vertex count and a cut face gets vertices of its own.
std::shared_ptr<render::MeshData> meshData(const TriMesh& mesh, double creaseDegrees = kCreaseAngleDegrees);

// The reverse, for a drawn mesh that has no planning mesh beside it: its triangles in world
// coordinates, `transform` applied.
TriMesh triMesh(const render::MeshData& data, const glm::mat4& transform = glm::mat4(1.0f));

// The curves of a plane section as polylines of `colour`, `width` pixels wide.
std::vector<render::Polyline> sectionPolylines(const PlaneSection& section, const glm::vec3& colour, float width = 2.5f);

}  // namespace calvaria::interaction
