#pragma once
// The plan against the outcome: the post-operative skull matched to the plan (paper 000 matches the
// post-operative CT to the plan and finds the bone pieces within 1-2 mm). The post-operative skull is
// first matched to the bone the plan leaves where it is (the segments it does not move); then each
// moved segment is matched on its own, by ICP from where the plan puts it, and the motion from its
// planned to its achieved pose reported, with how far the planned segment lies from the outcome.

#include <string>
#include <vector>

#include "calvaria/planning/compare/surface_comparison.hpp"
#include "calvaria/planning/plan/plan.hpp"
#include "calvaria/planning/plan/plan_evaluation.hpp"

namespace calvaria {

struct PostopOptions {
  double thinningMm = kThinningGridMm;
  // The unmoved bone against the whole post-operative skull: only its worst pairs (where the scan
  // lacks bone, or bone has healed over) are left out.
  double baseTrimmedShare = 0.9;
  // A moved segment against the skull round it too: its cut faces lie against other bone.
  double segmentTrimmedShare = 0.8;
};

struct SegmentOutcome {
  std::string osteotomy, entityId, name;
  std::size_t number = 0;         // in its osteotomy, from 1
  RigidMotion plannedToAchieved;  // in the plan's frame: from where the plan puts the segment to where it is
  Eigen::Vector3d centroidShiftMm = Eigen::Vector3d::Zero();  // of the planned segment's centroid, LPS
  double rotationDegrees = 0.0;
  double fitRmsMm = 0.0;          // of its own ICP
  int iterations = 0;
  SurfaceComparison plannedAgainstOutcome;  // the segment where planned, measured against the post-operative skull
  TriMesh planned;                          // the segment where planned, in the post-operative frame
};

struct PostopOutcome {
  RigidMotion planToPostop;       // the unmoved bone's match
  double baseRmsMm = 0.0;
  int baseIterations = 0;
  std::size_t basePoints = 0;
  std::vector<SegmentOutcome> segments;  // the moved ones, by osteotomy and number
};

// Throws Error for a plan with no osteotomy, one that moves every segment (nothing to match the
// skull to) or none, and where a match fails (see alignByIcp).
PostopOutcome matchPostop(const Plan& plan, PlanEvaluation& evaluation, const TriMesh& postop, const PostopOptions& options = {});

}  // namespace calvaria
