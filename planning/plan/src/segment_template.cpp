#include "calvaria/planning/plan/segment_template.hpp"

#include <fmt/format.h>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria {

namespace {
// How near the segment's grown outside a face of the contour surface must lie to cover it: the contour
// surface is within a voxel of the outer table; farther faces lie beyond the saw cut.
constexpr double kOuterBoneCoverMm = 1.5;
}  // namespace

Eigen::Vector3d boundingBoxCentre(const TriMesh& mesh) {
  return 0.5 * (mesh.V.colwise().minCoeff() + mesh.V.colwise().maxCoeff()).transpose();
}

SegmentTemplate templateOnSegment(const StripTemplateEntity& entity, const TriMesh& segment, const Eigen::Vector3d& skullCentre,
                                  const OsteotomyCuts& cuts, const TriMesh* outerBone) {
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
  if (outerBone) {
    try {
      made.outer = coveringOuterSurface(*outerBone, made.outer, kOuterBoneCoverMm);
    } catch (const Error& error) {
      throw Error(fmt::format("on the outer surface '{}': {}", entity.outerSurface, error.what()));
    }
  }
  StripTemplateOptions options;
  options.stripWidthMm = entity.stripWidthMm.value_or(kStripWidthMm);
  made.strips = makeStripTemplate(made.outer.surface, entity.mainPoints, entity.crossPoints, options);
  return made;
}

}  // namespace calvaria
