#pragma once
// The skull's outer table alone, from a CT's slice contours, as the contour papers build the surface
// their templates and plates are made on (000 section 2.1, 002 section 2.2.1): contours per slice, the
// outer-contour filter, a periodic least-squares spline per slice with the imposed accuracy, and the
// quad mesh through a fixed number of points per spline, closed at the top. A light surface (thousands
// of quads, not millions of triangles) that never runs on the inner table, and whose splines bridge a
// defect's gap with the skull's curvature.
//
//   volume   a CT (HU) or a mask; or a contour set (a mesh resliced by contoursFromMesh)
//   →        the quad mesh, the outer contours and splines per slice, and a report with the counts at
//            each step and the splines' imposed and obtained accuracy

#include <functional>
#include <optional>
#include <vector>

#include "calvaria/planning/ct/outer_contour_filter.hpp"
#include "calvaria/planning/ct/periodic_spline.hpp"
#include "calvaria/planning/ct/quad_surface.hpp"
#include "calvaria/planning/ct/slice_contours.hpp"

namespace calvaria {

struct OuterBoneSurfaceOptions {
  VolumeContourOptions contours;  // threshold (HU or mask), slice axis, stride
  OuterContourOptions filter;
  PeriodicSplineOptions spline;
  int pointsPerSpline = kPointsPerSpline;
  // Only slices whose position along the set's normal lies in [lowest, highest] (mm). By default the
  // longest run of consecutive slices whose outer contour is regular: no step between neighbouring
  // outer points longer than regularStepMm. That is the vault (the papers' "exploitable outer
  // hemispheric part"); below it the skull base and the face are no ring round the slice's centre, and
  // the outermost crossings jump between bones.
  std::optional<double> lowestMm, highestMm;
  double regularStepMm = 15.0;
  std::function<void(double fraction, const char* phase)> progress;
};

struct MeanAndSpread {
  double mean = 0.0, sd = 0.0;
};

struct OuterBoneSurfaceReport {
  OuterContourCounts counts;
  int slicesUsed = 0;          // layers in the mesh
  double lowestUsedMm = 0.0, highestUsedMm = 0.0;  // their positions along the slice normal
  bool rangeGiven = false;     // lowestMm or highestMm given; otherwise the regular run
  MeanAndSpread imposedMm;     // the maximum deviation asked of each spline
  MeanAndSpread obtainedMm;    // each spline's largest point deviation
  MeanAndSpread meanDeviationMm;
  int splinesMissingAccuracy = 0;  // splines that could not meet their imposed accuracy
  int raysWithoutBone = 0;         // over all slices: the gaps the splines bridged
  int quads = 0, capTriangles = 0, triangles = 0;
  double seconds = 0.0;
};

struct OuterBoneSurface {
  QuadMesh mesh;
  std::vector<OuterContour> outerContours;  // the filter's output, one per layer
  std::vector<SurfaceLayer> splines;        // pointsPerSpline points of each layer's spline
  std::vector<PeriodicSplineFit> fits;
  double threshold = 0.0;  // a volume's contours' (0 for a contour set given)
  OuterBoneSurfaceReport report;
};

// Throws calvaria::Error naming the problem: no bone at the threshold, fewer than two slices with an
// outer contour, an accuracy ≤ 0, under 8 points per spline.
OuterBoneSurface outerBoneSurface(const Volume& volume, const OuterBoneSurfaceOptions& options);
OuterBoneSurface outerBoneSurface(const ContourSet& set, const OuterBoneSurfaceOptions& options);

}  // namespace calvaria
