#pragma once
// The Plan document: everything a surgical plan is, as data. A plan names its input files (relative to
// the plan, with SHA-256), holds entities with stable ids, parameters with their defaults, and the
// products `calvaria run` makes. Its file format is documented in docs/plan-format.md.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "calvaria/planning/implant_marker.hpp"
#include "calvaria/planning/paper_size.hpp"
#include "calvaria/planning/plane.hpp"
#include "calvaria/planning/template_method.hpp"

namespace calvaria {

// The plan format version this build reads and writes. A newer file is refused, never half-read.
inline constexpr int kPlanFormatVersion = 1;

enum class InputKind { Mesh, Volume };

struct PlanInput {
  std::string id;
  InputKind kind = InputKind::Mesh;
  std::filesystem::path path;         // relative to the plan file (or absolute)
  std::optional<std::string> sha256;  // lower-case hex; absent until the plan records it
};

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
  TemplateMethod templateMethod = TemplateMethod::Automatic;
  std::string templateMesh;                     // id of a mesh input, for TemplateMethod::Mesh
  std::optional<Plane> symmetryPlane;
  std::optional<double> markerSpacingMm, clearanceMm, thicknessMm, smoothingRadiusMm, borderWeight;
  std::optional<int> smoothingIterations;
  bool plainSphere = false;  // a sphere template is the fitted sphere alone, not bent onto the bone next to the defect
  std::vector<ImplantMarker> markers;  // empty: proposed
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
  // What the printout measures the strip ends from: ids of reference_point entities, or of other
  // strip_template entities (placed before this one in the operating room: their nearest strip end).
  std::vector<std::string> references;
};

using Entity = std::variant<ReferencePoint, ImplantDesignEntity, CuttingPlaneEntity, BoneSegmentEntity, CutPathEntity, MeasurementEntity,
                            StripTemplateEntity>;

// Parameters a plan may override; the defaults are the values used when a plan says nothing.
struct PlanParameters {
  double weldToleranceMm = 0.0;  // 0: weld bit-identical corners only (what STL needs)
};

// An input mesh, welded, stripped of degenerate faces and consistently oriented, with its statistics.
struct CleanMeshProduct {
  std::string id;
  std::string input;  // id of a mesh input
  std::string file;   // output file name inside the run's folder (.stl, .obj or .ply)
};

// The iso-surface of an input volume (see mesh_from_volume.hpp).
struct MeshFromVolumeProduct {
  std::string id;
  std::string input;  // id of a volume input
  std::string file;
  double iso = 0.5;
  double smoothingSigmaMm = 0.0;
  bool largestComponentOnly = true;
  double minComponentVolumeMm3 = 0.0;
  long long targetTriangles = 0;  // 0: keep every triangle of the extraction
};

// A craniectomy cut into a skull on purpose (defect.hpp): the skull with the hole, and the removed
// bone as the ground truth an implant is measured against.
struct DefectProduct {
  std::string id;
  std::string input;      // id of a mesh input or of an earlier product that makes a mesh
  std::string file;       // the skull with the defect
  std::string pieceFile;  // the removed bone
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 20.0;
  std::string shape = "cylinder";   // "cylinder" or "sphere"
  std::optional<double> depthMm;    // cylinder half length; the core's default when absent
};

// The implant of an implant_design entity: the solid, and its figures in the report.
struct ImplantProduct {
  std::string id;
  std::string design;  // id of an implant_design entity
  std::string file;
  std::string compareWith;  // id of an earlier defect product: report the fit against the bone it removed
};

// A skull or bone cut by cutting planes and along cut paths into segments (bone_cut.hpp): `file`'s stem numbered from 1,
// largest first (skull_cut.stl → skull_cut_1.stl, skull_cut_2.stl, …), each segment that a
// bone_segment entity names written where the entity moves it.
struct OsteotomyProduct {
  std::string id;
  std::string input;  // id of a mesh input or of an earlier product that makes a mesh
  std::string file;
  std::vector<std::string> planes;  // ids of cutting_plane entities, cut in this order
  std::vector<std::string> paths;   // ids of cut_path entities, cut after the planes
  double kerfMm = 1.0;
};

// The printed pattern and the mesh of a strip_template entity: `file` is the PDF; the SVG and the
// template mesh (STL, where the template lies on the unmoved segment) have the same stem.
struct StripTemplateProduct {
  std::string id;
  std::string design;  // id of a strip_template entity
  std::string file;
  PaperSize paper = PaperSize::A4;
};

struct TemplateFiles {
  std::string pdf, svg, stl;
};
TemplateFiles templateFiles(const StripTemplateProduct& product);

// The file of an osteotomy's n-th segment (n from 1).
std::string segmentFileName(const OsteotomyProduct& product, std::size_t n);

using Product = std::variant<CleanMeshProduct, MeshFromVolumeProduct, DefectProduct, ImplantProduct, OsteotomyProduct, StripTemplateProduct>;

// The files a product writes into the run's folder, each with the field of the plan that names it
// (an osteotomy's numbered segments are not listed: they follow from its `file`).
std::vector<std::pair<std::string, std::string>> productOutputFiles(const Product& product);

struct Plan {
  std::string id;     // identifies the plan on every printout
  std::string title;
  std::string date;   // ISO 8601 date of the plan (printed on products instead of the clock)
  std::vector<PlanInput> inputs;
  std::vector<Entity> entities;
  PlanParameters parameters;
  std::vector<Product> products;
  unsigned long long nextEntityNumber = 1;  // ids handed out never come back, even after a delete

  const PlanInput* findInput(const std::string& id) const;
  const Product* findProduct(const std::string& id) const;
  const Entity* findEntity(const std::string& id) const;
  // A fresh id such as "reference-point-7" that no entity has ever had.
  std::string newEntityId(const std::string& prefix);
};

const std::string& entityId(const Entity& entity);
const std::string& productId(const Product& product);
std::string productType(const Product& product);

// Reads and validates a plan. Throws PlanError (unknown field, wrong type, newer version, dangling
// reference, duplicate id) or FileError (cannot read, not JSON).
Plan loadPlan(const std::filesystem::path& file);
Plan parsePlan(const std::string& json, const std::filesystem::path& file);

// The plan as canonical JSON (stable key order, two-space indent, trailing newline).
std::string formatPlan(const Plan& plan);

// Writes the plan atomically: the previous version stays intact until the new one is complete.
void savePlan(const Plan& plan, const std::filesystem::path& file);

// Where an input's file is, given the plan file that names it.
std::filesystem::path resolveInputPath(const std::filesystem::path& planFile, const PlanInput& input);

}  // namespace calvaria
