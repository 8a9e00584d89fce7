#pragma once
// The outer-contour filter of the contour papers (000, section 2.1, and its reference): only the outline
// of the bone's outer surface is kept from each slice. Contours are classified by nesting — one inside
// another is an inner contour (the inner table, the marrow, bone inside the head) and is removed — and
// tiny contours (noise: the few-voxel crumbs a threshold leaves) and small ones are dropped; before that,
// each outline loses its internal loops (an opening in the cortex). Then the
// outer contours left in a slice are stitched into one: rays from the slice's bone centroid at a fixed
// number of equal angles (default 300, as 000) each keep their outermost crossing, so that separate
// bone plates, a suture's gap or a hole's rim give one contour per slice. A ray that meets no bone
// (through a defect) leaves a gap that the spline bridges.
//
//   set   contours as contoursFromVolume or contoursFromMesh gives them
//   →     one outer contour per slice that has bone (its outer points in angle order, counter-clockwise),
//         and the counts at each step

#include <optional>
#include <vector>

#include "calvaria/planning/ct/internal_loops.hpp"
#include "calvaria/planning/ct/slice_contours.hpp"

namespace calvaria {

inline constexpr int kOuterContourPoints = 300;  // paper 000's outer points per slice

struct OuterContourOptions {
  int outerPoints = kOuterContourPoints;
  double noiseAreaMm2 = 2.0;   // below it a contour is noise
  double smallAreaMm2 = 20.0;  // below it a contour is small: an island of bone too little to shape the surface
  // A ray's crossing next to a gap (a ray that met no bone) lies on the rim's wall, not on the outer
  // table: at least gapMargin neighbours on each side of a gap are dropped with it, and further ones
  // while each lies more than wallDropMm nearer the centre than the next one out (down to wallRays).
  int gapMargin = 1;
  double wallDropMm = 0.5;
  int wallRays = 12;
  // Internal loops (an opening in the cortex that lets the contour run round the inner table) are
  // removed from each outline before the classification; see internal_loops.hpp.
  bool removeLoops = true;
  LoopRemovalOptions loops;
  // Variant 3's search region on the 3D surface: a ball (LPS centre, radius mm); each slice searches
  // the disc where the ball meets its plane.
  std::optional<Eigen::Vector3d> loopSearchCentre;
  double loopSearchRadiusMm = 0.0;
};

struct OuterContour {
  double position = 0.0;  // as its slice's
  SliceFrame frame;
  Contour2d points;        // outer points, counter-clockwise, at most outerPoints of them
  int raysWithoutBone = 0; // rays that met no bone (gaps), with the dropped margins not counted
  // The longest step between neighbouring outer points that are both next to bone-meeting rays: a few
  // mm round a skull's vault, tens of mm where the slice's bone is no ring round its centre (the skull
  // base, the face) and the outermost crossings jump between bones.
  double largestStepMm = 0.0;
  std::vector<RemovedLoop> loops;  // removed from this slice's outlines
};

struct OuterContourCounts {
  int slices = 0;          // slices given
  int contours = 0;        // contours given
  int loopsRemoved[3] = {0, 0, 0};  // by variant 1, 2, 3
  int innerRemoved = 0;
  int noiseRemoved = 0;
  int smallRemoved = 0;
  int stitched = 0;        // outer contours that went into the stitched ones
  int outerContours = 0;   // slices left with one outer contour
};

struct OuterContourResult {
  std::vector<OuterContour> contours;  // in the set's slice order
  OuterContourCounts counts;
};

OuterContourResult filterOuterContours(const ContourSet& set, const OuterContourOptions& options = {});

}  // namespace calvaria
