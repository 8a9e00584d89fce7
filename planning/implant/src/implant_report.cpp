#include "calvaria/planning/implant/implant_report.hpp"

#include <nlohmann/json.hpp>

#include "calvaria/planning/common/report_numbers.hpp"
#include "calvaria/planning/implant/implant_report_object.hpp"
#include "calvaria/planning/io/file_io.hpp"

namespace calvaria {
namespace {

using detail::rounded;

nlohmann::json point(const Eigen::Vector3d& p) { return detail::roundedPoint(p); }

}  // namespace

namespace detail {

nlohmann::ordered_json implantReportObject(const ImplantDesign& design, const std::string& implantFile) {
  nlohmann::ordered_json report;
  report["file"] = implantFile;
  report["triangles"] = design.solid.mesh.F.rows();
  report["volume_mm3"] = rounded(design.solid.volume, 0.01);
  report["area_mm2"] = rounded(design.solid.area, 0.01);
  report["outer_area_mm2"] = rounded(design.solid.outerArea, 0.01);
  report["thickness_mm"] = {{"min", rounded(design.solid.thicknessMin)}, {"max", rounded(design.solid.thicknessMax)}};
  report["border_to_defect_mm"] = {{"mean", rounded(design.borderDistanceMean)}, {"max", rounded(design.borderDistanceMax)}};
  nlohmann::ordered_json confidence = {{"template_fit_rms_mm", rounded(design.referenceFitRms)},
                                       {"open_border_fraction", rounded(design.openBorderFraction)},
                                       {"border_bone_thickness_mm", rounded(design.medianBoneThickness)},
                                       {"side_wall_gap_mm", {{"mean", rounded(design.sideWallGapMean)}, {"max", rounded(design.sideWallGapMax)}}},
                                       {"inside_border", design.insidePlacement}};
  if (design.predictedBoneVolume > 0.0) {
    confidence["predicted_bone_volume_mm3"] = rounded(design.predictedBoneVolume, 0.01);
    confidence["volume_to_predicted"] = rounded(design.solid.volume / design.predictedBoneVolume);
  }
  report["confidence"] = confidence;
  report["defect"] = {{"centre", point(design.patch.centre)},
                      {"axis", {rounded(design.patch.axis.x(), 1e-6), rounded(design.patch.axis.y(), 1e-6), rounded(design.patch.axis.z(), 1e-6)}},
                      {"border_radius_max_mm", rounded(design.defectRadius)},
                      {"found_by", design.found ? design.found->evidence : "given"}};
  if (!design.foundAlso.empty()) {
    nlohmann::ordered_json seen = nlohmann::ordered_json::array();
    for (const FoundDefect& other : design.foundAlso)
      seen.push_back({{"centre", point(other.centre)}, {"radius_mm", rounded(other.radius)}, {"evidence", other.evidence}});
    report["defect"]["also_seen"] = seen;
  }
  nlohmann::ordered_json referenceEntry = {{"method", referenceMethodName(design.referenceMethod)},
                                          {"reason", design.referenceReason},
                                          {"fit_rms_mm", rounded(design.referenceFitRms)}};
  if (design.referenceBendAtCentre) referenceEntry["bend_at_centre_mm"] = rounded(*design.referenceBendAtCentre);
  if (design.symmetryPlane)
    referenceEntry["symmetry_plane"] = {{"point", point(design.symmetryPlane->point)},
                                       {"normal",
                                        {rounded(design.symmetryPlane->normal.x(), 1e-6), rounded(design.symmetryPlane->normal.y(), 1e-6),
                                         rounded(design.symmetryPlane->normal.z(), 1e-6)}}};
  report["template"] = referenceEntry;
  nlohmann::ordered_json counts;
  for (MarkerSide side : {MarkerSide::Outside, MarkerSide::Inside})
    for (MarkerKind kind : {MarkerKind::Edge, MarkerKind::Surface}) {
      int n = 0;
      for (const ImplantMarker& marker : design.markers) n += marker.side == side && marker.kind == kind;
      counts[std::string(markerSideName(side)) + "_" + markerKindName(kind)] = n;
    }
  report["markers"] = counts;
  return report;
}

nlohmann::ordered_json implantAccuracyObject(const std::string& comparedWith, const SurfaceDeviation& deviation, double dice) {
  return {{"compared_with", comparedWith},
          {"outer_surface_deviation_mm",
           {{"mean", rounded(deviation.mean)}, {"rms", rounded(deviation.rms)}, {"hd95", rounded(deviation.hd95)}, {"max", rounded(deviation.max)}}},
          {"dice_voxel_0_5_mm", rounded(dice)}};
}

}  // namespace detail

std::string implantReportJson(const ImplantDesign& design, const std::string& implantFile) {
  return detail::implantReportObject(design, implantFile).dump(2) + "\n";
}

void writeImplantReport(const std::string& path, const ImplantDesign& design, const std::string& implantFile) {
  writeFileAtomically(path, implantReportJson(design, implantFile));
}

}  // namespace calvaria
