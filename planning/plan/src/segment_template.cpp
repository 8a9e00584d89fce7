#include "calvaria/planning/plan/segment_template.hpp"

#include <fmt/format.h>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria {

Eigen::Vector3d boundingBoxCentre(const TriMesh& mesh) {
  return 0.5 * (mesh.V.colwise().minCoeff() + mesh.V.colwise().maxCoeff()).transpose();
}

SegmentTemplate templateOnSegment(const StripTemplateEntity& entity, const TriMesh& segment, const Eigen::Vector3d& skullCentre,
                                  const OsteotomyCuts& cuts) {
  OuterSurfaceOptions growing;
  growing.thresholdDegrees = entity.growingThresholdDegrees.value_or(kGrowingThresholdDegrees);
  // The saw's plane cuts are no bone surface: the growing never crosses onto them.
  growing.excludedFaces = facesOnPlanes(segment, cuts.planes, 0.5 * cuts.options.kerfMm);
  if (entity.outerSeed) {
    const std::optional<SurfacePoint> seed = SurfaceIndex(segment).closestPoint(*entity.outerSeed, kTemplatePointToleranceMm);
    if (!seed) throw Error(fmt::format("its outer seed lies more than {:g} mm from the segment", kTemplatePointToleranceMm));
    growing.seedFace = static_cast<int>(seed->face);
  }
  SegmentTemplate made;
  made.outer = growOuterSurface(segment, skullCentre, growing);
  StripTemplateOptions options;
  options.stripWidthMm = entity.stripWidthMm.value_or(kStripWidthMm);
  made.strips = makeStripTemplate(made.outer.surface, entity.mainPoints, entity.crossPoints, options);
  return made;
}

}  // namespace calvaria
