#include "calvaria/interaction/editing_session.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "calvaria/interaction/camera.hpp"
#include "calvaria/interaction/measure_tool.hpp"
#include "calvaria/interaction/plan_scene.hpp"
#include "calvaria/interaction/render_interop.hpp"
#include "calvaria/planning/error.hpp"
#include "calvaria/planning/mesh_io.hpp"
#include "calvaria/planning/osteotomy_cuts.hpp"

namespace calvaria::interaction {
namespace {

// A point strictly inside a closed, outward segment: a little way in from its largest face.
std::optional<Eigen::Vector3d> pointInside(const TriMesh& segment, const SurfaceIndex& index) {
  const Eigen::VectorXd areas = faceAreas(segment);
  const Eigen::MatrixX3d normals = faceNormals(segment);
  Eigen::Index largest = 0;
  areas.maxCoeff(&largest);
  for (const double depth : {0.05, 0.2, 0.5, 1.0, 2.0}) {
    const Eigen::Vector3d candidate = faceCentroid(segment, largest) - depth * normals.row(largest).transpose();
    if (index.contains(candidate)) return candidate;
  }
  return std::nullopt;
}

glm::mat4 toGlm(const Eigen::Isometry3d& pose) {
  glm::mat4 m(1.0f);
  for (int column = 0; column < 4; ++column)
    for (int row = 0; row < 3; ++row) m[column][row] = static_cast<float>(pose.matrix()(row, column));
  return m;
}

}  // namespace

EditingSession::EditingSession(const std::filesystem::path& planFile, Plan plan)
    : planFile_(planFile), history_(std::move(plan), autosavePath(planFile)), context_{history_, index_, {}, {}, {}} {
  for (const PlanInput& input : history_.plan().inputs)
    if (input.kind == InputKind::Mesh) inputMeshes_.emplace(input.id, readMesh(resolveInputPath(planFile, input)));
  rebuild();
}

std::string EditingSession::cutSignature() const {
  const Plan& plan = history_.plan();
  std::string signature;
  for (const Product& product : plan.products)
    if (const auto* osteotomy = std::get_if<OsteotomyProduct>(&product)) {
      signature += fmt::format("{}<{}|{}", osteotomy->id, osteotomy->input, osteotomy->kerfMm);
      const OsteotomyCuts cuts = osteotomyCuts(*osteotomy, plan);
      for (const Plane& plane : cuts.planes)
        signature += fmt::format("|{},{},{},{},{},{}", plane.point.x(), plane.point.y(), plane.point.z(), plane.normal.x(),
                                 plane.normal.y(), plane.normal.z());
      for (const CutPath& path : cuts.paths) {
        signature += path.closed ? "|closed" : "|open";
        for (const Eigen::Vector3d& p : path.points) signature += fmt::format(";{},{},{}", p.x(), p.y(), p.z());
      }
      signature += ">";
    }
  return signature;
}

void EditingSession::rebuild() {
  const Plan& plan = history_.plan();
  for (ObjectId object = 1; object <= ObjectId(scene_.meshes.size()); ++object) index_.remove(object);
  scene_.meshes.clear();
  segments_.clear();
  context_.entityOfObject.clear();
  context_.unnamedSegments.clear();
  ObjectId nextObject = 1;
  std::set<std::string> cut;
  for (const Product& product : plan.products) {
    const auto* osteotomy = std::get_if<OsteotomyProduct>(&product);
    if (!osteotomy) continue;
    const auto input = inputMeshes_.find(osteotomy->input);
    if (input == inputMeshes_.end())
      throw Error(fmt::format("osteotomy '{}': editing needs its input '{}' to be a mesh input of the plan", osteotomy->id, osteotomy->input));
    const OsteotomyCuts cuts = osteotomyCuts(*osteotomy, plan);
    const BoneCut result = cutBone(input->second, cuts.planes, cuts.paths, cuts.options);
    cut.insert(input->first);
    for (const TriMesh& segment : result.segments) {
      auto index = std::make_shared<const SurfaceIndex>(segment);
      const ObjectId object = nextObject++;
      std::optional<std::string> named;
      for (const Entity& entity : plan.entities)
        if (const auto* e = std::get_if<BoneSegmentEntity>(&entity); e && e->osteotomy == osteotomy->id && index->contains(e->seed)) named = e->id;
      if (named) {
        context_.entityOfObject[object] = *named;
      } else if (const std::optional<Eigen::Vector3d> seed = pointInside(segment, *index)) {
        context_.unnamedSegments[object] = UnnamedSegment{osteotomy->id, *seed};
      }
      index_.addMesh(object, index, layer::kBone);
      render::SceneMesh shown;
      shown.name = named ? *named : fmt::format("{} piece {}", osteotomy->id, segments_.size() + 1);
      shown.mesh = render::meshData(segment);
      shown.colour = render::kSegmentColours[segments_.size() % render::kSegmentColours.size()];
      shown.closed = true;
      segments_.push_back({object, scene_.meshes.size()});
      scene_.meshes.push_back(std::move(shown));
    }
  }
  for (const auto& [id, mesh] : inputMeshes_) {
    if (cut.contains(id)) continue;
    const ObjectId object = nextObject++;
    index_.addMesh(object, std::make_shared<const SurfaceIndex>(mesh), layer::kBone);
    render::SceneMesh shown;
    shown.name = id;
    shown.mesh = render::meshData(mesh);
    shown.colour = render::kBoneColour;
    shown.closed = true;
    scene_.meshes.push_back(std::move(shown));
  }
  builtSignature_ = cutSignature();
  syncWithPlan();
}

bool EditingSession::cutAlong(const std::string& cut) {
  cutProblem_.clear();
  const Plan& plan = history_.plan();
  const Entity* entity = plan.findEntity(cut);
  const bool isPlane = entity && std::holds_alternative<CuttingPlaneEntity>(*entity);
  const bool isPath = entity && std::holds_alternative<CutPathEntity>(*entity);
  if ((!isPlane && !isPath) || inputMeshes_.empty()) return false;
  const auto cutsOf = [&](auto& osteotomy) -> auto& { return isPlane ? osteotomy.planes : osteotomy.paths; };
  std::string osteotomyId;
  for (const Product& product : plan.products)
    if (const auto* osteotomy = std::get_if<OsteotomyProduct>(&product); osteotomy && inputMeshes_.contains(osteotomy->input)) {
      const auto& ids = cutsOf(*osteotomy);
      if (std::find(ids.begin(), ids.end(), cut) != ids.end()) return false;
      if (osteotomyId.empty()) osteotomyId = osteotomy->id;
    }
  // The cut is tried before it becomes a step: a path the saw cannot follow, or one that needs a
  // kerf the osteotomy does not have, leaves the plan as it was and says why.
  history_.begin("cut along " + cut);
  history_.update([&](Plan& edited) {
    for (Product& product : edited.products)
      if (auto* osteotomy = std::get_if<OsteotomyProduct>(&product); osteotomy && osteotomy->id == osteotomyId) {
        cutsOf(*osteotomy).push_back(cut);
        return;
      }
    OsteotomyProduct made;
    made.id = edited.newEntityId("osteotomy");
    made.input = inputMeshes_.begin()->first;
    made.file = made.id + "_segment.stl";
    cutsOf(made).push_back(cut);
    edited.products.push_back(made);
  });
  try {
    rebuild();
  } catch (const Error& error) {
    history_.cancel();
    rebuild();
    cutProblem_ = error.what();
    return false;
  }
  history_.commit();
  cutProblem_.clear();
  return true;
}

void EditingSession::syncWithPlan() {
  const Plan& plan = history_.plan();
  for (const ShownSegment& shown : segments_) {
    // The move tool may have named the piece since; an undo may have taken the name away again.
    const auto named = context_.entityOfObject.find(shown.object);
    const Entity* entity = named != context_.entityOfObject.end() ? plan.findEntity(named->second) : nullptr;
    const auto* segment = entity ? std::get_if<BoneSegmentEntity>(entity) : nullptr;
    render::SceneMesh& mesh = scene_.meshes[shown.sceneMesh];
    if (!segment) {
      mesh.transform = glm::mat4(1.0f);
      index_.setPose(shown.object, Eigen::Isometry3d::Identity());
      continue;
    }
    mesh.name = segment->id;
    if (const auto colour = segment->colour) mesh.colour = glm::vec3(float(colour->x()), float(colour->y()), float(colour->z()));
    const Eigen::Isometry3d pose = segment->pose();
    mesh.transform = toGlm(pose);
    index_.setPose(shown.object, pose);
  }
  scene_.planes.clear();
  const render::Bounds bounds = render::sceneBounds(scene_);
  for (const Entity& entity : plan.entities)
    if (const auto* cutting = std::get_if<CuttingPlaneEntity>(&entity)) {
      render::PlaneOverlay overlay;
      overlay.centre = render::toGlm(cutting->plane.point);
      overlay.normal = render::toGlm(cutting->plane.normal);
      overlay.size = 1.2f * bounds.radius();  // about the skull's size, centred where the plane was drawn
      scene_.planes.push_back(overlay);
    }
  scene_.polylines.clear();
  for (const Entity& entity : plan.entities)
    if (const auto* path = std::get_if<CutPathEntity>(&entity)) scene_.polylines.push_back(pathOnBone(*path));
  showMarkers();
  showMeasurements();
  shownRevision_ = history_.revision();
}

void EditingSession::showMarkers() {
  // Every implant design's markers, in the four kinds' colours, drawn and pickable as one object of
  // balls (a marker sits half sunk in the bone, so its ball is met before the bone around it).
  constexpr float kMarkerRadiusMm = 1.5f;
  scene_.markers.clear();
  std::vector<PickSphere> spheres;
  std::vector<MarkerRef> refs;
  for (const Entity& entity : history_.plan().entities)
    if (const auto* design = std::get_if<ImplantDesignEntity>(&entity))
      for (const ImplantMarker& marker : design->markers) {
        scene_.markers.push_back({render::toGlm(marker.position), markerColour(marker.kind, marker.side), kMarkerRadiusMm});
        spheres.push_back({marker.position, kMarkerRadiusMm});
        refs.push_back({design->id, marker.id});
      }
  context_.markersOfObject.clear();
  if (spheres.empty()) {
    if (index_.contains(kMarkersObject)) index_.remove(kMarkersObject);
    return;
  }
  index_.addSpheres(kMarkersObject, spheres, layer::kMarker);
  context_.markersOfObject[kMarkersObject] = std::move(refs);
}

void EditingSession::showMeasurements() {
  // Each measurement as its line (to the reference point for one, through the vertex for an angle)
  // and a label at its middle point.
  const Plan& plan = history_.plan();
  scene_.labels.clear();
  for (const Entity& entity : plan.entities) {
    const auto* measurement = std::get_if<MeasurementEntity>(&entity);
    if (!measurement) continue;
    render::Polyline line;
    line.colour = glm::vec3(0.95f, 0.95f, 0.6f);
    line.onTop = true;
    for (const Eigen::Vector3d& p : measurement->points) line.points.push_back(render::toGlm(p));
    if (measurement->kind == MeasurementKind::ToReference)
      if (const Entity* reference = plan.findEntity(measurement->reference); reference && std::holds_alternative<ReferencePoint>(*reference))
        line.points.push_back(render::toGlm(std::get<ReferencePoint>(*reference).position));
    const glm::vec3 anchor = line.points.size() == 3 ? line.points[1] : 0.5f * (line.points.front() + line.points.back());
    scene_.labels.push_back({anchor, measurementText(*measurement, plan), line.colour});
    scene_.polylines.push_back(std::move(line));
  }
}

glm::vec3 markerColour(MarkerKind kind, MarkerSide side) {
  // Edge markers warm, surface markers cool; the outside's bright, the inside's deeper.
  if (kind == MarkerKind::Edge) return side == MarkerSide::Outside ? glm::vec3(1.0f, 0.2f, 0.2f) : glm::vec3(1.0f, 0.8f, 0.1f);
  return side == MarkerSide::Outside ? glm::vec3(0.2f, 0.6f, 1.0f) : glm::vec3(0.2f, 0.9f, 0.4f);
}

render::Polyline EditingSession::pathOnBone(const CutPathEntity& path) const {
  // The drawn points joined on the surface (every millimetre moved onto the bone), not by chords
  // through it.
  render::Polyline line;
  line.closed = path.closed;
  line.colour = glm::vec3(1.0f, 0.55f, 0.1f);
  line.width = 3.0f;
  const std::size_t spans = path.closed ? path.points.size() : path.points.size() - 1;
  for (std::size_t k = 0; k < spans; ++k) {
    const Eigen::Vector3d& from = path.points[k];
    const Eigen::Vector3d& to = path.points[(k + 1) % path.points.size()];
    const int steps = std::max(1, static_cast<int>(std::ceil((to - from).norm())));
    for (int i = 0; i < steps; ++i) {
      const Eigen::Vector3d p = from + (to - from) * (double(i) / steps);
      const std::optional<ClosestSurfacePoint> onBone = index_.closestPoint(p, layer::kBone, 5.0);
      line.points.push_back(render::toGlm(onBone ? onBone->position : p));
    }
  }
  if (!path.closed) line.points.push_back(render::toGlm(path.points.back()));
  return line;
}

render::Scene& EditingSession::scene() {
  // A drag moves the index itself; undo, redo and other edits are caught up with here, and a change
  // of the cuts cuts the bone again.
  if (history_.revision() != shownRevision_) {
    if (cutSignature() != builtSignature_) rebuild();
    else syncWithPlan();
  }
  return scene_;
}

void EditingSession::save() {
  savePlan(history_.plan(), planFile_);
  std::filesystem::remove(autosavePath(planFile_));
}

}  // namespace calvaria::interaction
