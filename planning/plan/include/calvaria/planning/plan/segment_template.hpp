#pragma once
// A strip_template entity on its segment, as `calvaria run` prints it and the viewer draws it while
// it is laid out: the segment's outer surface grown as the entity says (from its seed or the
// outermost face, never across the osteotomy's plane cuts), then the strips on it.
//
//   segment      the bone segment where the cut left it (unmoved), closed, outward
//   skullCentre  a point inside the skull the segment was cut from (its bounding box's middle)
//   cuts         the osteotomy that cut it out

#include <Eigen/Core>

#include "calvaria/planning/plan/osteotomy_cuts.hpp"
#include "calvaria/planning/plan/plan.hpp"
#include "calvaria/planning/strip_template/outer_surface.hpp"
#include "calvaria/planning/strip_template/strip_template.hpp"

namespace calvaria {

struct SegmentTemplate {
  OuterSurface outer;
  StripTemplate strips;
};

// With `outerBone` (the outer table from contours, where the entity names an outer_surface), the strips
// lie on its part over the grown surface instead (coveringOuterSurface).
// Throws Error (what is wrong with the points, the seed or the width) as makeStripTemplate does.
SegmentTemplate templateOnSegment(const StripTemplateEntity& entity, const TriMesh& segment, const Eigen::Vector3d& skullCentre,
                                  const OsteotomyCuts& cuts, const TriMesh* outerBone = nullptr);

// The middle of a mesh's bounding box.
Eigen::Vector3d boundingBoxCentre(const TriMesh& mesh);

}  // namespace calvaria
