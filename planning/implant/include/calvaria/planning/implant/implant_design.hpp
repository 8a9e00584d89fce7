#pragma once
// Cranial implant design, the whole workflow of the implant paper on a skull with a defect: find the
// defect, choose and fit a reference surface, place the four kinds of markers, smooth them, triangulate
// the outside and the inside surface, and join them into a printable solid. Every step can be
// overridden (defect centre, reference method or mesh, symmetry plane, markers, parameters), which is
// what the plan and the interactive tools do.

#include <optional>
#include <string>
#include <vector>

#include "calvaria/planning/geometry/plane.hpp"
#include "calvaria/planning/implant/defect_finder.hpp"
#include "calvaria/planning/implant/defect_patch.hpp"
#include "calvaria/planning/implant/implant_solid.hpp"
#include "calvaria/planning/implant/marker_proposal.hpp"
#include "calvaria/planning/implant/marker_smoothing.hpp"
#include "calvaria/planning/implant/reference_method.hpp"
#include "calvaria/planning/mesh/tri_mesh.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria {

// Where a design located the defect: the patch frame on it, its size, and the sphere its border
// was traced near (the border guide of the marker proposal). An earlier design's, given back in the
// options, spares a design that only moves markers the search.
struct LocatedDefect {
  DefectPatch patch;
  double radius = 0.0;  // mm, the border's largest distance from the axis and the wall's median width: to the rim
  TriMesh guide;
};

struct ImplantDesignOptions {
  ReferenceMethod referenceMethod = ReferenceMethod::Automatic;
  std::optional<TriMesh> referenceMesh;            // for ReferenceMethod::Mesh
  std::optional<Eigen::Vector3d> defectCentre;    // a hint; otherwise the defect is found
  std::optional<Plane> symmetryPlane;             // otherwise estimated
  std::optional<std::vector<ImplantMarker>> markers;  // placed markers; otherwise proposed
  std::optional<LocatedDefect> located;           // as an earlier design located it; otherwise located from the centre
  double referenceRingWidth = 20.0;  // mm of bone around the defect the reference is fitted to
  double midlineMargin = 10.0;      // mm: a defect border this close to the symmetry plane counts as midline
  bool bendSphereToRing = true;     // the sphere reference bent onto the ring (bent_sphere_reference.hpp)
  MarkerProposalOptions proposal;
  MarkerSmoothingOptions smoothing;
  ImplantSolidOptions solid;
  DefectSearchOptions search;
};

struct ImplantDesign {
  ImplantSolid solid;
  DefectPatch patch;
  double defectRadius = 0.0;                 // mm, to the outer table's rim from the axis (LocatedDefect::radius)
  TriMesh borderGuide;                       // the sphere the border was traced near
  std::optional<FoundDefect> found;          // how the defect was found, when it was not given
  std::vector<FoundDefect> foundAlso;        // the other defects the search saw, likeliest first
  std::optional<Plane> symmetryPlane;
  ReferenceMethod referenceMethod = ReferenceMethod::Mirror;  // the one used
  std::string referenceReason;                // why that one
  TriMesh referenceMesh;                      // as fitted, for display
  double referenceFitRms = 0.0;               // mm, reference vs. bone around the defect
  // mm the sphere reference was bent along the axis at the defect's centre (out of the head: +), when
  // it was bent: how far the bone next to the defect carried it from the fitted sphere.
  std::optional<double> referenceBendAtCentre;
  double medianBoneThickness = 0.0;          // mm, around the defect
  std::vector<ImplantMarker> markers;        // as placed
  std::vector<ImplantMarker> smoothedMarkers;
  double borderDistanceMean = 0.0, borderDistanceMax = 0.0;  // mm, implant's outer border to the skull
  // How sure the design is (the report's "confidence"): the share of the border that met no bone,
  // the gap between the implant's side and the defect's wall, and the implant's volume against the
  // bone the template predicts (its outside and inside area by the bone thickness at the border).
  double openBorderFraction = 0.0;
  double sideWallGapMean = 0.0, sideWallGapMax = 0.0;  // mm
  double predictedBoneVolume = 0.0;                    // mm³
  // Whether the inside's border follows the defect's wall to the inner table's rim, or lies under the
  // outside's (a wall along the axis) because following it folded the solid: `insidePlacement` says which.
  bool insideFollowsWall = true;
  std::string insidePlacement;
};

ImplantDesign designImplant(const TriMesh& skull, const ImplantDesignOptions& options = {});
// The same on a skull already indexed: what the implant preview uses, so that a marker drag does
// not build the skull's BVH again.
ImplantDesign designImplant(const SurfaceIndex& skull, const ImplantDesignOptions& options = {});

}  // namespace calvaria
