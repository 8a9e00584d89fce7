// Reading and writing the plan's JSON, with validation that names the exact field at fault.

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "calvaria/planning/error.hpp"
#include "calvaria/planning/file_io.hpp"
#include "calvaria/planning/plan.hpp"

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

std::string indexed(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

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
  const std::string method = r.string("template", templateMethodName(design.templateMethod));
  const std::optional<TemplateMethod> named = templateMethodNamed(method);
  if (!named) r.fail(r.at("template"), "expected \"auto\", \"mirror\", \"sphere\" or \"mesh\", found \"" + method + "\"");
  design.templateMethod = *named;
  if (design.templateMethod == TemplateMethod::Mesh) design.templateMesh = r.string("template_mesh");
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
  if (design.plainSphere && design.templateMethod != TemplateMethod::Sphere && design.templateMethod != TemplateMethod::Automatic)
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
    product.iso = r.number("iso", product.iso);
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
  r.fail(r.at("type"), "unknown product type \"" + type + "\"");
}

void checkReferences(const Plan& plan, const std::filesystem::path& file) {
  std::set<std::string> ids, outputs, meshesSoFar;
  const auto claim = [&](const std::string& id, const std::string& where) {
    if (id.empty()) throw PlanError(file, where, "an id must not be empty");
    if (!ids.insert(id).second) throw PlanError(file, where, "the id \"" + id + "\" is used twice");
  };
  for (std::size_t i = 0; i < plan.inputs.size(); ++i) claim(plan.inputs[i].id, indexed("inputs", i) + ".id");
  for (std::size_t i = 0; i < plan.entities.size(); ++i) {
    claim(entityId(plan.entities[i]), indexed("entities", i) + ".id");
    if (const auto* design = std::get_if<ImplantDesignEntity>(&plan.entities[i]))
      for (std::size_t m = 0; m < design->markers.size(); ++m)
        claim(design->markers[m].id, indexed(indexed("entities", i) + ".markers", m) + ".id");
  }
  for (const PlanInput& input : plan.inputs)
    if (input.kind == InputKind::Mesh) meshesSoFar.insert(input.id);
  for (std::size_t i = 0; i < plan.products.size(); ++i) claim(productId(plan.products[i]), indexed("products", i) + ".id");

  auto requireInput = [&](const std::string& id, InputKind wanted, const std::string& where) {
    const PlanInput* input = plan.findInput(id);
    if (!input) throw PlanError(file, where, "names no input of this plan: \"" + id + "\"");
    if (input->kind != wanted)
      throw PlanError(file, where, "\"" + id + "\" is a " + (input->kind == InputKind::Mesh ? "mesh" : "volume") +
                                       ", this needs a " + (wanted == InputKind::Mesh ? "mesh" : "volume"));
  };
  // A mesh comes from a mesh input or from a product listed earlier that makes one.
  auto requireMesh = [&](const std::string& id, const std::string& where) {
    if (meshesSoFar.count(id)) return;
    if (plan.findProduct(id))
      throw PlanError(file, where, "\"" + id + "\" is not a mesh made before this product (list it earlier)");
    requireInput(id, InputKind::Mesh, where);
  };
  for (std::size_t i = 0; i < plan.entities.size(); ++i)
    if (const auto* measurement = std::get_if<MeasurementEntity>(&plan.entities[i]); measurement && measurement->kind == MeasurementKind::ToReference) {
      const Entity* reference = plan.findEntity(measurement->reference);
      if (!reference || !std::holds_alternative<ReferencePoint>(*reference))
        throw PlanError(file, indexed("entities", i) + ".reference", "names no reference_point entity of this plan: \"" + measurement->reference + "\"");
    }
  for (std::size_t i = 0; i < plan.products.size(); ++i) {
    const std::string where = indexed("products", i);
    const Product& product = plan.products[i];
    if (const auto* p = std::get_if<CleanMeshProduct>(&product)) requireInput(p->input, InputKind::Mesh, where + ".input");
    if (const auto* p = std::get_if<MeshFromVolumeProduct>(&product)) requireInput(p->input, InputKind::Volume, where + ".input");
    if (const auto* p = std::get_if<DefectProduct>(&product)) requireMesh(p->input, where + ".input");
    if (const auto* p = std::get_if<OsteotomyProduct>(&product)) {
      requireMesh(p->input, where + ".input");
      for (std::size_t k = 0; k < p->planes.size(); ++k) {
        const Entity* entity = plan.findEntity(p->planes[k]);
        if (!entity || !std::holds_alternative<CuttingPlaneEntity>(*entity))
          throw PlanError(file, indexed(where + ".planes", k), "names no cutting_plane entity of this plan: \"" + p->planes[k] + "\"");
      }
      for (std::size_t k = 0; k < p->paths.size(); ++k) {
        const Entity* entity = plan.findEntity(p->paths[k]);
        if (!entity || !std::holds_alternative<CutPathEntity>(*entity))
          throw PlanError(file, indexed(where + ".paths", k), "names no cut_path entity of this plan: \"" + p->paths[k] + "\"");
      }
    }
    if (const auto* p = std::get_if<ImplantProduct>(&product)) {
      const Entity* entity = plan.findEntity(p->design);
      if (!entity || !std::holds_alternative<ImplantDesignEntity>(*entity))
        throw PlanError(file, where + ".design", "names no implant_design entity of this plan: \"" + p->design + "\"");
      const auto& design = std::get<ImplantDesignEntity>(*entity);
      requireMesh(design.skull, "entity " + design.id + ".skull (used by " + where + ")");
      if (design.templateMethod == TemplateMethod::Mesh) requireInput(design.templateMesh, InputKind::Mesh, "entity " + design.id + ".template_mesh");
      if (!p->compareWith.empty()) {
        const Product* truth = plan.findProduct(p->compareWith);
        if (!truth || !std::holds_alternative<DefectProduct>(*truth) || !meshesSoFar.count(p->compareWith))
          throw PlanError(file, where + ".compare_with", "names no defect product listed before this one: \"" + p->compareWith + "\"");
      }
    }
    if (const auto* p = std::get_if<StripTemplateProduct>(&product)) {
      const Entity* entity = plan.findEntity(p->design);
      if (!entity || !std::holds_alternative<StripTemplateEntity>(*entity))
        throw PlanError(file, where + ".template", "names no strip_template entity of this plan: \"" + p->design + "\"");
      const auto& strips = std::get<StripTemplateEntity>(*entity);
      const Entity* segment = plan.findEntity(strips.segment);
      if (!segment || !std::holds_alternative<BoneSegmentEntity>(*segment))
        throw PlanError(file, "entity " + strips.id + ".segment", "names no bone_segment entity of this plan: \"" + strips.segment + "\"");
      const std::string& osteotomy = std::get<BoneSegmentEntity>(*segment).osteotomy;
      const bool cutBefore = std::any_of(plan.products.begin(), plan.products.begin() + static_cast<std::ptrdiff_t>(i),
                                         [&](const Product& earlier) { return productId(earlier) == osteotomy; });
      if (!cutBefore)
        throw PlanError(file, where + ".template", "its segment \"" + strips.segment + "\" is cut out by osteotomy \"" + osteotomy +
                                                       "\", which must be listed before this product");
      for (std::size_t k = 0; k < strips.references.size(); ++k) {
        const Entity* reference = plan.findEntity(strips.references[k]);
        const bool otherTemplate = reference && std::holds_alternative<StripTemplateEntity>(*reference) && strips.references[k] != strips.id;
        if (!reference || !(std::holds_alternative<ReferencePoint>(*reference) || otherTemplate))
          throw PlanError(file, indexed("entity " + strips.id + ".references", k),
                          "names no reference_point or other strip_template entity of this plan: \"" + strips.references[k] + "\"");
        if (otherTemplate) {
          const auto& other = std::get<StripTemplateEntity>(*reference);
          const Entity* otherSegment = plan.findEntity(other.segment);
          if (!otherSegment || !std::holds_alternative<BoneSegmentEntity>(*otherSegment) ||
              !std::any_of(plan.products.begin(), plan.products.begin() + static_cast<std::ptrdiff_t>(i), [&](const Product& earlier) {
                return productId(earlier) == std::get<BoneSegmentEntity>(*otherSegment).osteotomy;
              }))
            throw PlanError(file, indexed("entity " + strips.id + ".references", k),
                            "the template \"" + other.id + "\" must lie on a segment cut out before this product");
        }
      }
    }
    for (const auto& [key, name] : productOutputFiles(product))
      if (!outputs.insert(name).second) throw PlanError(file, where + "." + key, "another product already writes \"" + name + "\"");
    // An implant or a template is not bone to build on; an osteotomy makes several meshes, not one.
    if (!std::holds_alternative<ImplantProduct>(product) && !std::holds_alternative<OsteotomyProduct>(product) &&
        !std::holds_alternative<StripTemplateProduct>(product))
      meshesSoFar.insert(productId(product));
  }
  for (std::size_t i = 0; i < plan.entities.size(); ++i)
    if (const auto* segment = std::get_if<BoneSegmentEntity>(&plan.entities[i])) {
      const Product* cut = plan.findProduct(segment->osteotomy);
      if (!cut || !std::holds_alternative<OsteotomyProduct>(*cut))
        throw PlanError(file, indexed("entities", i) + ".osteotomy", "names no osteotomy product of this plan: \"" + segment->osteotomy + "\"");
    }
}

}  // namespace

