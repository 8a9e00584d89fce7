#include "calvaria/planning/plate/plate_report_object.hpp"

namespace calvaria {
namespace {

nlohmann::ordered_json point(const Eigen::Vector3d& p) { return nlohmann::ordered_json::array({p.x(), p.y(), p.z()}); }

}  // namespace

nlohmann::ordered_json plateReportObject(const CranioplastyPlate& plate, const PlateOptions& options) {
  nlohmann::ordered_json report;
  report["overlap_mm"] = options.outline.empty() ? nlohmann::ordered_json(options.overlapMm) : nlohmann::ordered_json("as the outline");
  report["overlap_made_mm"] = {{"min", plate.overlapMinMm}, {"max", plate.overlapMaxMm}};
  if (!options.sideOverlaps.empty()) {
    nlohmann::ordered_json sides = nlohmann::ordered_json::object();
    for (const SideOverlap& side : options.sideOverlaps) sides[patientSideName(side.side)] = side.mm;
    report["overlap_by_side_mm"] = sides;
  }
  report["thickness_mm"] = {{"asked", options.thicknessMm}, {"mean", plate.thicknessMean}, {"sd", plate.thicknessSd}};
  report["press_axis"] = point(plate.axis);
  report["smoothing_mm2"] = plate.smoothing;
  report["smoothing_by"] = options.smoothing ? "given" : "generalised cross-validation";
  report["fit_rms_mm"] = plate.fitRms;
  report["heights_left_out"] = plate.heightsLeftOut;
  report["overlap_gap_mm"] = {{"mean", plate.overlapGapMean}, {"max", plate.overlapGapMax}};
  report["max_curvature_per_mm"] = plate.maxCurvature;
  report["border_slope_change_degrees"] = plate.borderSlopeChangeDegrees;
  report["area_mm2"] = plate.area;
  report["volume_mm3"] = plate.volume;
  const auto holes = [&](const std::vector<PlateHole>& list) {
    nlohmann::ordered_json all = nlohmann::ordered_json::array();
    for (const PlateHole& hole : list) all.push_back({{"centre", point(hole.centre)}, {"axis", point(hole.axis)}, {"diameter_mm", hole.diameterMm}});
    return all;
  };
  report["screw_holes"] = holes(plate.screwHoles);
  report["perforations"] = holes(plate.perforations);
  nlohmann::ordered_json outline = nlohmann::ordered_json::array();
  for (const Eigen::Vector3d& p : plate.outline) outline.push_back(point(p));
  report["outline"] = outline;
  return report;
}

nlohmann::ordered_json drawingReportObject(const PlateDrawing& drawing, const std::vector<std::string>& files) {
  nlohmann::ordered_json report;
  report["files"] = files;
  report["seen_down"] = "the press axis, from outside";
  report["origin"] = point(drawing.origin);
  report["right"] = point(drawing.right);
  report["up"] = point(drawing.up);
  report["size_mm"] = nlohmann::ordered_json::array({drawing.high.x() - drawing.low.x(), drawing.high.y() - drawing.low.y()});
  return report;
}

nlohmann::ordered_json dieReportObject(const HydroformingDie& die, const DieOptions& o) {
  nlohmann::ordered_json report;
  report["press_axis"] = point(die.axis);
  report["extension_mm"] = o.extensionMm;
  report["trench_mm"] = {{"width", o.trenchWidthMm}, {"depth", o.trenchDepthMm}};
  report["collar_mm"] = {{"height", o.collarHeightMm}, {"ramp", o.collarRampMm}, {"top", o.collarTopMm}};
  report["base_mm"] = o.baseMm;
  report["blank_mm"] = {{"given", o.blankDiameterMm}, {"needed", die.neededBlankDiameterMm}};
  report["footprint_diameter_mm"] = die.footprintDiameterMm;
  report["height_mm"] = die.heightMm;
  report["milling"] = {{"tool_radius_mm", o.toolRadiusMm},
                       {"steepest_top_degrees", die.steepestTopDegrees},
                       {"smallest_hollow_radius_mm", die.smallestHollowRadiusMm},
                       {"smallest_hollow_at", point(die.smallestHollowAt)},
                       {"millable", die.millable}};
  report["plate_to_top_max_mm"] = die.plateToTopMaxMm;
  report["plate_thickness_along_axis_mm"] = {{"mean", die.plateThicknessMean}, {"sd", die.plateThicknessSd}};
  return report;
}

}  // namespace calvaria
