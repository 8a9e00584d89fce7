#pragma once
// Finding the defect in a skull without being told where it is. Two kinds of evidence:
//  - mirror: bone the mirrored skull has and the skull lacks (a one-sided defect), kept only where
//    the skull has bone all around it, so the cut edge of a partial skull base does not count, and
//    ranked by the widest ball of missing bone it holds, so that ragged thin bone the segmentation
//    lost (a temporal squama) gives way to a round craniectomy;
//  - opening: directions from inside the cranium in which rays leave the head without meeting bone,
//    apart from the largest such opening (the foramen magnum or the missing skull base) and those on
//    its side of the head (orbits, nose, ears). This also finds defects on the mid-sagittal plane,
//    which mirroring cannot see.

#include <string>
#include <vector>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/geometry/plane.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria {

struct DefectSearchOptions {
  double missingDistance = 3.0;  // mm: mirrored bone farther than this from the skull is missing
  double minimumArea = 150.0;    // mm² of opening for a defect (a 7 mm hole)
  double coreRadius = 5.0;       // mm of missing bone all around the core of a defect
  double minimumCoreArea = 50.0; // mm² of missing outer surface in the core (a 14 mm hole less its rim)
  double minimumInscribedRadius = 10.0;  // mm: the defect holds a ball this wide with no bone in it
  std::size_t samples = 40000;   // surface samples for the mirror test
  int rayDirections = 12000;     // directions for the opening test
  double vaultBelowEquator = 0.3;  // cosine to the skull base's direction up to which an opening counts as the vault's
  double midlineReach = 10.0;      // mm beyond its radius from the mid-sagittal plane that an opening may lie
  double mirrorSupport = 0.3;      // of its own area that a one-sided opening must lack in the mirror image
  // mm: a one-sided opening narrower is a foramen or thin bone the segmentation lost (the intact CT
  // skull has two of 7-9 mm), not a craniectomy; a burr hole's is given by its centre
  double minimumOneSidedRadius = 10.0;
};

struct FoundDefect {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // mm, LPS, near the missing bone
  double radius = 0.0;                               // mm, rough
  std::string evidence;                              // "mirror" or "opening"
  double area = 0.0;                                 // mm² (mirror) or solid angle in sr (opening)
  double score = 0.0;                                // mm² of bone it lacks: candidates are ranked by it
};

// Every defect the search saw, the likeliest first (empty when none).
std::vector<FoundDefect> findDefectCandidates(const SurfaceIndex& skull, const Plane& symmetryPlane, const DefectSearchOptions& options = {});
// The error for a skull in which the search saw nothing, saying how to give the centre instead.
Error noDefectFound(const DefectSearchOptions& options);
// "(x, y, z), about N mm across, by EVIDENCE; ..." for a message that lets the user pick one.
std::string describeCandidates(const std::vector<FoundDefect>& candidates);

// Throws Error when no defect is found, saying how to give the centre instead.
FoundDefect findDefect(const SurfaceIndex& skull, const Plane& symmetryPlane, const DefectSearchOptions& options = {});

}  // namespace calvaria