const PlanInput* Plan::findInput(const std::string& inputId) const {
  for (const PlanInput& input : inputs)
    if (input.id == inputId) return &input;
  return nullptr;
}
const Product* Plan::findProduct(const std::string& wanted) const {
  for (const Product& product : products)
    if (productId(product) == wanted) return &product;
  return nullptr;
}
const Entity* Plan::findEntity(const std::string& wanted) const {
  for (const Entity& entity : entities)
    if (entityId(entity) == wanted) return &entity;
  return nullptr;
}

Eigen::Isometry3d BoneSegmentEntity::pose() const {
  Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
  moved.linear() = rotation.toRotationMatrix();
  moved.translation() = translation;
  return moved;
}

double measurementValue(const MeasurementEntity& measurement, const Eigen::Vector3d& referencePosition) {
  const auto& p = measurement.points;
  switch (measurement.kind) {
    case MeasurementKind::Distance:
      return (p[1] - p[0]).norm();
    case MeasurementKind::ToReference:
      return (p[0] - referencePosition).norm();
    case MeasurementKind::Angle: {
      const Eigen::Vector3d a = p[0] - p[1], b = p[2] - p[1];
      return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / EIGEN_PI;
    }
  }
  return 0.0;
}

std::string segmentFileName(const OsteotomyProduct& product, std::size_t n) {
  const std::filesystem::path file(product.file);
  return file.stem().string() + "_" + std::to_string(n) + file.extension().string();
}

