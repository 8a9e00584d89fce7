#include "calvaria/planning/implant/defect.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/implant/defect_tool.hpp"
#include "calvaria/planning/mesh/mesh_boolean.hpp"
#include "calvaria/planning/mesh/primitive_meshes.hpp"

namespace calvaria {
namespace {

Error noBoneError(const DefectSpec& spec) {
  return Error(fmt::format("defect at ({:.1f}, {:.1f}, {:.1f}) with radius {} mm does not cut the skull: no bone to "
                           "remove (is the centre on the bone surface?)",
                           spec.centre.x(), spec.centre.y(), spec.centre.z(), spec.radius));
}

// A round ball or a round perpendicular cylinder: the primitives, as defects were always cut.
bool isPlain(const DefectSpec& spec) {
  return spec.aspect == 1.0 && spec.irregularity == 0.0 && spec.raggedness == 0.0 && spec.bevelDegrees == 0.0;
}

}  // namespace

DefectResult makeDefect(const TriMesh& skull, const DefectSpec& spec) {
  if (!spec.centre.allFinite()) throw Error("defect: the centre must be three finite numbers");
  if (!(spec.radius > 0.0)) throw Error(fmt::format("defect: the radius must be positive, not {} mm", spec.radius));
  DefectResult result;
  result.axis = defectAxis(skull, spec.centre, 0.5 * spec.radius);
  TriMesh tool;
  if (isPlain(spec)) {
    const int segments = std::max(48, static_cast<int>(std::ceil(2.0 * std::numbers::pi * spec.radius / spec.cutResolution)));
    tool = spec.shape == DefectShape::Sphere ? sphereMesh(spec.centre, spec.radius, segments / 2, segments)
                                             : cylinderMesh(spec.centre, result.axis, spec.radius, spec.cylinderHalfLength, segments);
  } else {
    tool = DefectTool(spec, result.axis).mesh();
  }
  result.piece = meshIntersection(skull, tool);
  result.removedVolume = signedVolume(result.piece);
  if (result.piece.F.rows() == 0 || result.removedVolume <= 0.0) throw noBoneError(spec);
  result.defective = meshDifference(skull, tool);
  return result;
}

MaskDefect makeDefectInMask(const Volume& mask, double iso, const DefectSpec& spec, const Eigen::Vector3d& axis) {
  const DefectTool tool(spec, axis);
  MaskDefect result;
  result.axis = tool.axis();
  for (Volume* out : {&result.defective, &result.piece}) {
    *out = mask;
    out->type = ScalarType::UInt8;
    out->data.assign(mask.voxelCount(), std::byte{0});
  }
  const std::vector<double> values = voxelValues(mask);
  const double voxelVolume = mask.spacing.prod();
  std::size_t removed = 0;
  for (int k = 0; k < mask.size[2]; ++k)
    for (int j = 0; j < mask.size[1]; ++j)
      for (int i = 0; i < mask.size[0]; ++i) {
        const std::size_t at = mask.index(i, j, k);
        if (!(values[at] > iso)) continue;
        const bool cut = tool.contains(mask.position(Eigen::Vector3d(i, j, k)));
        (cut ? result.piece : result.defective).data[at] = std::byte{1};
        removed += cut ? 1 : 0;
      }
  if (removed == 0) throw noBoneError(spec);
  result.removedVolume = static_cast<double>(removed) * voxelVolume;
  return result;
}

}  // namespace calvaria
