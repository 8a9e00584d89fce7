#pragma once
// The one place where planning's Eigen meshes become the renderer's GLM data.

#include <glm/glm.hpp>
#include <memory>

#include "calvaria/interaction/scene.hpp"
#include "calvaria/planning/plane_section.hpp"
#include "calvaria/planning/tri_mesh.hpp"

namespace calvaria::render {

inline glm::vec3 toGlm(const Eigen::Vector3d& v) { return {float(v.x()), float(v.y()), float(v.z())}; }
inline Eigen::Vector3d toEigen(const glm::vec3& v) { return {v.x, v.y, v.z}; }

// Positions, area-weighted vertex normals and the triangles of `mesh`, as floats.
std::shared_ptr<MeshData> meshData(const TriMesh& mesh);

// The curves of a plane section as polylines of `colour`, `width` pixels wide.
std::vector<Polyline> sectionPolylines(const PlaneSection& section, const glm::vec3& colour, float width = 2.5f);

}  // namespace calvaria::render
