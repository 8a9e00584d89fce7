#include "calvaria/interaction/render_interop.hpp"

namespace calvaria::render {

std::shared_ptr<MeshData> meshData(const TriMesh& mesh) {
  auto data = std::make_shared<MeshData>();
  const Eigen::MatrixX3d normals = vertexNormals(mesh);
  data->positions.reserve(static_cast<std::size_t>(mesh.V.rows()));
  data->normals.reserve(static_cast<std::size_t>(mesh.V.rows()));
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    data->positions.push_back(toGlm(mesh.V.row(v).transpose()));
    data->normals.push_back(toGlm(normals.row(v).transpose()));
  }
  data->indices.reserve(static_cast<std::size_t>(3 * mesh.F.rows()));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) data->indices.push_back(static_cast<std::uint32_t>(mesh.F(f, k)));
  return data;
}

std::vector<Polyline> sectionPolylines(const PlaneSection& section, const glm::vec3& colour, float width) {
  std::vector<Polyline> lines;
  for (const SectionCurve& curve : section.curves) {
    Polyline line;
    for (const Eigen::Vector3d& p : curve.points) line.points.push_back(toGlm(p));
    line.closed = curve.closed;
    line.colour = colour;
    line.width = width;
    lines.push_back(std::move(line));
  }
  return lines;
}

}  // namespace calvaria::render
