#include "calvaria/interaction/deviation_scene.hpp"

#include "calvaria/interaction/render_interop.hpp"
#include "calvaria/scene/colour_map.hpp"

namespace calvaria::interaction {

std::vector<float> drawnScalars(const TriMesh& mesh, const render::MeshData& data, const std::vector<double>& perVertex) {
  std::vector<float> scalars(data.positions.size(), 0.0f);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      scalars[data.indices[3 * static_cast<std::size_t>(f) + static_cast<std::size_t>(k)]] = static_cast<float>(perVertex[static_cast<std::size_t>(mesh.F(f, k))]);
  return scalars;
}

render::Scene deviationScene(const TriMesh& shape, const std::vector<double>& signedPerVertexMm, double rangeMm) {
  render::Scene scene;
  const render::ScalarColouring colouring{render::ColourMap::Diverging, -static_cast<float>(rangeMm), static_cast<float>(rangeMm)};
  if (shape.F.rows() > 0) {
    auto data = meshData(shape);
    data->scalars = drawnScalars(shape, *data, signedPerVertexMm);
    render::SceneMesh mesh;
    mesh.name = "deviation";
    mesh.mesh = std::move(data);
    mesh.colouring = colouring;
    scene.meshes.push_back(std::move(mesh));
  } else {
    const auto n = static_cast<std::size_t>(shape.V.rows());
    const std::size_t drawn = std::min(n, kMostDeviationMarkers);
    // Balls about as wide as the gaps between the drawn points of a skull-sized cloud.
    const float radius = n > drawn ? 0.8f : 0.5f;
    for (std::size_t k = 0; k < drawn; ++k) {
      const std::size_t i = k * n / drawn;
      scene.markers.push_back({toGlm(shape.V.row(static_cast<Eigen::Index>(i)).transpose()),
                               render::mappedColour(colouring, static_cast<float>(signedPerVertexMm[i])), radius});
    }
  }
  scene.legend = render::Legend{colouring, "signed deviation (mm)"};
  return scene;
}

}  // namespace calvaria::interaction
