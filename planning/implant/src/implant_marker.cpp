#include "calvaria/planning/implant/implant_marker.hpp"

namespace calvaria {

const char* markerKindName(MarkerKind kind) { return kind == MarkerKind::Edge ? "edge" : "surface"; }
const char* markerSideName(MarkerSide side) { return side == MarkerSide::Outside ? "outside" : "inside"; }

}  // namespace calvaria