std::vector<std::pair<std::string, std::string>> productOutputFiles(const Product& product) {
  if (const auto* defect = std::get_if<DefectProduct>(&product)) return {{"file", defect->file}, {"piece_file", defect->pieceFile}};
  if (const auto* strips = std::get_if<StripTemplateProduct>(&product)) {
    const TemplateFiles files = templateFiles(*strips);
    return {{"file", files.pdf}, {"file (its SVG)", files.svg}, {"file (its STL)", files.stl}};
  }
  return {{"file", std::visit([](const auto& p) { return p.file; }, product)}};
}

TemplateFiles templateFiles(const StripTemplateProduct& product) {
  const std::string stem = std::filesystem::path(product.file).stem().string();
  return {product.file, stem + ".svg", stem + ".stl"};
}

std::string Plan::newEntityId(const std::string& prefix) { return prefix + "-" + std::to_string(nextEntityNumber++); }

const std::string& entityId(const Entity& entity) {
  return std::visit([](const auto& e) -> const std::string& { return e.id; }, entity);
}
const std::string& productId(const Product& product) {
  return std::visit([](const auto& p) -> const std::string& { return p.id; }, product);
}
std::string productType(const Product& product) {
  static const char* const names[] = {"clean_mesh", "mesh_from_volume", "defect", "implant", "osteotomy", "strip_template"};
  static_assert(std::variant_size_v<Product> == 6, "name every product type");
  return names[product.index()];
}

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
  checkReferences(plan, file);
  return plan;
}

Plan loadPlan(const std::filesystem::path& file) { return parsePlan(readFileBytes(file), file); }

