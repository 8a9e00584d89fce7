#pragma once
// The four kinds of implant markers (implant paper, section II.C): edge markers on the defect border
// of the skull and surface markers on the template inside the defect, each for the outside and the
// inside surface of the implant. Edge markers are immutable under smoothing; each side's edge
// markers, in order, are the border loop of that surface (counter-clockwise seen from outside).

#include <string>
#include <vector>

#include "calvaria/planning/defect_patch.hpp"
#include "calvaria/planning/surface_index.hpp"

namespace calvaria {

enum class MarkerKind { Edge, Surface };
enum class MarkerSide { Outside, Inside };

struct ImplantMarker {
  std::string id;  // stable in the plan, e.g. "marker-12"
  MarkerKind kind = MarkerKind::Surface;
  MarkerSide side = MarkerSide::Outside;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // mm, LPS
};

const char* markerKindName(MarkerKind kind);  // "edge" / "surface"
const char* markerSideName(MarkerSide side);  // "outside" / "inside"

// The markers of one side, edge markers first in border order.
std::vector<ImplantMarker> markersOf(const std::vector<ImplantMarker>& markers, MarkerSide side);

struct MarkerProposalOptions {
  double spacing = 3.0;           // mm between neighbouring markers (issue default)
  double clearance = 0.0;         // mm the implant border stays inside the defect border
  bool insideFromTemplate = true; // false: no inside markers (the inside is an offset of the outside)
  double maxBoneThickness = 15.0; // mm below the outer surface searched for the inner table
  double searchRadius = 90.0;     // mm from the centre searched for the defect border
  double tableTolerance = 5.0;    // mm the skull's outer table may lie off the template at the border
  double patchDepth = 35.0;       // mm above and below the patch plane the template surface may lie
  double maxUncoveredFraction = 0.1;  // of the surface-marker places the template may leave bare
  bool blendTemplateToBorder = true;  // move surface markers by the template's misfit at the border
  double minimumThickness = 1.0;      // mm the inside markers stay below the outside surface
};

struct MarkerProposal {
  std::vector<ImplantMarker> markers;
  double borderRadiusMax = 0.0;                         // mm, outer border from the axis
  Eigen::Vector2d borderCentroid = Eigen::Vector2d::Zero();  // the outer border's centroid on the patch plane
  double medianBoneThickness = 0.0;                     // mm, outer to inner table just outside the border
};

// Places markers automatically: edge markers where rays parallel to the axis first meet the outer
// (inner) table of the skull, at equal angles about the axis, `spacing` apart; surface markers on a
// triangular grid of `spacing` inside each border, on the template's outer (inner) table. Throws
// Error naming the direction when the border is open or the template leaves a gap.
MarkerProposal proposeMarkers(const SurfaceIndex& skull, const SurfaceIndex& templateSurface, const DefectPatch& patch,
                              const MarkerProposalOptions& options = {});

// Every marker must lie on the surface it belongs to: edge markers on the skull, surface markers on
// the template, within `tolerance` mm. Throws Error naming the first marker that does not.
void checkMarkersOnSurfaces(const std::vector<ImplantMarker>& markers, const SurfaceIndex& skull,
                            const SurfaceIndex& templateSurface, double tolerance);

}  // namespace calvaria
