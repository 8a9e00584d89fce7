#include "calvaria/interaction/render_interop.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace calvaria::interaction {

std::shared_ptr<render::MeshData> meshData(const TriMesh& mesh, double creaseDegrees) {
  const double cosCrease = std::cos(creaseDegrees * std::numbers::pi / 180.0);
  const auto faceCount = static_cast<std::size_t>(mesh.F.rows()), vertexCount = static_cast<std::size_t>(mesh.V.rows());
  // Area-weighted face normals (the cross product) and unit ones, and the faces round each vertex.
  std::vector<Eigen::Vector3d> weighted(faceCount), unit(faceCount);
  for (std::size_t f = 0; f < faceCount; ++f) {
    const auto face = static_cast<Eigen::Index>(f);
    const Eigen::Vector3d a = mesh.V.row(mesh.F(face, 0)), b = mesh.V.row(mesh.F(face, 1)), c = mesh.V.row(mesh.F(face, 2));
    weighted[f] = (b - a).cross(c - a);
    const double length = weighted[f].norm();
    unit[f] = length > 0.0 ? Eigen::Vector3d(weighted[f] / length) : Eigen::Vector3d::Zero();
  }
  std::vector<std::size_t> firstFace(vertexCount + 1, 0);
  for (std::size_t f = 0; f < faceCount; ++f)
    for (int k = 0; k < 3; ++k) ++firstFace[static_cast<std::size_t>(mesh.F(static_cast<Eigen::Index>(f), k)) + 1];
  for (std::size_t v = 0; v < vertexCount; ++v) firstFace[v + 1] += firstFace[v];
  std::vector<std::size_t> facesRound(firstFace.back()), filled(firstFace.begin(), firstFace.end() - 1);
  for (std::size_t f = 0; f < faceCount; ++f)
    for (int k = 0; k < 3; ++k) facesRound[filled[static_cast<std::size_t>(mesh.F(static_cast<Eigen::Index>(f), k))]++] = f;

  auto data = std::make_shared<render::MeshData>();
  data->positions.reserve(vertexCount);
  data->normals.reserve(vertexCount);
  data->indices.assign(3 * faceCount, 0);
  std::vector<std::uint32_t> drawnOfVertex;  // the drawn vertices made for the current vertex
  for (std::size_t v = 0; v < vertexCount; ++v) {
    drawnOfVertex.clear();
    const glm::vec3 position = toGlm(mesh.V.row(static_cast<Eigen::Index>(v)).transpose());
    for (std::size_t i = firstFace[v]; i < firstFace[v + 1]; ++i) {
      const std::size_t f = facesRound[i];
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::size_t j = firstFace[v]; j < firstFace[v + 1]; ++j)
        if (unit[f].dot(unit[facesRound[j]]) >= cosCrease) sum += weighted[facesRound[j]];
      const double length = sum.norm();
      const glm::vec3 normal = toGlm(length > 0.0 ? Eigen::Vector3d(sum / length) : unit[f]);
      std::uint32_t drawn = 0;
      bool found = false;
      for (const std::uint32_t candidate : drawnOfVertex)
        if (glm::dot(data->normals[candidate], normal) > 0.9999f) {
          drawn = candidate, found = true;
          break;
        }
      if (!found) {
        drawn = static_cast<std::uint32_t>(data->positions.size());
        data->positions.push_back(position);
        data->normals.push_back(normal);
        drawnOfVertex.push_back(drawn);
      }
      for (int k = 0; k < 3; ++k)
        if (static_cast<std::size_t>(mesh.F(static_cast<Eigen::Index>(f), k)) == v) data->indices[3 * f + static_cast<std::size_t>(k)] = drawn;
    }
  }
  return data;
}

TriMesh triMesh(const render::MeshData& data, const glm::mat4& transform) {
  TriMesh mesh;
  mesh.V.resize(static_cast<Eigen::Index>(data.positions.size()), 3);
  for (std::size_t v = 0; v < data.positions.size(); ++v)
    mesh.V.row(static_cast<Eigen::Index>(v)) = toEigen(glm::vec3(transform * glm::vec4(data.positions[v], 1.0f))).transpose();
  mesh.F.resize(static_cast<Eigen::Index>(data.indices.size() / 3), 3);
  for (std::size_t f = 0; f < data.indices.size() / 3; ++f)
    for (int k = 0; k < 3; ++k) mesh.F(static_cast<Eigen::Index>(f), k) = static_cast<int>(data.indices[3 * f + k]);
  return mesh;
}

std::vector<render::Polyline> sectionPolylines(const PlaneSection& section, const glm::vec3& colour, float width) {
  std::vector<render::Polyline> lines;
  for (const SectionCurve& curve : section.curves) {
    render::Polyline line;
    for (const Eigen::Vector3d& p : curve.points) line.points.push_back(toGlm(p));
    line.closed = curve.closed;
    line.colour = colour;
    line.width = width;
    lines.push_back(std::move(line));
  }
  return lines;
}

}  // namespace calvaria::interaction
