#pragma once
// Rigid point-to-plane ICP (Chen and Medioni; paper 002 matches its point sets by ICP before measuring
// them): A's points are moved onto B's surface, pairing each with its nearest point on B. A trimmed
// share lets a partial scan match: only the nearest pairs steer, the parts of A that B lacks do not.

#include <Eigen/Core>
#include <cstddef>

#include "calvaria/planning/compare/rigid_motion.hpp"
#include "calvaria/planning/compare/surface_distance.hpp"

namespace calvaria {

struct IcpOptions {
  double trimmedShare = 0.9;          // of the pairs, the nearest this share steer each step (0.1–1)
  double farthestPairMm = 0.0;        // and of those only the pairs this close; 0: no limit
  int maxIterations = 100;
  // Done when a step moves no point of A by more than this: well below what is reported, and above
  // the micrometre steps where nearest partners switch between a coarse mesh's faces.
  double convergedMm = 0.005;
  std::size_t maxPoints = 100000;     // A's points used for the alignment, evenly picked; all are measured
  double overlapMm = 5.0;             // A and B overlap where A's points lie this close to B at the start
  double smallestOverlapShare = 0.1;  // refused below this share
  // Leap further along a direction the steps keep taking, kept where it lowers the cost: a thin
  // shell on a shell (a plate on the bone) otherwise creeps there for thousands of steps.
  bool accelerate = false;
};

struct IcpResult {
  RigidMotion motion;         // takes A onto B
  double rmsMm = 0.0;         // of the kept pairs' distances at the end
  int iterations = 0;
};

// From `start` (identity, or the landmarks' motion). Throws Error when A and B do not overlap at the
// start, or when ICP has not converged after maxIterations (and for options out of range).
IcpResult alignByIcp(const Eigen::MatrixX3d& pointsOfA, const DistanceTarget& b, const RigidMotion& start,
                     const IcpOptions& options = {});

}  // namespace calvaria
