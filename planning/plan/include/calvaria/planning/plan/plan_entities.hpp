#pragma once
// The plan's entities: what a surgeon places on the skull (reference points, cutting planes, cut
// paths, measurements), the bone segments an osteotomy makes and where they move, and the designs of
// the products made from them (an implant, a strip template). Each has a stable id.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "calvaria/planning/geometry/plane.hpp"
#include "calvaria/planning/implant/implant_marker.hpp"
#include "calvaria/planning/implant/reference_method.hpp"

namespace calvaria {

// A named landmark on the skull (nasion, porion...) that products measure distances from.
struct ReferencePoint {
  std::string id;
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // mm, LPS
};

// The design of a cranial implant (implant_design.hpp) as the user set it up. What is left out is
// found or proposed when the plan runs, with the planning core's defaults: the defect, the symmetry
// plane, the markers. Markers placed or moved by a user are kept here with their ids.
struct ImplantDesignEntity {
  std::string id;
  std::string name;
  std::string skull;  // id of a mesh input, or of an earlier product that makes the skull with the defect
  std::optional<Eigen::Vector3d> defectCentre;  // mm, LPS: a hint near the middle of the defect
  ReferenceMethod referenceMethod = ReferenceMethod::Automatic;
  std::string referenceMesh;                     // id of a mesh input, for ReferenceMethod::Mesh
  std::optional<Plane> symmetryPlane;
  std::optional<double> markerSpacingMm, clearanceMm, thicknessMm, smoothingRadiusMm, borderWeight;
  std::optional<int> smoothingIterations;
  bool plainSphere = false;  // a sphere template is the fitted sphere alone, not bent onto the bone next to the defect
  std::vector<ImplantMarker> markers;  // empty: proposed

  bool operator==(const ImplantDesignEntity&) const = default;
};

// A plane the surgeon drew for a saw cut; osteotomy products cut along it.
struct CuttingPlaneEntity {
  std::string id;
  std::string name;
  Plane plane;  // unit normal
};

// A line the surgeon drew on the bone for a saw or burr to follow (cut_path.hpp); osteotomy
// products cut along it, after their planes.
struct CutPathEntity {
  std::string id;
  std::string name;
  std::vector<Eigen::Vector3d> points;  // mm, LPS, on the bone, in drawing order
  bool closed = false;                  // the last point joins the first (a bone flap)
};

// A measurement the surgeon took on the plan, kept with it and shown as a label: the distance
// between two points, the distance from a point to a reference point, or the angle at the middle
// of three points.
enum class MeasurementKind { Distance, ToReference, Angle };

struct MeasurementEntity {
  std::string id;
  std::string name;
  MeasurementKind kind = MeasurementKind::Distance;
  std::vector<Eigen::Vector3d> points;  // mm, LPS: 2 for a distance, 1 to a reference, 3 for an angle
  std::string reference;                // id of a reference_point entity (ToReference only)
};

// The value of a measurement: mm, or degrees for an angle. `referencePosition` is the reference
// point's position for ToReference.
double measurementValue(const MeasurementEntity& measurement, const Eigen::Vector3d& referencePosition = Eigen::Vector3d::Zero());

// A bone segment an osteotomy makes, and where the plan moves it. The seed says which piece it is:
// the one that contains the seed before it moves, so the segment keeps its id, name and pose when the
// cutting planes are edited.
struct BoneSegmentEntity {
  std::string id;
  std::string name;
  std::string osteotomy;                           // id of the osteotomy product that cuts it out
  Eigen::Vector3d seed = Eigen::Vector3d::Zero();  // mm, LPS: a point inside the segment, unmoved
  std::optional<Eigen::Vector3d> colour;           // linear RGB in [0, 1]
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  // the move: x' = R x + t
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Isometry3d pose() const;
};

// A strip cutting template on a bone segment (strip_template.hpp), as the surgeon laid it out: points
// on the segment where it lies before it is moved, which is where the template goes on the patient.
// What is left out takes the planning core's defaults.
struct StripTemplateEntity {
  std::string id;
  std::string name;
  std::string segment;                       // id of a bone_segment entity
  std::vector<Eigen::Vector3d> mainPoints;   // mm, LPS, on the segment's outside, in order along the main curve
  std::vector<Eigen::Vector3d> crossPoints;  // mm, LPS, on the main curve: one vertical strip each
  std::optional<double> stripWidthMm;        // kStripWidthMm
  std::optional<double> growingThresholdDegrees;  // kGrowingThresholdDegrees, for the segment's outer surface
  std::optional<Eigen::Vector3d> outerSeed;  // a point on the segment's outside to grow it from; found otherwise
  // The id of an outer_surface product: the strips are laid on its part over the grown outer surface
  // (the outer table from contours) instead of on the segment's own faces. Empty: the segment's.
  std::string outerSurface;
  // What the printout measures the strip ends from: ids of reference_point entities, or of other
  // strip_template entities (placed before this one in the operating room: their nearest strip end).
  std::vector<std::string> references;

  bool operator==(const StripTemplateEntity&) const = default;
};

using Entity = std::variant<ReferencePoint, ImplantDesignEntity, CuttingPlaneEntity, BoneSegmentEntity, CutPathEntity, MeasurementEntity,
                            StripTemplateEntity>;

const std::string& entityId(const Entity& entity);

}  // namespace calvaria
