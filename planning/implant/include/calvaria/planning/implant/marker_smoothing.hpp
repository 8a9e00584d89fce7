#pragma once
// Laplacian smoothing of the surface markers, the implant paper's equation (1):
//
//   x_i = (1/N) Σ_j x_j   over the N markers within radius x of marker i,
//
// with the paper's two changes: neighbours only within the radius x, and edge markers immutable,
// entering their neighbours' averages with weight y. It evens out the step a reference that does not
// fit perfectly leaves at the border. Each side (outside, inside) is smoothed on its own.

#include <vector>

#include "calvaria/planning/implant/marker_proposal.hpp"

namespace calvaria {

struct MarkerSmoothingOptions {
  double radius = 6.0;        // x, mm: neighbours within this distance (two marker spacings)
  double borderWeight = 2.0;  // y: weight of an edge marker in a neighbour's average
  int iterations = 2;         // 0 turns smoothing off
};

// Throws Error when the radius is not positive, the weight negative or the iterations negative.
void checkSmoothingOptions(const MarkerSmoothingOptions& options);

// Validates the options (radius > 0, weight ≥ 0, iterations ≥ 0) and returns the smoothed markers;
// ids, kinds, sides and order are kept. Neighbourhoods are set up once from the placed positions.
// Each marker moves only along `axis` (the patch axis, its placing ray) to the height of its
// neighbours' average, so smoothing changes the shape and never the spacing of the markers.
std::vector<ImplantMarker> smoothMarkers(const std::vector<ImplantMarker>& markers, const Eigen::Vector3d& axis,
                                         const MarkerSmoothingOptions& options);

}  // namespace calvaria
