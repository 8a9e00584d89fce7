#pragma once
// The sphere reference bent onto the bone around the defect. A sphere through a wide ring of bone
// misses the ring by its fit's residual, several mm around a large defect, because a skull is not a
// sphere. Here the outer table's heights on the ring's inner edge, seen along the patch axis, less the
// sphere's, are carried across the defect by a smoothing thin-plate spline: the reference meets the
// bone around the hole with the bone's own slopes and keeps the sphere's dome in the middle. Only the
// bone next to the hole bends it: the spline carries a slope across the ring straight on into the
// hole, and farther out (brow ridges, the temporal lines) the slopes are not the defect's.

#include "calvaria/planning/implant/defect_patch.hpp"
#include "calvaria/planning/implant/reference_surface.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria {

struct BentSphereOptions {
  double smoothing = 100.0;      // thin-plate spline smoothing (mm²): evens out stair steps and ring spurs
  // mm of the ring, from its inner edge, whose heights bend the sphere (the sphere itself is fitted to
  // the whole ring). bench/implant_accuracy, 45 mm defects, Dice with 4/6/8/20 mm: bifrontal
  // 0.73/0.70/0.67/0.66, occipital 0.86/0.86/0.85/0.84, parietal 0.88 with each.
  double bendRingWidth = 6.0;
  double gridSpacing = 1.0;      // mm between the reference's vertices
  double guideTolerance = 12.0;  // mm the outer table may lie off the sphere and still be ring bone
};

// A height field over the patch out to the ring's outer edge, as a shell of the ring's bone
// thickness (outer surface facing out, inner facing in), like sphereReference. `region.radius` is the
// defect's border radius plus a margin. Throws Error when too little bone is found on the ring.
SphereReference bentSphereReference(const SurfaceIndex& skull, const DefectPatch& patch, const DefectRegion& region,
                                  const BentSphereOptions& options = {});

}  // namespace calvaria
