// Reading a plan's JSON, with validation that names the exact field at fault: every field typed and
// checked, an unknown or misspelt field an error, a newer format version refused before anything
// else is read.

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "plan_references.hpp"

namespace calvaria {
namespace {

using Json = nlohmann::ordered_json;

std::string typeName(const Json& value) {
  if (value.is_number()) return "a number";
  if (value.is_string()) return "a string";
  if (value.is_boolean()) return "true/false";
  if (value.is_array()) return "a list";
  if (value.is_object()) return "an object";
  return "null";
}

// One JSON object being read: typed field access with the field's path in every error, and a final
// check that the object had no field this version does not know.
class ObjectReader {
 public:
  ObjectReader(const Json& object, std::string path, const std::filesystem::path& file)
      : object_(object), path_(std::move(path)), file_(file) {
    if (!object.is_object()) fail(path_, "expected an object, found " + typeName(object));
  }

  bool has(const std::string& key) const { return object_.contains(key); }

  const Json& field(const std::string& key) {
    if (!object_.contains(key)) fail(at(key), "is missing");
    used_.insert(key);
    return object_.at(key);
  }

  std::string string(const std::string& key) {
    const Json& value = field(key);
    if (!value.is_string()) fail(at(key), "expected a string, found " + typeName(value));
    return value.get<std::string>();
  }
  std::string string(const std::string& key, const std::string& fallback) { return has(key) ? string(key) : fallback; }

  double number(const std::string& key) {
    const Json& value = field(key);
    if (!value.is_number()) fail(at(key), "expected a number, found " + typeName(value));
    const double x = value.get<double>();
    if (!std::isfinite(x)) fail(at(key), "must be a finite number");
    return x;
  }
  double number(const std::string& key, double fallback) { return has(key) ? number(key) : fallback; }

  long long integer(const std::string& key) {
    const Json& value = field(key);
    if (!value.is_number_integer()) fail(at(key), "expected a whole number, found " + typeName(value));
    return value.get<long long>();
  }

  bool boolean(const std::string& key, bool fallback) {
    if (!has(key)) return fallback;
    const Json& value = field(key);
    if (!value.is_boolean()) fail(at(key), "expected true or false, found " + typeName(value));
    return value.get<bool>();
  }

  Eigen::Vector3d point(const std::string& key) {
    const Json& value = field(key);
    if (!value.is_array() || value.size() != 3) fail(at(key), "expected a list of 3 numbers [x, y, z] in mm");
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) {
      if (!value[k].is_number()) fail(at(key), "expected a list of 3 numbers, found " + typeName(value[k]));
      p[k] = value[k].get<double>();
    }
    if (!p.allFinite()) fail(at(key), "coordinates must be finite");
    return p;
  }

  std::optional<double> optionalNumber(const std::string& key) {
    if (!has(key)) return std::nullopt;
    return number(key);
  }
  std::optional<double> optionalPositive(const std::string& key) {
    const auto x = optionalNumber(key);
    if (x && !(*x > 0.0)) fail(at(key), "must be positive");
    return x;
  }
  std::optional<double> optionalNonNegative(const std::string& key) {
    const auto x = optionalNumber(key);
    if (x && *x < 0.0) fail(at(key), "must not be negative");
    return x;
  }

  const Json& list(const std::string& key) {
    const Json& value = field(key);
    if (!value.is_array()) fail(at(key), "expected a list, found " + typeName(value));
    return value;
  }

  void finish() const {
    for (const auto& [key, value] : object_.items())
      if (!used_.count(key)) fail(at(key), "unknown field (not part of plan format version " +
                                               std::to_string(kPlanFormatVersion) + ")");
  }

