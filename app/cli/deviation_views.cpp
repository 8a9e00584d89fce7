#include "deviation_views.hpp"

#include "calvaria/interaction/deviation_scene.hpp"

namespace calvaria::app {

std::vector<std::filesystem::path> writeDeviationViews(PictureWriter& pictures, const TriMesh& shape, const std::vector<double>& signedPerVertexMm,
                                                       double rangeMm, const std::filesystem::path& folder) {
  constexpr render::AnatomicalView kViews[] = {render::AnatomicalView::Anterior, render::AnatomicalView::Posterior, render::AnatomicalView::Left,
                                               render::AnatomicalView::Right,    render::AnatomicalView::Superior,  render::AnatomicalView::Inferior};
  const render::Scene scene = interaction::deviationScene(shape, signedPerVertexMm, rangeMm);
  std::filesystem::create_directories(folder);
  std::vector<std::filesystem::path> files;
  for (const render::AnatomicalView view : kViews) {
    files.push_back(folder / ("deviation_" + std::string(render::anatomicalViewName(view)) + ".png"));
    pictures.write(scene, {view, 800, 600, false}, files.back());
  }
  return files;
}

}  // namespace calvaria::app
