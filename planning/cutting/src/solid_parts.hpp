#pragma once
// The separate solids of a closed mesh. A bone piece's surface can have several connected parts
// that bound one solid: the outer surface and, inside it, the inward-facing surface of each closed
// cavity (a skull-like shell's inner table, a void in the diploë). Each solid is its outward surface
// with the cavities it holds, so that its signed volume is the bone's.

#include <vector>

#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

// Every cavity (a connected part of negative signed volume) joins the smallest outward part that
// contains it; solids come in no particular order. A cavity that no outward part holds stays a
// solid of its own (of negative volume, for the caller to refuse or drop).
std::vector<TriMesh> solidParts(const TriMesh& closed);

}  // namespace calvaria