  std::string at(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void fail(const std::string& where, const std::string& problem) const {
    throw PlanError(file_, where, problem);
  }

 private:
  const Json& object_;
  std::string path_;
  const std::filesystem::path& file_;
  std::set<std::string> used_;
};

// A product's output name must stay inside the run's folder.
std::string outputFileName(ObjectReader& reader, const std::string& key, const std::string& fallback) {
  const std::string name = reader.string(key, fallback);
  if (name.empty() || name.find('/') != std::string::npos || name.find('\\') != std::string::npos || name == "." ||
      name == ".." || name == "report.json")
    reader.fail(reader.at(key), "must be a plain file name inside the output folder, not '" + name + "'");
  return name;
}
std::string outputFileName(ObjectReader& reader, const std::string& fallback) { return outputFileName(reader, "file", fallback); }

PlanInput readInput(const Json& json, const std::string& path, const std::filesystem::path& file) {
  ObjectReader r(json, path, file);
  PlanInput input;
  input.id = r.string("id");
  const std::string kind = r.string("kind");
  if (kind == "mesh") input.kind = InputKind::Mesh;
  else if (kind == "volume") input.kind = InputKind::Volume;
  else r.fail(r.at("kind"), "expected \"mesh\" or \"volume\", found \"" + kind + "\"");
  input.path = r.string("path");
  if (r.has("sha256")) {
    const std::string sha = r.string("sha256");
    if (sha.size() != 64 || sha.find_first_not_of("0123456789abcdef") != std::string::npos)
      r.fail(r.at("sha256"), "expected 64 lower-case hexadecimal digits");
    input.sha256 = sha;
  }
  if (r.has("series")) input.series = r.string("series");
  if (r.has("segment")) input.segment = r.string("segment");
  if ((!input.series.empty() || !input.segment.empty()) && input.kind != InputKind::Volume)
    r.fail(r.at(input.series.empty() ? "segment" : "series"), "only a volume input has a series or a segment");
  r.finish();
  return input;
}

ImplantMarker readMarker(const Json& json, const std::string& path, const std::filesystem::path& file) {
  ObjectReader r(json, path, file);
  ImplantMarker marker;
  marker.id = r.string("id");
  const std::string kind = r.string("kind"), side = r.string("side");
  if (kind == "edge") marker.kind = MarkerKind::Edge;
  else if (kind == "surface") marker.kind = MarkerKind::Surface;
  else r.fail(r.at("kind"), "expected \"edge\" or \"surface\", found \"" + kind + "\"");
  if (side == "outside") marker.side = MarkerSide::Outside;
  else if (side == "inside") marker.side = MarkerSide::Inside;
  else r.fail(r.at("side"), "expected \"outside\" or \"inside\", found \"" + side + "\"");
  marker.position = r.point("position");
  r.finish();
  return marker;
}

ImplantDesignEntity readImplantDesign(ObjectReader& r, const std::filesystem::path& file) {
  ImplantDesignEntity design;
  design.id = r.string("id");
  design.name = r.string("name", "");
  design.skull = r.string("skull");
  if (r.has("defect_center")) design.defectCentre = r.point("defect_center");
  const std::string method = r.string("template", referenceMethodName(design.referenceMethod));
  const std::optional<ReferenceMethod> named = referenceMethodNamed(method);
  if (!named) r.fail(r.at("template"), "expected \"auto\", \"mirror\", \"sphere\" or \"mesh\", found \"" + method + "\"");
  design.referenceMethod = *named;
  if (design.referenceMethod == ReferenceMethod::Mesh) design.referenceMesh = r.string("template_mesh");
  else if (r.has("template_mesh")) r.fail(r.at("template_mesh"), "is only read with \"template\": \"mesh\"");
  if (r.has("symmetry_plane")) {
    ObjectReader p(r.field("symmetry_plane"), r.at("symmetry_plane"), file);
    Plane plane;
    plane.point = p.point("point");
    const Eigen::Vector3d normal = p.point("normal");
    if (normal.norm() < 1e-9) p.fail(p.at("normal"), "must not be the zero vector");
    plane.normal = normal.normalized();
    p.finish();
    design.symmetryPlane = plane;
  }
  design.plainSphere = r.boolean("plain_sphere", false);
  if (design.plainSphere && design.referenceMethod != ReferenceMethod::Sphere && design.referenceMethod != ReferenceMethod::Automatic)
    r.fail(r.at("plain_sphere"), "is only read with \"template\": \"sphere\" or \"auto\"");
  design.markerSpacingMm = r.optionalPositive("marker_spacing_mm");
  design.clearanceMm = r.optionalNonNegative("clearance_mm");
  design.thicknessMm = r.optionalPositive("thickness_mm");
  if (r.has("smoothing")) {
    ObjectReader m(r.field("smoothing"), r.at("smoothing"), file);
    design.smoothingRadiusMm = m.optionalPositive("radius_mm");
    design.borderWeight = m.optionalNonNegative("border_weight");
    if (m.has("iterations")) {
      const long long n = m.integer("iterations");
      if (n < 0 || n > 1000) m.fail(m.at("iterations"), "must be between 0 and 1000");
      design.smoothingIterations = static_cast<int>(n);
    }
    m.finish();
  }
  if (r.has("markers")) {
    const Json& markers = r.list("markers");
    for (std::size_t i = 0; i < markers.size(); ++i) design.markers.push_back(readMarker(markers[i], indexed(r.at("markers"), i), file));
  }
  r.finish();
  return design;
}

// A list of [x, y, z] points in mm.
std::vector<Eigen::Vector3d> readPoints(ObjectReader& r, const std::string& key) {
  const Json& points = r.list(key);
  std::vector<Eigen::Vector3d> read;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Json& p = points[i];
    if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
      r.fail(indexed(r.at(key), i), "expected a list of 3 numbers [x, y, z] in mm");
    const Eigen::Vector3d point(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    if (!point.allFinite()) r.fail(indexed(r.at(key), i), "coordinates must be finite");
    read.push_back(point);
  }
  return read;
}

Entity readEntity(const Json& json, const std::string& path, const std::filesystem::path& file) {
  ObjectReader r(json, path, file);
  const std::string type = r.string("type");
  if (type == "reference_point") {
    ReferencePoint point;
    point.id = r.string("id");
    point.name = r.string("name");
    point.position = r.point("position");
    r.finish();
    return point;
  }
  if (type == "implant_design") return readImplantDesign(r, file);
  if (type == "cutting_plane") {
    CuttingPlaneEntity cutting;
    cutting.id = r.string("id");
    cutting.name = r.string("name", "");
    cutting.plane.point = r.point("point");
    const Eigen::Vector3d normal = r.point("normal");
    if (normal.norm() < 1e-9) r.fail(r.at("normal"), "must not be the zero vector");
    cutting.plane.normal = normal.normalized();
    r.finish();
    return cutting;
  }
  if (type == "cut_path") {
    CutPathEntity path;
    path.id = r.string("id");
    path.name = r.string("name", "");
    path.points = readPoints(r, "points");
    if (path.points.size() < 2) r.fail(r.at("points"), "must hold at least two points");
    path.closed = r.boolean("closed", false);
    if (path.closed && path.points.size() < 3) r.fail(r.at("points"), "a closed path must hold at least three points");
    r.finish();
    return path;
  }
  if (type == "measurement") {
    MeasurementEntity measurement;
    measurement.id = r.string("id");
    measurement.name = r.string("name", "");
    const std::string kind = r.string("kind");
    const std::size_t needed = kind == "distance" ? 2 : kind == "to_reference" ? 1 : kind == "angle" ? 3 : 0;
    if (needed == 0) r.fail(r.at("kind"), "expected \"distance\", \"to_reference\" or \"angle\", found \"" + kind + "\"");
    measurement.kind = kind == "distance" ? MeasurementKind::Distance : kind == "angle" ? MeasurementKind::Angle : MeasurementKind::ToReference;
    measurement.points = readPoints(r, "points");
    if (measurement.points.size() != needed)
      r.fail(r.at("points"), (kind == "angle" ? "an " : "a ") + kind + " measurement holds " + std::to_string(needed) + " point" + (needed == 1 ? "" : "s"));
    if (measurement.kind == MeasurementKind::ToReference) measurement.reference = r.string("reference");
    r.finish();
    return measurement;
  }
  if (type == "bone_segment") {
    BoneSegmentEntity segment;
    segment.id = r.string("id");
    segment.name = r.string("name", "");
    segment.osteotomy = r.string("osteotomy");
    segment.seed = r.point("seed");
    if (r.has("colour")) {
      segment.colour = r.point("colour");
      if ((segment.colour->array() < 0.0).any() || (segment.colour->array() > 1.0).any())
        r.fail(r.at("colour"), "expected red, green and blue between 0 and 1");
    }
    if (r.has("rotation")) {
      const Json& q = r.field("rotation");
      if (!q.is_array() || q.size() != 4 || !std::all_of(q.begin(), q.end(), [](const Json& x) { return x.is_number(); }))
        r.fail(r.at("rotation"), "expected a unit quaternion [w, x, y, z]");
      const Eigen::Quaterniond rotation(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>());
      if (!rotation.coeffs().allFinite() || std::abs(rotation.norm() - 1.0) > 1e-6)
        r.fail(r.at("rotation"), "expected a unit quaternion [w, x, y, z] (its length must be 1)");
      segment.rotation = rotation.normalized();
    }
    if (r.has("translation")) segment.translation = r.point("translation");
    r.finish();
    return segment;
  }
  if (type == "strip_template") {
    StripTemplateEntity strips;
    strips.id = r.string("id");
    strips.name = r.string("name", "");
    strips.segment = r.string("segment");
    strips.mainPoints = readPoints(r, "main_points");
    if (strips.mainPoints.size() < 2) r.fail(r.at("main_points"), "must hold at least two points");
    if (r.has("cross_points")) strips.crossPoints = readPoints(r, "cross_points");
    strips.stripWidthMm = r.optionalPositive("strip_width_mm");
    strips.growingThresholdDegrees = r.optionalPositive("growing_threshold_deg");
    if (strips.growingThresholdDegrees && *strips.growingThresholdDegrees >= 180.0)
      r.fail(r.at("growing_threshold_deg"), "must be below 180 degrees");
    if (r.has("outer_seed")) strips.outerSeed = r.point("outer_seed");
    strips.outerSurface = r.string("outer_surface", "");
    if (r.has("references")) {
      const Json& list = r.list("references");
      for (std::size_t i = 0; i < list.size(); ++i) {
        if (!list[i].is_string()) r.fail(indexed(r.at("references"), i), "expected the id of a reference_point entity, found " + typeName(list[i]));
        strips.references.push_back(list[i].get<std::string>());
      }
    }
    r.finish();
    return strips;
  }
  r.fail(r.at("type"), "unknown entity type \"" + type + "\"");
}

// What every product made from one mesh or volume has: its id, its source and the file it writes.
template <typename MadeFromInput>
void readIdInputAndFile(ObjectReader& r, MadeFromInput& product) {
  product.id = r.string("id");
  product.input = r.string("input");
  product.file = outputFileName(r, product.id + ".stl");
}

Product readProduct(const Json& json, const std::string& path, const std::filesystem::path& file) {
  ObjectReader r(json, path, file);
  const std::string type = r.string("type");
  if (type == "clean_mesh") {
    CleanMeshProduct product;
    readIdInputAndFile(r, product);
    r.finish();
    return product;
  }
  if (type == "mesh_from_volume") {
    MeshFromVolumeProduct product;
    readIdInputAndFile(r, product);
    if (r.has("iso")) product.iso = r.number("iso");
    product.smoothingSigmaMm = r.number("smoothing_sigma_mm", product.smoothingSigmaMm);
    if (product.smoothingSigmaMm < 0) r.fail(r.at("smoothing_sigma_mm"), "must not be negative");
    product.largestComponentOnly = r.boolean("largest_component_only", product.largestComponentOnly);
    product.minComponentVolumeMm3 = r.number("min_component_volume_mm3", product.minComponentVolumeMm3);
    if (product.minComponentVolumeMm3 < 0) r.fail(r.at("min_component_volume_mm3"), "must not be negative");
    if (r.has("target_triangles")) {
      product.targetTriangles = r.integer("target_triangles");
      if (product.targetTriangles != 0 && product.targetTriangles < 4)
        r.fail(r.at("target_triangles"), "must be 0 (no simplification) or at least 4");
    }
    r.finish();
    return product;
  }
  if (type == "outer_surface") {
    OuterSurfaceProduct product;
    readIdInputAndFile(r, product);
    if (r.has("threshold")) product.threshold = r.number("threshold");
    product.accuracyMm = r.optionalPositive("accuracy_mm").value_or(product.accuracyMm);
    if (r.has("points_per_spline")) {
      const long long points = r.integer("points_per_spline");
      if (points < 8 || points > 2000) r.fail(r.at("points_per_spline"), "must be from 8 to 2000");
      product.pointsPerSpline = static_cast<int>(points);
    }
    if (r.has("outer_points")) {
      const long long points = r.integer("outer_points");
      if (points < 8 || points > 20000) r.fail(r.at("outer_points"), "must be from 8 to 20000");
      product.outerPoints = static_cast<int>(points);
    }
    product.sliceSpacingMm = r.optionalPositive("slice_spacing_mm").value_or(product.sliceSpacingMm);
    if (r.has("lowest_mm")) product.lowestMm = r.number("lowest_mm");
    if (r.has("highest_mm")) product.highestMm = r.number("highest_mm");
    if (r.has("loop_search_center")) {
      product.loopSearchCentre = r.point("loop_search_center");
      const std::optional<double> radius = r.optionalPositive("loop_search_radius_mm");
      if (!radius) r.fail(r.at("loop_search_center"), "needs loop_search_radius_mm beside it");
      product.loopSearchRadiusMm = *radius;
    }
    if (product.lowestMm && product.highestMm && *product.lowestMm > *product.highestMm)
      r.fail(r.at("highest_mm"), "must not lie below lowest_mm");
    r.finish();
    return product;
  }
  if (type == "defect") {
    DefectProduct product;
    readIdInputAndFile(r, product);
    product.pieceFile = outputFileName(r, "piece_file", product.id + "_piece.stl");
    product.centre = r.point("center");
    product.radius = r.number("radius_mm");
    if (!(product.radius > 0.0)) r.fail(r.at("radius_mm"), "must be positive");
    product.shape = r.string("shape", product.shape);
    if (product.shape != "cylinder" && product.shape != "sphere")
      r.fail(r.at("shape"), "expected \"cylinder\" or \"sphere\", found \"" + product.shape + "\"");
    product.depthMm = r.optionalPositive("depth_mm");
    product.bevelDegrees = r.number("bevel_deg", product.bevelDegrees);
    product.raggedMm = r.number("ragged_mm", product.raggedMm);
    product.aspect = r.number("aspect", product.aspect);
    product.orientationDegrees = r.number("orientation_deg", product.orientationDegrees);
    product.irregularity = r.number("irregularity", product.irregularity);
    if (r.has("seed")) {
      const long long seed = r.integer("seed");
      if (seed < 0 || seed > 4294967295LL) r.fail(r.at("seed"), "must be a whole number from 0 to 4294967295");
      product.seed = static_cast<unsigned>(seed);
    }
    r.finish();
    return product;
  }
  if (type == "osteotomy") {
    OsteotomyProduct product;
    readIdInputAndFile(r, product);
    const auto readIds = [&](const std::string& key, const std::string& kind, std::vector<std::string>& ids) {
      if (!r.has(key)) return;
      const Json& list = r.list(key);
      for (std::size_t i = 0; i < list.size(); ++i) {
        if (!list[i].is_string()) r.fail(indexed(r.at(key), i), "expected the id of a " + kind + " entity, found " + typeName(list[i]));
        ids.push_back(list[i].get<std::string>());
      }
    };
    readIds("planes", "cutting_plane", product.planes);
    readIds("paths", "cut_path", product.paths);
    if (product.planes.empty() && product.paths.empty())
      r.fail(r.at("planes"), "an osteotomy must name at least one cutting_plane or cut_path entity (in planes or paths)");
    product.kerfMm = r.number("kerf_mm", product.kerfMm);
    if (product.kerfMm < 0.0) r.fail(r.at("kerf_mm"), "must not be negative");
    r.finish();
    return product;
  }
  if (type == "implant") {
    ImplantProduct product;
    product.id = r.string("id");
    product.design = r.string("design");
    product.file = outputFileName(r, product.id + ".stl");
    product.compareWith = r.string("compare_with", "");
    r.finish();
    return product;
  }
  if (type == "strip_template") {
    StripTemplateProduct product;
    product.id = r.string("id");
    product.design = r.string("template");
    product.file = outputFileName(r, "template_" + product.id + ".pdf");
    if (std::filesystem::path(product.file).extension() != ".pdf") r.fail(r.at("file"), "the printed template is a PDF: its name ends in .pdf");
    const std::string paper = r.string("paper", paperSizeName(product.paper));
    const std::optional<PaperSize> named = paperSizeNamed(paper);
    if (!named) r.fail(r.at("paper"), "expected \"a4\" or \"letter\", found \"" + paper + "\"");
    product.paper = *named;
    r.finish();
    return product;
  }
  if (type == "plate") {
    PlateProduct product;
    product.id = r.string("id");
    product.design = r.string("design");
    product.file = outputFileName(r, product.id + ".stl");
    product.outline = r.string("outline", "");
    product.overlapMm = r.number("overlap_mm", product.overlapMm);
    if (r.has("overlap_by_side_mm")) {
      const Json& given = r.field("overlap_by_side_mm");
      ObjectReader sides(given, r.at("overlap_by_side_mm"), file);
      for (const auto& [name, value] : given.items())
        if (!patientSideNamed(name)) sides.fail(sides.at(name), "expected left, right, anterior, posterior, superior or inferior");
      for (const PatientSide side : kPatientSides)
        if (sides.has(patientSideName(side))) product.sideOverlaps.push_back({side, sides.number(patientSideName(side))});
      sides.finish();
    }
    product.thicknessMm = r.number("thickness_mm", product.thicknessMm);
    if (r.has("smoothing_mm2")) product.smoothing = r.number("smoothing_mm2");
    if (r.has("screw_spacing_mm")) product.screwSpacingMm = r.number("screw_spacing_mm");
    if (r.has("screw_positions")) product.screwPositions = readPoints(r, "screw_positions");
    product.screwDiameterMm = r.number("screw_diameter_mm", product.screwDiameterMm);
    if (r.has("perforation_spacing_mm")) product.perforationSpacingMm = r.number("perforation_spacing_mm");
    product.perforationDiameterMm = r.number("perforation_diameter_mm", product.perforationDiameterMm);
    try {
      checkPlateOptions(plateOptionsOf(product));
    } catch (const Error& error) {
      r.fail(r.at("id"), error.what());
    }
    r.finish();
    return product;
  }
  if (type == "die") {
    DieProduct product;
    product.id = r.string("id");
    product.plate = r.string("plate");
    product.file = outputFileName(r, product.id + ".stl");
    product.extensionMm = r.number("extension_mm", product.extensionMm);
    product.trenchWidthMm = r.number("trench_width_mm", product.trenchWidthMm);
    product.trenchDepthMm = r.number("trench_depth_mm", product.trenchDepthMm);
    product.collarHeightMm = r.number("collar_height_mm", product.collarHeightMm);
    product.toolRadiusMm = r.number("tool_radius_mm", product.toolRadiusMm);
    product.blankDiameterMm = r.number("blank_diameter_mm", product.blankDiameterMm);
    try {
      checkDieOptions(dieOptionsOf(product));
    } catch (const Error& error) {
      r.fail(r.at("id"), error.what());
    }
    r.finish();
    return product;
  }
  r.fail(r.at("type"), "unknown product type \"" + type + "\"");
}

}  // namespace

Plan parsePlan(const std::string& text, const std::filesystem::path& file) {
  Json json;
  try {
    json = Json::parse(text);
  } catch (const Json::parse_error& e) {
    std::string what = e.what();
    if (const auto bracket = what.find("] "); what.rfind("[json.exception", 0) == 0 && bracket != std::string::npos)
      what = what.substr(bracket + 2);
    throw FileError(file, "not valid JSON: " + what);
  }
  if (!json.is_object() || !json.contains("calvaria_plan"))
    throw PlanError(file, "", "not a Calvaria plan (no \"calvaria_plan\" version field)");

  ObjectReader r(json, "", file);
  const long long version = r.integer("calvaria_plan");
  if (version > kPlanFormatVersion)
    r.fail("calvaria_plan", "this plan has format version " + std::to_string(version) + ", newer than the version " +
                                std::to_string(kPlanFormatVersion) + " this Calvaria reads; update Calvaria to open it");
  if (version < 1) r.fail("calvaria_plan", "version must be 1 or more");

  Plan plan;
  plan.id = r.string("id");
  plan.title = r.string("title", "");
  plan.date = r.string("date");
  if (plan.date.size() < 10 || plan.date[4] != '-' || plan.date[7] != '-')
    r.fail("date", "expected an ISO 8601 date such as \"2026-12-13\"");
  if (r.has("next_entity_number")) {
    const long long next = r.integer("next_entity_number");
    if (next < 1) r.fail("next_entity_number", "must be 1 or more");
    plan.nextEntityNumber = static_cast<unsigned long long>(next);
  }
  const Json& inputs = r.list("inputs");
  for (std::size_t i = 0; i < inputs.size(); ++i) plan.inputs.push_back(readInput(inputs[i], indexed("inputs", i), file));
  if (r.has("entities")) {
    const Json& entities = r.list("entities");
    for (std::size_t i = 0; i < entities.size(); ++i)
      plan.entities.push_back(readEntity(entities[i], indexed("entities", i), file));
  }
  if (r.has("parameters")) {
    ObjectReader p(r.field("parameters"), "parameters", file);
    plan.parameters.weldToleranceMm = p.number("weld_tolerance_mm", plan.parameters.weldToleranceMm);
    if (plan.parameters.weldToleranceMm < 0) p.fail(p.at("weld_tolerance_mm"), "must not be negative");
    p.finish();
  }
  const Json& products = r.list("products");
  for (std::size_t i = 0; i < products.size(); ++i)
    plan.products.push_back(readProduct(products[i], indexed("products", i), file));
  r.finish();
  checkPlanReferences(plan, file);
  return plan;
}

Plan loadPlan(const std::filesystem::path& file) { return parsePlan(readFileBytes(file), file); }

}  // namespace calvaria
