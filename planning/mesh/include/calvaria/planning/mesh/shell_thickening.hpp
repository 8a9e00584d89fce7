#pragma once
// The reverse of outer-surface growing: an open outer surface given a thickness inward, as the
// template paper's 1 mm internal offset, closed into a solid for the tools that need a volume
// (cutting, booleans, printing a check model). The surface itself is the solid's outside, a copy
// moved along the inward vertex normals its inside, and a wall of faces joins their borders.

#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

inline constexpr double kShellThicknessMm = 1.0;  // the template paper's internal offset

// `surface`: open, consistently oriented, outward normals, with a border (a closed surface has none
// to join and is refused). The result is closed and consistently oriented, its volume about the
// surface's area times the thickness. Throws Error for a thickness that is not positive or a surface
// without a border.
TriMesh thickenInward(const TriMesh& surface, double thicknessMm = kShellThicknessMm);

}  // namespace calvaria
