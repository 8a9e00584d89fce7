#pragma once
// Internal-loop removal, paper 002's section 2.2.1 and table 1. Where the cortex has an opening in a
// slice (a thin wall the threshold lost, a suture, a defect), the bone's contour runs in through it,
// round the inner table and out again: an internal loop that would drag the outer surface inwards.
// Three variants find it, by the loop's start–end distance D, the search area A and the share N of the
// contour's points it encloses:
//
//   variant 1   D restricted   A global   N ≥ 15 %   the loop's bounding box meets the contour's on at most
//                                                    one side; the largest (by area) first, iterated, the
//                                                    gap bridged by interpolated points
//   variant 2   D infinite     A global   N ≈ 50 %   only where the cumulative angle diagram's least-squares
//                                                    line has a small range (a wide-open U); the largest only,
//                                                    among the pockets behind the convex hull's edges that
//                                                    reach deep (not a flat stretch of the outer table)
//   variant 3   D infinite     A local    N ≥ 25 %   start and end inside a search region the user gives
//
//   contour   a closed contour, bone on its left (as contoursFromVolume gives it)
//   →         the contour without its internal loops, and what was removed

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "calvaria/planning/ct/slice_contours.hpp"

namespace calvaria {

inline constexpr double kFirstVariantShare = 0.15;   // table 1, N of variant 1
inline constexpr double kSecondVariantShare = 0.50;  // table 1, N of variant 2
inline constexpr double kThirdVariantShare = 0.25;   // table 1, N of variant 3

enum class LoopVariant { Restricted = 1, WideOpen = 2, SearchRegion = 3 };

struct LoopRemovalOptions {
  // Variant 1: start and end at most this far apart (002's case: 3.5 mm), the loop at least this share
  // of the contour's points.
  double firstVariantDistanceMm = 5.0;
  double firstVariantShare = kFirstVariantShare;
  // A loop's bounding box "meets" the contour's on a side when within this distance of it.
  double envelopeToleranceMm = 0.5;
  int maximumIterations = 20;
  // A loop must also hold this many points and enclose this much: a few-voxel notch is the bone's
  // outline, not a loop.
  int leastPoints = 8;
  double leastAreaMm2 = 4.0;
  // Variant 2: the cumulative angle diagram's least-squares line spans less than this share of the
  // diagram's own range; the loop holds about secondVariantShare of the points (± secondVariantSpread).
  bool secondVariant = true;
  // Measured: a ring 0.86–0.99, a 100° opening 0.60, a skull's defect slices 0.44–0.48.
  double secondVariantLineRange = 0.7;
  double secondVariantShare = kSecondVariantShare;
  double secondVariantSpread = 0.15;
  // The pocket behind an opening reaches deep into the head; a hull edge across a flat or concave stretch
  // of the outer table has a shallow one. The loop must reach this many times its chord's length from it.
  double secondVariantDepth = 0.5;
  // Variant 3: start and end inside this disc of the slice's 2D coordinates; off by default.
  std::optional<Eigen::Vector2d> searchCentre;
  double searchRadiusMm = 0.0;
  double thirdVariantShare = kThirdVariantShare;
};

struct RemovedLoop {
  LoopVariant variant = LoopVariant::Restricted;
  Eigen::Vector2d start = Eigen::Vector2d::Zero(), end = Eigen::Vector2d::Zero();
  int points = 0;        // contour points the loop held
  double areaMm2 = 0.0;  // enclosed between the loop and its start–end chord
};

struct LoopRemoval {
  Contour2d contour;
  // Per segment (point k to point k + 1): whether it bridges a removed loop. The outer-contour filter
  // takes a ray that leaves the bone there as one that met none, so that the spline, not the chord,
  // spans the opening.
  std::vector<char> bridged;
  std::vector<RemovedLoop> removed;
};

LoopRemoval removeInternalLoops(const Contour2d& contour, const LoopRemovalOptions& options = {});

}  // namespace calvaria
