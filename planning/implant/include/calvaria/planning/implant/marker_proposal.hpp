#pragma once
// Placing the four kinds of implant markers automatically, and checking placed ones.

#include <string>
#include <vector>

#include "calvaria/planning/implant/defect_patch.hpp"
#include "calvaria/planning/implant/implant_marker.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria {

// The markers of one side, edge markers first in border order.
std::vector<ImplantMarker> markersOf(const std::vector<ImplantMarker>& markers, MarkerSide side);

// Where the inside surface markers go.
enum class InsideSurface {
  BorderThickness,  // under the outside surface by the bone thickness at the border, interpolated across the defect
  Reference,        // on the reference's inner table (moved by its misfit at the border)
};

struct MarkerProposalOptions {
  double spacing = 3.0;           // mm between neighbouring markers (issue default)
  double clearance = 0.0;         // mm the implant border stays inside the defect border
  bool proposeInside = true;      // false: no inside markers (the inside is an offset of the outside)
  // The bone thickness at the border is the better guide: a mirrored reference's inner table carries the
  // other side's diploe and thin spots (bench/implant_accuracy measures both).
  InsideSurface insideSurface = InsideSurface::BorderThickness;
  double maxBoneThickness = 15.0; // mm below the outer surface searched for the inner table
  double searchRadius = 90.0;     // mm from the centre searched for the defect border
  double maxOpenFraction = 0.25;  // of the border directions that may find no bone (open to the orbit, the skull base)
  double tableTolerance = 5.0;    // mm the skull's outer table may lie off the reference at the border
  double borderGuideTolerance = 12.0;  // mm it may lie off the border guide, when one is given
  double patchDepth = 35.0;       // mm above and below the patch plane the reference surface may lie
  double maxUncoveredFraction = 0.1;  // of the surface-marker places the reference may leave bare
  bool blendReferenceToBorder = true;  // move surface markers by the reference's misfit at the border
  double minimumThickness = 1.0;      // mm the inside markers stay below the outside surface
  // The inside's border on the inner table's own rim, so that the implant's side follows the defect's
  // wall; false: under the outside's border (a wall along the axis), the cautious placement.
  bool insideFollowsWall = true;
};

struct MarkerProposal {
  std::vector<ImplantMarker> markers;
  double medianBoneThickness = 0.0;  // mm, outer to inner table at the border (the inside follows it)
  double openBorderFraction = 0.0;   // of the border directions that met no bone (interpolated across)
};

// After smoothing, which may lower inside surface markers into the bone of a bevelled or carved
// wall: each goes back up onto the bone under it (plus `clearance`), and every inside marker stays at
// least `minimumThickness` under the outside marker at its place, so that the two surfaces,
// triangulated alike, never cross. It asks only the skull and the markers, so that markers
// recorded into a plan give the same implant again.
void keepInsideOutOfBone(std::vector<ImplantMarker>& smoothed, const SurfaceIndex& skull, const DefectPatch& patch,
                         double minimumThickness, double clearance);

// The defect's outer border on the patch plane: where rays parallel to the axis first meet the
// skull's outer table, at equal angles about the axis (counter-clockwise), `spacing` apart. A
// direction without bone (open to the orbit or the skull base) is interpolated and marked open.
struct DefectBorder {
  std::vector<Eigen::Vector2d> points;
  std::vector<bool> open;
  // Where the outer table begins beyond each point, out along the defect's wall (a bevelled or
  // carved wall is several mm wide); the point itself where no rim is found. Traced by
  // traceDefectBorder only.
  std::vector<Eigen::Vector2d> rims;
  double radiusMax() const;         // mm from the axis
  double rimRadiusMax() const;      // radiusMax() and the wall's median width; radiusMax() without rims
  Eigen::Vector2d centroid() const;  // on the patch plane
};

// The border alone, looked for near `guide` (within borderGuideTolerance), and its rims, found
// against the guide: what locating a defect needs. Throws Error like proposeMarkers when too much of
// it is open.
DefectBorder traceDefectBorder(const SurfaceIndex& skull, const SurfaceIndex& guide, const DefectPatch& patch,
                               const MarkerProposalOptions& options = {});

// Places markers automatically: edge markers where rays parallel to the axis first meet the outer
// (inner) table of the skull, at equal angles about the axis, `spacing` apart; surface markers on a
// triangular grid of `spacing` inside each border, on the reference's outer (inner) table. Throws
// Error naming the direction when the border is open or the reference leaves a gap.
// The outer border is looked for near `borderGuide` when one is given (a rough surface such as the
// sphere that located the defect, with the wider borderGuideTolerance), otherwise near the reference:
// a large defect's border must not depend on how well the reference fits far from the centre.
MarkerProposal proposeMarkers(const SurfaceIndex& skull, const SurfaceIndex& referenceSurface, const DefectPatch& patch,
                              const MarkerProposalOptions& options = {}, const SurfaceIndex* borderGuide = nullptr);

// Every marker must lie on the surface it belongs to: edge markers on the skull, surface markers on
// the reference, within `tolerance` mm. Throws Error naming the first marker that does not.
void checkMarkersOnSurfaces(const std::vector<ImplantMarker>& markers, const SurfaceIndex& skull,
                            const SurfaceIndex& referenceSurface, double tolerance);

}  // namespace calvaria
