#include "deviation_views.hpp"

#include <cstdio>

#include "calvaria/interaction/deviation_scene.hpp"
#include "calvaria/interaction/plan_scene.hpp"
#include "calvaria/interaction/render_interop.hpp"
#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/compare/surface_comparison.hpp"
#include "compared_shape.hpp"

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

render::Scene deviationSceneOfFiles(const std::string& a, const std::string& b, bool align) {
  const TriMesh shape = readComparedShape(a, std::nullopt), reference = readComparedShape(b, std::nullopt);
  ComparisonOptions options;
  if (!align) options.alignment = AlignmentMethod::None;
  SurfaceComparison comparison;
  try {
    comparison = compareSurfaces(shape, reference, options);
  } catch (const Error& error) {
    throw Error(a + " against " + b + ": " + error.what());
  }
  TriMesh onB = shape;
  transformMesh(onB, comparison.motion.rotation, comparison.motion.translation);
  render::Scene scene = interaction::deviationScene(onB, comparison.vertexSignedMm, -comparison.histogram.lowMm);
  if (reference.F.rows() > 0) {
    render::SceneMesh other;
    other.name = std::filesystem::path(b).filename().string();
    other.mesh = interaction::meshData(reference);
    other.colour = interaction::kBoneColour;
    other.opacity = 0.25f;
    scene.meshes.push_back(std::move(other));
  }
  const DeviationStatistics& s = comparison.statistics;
  std::printf("%s against %s (%s): signed %.3f ± %.3f mm, unsigned mean %.3f, p95 %.3f, max %.3f mm\n", a.c_str(), b.c_str(),
              alignmentMethodName(comparison.method), s.signedMm.mean, s.signedMm.sd, s.unsignedMm.mean, s.unsignedMm.p95, s.unsignedMm.max);
  return scene;
}

}  // namespace calvaria::app
