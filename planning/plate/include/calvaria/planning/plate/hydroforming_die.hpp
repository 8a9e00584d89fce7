#pragma once
// The die a cranioplasty plate is hydroformed on (paper 002, 2.2.3 and figure 5): a titanium blank is
// clamped at its border and pressed onto the die's top. The top is the plate's inside, continued by a
// uniform extension beyond the plate's outline (along the surface's tangent there, so the blank
// leaves the plate region without a crease), a narrow trench round the extension (the blank is drawn
// into it and so touches the whole extension), and a rising collar beyond (the blank's border stays
// clamped while it is formed and trimmed in stages), all on a base block whose bottom is square to
// the press axis. The die is cut by 3-axis milling: it must have no undercut along the axis and no
// hollow tighter than the ball-end tool.
//
// Trench: 6 mm wide and 2 mm deep, the circular arc a ball end leaves (3.25 mm radius on the level,
// more where the extension slopes, so the 3 mm ball reaches its floor).
// Collar: rising 5 mm over 10 mm (a cosine ramp, its hollow radius 4 mm), then a 5 mm flat clamping
// ring. Base: 10 mm under the top's lowest point.

#include <Eigen/Core>

#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

inline constexpr double kDieExtensionMm = 15.0;
inline constexpr double kDieTrenchWidthMm = 6.0, kDieTrenchDepthMm = 2.0;
inline constexpr double kDieCollarHeightMm = 5.0, kDieCollarRampMm = 10.0, kDieCollarTopMm = 5.0;
inline constexpr double kDieBaseMm = 10.0;
inline constexpr double kDieToolRadiusMm = 3.0;  // ball end
inline constexpr double kDieBlankDiameterMm = 150.0;  // the paper's smallest circular blank
inline constexpr double kDieGridMm = 1.0;

struct DieOptions {
  double extensionMm = kDieExtensionMm;
  double trenchWidthMm = kDieTrenchWidthMm, trenchDepthMm = kDieTrenchDepthMm;
  double collarHeightMm = kDieCollarHeightMm, collarRampMm = kDieCollarRampMm, collarTopMm = kDieCollarTopMm;
  double baseMm = kDieBaseMm;
  double toolRadiusMm = kDieToolRadiusMm;
  double blankDiameterMm = kDieBlankDiameterMm;
  double gridMm = kDieGridMm;
};

// A plate solid as `calvaria plate` writes it: its inside sheet (toward the bone), the press axis
// (out of the head) and the sheet's outline.
struct PlateSheet {
  TriMesh inside;  // normals toward the bone
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  std::vector<Eigen::Vector3d> outline;  // closed, in order
  std::vector<int> outlineVertices;      // the outline's vertices in `inside`
  double thicknessMean = 0.0, thicknessSd = 0.0;  // mm, from the inside up the axis to the outside
};
// Throws Error where the solid is not one closed thin sheet (at most 3 mm) that is a height field along
// its axis.
PlateSheet plateSheetOf(const TriMesh& plateSolid);

struct HydroformingDie {
  TriMesh solid;  // closed, oriented outward, its top up the axis
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // the press axis, the block's
  double neededBlankDiameterMm = 0.0;  // twice the longest path over the top from the plate's middle to the collar's outer edge
  double footprintDiameterMm = 0.0;    // the block's widest extent across the axis
  double heightMm = 0.0;               // the block's extent along the axis
  // 3-axis milling along the axis: the steepest top face against the axis (< 90: no undercut) and the
  // tightest hollow of the top (its smallest concave radius), against the tool's radius.
  double steepestTopDegrees = 0.0;
  double smallestHollowRadiusMm = 0.0;
  Eigen::Vector3d smallestHollowAt = Eigen::Vector3d::Zero();
  bool millable = false;
  double plateToTopMaxMm = 0.0;  // the plate's inside to the die's top: how exactly it carries the plate
  double plateThicknessMean = 0.0, plateThicknessSd = 0.0;  // mm, the plate's, along the axis
};

// Throws Error naming the problem: options out of range, a plate that is no sheet, a blank smaller than
// the die needs (with the diameter it needs).
HydroformingDie makeDie(const TriMesh& plateSolid, const DieOptions& options = {});
void checkDieOptions(const DieOptions& options);

}  // namespace calvaria
