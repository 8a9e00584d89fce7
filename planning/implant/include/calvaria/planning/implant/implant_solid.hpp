#pragma once
// The printable implant (implant paper, "save as STL"): the outside and the inside surface joined
// along the border into one closed, outward-oriented solid, checked before it is handed out.

#include <optional>
#include <vector>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/implant/marker_proposal.hpp"
#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

struct ImplantSolidOptions {
  // Unset: the inside surface comes from the inside markers (the reference's inner table). Set: the
  // inside is the outside offset inward by this many mm (PMMA or PEEK plates of one thickness,
  // titanium sheet), and inside markers are ignored.
  std::optional<double> thickness;
  // Exact self-intersection test of the result. Only a preview while a marker is being dragged
  // skips it; anything written to disk is checked.
  bool checkSelfIntersections = true;
};

// The joined surfaces cross: the markers fold the solid. A design from proposed markers answers it
// by placing them again more cautiously (implant_design.cpp); a user's markers are refused with it.
class FoldedSolidError : public Error {
 public:
  using Error::Error;
};

struct ImplantSolid {
  TriMesh mesh;          // closed, consistently oriented, outward, no self-intersections
  TriMesh outerSurface;  // the outside surface alone, normals out of the head
  double area = 0.0;     // mm², whole solid
  double outerArea = 0.0;  // mm², outside surface
  double volume = 0.0;   // mm³
  double thicknessMin = 0.0, thicknessMax = 0.0;  // mm, outside surface vertices to the inside surface
  Eigen::Index sideWallFaceStart = 0;  // the faces from here on are the side wall, between the two borders
};

// `placed` are the markers as placed (their projection is triangulated), `positions` the same
// markers after smoothing. Throws Error when a surface cannot be triangulated, the two surfaces
// cross, or the result is not a clean closed solid.
ImplantSolid buildImplantSolid(const std::vector<ImplantMarker>& placed, const std::vector<ImplantMarker>& positions,
                               const DefectPatch& patch, const ImplantSolidOptions& options = {});

}  // namespace calvaria
