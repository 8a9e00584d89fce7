#pragma once
// The products a plan makes (`calvaria run`), each with the file names it writes into the run's
// folder. A new product kind is a struct here, its maker in src/products/, and its fields in the plan
// reader and writer.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "calvaria/planning/ct/outer_bone_surface.hpp"
#include "calvaria/planning/plate/cranioplasty_plate.hpp"
#include "calvaria/planning/plate/hydroforming_die.hpp"
#include "calvaria/planning/strip_template/paper_size.hpp"

namespace calvaria {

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
  std::optional<double> iso;  // absent: the volume's bone threshold (300 HU for a CT, 0.5 for a mask)
  double smoothingSigmaMm = 0.0;
  bool largestComponentOnly = true;
  double minComponentVolumeMm3 = 0.0;
  long long targetTriangles = 0;  // 0: keep every triangle of the extraction
};

// The skull's outer table alone, from slice contours (outer_bone_surface.hpp): of a volume input's
// slices, or of a mesh input or an earlier mesh product resliced. An .obj file keeps the quads. Not
// bone to cut or to build an implant on (it is open below); a strip_template may grow on it.
struct OuterSurfaceProduct {
  std::string id;
  std::string input;  // id of a volume input, or of a mesh made before this product
  std::string file;
  std::optional<double> threshold;             // a volume: absent, its bone threshold
  double accuracyMm = kSplineAccuracyMm;       // imposed maximum deviation of a contour point from its spline
  int pointsPerSpline = kPointsPerSpline;
  int outerPoints = kOuterContourPoints;
  double sliceSpacingMm = 1.0;                 // a mesh: between its axial slices
  std::optional<double> lowestMm, highestMm;   // absent: the regular run (the vault)
  // Variant 3's search region (paper 002, table 1): a ball on the surface, LPS centre and radius mm.
  std::optional<Eigen::Vector3d> loopSearchCentre;
  double loopSearchRadiusMm = 0.0;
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
  // The wall and the outline (DefectSpec): a bevel (+ wider outside), a ragged wall, an oval or an
  // irregular outline, and the seed of the raggedness and the irregularity.
  double bevelDegrees = 0.0;
  double raggedMm = 0.0;
  double aspect = 1.0;
  double orientationDegrees = 0.0;
  double irregularity = 0.0;
  unsigned seed = 1;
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

// The cranioplasty plate over the defect of an implant_design entity's skull (cranioplasty_plate.hpp):
// the design's outer surface spans the defect, the plate overlaps the bone round it.
struct PlateProduct {
  std::string id;
  std::string design;   // id of an implant_design entity
  std::string outline;  // id of a closed cut_path entity round the defect; none: the defect's grown by the overlap
  std::string file;
  double overlapMm = kPlateOverlapMm;
  std::vector<SideOverlap> sideOverlaps;  // in the patient's sides' order
  double thicknessMm = kPlateThicknessMm;
  std::optional<double> smoothing;  // mm²; absent: generalised cross-validation
  std::optional<double> screwSpacingMm, perforationSpacingMm;  // absent: no screw holes, no perforations
  std::vector<Eigen::Vector3d> screwPositions;                 // picked one by one, instead of the spacing
  double screwDiameterMm = kPlateScrewDiameterMm, perforationDiameterMm = kPlatePerforationDiameterMm;
  bool operator==(const PlateProduct&) const = default;
};

// The hydroforming die of an earlier plate product (hydroforming_die.hpp).
struct DieProduct {
  std::string id;
  std::string plate;  // id of a plate product listed before this one
  std::string file;
  double extensionMm = kDieExtensionMm;
  double trenchWidthMm = kDieTrenchWidthMm, trenchDepthMm = kDieTrenchDepthMm;
  double collarHeightMm = kDieCollarHeightMm;
  double toolRadiusMm = kDieToolRadiusMm;
  double blankDiameterMm = kDieBlankDiameterMm;
};

PlateOptions plateOptionsOf(const PlateProduct& product);
DieOptions dieOptionsOf(const DieProduct& product);

struct TemplateFiles {
  std::string pdf, svg, stl;
};
TemplateFiles templateFiles(const StripTemplateProduct& product);

// A plate's solid is `file`; its cutting outline (plate_drawing.hpp) has the stem and "_outline".
struct PlateFiles {
  std::string solid, outlineSvg, outlineDxf;
};
PlateFiles plateFiles(const PlateProduct& product);

// The file of an osteotomy's n-th segment (n from 1).
std::string segmentFileName(const OsteotomyProduct& product, std::size_t n);

using Product = std::variant<CleanMeshProduct, MeshFromVolumeProduct, DefectProduct, ImplantProduct, OsteotomyProduct, StripTemplateProduct,
                             PlateProduct, DieProduct, OuterSurfaceProduct>;

// The files a product writes into the run's folder, each with the field of the plan that names it
// (an osteotomy's numbered segments are not listed: they follow from its `file`).
std::vector<std::pair<std::string, std::string>> productOutputFiles(const Product& product);

const std::string& productId(const Product& product);
std::string productType(const Product& product);  // as the plan spells it: "clean_mesh", "osteotomy", ...

}  // namespace calvaria
