#pragma once
// A cranioplasty plate (paper 002, 2.2.2): a thin titanium sheet over a defect that overlaps the sound
// bone around it. The region is the defect's outline grown by the overlap on a plane across the
// region's mean normal (the paper's reorientation, so that the region is a height field); its heights
// come from the bone in the overlap and from a reconstruction across the defect (an implant's outer
// surface), a thin-plate smoothing spline is fitted to them (the smoothing by generalised
// cross-validation unless given), evaluated on the region's grid, and the sheet is thickened away
// from the bone into a closed solid. The inside is the spline: on the bone in the overlap, smooth
// across the defect.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/common/patient_side.hpp"
#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

inline constexpr double kPlateOverlapMm = 10.0;    // beyond the defect's border onto sound bone
inline constexpr double kPlateThicknessMm = 0.5;   // the paper's blanks are 0.2-0.7 mm
inline constexpr double kPlateGridMm = 1.0;        // the spline evaluated on this grid
inline constexpr std::size_t kPlateFitPoints = 600;  // heights the spline is fitted to, evenly over the region
inline constexpr double kPlateScrewDiameterMm = 1.6;        // for the 1.5 mm cranial screws
inline constexpr double kPlatePerforationDiameterMm = 1.5;  // for the cerebrospinal fluid
// The bone's heights count this many times the reconstruction's in the spline's fit: the bone is
// measured, the reconstruction a guess, so the plate lies on the bone and the smoothing goes to the defect.
inline constexpr double kPlateBoneWeight = 100.0;
// The tightest the plate may bend (mm radius): the die's default ball-end tool (3 mm) must reach every
// hollow, and a hydroformed sheet does not take a sharper crease.
inline constexpr double kPlateTightestBendMm = 3.0;
// A given outline's points lie on the bone: within this of its surface.
inline constexpr double kPlateOutlineOnBoneMm = 2.0;
// A screw hole picked by the surgeon stays this far (mm) beyond its own rim from the defect's border
// and the plate's, and from the next hole.
inline constexpr double kPlateScrewClearanceMm = 0.5;
// The steepest the region may be against its mean normal and stay a height field.
inline constexpr double kPlateSteepestDegrees = 75.0;

// The overlap toward one of the patient's sides instead of the plate's own (over the orbit, toward a
// suture, where the bone is thin). Round the defect the overlaps blend: at a point of the border
// seen from the defect's centre in direction d (on the plane across the press axis), each side s
// weighs (d · ŝ)² |s|² where d points its way (ŝ its direction on the plane, |s| how much of it lies
// there), the sides not given taking the plate's overlap.
struct SideOverlap {
  PatientSide side = PatientSide::Superior;
  double mm = kPlateOverlapMm;
  bool operator==(const SideOverlap&) const = default;
};

struct PlateOptions {
  double overlapMm = kPlateOverlapMm;
  std::vector<SideOverlap> sideOverlaps;  // each side at most once
  // The plate's outline drawn on the bone round the defect (closed, its last point not repeating the
  // first), instead of the defect's grown by the overlap; seen down the press axis it bounds the plate.
  std::vector<Eigen::Vector3d> outline;
  double thicknessMm = kPlateThicknessMm;
  std::optional<double> smoothing;  // mm² on the spline's diagonal; none: generalised cross-validation
  double boneWeight = kPlateBoneWeight;
  // Screw holes proposed along the middle of the overlap, this far apart (none: no holes), or where
  // the surgeon picked them (points on the bone of the overlap; not with the spacing), and a grid of
  // perforations over the defect at this spacing (none: none).
  std::optional<double> screwSpacingMm;
  std::vector<Eigen::Vector3d> screwPositions;
  double screwDiameterMm = kPlateScrewDiameterMm;
  std::optional<double> perforationSpacingMm;
  double perforationDiameterMm = kPlatePerforationDiameterMm;
  double gridMm = kPlateGridMm;
  std::size_t fitPoints = kPlateFitPoints;
};

// A hole cut through the plate along its normal: its middle on the inside.
struct PlateHole {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(), axis = Eigen::Vector3d::UnitZ();
  double diameterMm = 0.0;
};

struct CranioplastyPlate {
  TriMesh solid;  // closed, oriented outward, the inside on the bone
  TriMesh inside;  // the spline's sheet, its normals toward the bone
  std::vector<Eigen::Vector3d> outline;      // the plate's border on its inside, closed, in order
  std::vector<Eigen::Vector3d> defectOutline;  // the defect's border it spans
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // the region's mean normal: the press direction
  double smoothing = 0.0;           // as chosen or given, mm²
  double fitRms = 0.0;              // mm, the spline from the heights it was fitted to
  int heightsLeftOut = 0;           // far off a first fit (past the rim, on the defect's wall): not fitted
  double overlapMinMm = 0.0, overlapMaxMm = 0.0;     // how far the outline lies beyond the defect, round it (on the plane)
  double overlapGapMean = 0.0, overlapGapMax = 0.0;  // mm, the inside to the bone in the overlap
  double maxCurvature = 0.0;        // 1/mm, the inside's largest normal curvature
  // The largest angle between the plate and the bone's tangent plane (fitted within 5 mm) in the 3 mm
  // of bone outside the defect: how smoothly the plate leaves the bone.
  double borderSlopeChangeDegrees = 0.0;
  double area = 0.0, volume = 0.0;  // mm² of the inside, mm³
  double thicknessMean = 0.0, thicknessSd = 0.0;  // mm, the outside's vertices to the inside
  std::vector<PlateHole> screwHoles, perforations;  // cut through `solid` (not through `inside`)
};

// The overlap leaves the bone (over the orbit, past the skull's edge): where, and the patient's side
// that faces that stretch of the border, so that the overlap can be narrowed there.
class PlateOverlapOffBone : public Error {
 public:
  PlateOverlapOffBone(const std::string& message, PatientSide side, const Eigen::Vector3d& where) : Error(message), side_(side), where_(where) {}
  PatientSide side() const { return side_; }
  const Eigen::Vector3d& where() const { return where_; }

 private:
  PatientSide side_;
  Eigen::Vector3d where_;
};

// `skull`: the skull with the defect (outward). `defectSurface`: the outer surface across the defect,
// open, its border on the defect's rim (an implant's outer surface). Throws Error naming the problem:
// an overlap ≤ 0, a thickness outside 0.1-3 mm, an outline off the bone, crossing itself or not round
// the defect, a screw hole picked off the overlap, a defect surface without a border, a region that is no height field, an overlap that
// runs off the bone, a solid that intersects itself.
CranioplastyPlate makePlate(const TriMesh& skull, const TriMesh& defectSurface, const PlateOptions& options = {});
// The options' part of those refusals, before any work.
void checkPlateOptions(const PlateOptions& options);
// The smallest and the largest overlap the options give anywhere round a defect.
double smallestOverlap(const PlateOptions& options);
double largestOverlap(const PlateOptions& options);

}  // namespace calvaria
