#include "calvaria/interaction/editing_session.hpp"

#include <fmt/format.h>

#include <set>

#include "calvaria/interaction/camera.hpp"
#include "calvaria/interaction/plan_scene.hpp"
#include "calvaria/interaction/render_interop.hpp"
#include "calvaria/planning/error.hpp"
#include "calvaria/planning/mesh_io.hpp"
#include "calvaria/planning/plane_cut.hpp"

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
    : planFile_(planFile), history_(std::move(plan), autosavePath(planFile)), context_{history_, index_, {}} {
  const Plan& opened = history_.plan();
  ObjectId nextObject = 1;
  std::set<std::string> cut;
  std::vector<std::pair<std::string, Eigen::Vector3d>> unnamed;  // osteotomy, seed
  std::vector<std::pair<std::shared_ptr<const SurfaceIndex>, std::optional<std::string>>> pieces;  // segment, entity
  std::vector<std::string> pieceOsteotomy;
  for (const Product& product : opened.products) {
    const auto* osteotomy = std::get_if<OsteotomyProduct>(&product);
    if (!osteotomy) continue;
    const PlanInput* input = opened.findInput(osteotomy->input);
    if (!input) throw Error(fmt::format("osteotomy '{}': editing needs its input '{}' to be a mesh input of the plan", osteotomy->id, osteotomy->input));
    std::vector<Plane> planes;
    for (const std::string& id : osteotomy->planes) planes.push_back(std::get<CuttingPlaneEntity>(*opened.findEntity(id)).plane);
    PlaneCutOptions options;
    options.kerfMm = osteotomy->kerfMm;
    const PlaneCutResult result = cutByPlanes(readMesh(resolveInputPath(planFile, *input)), planes, options);
    cut.insert(input->id);
    for (const TriMesh& segment : result.segments) {
      auto index = std::make_shared<const SurfaceIndex>(segment);
      std::optional<std::string> named;
      for (const Entity& entity : opened.entities)
        if (const auto* e = std::get_if<BoneSegmentEntity>(&entity); e && e->osteotomy == osteotomy->id && index->contains(e->seed)) named = e->id;
      if (!named) {
        const std::optional<Eigen::Vector3d> seed = pointInside(segment, *index);
        if (!seed) throw Error(fmt::format("osteotomy '{}': a segment too thin to name", osteotomy->id));
        unnamed.emplace_back(osteotomy->id, *seed);
      }
      pieces.emplace_back(std::move(index), named);
      pieceOsteotomy.push_back(osteotomy->id);
    }
  }
  // Name the unnamed segments, as one step the user can undo.
  if (!unnamed.empty()) {
    std::vector<std::string> ids;
    history_.apply("name the segments", [&](Plan& edited) {
      for (const auto& [osteotomy, seed] : unnamed) {
        BoneSegmentEntity segment;
        segment.id = edited.newEntityId("bone-segment");
        segment.name = "segment " + std::to_string(ids.size() + 1);
        segment.osteotomy = osteotomy;
        segment.seed = seed;
        ids.push_back(segment.id);
        edited.entities.push_back(segment);
      }
    });
    std::size_t next = 0;
    for (auto& [index, named] : pieces)
      if (!named) named = ids[next++];
  }

  for (const PlanInput& input : opened.inputs) {
    if (input.kind != InputKind::Mesh || cut.contains(input.id)) continue;
    const TriMesh mesh = readMesh(resolveInputPath(planFile, input));
    const ObjectId object = nextObject++;
    index_.addMesh(object, std::make_shared<const SurfaceIndex>(mesh), layer::kBone);
    render::SceneMesh shown;
    shown.name = input.id;
    shown.mesh = render::meshData(mesh);
    shown.colour = render::kBoneColour;
    shown.closed = true;
    scene_.meshes.push_back(std::move(shown));
  }
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const auto& [index, named] = pieces[k];
    const ObjectId object = nextObject++;
    index_.addMesh(object, index, layer::kBone);
    context_.entityOfObject[object] = *named;
    render::SceneMesh shown;
    shown.name = *named;
    shown.mesh = render::meshData(index->mesh());
    shown.colour = render::kSegmentColours[k % render::kSegmentColours.size()];
    shown.closed = true;
    segments_.push_back({object, *named, scene_.meshes.size()});
    scene_.meshes.push_back(std::move(shown));
  }
  fixedOverlays_ = scene_.planes.size();
  syncWithPlan();
}

void EditingSession::syncWithPlan() {
  const Plan& plan = history_.plan();
  for (const ShownSegment& shown : segments_) {
    const Entity* entity = plan.findEntity(shown.entity);
    const auto* segment = entity ? std::get_if<BoneSegmentEntity>(entity) : nullptr;
    render::SceneMesh& mesh = scene_.meshes[shown.sceneMesh];
    mesh.visible = segment != nullptr;  // undone naming: the piece is not part of the plan now
    if (!segment) continue;
    if (const auto colour = segment->colour) mesh.colour = glm::vec3(float(colour->x()), float(colour->y()), float(colour->z()));
    const Eigen::Isometry3d pose = segment->pose();
    mesh.transform = toGlm(pose);
    index_.setPose(shown.object, pose);
  }
  scene_.planes.resize(fixedOverlays_);
  const render::Bounds bounds = render::sceneBounds(scene_);
  for (const Entity& entity : plan.entities)
    if (const auto* cutting = std::get_if<CuttingPlaneEntity>(&entity)) {
      render::PlaneOverlay overlay;
      overlay.centre = render::toGlm(cutting->plane.point);
      overlay.normal = render::toGlm(cutting->plane.normal);
      overlay.size = 1.2f * bounds.radius();  // about the skull's size, centred where the plane was drawn
      scene_.planes.push_back(overlay);
    }
  shownRevision_ = history_.revision();
}

render::Scene& EditingSession::scene() {
  // A drag moves the index itself; undo, redo and other edits are caught up with here.
  if (history_.revision() != shownRevision_) syncWithPlan();
  return scene_;
}

void EditingSession::save() {
  savePlan(history_.plan(), planFile_);
  std::filesystem::remove(autosavePath(planFile_));
}

}  // namespace calvaria::interaction
