#include "calvaria/planning/ct/outer_bone_surface.hpp"

#include <chrono>
#include <iterator>
#include <cmath>
#include <fmt/format.h>

#include "calvaria/planning/common/error.hpp"

namespace calvaria {

namespace {

MeanAndSpread meanAndSpread(const std::vector<double>& values) {
  MeanAndSpread result;
  if (values.empty()) return result;
  for (const double v : values) result.mean += v;
  result.mean /= static_cast<double>(values.size());
  for (const double v : values) result.sd += (v - result.mean) * (v - result.mean);
  result.sd = values.size() > 1 ? std::sqrt(result.sd / static_cast<double>(values.size() - 1)) : 0.0;
  return result;
}

// The longest run of consecutive contours whose largest step stays within the limit.
std::vector<OuterContour> longestRegularRun(std::vector<OuterContour> contours, double limitMm) {
  std::size_t bestStart = 0, bestLength = 0;
  for (std::size_t start = 0; start < contours.size();) {
    std::size_t end = start;
    while (end < contours.size() && contours[end].largestStepMm <= limitMm) ++end;
    if (end - start > bestLength) bestStart = start, bestLength = end - start;
    start = end + 1;
  }
  return {std::make_move_iterator(contours.begin() + static_cast<long>(bestStart)),
          std::make_move_iterator(contours.begin() + static_cast<long>(bestStart + bestLength))};
}

void report(const OuterBoneSurfaceOptions& options, double fraction, const char* phase) {
  if (options.progress) options.progress(fraction, phase);
}

}  // namespace

OuterBoneSurface outerBoneSurface(const Volume& volume, const OuterBoneSurfaceOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  report(options, 0.0, "contours");
  const ContourSet set = contoursFromVolume(volume, options.contours);
  if (set.contourCount() == 0)
    throw Error(fmt::format("no bone above the threshold {:g}: no contour in any slice", options.contours.threshold));
  OuterBoneSurface surface = outerBoneSurface(set, options);
  surface.threshold = options.contours.threshold;
  surface.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return surface;
}

OuterBoneSurface outerBoneSurface(const ContourSet& set, const OuterBoneSurfaceOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (options.pointsPerSpline < 8) throw Error("the outer surface needs at least 8 points per spline");
  if (!(options.spline.maximumDeviationMm > 0.0) || !std::isfinite(options.spline.maximumDeviationMm))
    throw Error("the spline accuracy must be above 0 mm");
  if (set.contourCount() == 0) throw Error("no contour in any slice: nothing to build an outer surface from");
  ContourSet chosen;
  chosen.normal = set.normal;
  for (const ContourSlice& slice : set.slices)
    if ((!options.lowestMm || slice.position >= *options.lowestMm) && (!options.highestMm || slice.position <= *options.highestMm))
      chosen.slices.push_back(slice);
  report(options, 0.2, "outer contours");
  OuterBoneSurface surface;
  OuterContourResult filtered = filterOuterContours(chosen, options.filter);
  surface.report.counts = filtered.counts;
  surface.outerContours = std::move(filtered.contours);
  surface.report.rangeGiven = options.lowestMm.has_value() || options.highestMm.has_value();
  if (!surface.report.rangeGiven) surface.outerContours = longestRegularRun(std::move(surface.outerContours), options.regularStepMm);
  if (surface.outerContours.size() < 2)
    throw Error(surface.report.rangeGiven
                    ? fmt::format("only {} slice(s) in the range given keep an outer bone contour: an outer surface needs two or more "
                                  "(check the slice range)", surface.outerContours.size())
                    : fmt::format("only {} consecutive slice(s) keep a regular outer bone contour: an outer surface needs two or more "
                                  "(check the threshold, or give the slice range)", surface.outerContours.size()));
  std::vector<double> imposed, obtained, mean;
  for (std::size_t i = 0; i < surface.outerContours.size(); ++i) {
    report(options, 0.3 + 0.6 * static_cast<double>(i) / static_cast<double>(surface.outerContours.size()), "splines");
    const OuterContour& contour = surface.outerContours[i];
    PeriodicSplineFit fit = fitPeriodicSpline(contour.points, options.spline);
    imposed.push_back(fit.imposedMm);
    obtained.push_back(fit.obtainedMm);
    mean.push_back(fit.meanDeviationMm);
    if (!fit.met) ++surface.report.splinesMissingAccuracy;
    surface.report.raysWithoutBone += contour.raysWithoutBone;
    // Each layer's points start where the layer below's first point lies nearest, so that the quads
    // run straight up the head instead of the correspondence's whole-point shifts twisting them.
    double start = 0.0;
    if (!surface.splines.empty())
      start = fit.spline.nearestParameter(contour.frame.project(surface.splines.back().frame.lift(surface.splines.back().points.front())));
    surface.splines.push_back({contour.frame, fit.spline.sampleEvenly(options.pointsPerSpline, start)});
    surface.fits.push_back(std::move(fit));
  }
  report(options, 0.9, "quad mesh");
  surface.mesh = quadSurfaceFromLayers(surface.splines);
  OuterBoneSurfaceReport& r = surface.report;
  r.slicesUsed = static_cast<int>(surface.splines.size());
  r.lowestUsedMm = surface.outerContours.front().position;
  r.highestUsedMm = surface.outerContours.back().position;
  r.imposedMm = meanAndSpread(imposed);
  r.obtainedMm = meanAndSpread(obtained);
  r.meanDeviationMm = meanAndSpread(mean);
  r.quads = static_cast<int>(surface.mesh.Q.rows());
  r.capTriangles = static_cast<int>(surface.mesh.T.rows());
  r.triangles = 2 * r.quads + r.capTriangles;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report(options, 1.0, "done");
  return surface;
}

}  // namespace calvaria
