#include "calvaria/planning/ct/outer_surface_report_object.hpp"

#include "calvaria/planning/common/report_numbers.hpp"

namespace calvaria {

namespace {

nlohmann::ordered_json spread(const MeanAndSpread& value) { return {{"mean", detail::rounded(value.mean)}, {"sd", detail::rounded(value.sd)}}; }

}  // namespace

nlohmann::ordered_json outerSurfaceReportObject(const OuterBoneSurfaceReport& r, const OuterBoneSurfaceOptions& options) {
  return {{"contours", {{"slices", r.counts.slices},
                        {"contours", r.counts.contours},
                        {"noise_removed", r.counts.noiseRemoved},
                        {"inner_removed", r.counts.innerRemoved},
                        {"small_removed", r.counts.smallRemoved},
                        {"loops_removed", {{"variant_1", r.counts.loopsRemoved[0]}, {"variant_2", r.counts.loopsRemoved[1]}, {"variant_3", r.counts.loopsRemoved[2]}}},
                        {"stitched", r.counts.stitched},
                        {"outer_contours", r.counts.outerContours},
                        {"outer_points_per_slice", options.filter.outerPoints},
                        {"rays_without_bone", r.raysWithoutBone}}},
          {"slices_used", {{"count", r.slicesUsed},
                           {"lowest_mm", detail::rounded(r.lowestUsedMm)},
                           {"highest_mm", detail::rounded(r.highestUsedMm)},
                           {"chosen_by", r.rangeGiven ? "the range given" : "the longest run of regular outer contours"}}},
          {"splines", {{"count", r.slicesUsed},
                       {"imposed_accuracy_mm", spread(r.imposedMm)},
                       {"obtained_accuracy_mm", spread(r.obtainedMm)},
                       {"mean_deviation_mm", spread(r.meanDeviationMm)},
                       {"missing_accuracy", r.splinesMissingAccuracy},
                       {"points_per_spline", options.pointsPerSpline}}},
          {"mesh", {{"quads", r.quads}, {"cap_triangles", r.capTriangles}, {"triangles", r.triangles}}}};
}

}  // namespace calvaria