namespace {

Json pointJson(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

Json entityJson(const Entity& entity) {
  if (const auto* point = std::get_if<ReferencePoint>(&entity))
    return {{"type", "reference_point"}, {"id", point->id}, {"name", point->name}, {"position", pointJson(point->position)}};
  if (const auto* cutting = std::get_if<CuttingPlaneEntity>(&entity)) {
    Json j{{"type", "cutting_plane"}, {"id", cutting->id}};
    if (!cutting->name.empty()) j["name"] = cutting->name;
    j["point"] = pointJson(cutting->plane.point);
    j["normal"] = pointJson(cutting->plane.normal);
    return j;
  }
  if (const auto* path = std::get_if<CutPathEntity>(&entity)) {
    Json j{{"type", "cut_path"}, {"id", path->id}};
    if (!path->name.empty()) j["name"] = path->name;
    Json points = Json::array();
    for (const Eigen::Vector3d& p : path->points) points.push_back(pointJson(p));
    j["points"] = points;
    j["closed"] = path->closed;
    return j;
  }
  if (const auto* measurement = std::get_if<MeasurementEntity>(&entity)) {
    Json j{{"type", "measurement"}, {"id", measurement->id}};
    if (!measurement->name.empty()) j["name"] = measurement->name;
    j["kind"] = measurement->kind == MeasurementKind::Distance ? "distance" : measurement->kind == MeasurementKind::Angle ? "angle" : "to_reference";
    Json points = Json::array();
    for (const Eigen::Vector3d& p : measurement->points) points.push_back(pointJson(p));
    j["points"] = points;
    if (measurement->kind == MeasurementKind::ToReference) j["reference"] = measurement->reference;
    return j;
  }
  if (const auto* segment = std::get_if<BoneSegmentEntity>(&entity)) {
    Json j{{"type", "bone_segment"}, {"id", segment->id}};
    if (!segment->name.empty()) j["name"] = segment->name;
    j["osteotomy"] = segment->osteotomy;
    j["seed"] = pointJson(segment->seed);
    if (segment->colour) j["colour"] = pointJson(*segment->colour);
    const Eigen::Quaterniond& q = segment->rotation;
    j["rotation"] = {q.w(), q.x(), q.y(), q.z()};
    j["translation"] = pointJson(segment->translation);
    return j;
  }
  if (const auto* strips = std::get_if<StripTemplateEntity>(&entity)) {
    Json j{{"type", "strip_template"}, {"id", strips->id}};
    if (!strips->name.empty()) j["name"] = strips->name;
    j["segment"] = strips->segment;
    const auto pointsJson = [](const std::vector<Eigen::Vector3d>& points) {
      Json list = Json::array();
      for (const Eigen::Vector3d& p : points) list.push_back(pointJson(p));
      return list;
    };
    j["main_points"] = pointsJson(strips->mainPoints);
    j["cross_points"] = pointsJson(strips->crossPoints);
    if (strips->stripWidthMm) j["strip_width_mm"] = *strips->stripWidthMm;
    if (strips->growingThresholdDegrees) j["growing_threshold_deg"] = *strips->growingThresholdDegrees;
    if (strips->outerSeed) j["outer_seed"] = pointJson(*strips->outerSeed);
    if (!strips->references.empty()) j["references"] = strips->references;
    return j;
  }
  const auto& design = std::get<ImplantDesignEntity>(entity);
  Json j;
  j["type"] = "implant_design";
  j["id"] = design.id;
  if (!design.name.empty()) j["name"] = design.name;
  j["skull"] = design.skull;
  if (design.defectCentre) j["defect_center"] = pointJson(*design.defectCentre);
  j["template"] = templateMethodName(design.templateMethod);
  if (design.templateMethod == TemplateMethod::Mesh) j["template_mesh"] = design.templateMesh;
  if (design.symmetryPlane) j["symmetry_plane"] = {{"point", pointJson(design.symmetryPlane->point)}, {"normal", pointJson(design.symmetryPlane->normal)}};
  if (design.plainSphere) j["plain_sphere"] = true;
  if (design.markerSpacingMm) j["marker_spacing_mm"] = *design.markerSpacingMm;
  if (design.clearanceMm) j["clearance_mm"] = *design.clearanceMm;
  if (design.thicknessMm) j["thickness_mm"] = *design.thicknessMm;
  Json smoothing = Json::object();
  if (design.smoothingRadiusMm) smoothing["radius_mm"] = *design.smoothingRadiusMm;
  if (design.borderWeight) smoothing["border_weight"] = *design.borderWeight;
  if (design.smoothingIterations) smoothing["iterations"] = *design.smoothingIterations;
  if (!smoothing.empty()) j["smoothing"] = smoothing;
  if (!design.markers.empty()) {
    j["markers"] = Json::array();
    for (const ImplantMarker& marker : design.markers)
      j["markers"].push_back({{"id", marker.id},
                              {"kind", markerKindName(marker.kind)},
                              {"side", markerSideName(marker.side)},
                              {"position", pointJson(marker.position)}});
  }
  return j;
}

Json productJson(const Product& product) {
  Json j;
  j["type"] = productType(product);
  j["id"] = productId(product);
  if (const auto* p = std::get_if<ImplantProduct>(&product)) {
    j["design"] = p->design;
    j["file"] = p->file;
    if (!p->compareWith.empty()) j["compare_with"] = p->compareWith;
    return j;
  }
  if (const auto* p = std::get_if<StripTemplateProduct>(&product)) {
    j["template"] = p->design;
    j["file"] = p->file;
    j["paper"] = paperSizeName(p->paper);
    return j;
  }
  std::visit(
      [&](const auto& p) {
        using Type = std::decay_t<decltype(p)>;
        if constexpr (!std::is_same_v<Type, ImplantProduct> && !std::is_same_v<Type, StripTemplateProduct>) j["input"] = p.input;
        j["file"] = p.file;
      },
      product);
  if (const auto* m = std::get_if<MeshFromVolumeProduct>(&product)) {
    j["iso"] = m->iso;
    j["smoothing_sigma_mm"] = m->smoothingSigmaMm;
    j["largest_component_only"] = m->largestComponentOnly;
    j["min_component_volume_mm3"] = m->minComponentVolumeMm3;
    j["target_triangles"] = m->targetTriangles;
  }
  if (const auto* o = std::get_if<OsteotomyProduct>(&product)) {
    j["planes"] = o->planes;
    if (!o->paths.empty()) j["paths"] = o->paths;
    j["kerf_mm"] = o->kerfMm;
  }
  if (const auto* d = std::get_if<DefectProduct>(&product)) {
    j["piece_file"] = d->pieceFile;
    j["center"] = pointJson(d->centre);
    j["radius_mm"] = d->radius;
    j["shape"] = d->shape;
    if (d->depthMm) j["depth_mm"] = *d->depthMm;
  }
  return j;
}

}  // namespace

std::string formatPlan(const Plan& plan) {
  Json json;
  json["calvaria_plan"] = kPlanFormatVersion;
  json["id"] = plan.id;
  if (!plan.title.empty()) json["title"] = plan.title;
  json["date"] = plan.date;
  json["next_entity_number"] = plan.nextEntityNumber;
  json["inputs"] = Json::array();
  for (const PlanInput& input : plan.inputs) {
    Json j;
    j["id"] = input.id;
    j["kind"] = input.kind == InputKind::Mesh ? "mesh" : "volume";
    j["path"] = input.path.generic_string();
    if (input.sha256) j["sha256"] = *input.sha256;
    json["inputs"].push_back(j);
  }
  json["parameters"] = {{"weld_tolerance_mm", plan.parameters.weldToleranceMm}};
  json["entities"] = Json::array();
  for (const Entity& entity : plan.entities) json["entities"].push_back(entityJson(entity));
  json["products"] = Json::array();
  for (const Product& product : plan.products) json["products"].push_back(productJson(product));
  return json.dump(2) + "\n";
}

void savePlan(const Plan& plan, const std::filesystem::path& file) { writeFileAtomically(file, formatPlan(plan)); }

std::filesystem::path resolveInputPath(const std::filesystem::path& planFile, const PlanInput& input) {
  if (input.path.is_absolute()) return input.path;
  return planFile.parent_path() / input.path;
}

}  // namespace calvaria
