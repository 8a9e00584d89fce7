#pragma once
// The iso-surface of a volume as a closed triangle mesh (bone from a thresholded CT or a mask).
//
// Marching tetrahedra on the Freudenthal (Kuhn) split of each voxel cell into six tetrahedra. Unlike
// table-driven marching cubes it has no ambiguous cases, so the surface is always a closed,
// consistently oriented 2-manifold: neighbouring cells split their shared faces the same way. The
// volume is padded with one layer of "outside" voxels so that bone touching the border is closed too.

#include <cstddef>
#include <functional>

#include "calvaria/planning/mesh/tri_mesh.hpp"
#include "calvaria/planning/volume/volume.hpp"

namespace calvaria {

struct MeshFromVolumeOptions {
  double iso = 0.5;                   // voxels with value > iso are inside (bone)
  double smoothingSigmaMm = 0.0;      // > 0: Gaussian-smooth first (see volume_filter.hpp); masks need it
  bool largestComponentOnly = false;  // keep only the component that encloses the most volume
  double minComponentVolume = 0.0;    // mm³: drop components enclosing less (fragments, specks, voids)
  std::size_t targetTriangles = 0;    // > 0: simplify to at most this many triangles (mesh_simplify.hpp)
  std::function<void(double)> progress;  // called with the fraction done, 0..1
};

struct MeshFromVolumeResult {
  TriMesh mesh;                  // outward normals, millimetres, LPS
  int componentsFound = 0;
  int componentsKept = 0;
};

MeshFromVolumeResult meshFromVolume(const Volume& volume, const MeshFromVolumeOptions& options = {});

}  // namespace calvaria
