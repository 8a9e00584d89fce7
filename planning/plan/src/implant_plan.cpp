#include "calvaria/planning/plan/implant_plan.hpp"

#include <fmt/format.h>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/mesh_io.hpp"

namespace calvaria {

ImplantDesignOptions implantDesignOptions(const ImplantDesignEntity& entity, const Plan& plan, const std::filesystem::path& planFile) {
  ImplantDesignOptions options;
  options.referenceMethod = entity.referenceMethod;
  if (options.referenceMethod == ReferenceMethod::Mesh) {
    const PlanInput* input = plan.findInput(entity.referenceMesh);
    if (!input) throw Error(fmt::format("implant design {}: its template mesh '{}' is no input of the plan", entity.id, entity.referenceMesh));
    options.referenceMesh = readMesh(resolveInputPath(planFile, *input));
  }
  options.bendSphereToRing = !entity.plainSphere;
  options.defectCentre = entity.defectCentre;
  options.symmetryPlane = entity.symmetryPlane;
  if (!entity.markers.empty()) options.markers = entity.markers;
  if (entity.markerSpacingMm) options.proposal.spacing = *entity.markerSpacingMm;
  if (entity.clearanceMm) options.proposal.clearance = *entity.clearanceMm;
  if (entity.thicknessMm) options.solid.thickness = *entity.thicknessMm;
  if (entity.smoothingRadiusMm) options.smoothing.radius = *entity.smoothingRadiusMm;
  if (entity.borderWeight) options.smoothing.borderWeight = *entity.borderWeight;
  if (entity.smoothingIterations) options.smoothing.iterations = *entity.smoothingIterations;
  return options;
}

void recordDesign(ImplantDesignEntity& entity, const ImplantDesign& design, Plan& plan) {
  // The hint the design started from (not the centre it settled on), so that the defect is located
  // along the same path and the markers meet the same patch.
  if (!entity.defectCentre && design.found) entity.defectCentre = design.found->centre;
  if (!entity.symmetryPlane) entity.symmetryPlane = design.symmetryPlane;
  entity.markers = design.markers;
  for (ImplantMarker& marker : entity.markers) marker.id = plan.newEntityId("marker");
}

}  // namespace calvaria
