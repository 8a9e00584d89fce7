#pragma once
// The four kinds of implant markers (implant paper, section II.C): edge markers on the defect border
// of the skull and surface markers on the reference inside the defect, each for the outside and the
// inside surface of the implant. Edge markers are immutable under smoothing; each side's edge
// markers, in order, are the border loop of that surface (counter-clockwise seen from outside).

#include <Eigen/Core>
#include <string>

namespace calvaria {

enum class MarkerKind { Edge, Surface };
enum class MarkerSide { Outside, Inside };

struct ImplantMarker {
  std::string id;  // stable in the plan, e.g. "marker-12"
  MarkerKind kind = MarkerKind::Surface;
  MarkerSide side = MarkerSide::Outside;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // mm, LPS

  bool operator==(const ImplantMarker&) const = default;
};

const char* markerKindName(MarkerKind kind);  // "edge" / "surface"
const char* markerSideName(MarkerSide side);  // "outside" / "inside"

}  // namespace calvaria
