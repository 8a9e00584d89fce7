#pragma once
// How close a designed part is to the truth: surface distances and volume overlap, the figures an
// implant is judged by against the bone that was removed.

#include <cstddef>

#include "calvaria/planning/implant/defect_patch.hpp"
#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

struct SurfaceDeviation {
  double mean = 0.0, rms = 0.0;  // mm, over the distances both ways
  double hd95 = 0.0;             // mm, the larger of the two one-way 95th percentiles
  double max = 0.0;              // mm, Hausdorff distance
};

// Symmetric distances between two surfaces: `samples` points spread by area on each, to the nearest
// point of the other.
SurfaceDeviation surfaceDeviation(const TriMesh& a, const TriMesh& b, std::size_t samples = 20000);

// Dice coefficient 2|A∩B| / (|A|+|B|) of two closed meshes voxelised on one grid of `voxel` mm
// (a voxel is inside when its centre is).
double diceOfSolids(const TriMesh& a, const TriMesh& b, double voxel = 0.5);

// The faces of `solid` that rays parallel to -patch.axis meet first, every `spacing` mm across the
// patch, and that face outward (within 75° of the axis): its outer surface seen from outside the
// head, without the cut walls.
TriMesh outerFacesAlong(const TriMesh& solid, const DefectPatch& patch, double spacing = 0.25);

}  // namespace calvaria
