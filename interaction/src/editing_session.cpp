#include "calvaria/interaction/editing_session.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "calvaria/scene/camera.hpp"
#include "calvaria/interaction/measure_tool.hpp"
#include "calvaria/interaction/plan_scene.hpp"
#include "calvaria/interaction/plate_parameters.hpp"
#include "calvaria/interaction/render_interop.hpp"
#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/cutting/plane_section.hpp"
#include "calvaria/planning/geometry/polyline.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/plan/implant_plan.hpp"
#include "calvaria/planning/plan/osteotomy_cuts.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "calvaria/planning/plate/cranioplasty_plate.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"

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

}  // namespace

EditingSession::EditingSession(const std::filesystem::path& planFile, Plan plan)
    : planFile_(planFile), history_(std::move(plan), autosavePath(planFile)), evaluation_(planFile), context_{history_, index_, {}, {}, {}, {}} {
  for (const PlanInput& input : history_.plan().inputs)
    if (input.kind == InputKind::Mesh) inputMeshes_.emplace(input.id, evaluation_.mesh(history_.plan(), input.id));
  if (const MeshFromVolumeProduct* surface = scanSurfaceOf(history_.plan()))
    inputMeshes_.emplace(surface->id, evaluation_.surface(history_.plan(), *surface));
  rebuild();
}

const MeshFromVolumeProduct* scanSurfaceOf(const Plan& plan) {
  for (const PlanInput& input : plan.inputs)
    if (input.kind == InputKind::Mesh) return nullptr;
  for (const Product& product : plan.products)
    if (const auto* surface = std::get_if<MeshFromVolumeProduct>(&product)) return surface;
  return nullptr;
}

std::vector<EditingSession::CutOf> EditingSession::cutsOfPlan() const {
  const Plan& plan = history_.plan();
  std::vector<CutOf> cuts;
  for (const Product& product : plan.products)
    if (const auto* osteotomy = std::get_if<OsteotomyProduct>(&product)) cuts.push_back({osteotomy->id, osteotomy->input, osteotomyCuts(*osteotomy, plan)});
  return cuts;
}

void EditingSession::rebuild() {
  const Plan& plan = history_.plan();
  // The segments are cut by the plan's cuts as they are now, and held at them until the next rebuild.
  std::vector<CutOf> cuts = cutsOfPlan();
  std::map<std::string, OsteotomyCuts> held;
  for (const CutOf& cut : cuts) held.emplace(cut.osteotomy, cut.cuts);
  evaluation_.holdCuts(std::move(held));
  for (const ShownBone& shown : shown_) index_.remove(shown.object);
  for (auto [kept, slot] : {std::pair(&previewMesh_, &previewSceneMesh_), std::pair(&plateMesh_, &plateSceneMesh_)})
    if (*kept && *slot && **slot < scene_.meshes.size()) **kept = scene_.meshes[**slot];
  scene_.meshes.clear();
  shown_.clear();
  planeCurves_.clear();
  context_.entityOfObject.clear();
  context_.unnamedSegments.clear();
  ObjectId nextObject = 1;
  std::set<std::string> cut;
  for (const Product& product : plan.products) {
    const auto* osteotomy = std::get_if<OsteotomyProduct>(&product);
    if (!osteotomy) continue;
    const auto input = inputMeshes_.find(osteotomy->input);
    if (input == inputMeshes_.end())
      throw Error(fmt::format("osteotomy '{}': editing needs its input '{}' to be a mesh input of the plan, or the surface of its scan",
                              osteotomy->id, osteotomy->input));
    const EvaluatedOsteotomy& evaluated = evaluation_.osteotomy(plan, *osteotomy);
    cut.insert(input->first);
    for (const EvaluatedSegment& segment : evaluated.segments) {
      const std::shared_ptr<const SurfaceIndex>& index = segment.index;
      const ObjectId object = nextObject++;
      std::optional<std::string> named;
      if (segment.entity) named = segment.entity->id;
      if (named) {
        context_.entityOfObject[object] = *named;
      } else if (const std::optional<Eigen::Vector3d> seed = pointInside(*segment.mesh, *index)) {
        context_.unnamedSegments[object] = UnnamedSegment{osteotomy->id, *seed};
      }
      index_.addMesh(object, index, layer::kBone);
      render::SceneMesh shown;
      shown.name = named ? *named : fmt::format("{} piece {}", osteotomy->id, shown_.size() + 1);
      shown.mesh = interaction::meshData(*segment.mesh);
      shown.colour = interaction::kSegmentColours[shown_.size() % interaction::kSegmentColours.size()];
      shown.closed = true;
      shown_.push_back({object, scene_.meshes.size(), index});
      scene_.meshes.push_back(std::move(shown));
    }
  }
  for (const auto& [id, mesh] : inputMeshes_) {
    if (cut.contains(id)) continue;
    const ObjectId object = nextObject++;
    auto index = std::make_shared<const SurfaceIndex>(*mesh);
    index_.addMesh(object, index, layer::kBone);
    render::SceneMesh shown;
    shown.name = id;
    shown.mesh = interaction::meshData(*mesh);
    shown.colour = interaction::kBoneColour;
    shown.closed = true;
    shown_.push_back({object, scene_.meshes.size(), index});
    scene_.meshes.push_back(std::move(shown));
  }
  // The objects are numbered afresh: a selected segment keeps its selection by its entity.
  Selection& selected = context_.selection;
  if (selected.object != 0) {
    selected.object = 0;
    for (const auto& [object, entity] : context_.entityOfObject)
      if (entity == selected.entity) selected.object = object;
    if (selected.object == 0) selected = {};
  }
  // The previews after the bone, as the panel left them.
  for (auto [kept, slot] : {std::pair(&previewMesh_, &previewSceneMesh_), std::pair(&plateMesh_, &plateSceneMesh_)})
    if (*kept) {
      *slot = scene_.meshes.size();
      scene_.meshes.push_back(**kept);
    }
  builtCuts_ = std::move(cuts);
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
  for (const ShownBone& shown : shown_) {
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
    mesh.transform = interaction::toGlm(pose);
    index_.setPose(shown.object, pose);
  }
  scene_.planes.clear();
  scene_.polylines.clear();
  shownPlanes_.clear();
  shownPaths_.clear();
  for (const Entity& entity : plan.entities)
    if (const auto* path = std::get_if<CutPathEntity>(&entity)) {
      scene_.polylines.push_back(pathOnBone(*path));
      shownPaths_.push_back(path->id);
    }
  const render::Bounds bounds = render::sceneBounds(scene_);
  std::set<std::string> planes;
  for (const Entity& entity : plan.entities)
    if (const auto* cutting = std::get_if<CuttingPlaneEntity>(&entity)) {
      render::PlaneOverlay overlay;
      overlay.centre = interaction::toGlm(cutting->plane.point);
      overlay.normal = interaction::toGlm(cutting->plane.normal);
      overlay.size = 1.2f * bounds.radius();  // about the skull's size, centred where the plane was drawn
      scene_.planes.push_back(overlay);
      shownPlanes_.push_back(cutting->id);
      for (const render::Polyline& line : curvesOnBone(*cutting)) scene_.polylines.push_back(line);
      planes.insert(cutting->id);
    }
  std::erase_if(planeCurves_, [&](const auto& kept) { return !planes.contains(kept.first); });
  showTemplates();
  showMarkers();
  showMeasurements();
  askForPreview();
  askForPlate();
  shownRevision_ = history_.revision();
}

void EditingSession::showTemplates() {
  const Plan& plan = history_.plan();
  scene_.points.clear();
  std::set<std::string> present;
  for (const Entity& entity : plan.entities) {
    const auto* strips = std::get_if<StripTemplateEntity>(&entity);
    if (!strips) continue;
    present.insert(strips->id);
    ShownTemplate& kept = templates_[strips->id];
    // Laid out again only when what it is made from changes; a move of the segment only moves it.
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    try {
      const EvaluatedTemplate laidOut = evaluation_.stripTemplate(plan, *strips);
      if (kept.made != laidOut.made) kept = {laidOut.made, {laidOut.made->strips, unfoldTemplate(laidOut.made->strips), ""}};
      pose = laidOut.pose;
    } catch (const Error& error) {
      kept = {nullptr, {std::nullopt, std::nullopt, error.what()}};
      // The points it is laid out by are still shown on a segment that is cut out.
      const BoneSegmentEntity* segment = entityNamed<BoneSegmentEntity>(plan, strips->segment);
      const bool shown = std::any_of(context_.entityOfObject.begin(), context_.entityOfObject.end(),
                                     [&](const auto& named) { return named.second == strips->segment; });
      if (!segment || !shown) continue;
      pose = segment->pose();
    }
    // Drawn where the plan moves the segment, with the points it was laid out by.
    if (kept.view.strips)
      for (const TemplateStrip& strip : kept.view.strips->strips)
        for (const Polyline& line : strip.lines) {
          render::Polyline drawn;
          drawn.colour = interaction::kTemplateColour;
          drawn.width = 2.5f;
          for (const Eigen::Vector3d& p : line) drawn.points.push_back(interaction::toGlm(pose * p));
          scene_.polylines.push_back(std::move(drawn));
        }
    render::PointSet points;
    points.colour = interaction::kTemplateColour;
    points.size = 7.0f;
    points.onTop = true;
    for (const auto* indicated : {&strips->mainPoints, &strips->crossPoints})
      for (const Eigen::Vector3d& p : *indicated) points.points.push_back(interaction::toGlm(pose * p));
    scene_.points.push_back(std::move(points));
  }
  std::erase_if(templates_, [&](const auto& kept) { return !present.contains(kept.first); });
}

const EditingSession::TemplateView* EditingSession::templateView(const std::string& entity) {
  scene();  // brought up to the plan as it is now
  const auto found = templates_.find(entity);
  return found == templates_.end() ? nullptr : &found->second.view;
}

void EditingSession::askForPreview() {
  // The first implant design on a skull of the plan's own meshes, made again when it changed.
  const Plan& plan = history_.plan();
  for (const Entity& entity : plan.entities) {
    const auto* design = std::get_if<ImplantDesignEntity>(&entity);
    if (!design) continue;
    const auto skull = inputMeshes_.find(design->skull);
    if (skull == inputMeshes_.end()) {
      previewStatus_ = fmt::format("no implant preview: {}'s skull '{}' is not a mesh input of the plan", design->id, design->skull);
      return;
    }
    // The entity's value decides the design; the part of it that decides the reference is its key.
    const ReferenceKey key{design->skull, design->referenceMethod, design->plainSphere, design->referenceMesh, design->defectCentre,
                           design->symmetryPlane};
    if (previewAsked_ && *previewAsked_ == *design) return;
    ImplantDesignOptions options;
    try {
      options = implantDesignOptions(*design, plan, planFile_);
    } catch (const std::exception& error) {
      previewStatus_ = fmt::format("no implant preview: {}", error.what());
      return;
    }
    if (!preview_) preview_ = std::make_unique<ImplantPreview>();
    previewAsked_ = *design;
    previewRequest_ = preview_->request(skull->second, options, key);
    previewRequestOf_ = design->id;
    previewStatus_ = fmt::format("designing the implant of {}", design->id);
    return;
  }
}

void EditingSession::showPreview(std::optional<PreviewResult> result) {
  if (!result) return;
  previewShown_ = result->request;
  if (!result->design) {
    previewStatus_ = fmt::format("implant not made: {}", result->problem);
    return;
  }
  const ImplantDesign& design = *result->design;
  previewStatus_ = fmt::format("implant made in {:.2f} s: {:.0f} mm³, {} markers{}", result->seconds, design.solid.volume, design.markers.size(),
                               preview_ && preview_->busy() ? " (designing again)" : "");
  render::SceneMesh shown;
  shown.name = "implant (preview)";
  shown.mesh = interaction::meshData(design.solid.mesh);
  shown.colour = interaction::kImplantColour;
  shown.opacity = 0.6f;
  shown.closed = true;
  showInSlot(std::move(shown), previewSceneMesh_);
  previewMesh_ = scene_.meshes[*previewSceneMesh_];
  previewDesign_ = design;
  previewDesignOf_ = previewRequestOf_;
  previewDesignRequest_ = result->request;
  previewOuterSurface_ = std::make_shared<const TriMesh>(design.solid.outerSurface);
  // The template in the index, so that surface markers go onto it inside the defect.
  index_.addMesh(kTemplateObject, std::make_shared<const SurfaceIndex>(design.referenceMesh), layer::kTemplate);
  askForPlate();
}

void EditingSession::showInSlot(render::SceneMesh shown, std::optional<std::size_t>& slot) {
  if (slot && *slot < scene_.meshes.size()) {
    shown.opacity = scene_.meshes[*slot].opacity;  // as the panel left it
    shown.visible = scene_.meshes[*slot].visible;
    scene_.meshes[*slot] = std::move(shown);
  } else {
    slot = scene_.meshes.size();
    scene_.meshes.push_back(std::move(shown));
  }
}

void EditingSession::askForPlate() {
  const Plan& plan = history_.plan();
  const PlateProduct* plate = plateOver(plan, previewDesignOf_);
  if (!plate || !previewDesign_) {
    plateStatus_ = plate ? fmt::format("{} waits for the implant design it spans", plate->id) : "";
    if (!plate && plateSceneMesh_ && *plateSceneMesh_ < scene_.meshes.size()) scene_.meshes[*plateSceneMesh_].visible = false;
    if (!plate) shownPlate_.reset(), plateAsked_.reset();
    return;
  }
  const auto* design = std::get_if<ImplantDesignEntity>(plan.findEntity(previewDesignOf_));
  const auto skull = design ? inputMeshes_.find(design->skull) : inputMeshes_.end();
  if (skull == inputMeshes_.end()) {
    plateStatus_ = fmt::format("no plate preview: the skull of {} is not a mesh input of the plan", previewDesignOf_);
    return;
  }
  const PlateOptions options = plateOptionsOf(*plate, plan);
  PlateAsked asked{*plate, options.outline, previewDesignRequest_};
  if (plateAsked_ && *plateAsked_ == asked) return;
  if (!platePreview_) platePreview_ = std::make_unique<PlatePreview>();
  plateAsked_ = std::move(asked);
  plateRequest_ = platePreview_->request(skull->second, previewOuterSurface_, options);
  plateStatus_ = fmt::format("making {}", plate->id);
}

void EditingSession::showPlate(std::optional<PlatePreviewResult> result) {
  if (!result) return;
  plateShown_ = result->request;
  if (!plateAsked_) return;  // the plate's product has gone since it was asked for
  const std::string id = plateAsked_->product.id;
  const char* again = platePreview_->busy() ? " (making it again)" : "";
  if (!result->plate) {
    plateStatus_ = fmt::format("{} not made: {}{}", id, result->problem, again);
    // A refused plate is not the plate of the plan as it is: the last one made is hidden.
    if (plateSceneMesh_ && *plateSceneMesh_ < scene_.meshes.size()) scene_.meshes[*plateSceneMesh_].visible = false;
    shownPlate_.reset();
    return;
  }
  const CranioplastyPlate& plate = *result->plate;
  plateStatus_ = fmt::format("{} made in {:.1f} s: overlap {:.1f}-{:.1f} mm, {:.2f} mm thick, {:.2f} mm (max {:.2f}) off the bone in the overlap, "
                             "{} screw holes, {} perforations{}",
                             id, result->seconds, plate.overlapMinMm, plate.overlapMaxMm, plate.thicknessMean, plate.overlapGapMean, plate.overlapGapMax,
                             plate.screwHoles.size(), plate.perforations.size(), again);
  render::SceneMesh shown;
  shown.name = "plate (preview)";
  shown.mesh = interaction::meshData(plate.solid);
  shown.colour = interaction::kPlateColour;
  shown.opacity = interaction::kPlateOpacity;
  shown.closed = true;
  const bool wasHidden = plateMesh_ && !shownPlate_;  // by a refusal, or by the plate's product going
  showInSlot(std::move(shown), plateSceneMesh_);
  if (wasHidden) scene_.meshes[*plateSceneMesh_].visible = true;
  plateMesh_ = scene_.meshes[*plateSceneMesh_];
  shownPlate_ = std::move(result->plate);
}

void EditingSession::waitForPlate() {
  waitForPreview();
  askForPlate();
  if (platePreview_ && plateRequest_ > plateShown_) showPlate(platePreview_->waitFor(plateRequest_));
}

bool EditingSession::takeProposedMarkers() {
  const Entity* entity = history_.plan().findEntity(previewDesignOf_);
  const auto* design = entity ? std::get_if<ImplantDesignEntity>(entity) : nullptr;
  if (!previewDesign_ || !design || !design->markers.empty()) return false;
  history_.apply("take the proposed markers of " + design->id, [&](Plan& plan) {
    if (ImplantDesignEntity* edited = entityNamed<ImplantDesignEntity>(plan, previewDesignOf_)) recordDesign(*edited, *previewDesign_, plan);
  });
  return true;
}

std::optional<std::string> EditingSession::proposePlateOutline() {
  const Plan& plan = history_.plan();
  const auto plate = std::find_if(plan.products.begin(), plan.products.end(), [&](const Product& product) {
    const auto* p = std::get_if<PlateProduct>(&product);
    return p && p->design == previewDesignOf_;
  });
  const Entity* entity = plan.findEntity(previewDesignOf_);
  if (!previewDesign_ || !entity) {
    plateProblem_ = "no implant design shown yet (the plate spans its defect)";
    return std::nullopt;
  }
  if (plate == plan.products.end()) {
    plateProblem_ = "the plan has no plate product over " + previewDesignOf_;
    return std::nullopt;
  }
  const PlateProduct& product = std::get<PlateProduct>(*plate);
  const auto skull = inputMeshes_.find(std::get<ImplantDesignEntity>(*entity).skull);
  if (skull == inputMeshes_.end()) {
    plateProblem_ = "the design's skull is not a mesh input of the plan";
    return std::nullopt;
  }
  std::vector<Eigen::Vector3d> points;
  try {
    const CranioplastyPlate made = makePlate(*skull->second, previewDesign_->solid.outerSurface, plateOptionsOf(product));
    // Evenly round the outline, about kProposedOutlineSpacingMm apart (the closing step as long as
    // the others), each put on the bone it lies on (within the plate's gap).
    const SurfaceIndex bone(*skull->second);
    std::vector<Eigen::Vector3d> loop = made.outline;
    loop.push_back(loop.front());
    const double length = polylineLength(loop);
    const int count = std::max(3, int(std::lround(length / kProposedOutlineSpacingMm)));
    for (int k = 0; k < count; ++k) {
      const Eigen::Vector3d p = pointAtArcLength(loop, length * k / count);
      const std::optional<SurfacePoint> onBone = bone.closestPoint(p, kPlateOutlineOnBoneMm);
      points.push_back(onBone ? onBone->point : p);
    }
  } catch (const Error& error) {
    plateProblem_ = error.what();
    return std::nullopt;
  }
  std::string id;
  const std::string plateId = product.id;
  history_.apply("propose the outline of " + plateId, [&](Plan& edited) {
    id = edited.newEntityId("cut-path");
    edited.entities.push_back(CutPathEntity{id, "outline of " + plateId, points, true});
    for (Product& p : edited.products)
      if (auto* outlined = std::get_if<PlateProduct>(&p); outlined && outlined->id == plateId) outlined->outline = id, outlined->sideOverlaps.clear();
  });
  plateProblem_.clear();
  return id;
}

bool EditingSession::takeProposedScrews() {
  const PlateProduct* plate = plateOver(history_.plan(), previewDesignOf_);
  if (!plate || !plate->screwSpacingMm || !shownPlate_ || shownPlate_->screwHoles.empty()) {
    plateProblem_ = "no proposed screw holes to take: give the plate a screw spacing, and wait for it";
    return false;
  }
  // Each on the bone under it (the hole's middle lies on the plate's inside, within its gap).
  const auto design = std::get_if<ImplantDesignEntity>(history_.plan().findEntity(previewDesignOf_));
  if (!design || !inputMeshes_.contains(design->skull)) {
    plateProblem_ = "the design the plate spans is gone, or its skull is not a mesh input of the plan";
    return false;
  }
  const SurfaceIndex bone(*inputMeshes_.at(design->skull));
  std::vector<Eigen::Vector3d> points;
  for (const PlateHole& hole : shownPlate_->screwHoles) {
    const std::optional<SurfacePoint> onBone = bone.closestPoint(hole.centre, 2.0);
    points.push_back(onBone ? onBone->point : hole.centre);
  }
  const std::string id = plate->id;
  history_.apply("take the proposed screw holes of " + id, [&](Plan& edited) {
    if (PlateProduct* p = plateNamed(edited, id)) p->screwSpacingMm.reset(), p->screwPositions = points;
  });
  plateProblem_.clear();
  return true;
}

void EditingSession::waitForPreview() {
  // A frame may have shown it already.
  if (preview_ && previewRequest_ > previewShown_) showPreview(preview_->waitFor(previewRequest_));
}

void EditingSession::showMarkers() {
  // Every implant design's markers, in the four kinds' colours, drawn and pickable as one object of
  // balls (a marker sits half sunk in the bone, so its ball is met before the bone around it).
  constexpr float kMarkerRadiusMm = 1.0f;  // at the proposal's 3 mm spacing the balls stay apart
  scene_.markers.clear();
  std::vector<PickSphere> spheres;
  std::vector<MarkerRef> refs;
  for (const Entity& entity : history_.plan().entities)
    if (const auto* design = std::get_if<ImplantDesignEntity>(&entity))
      for (const ImplantMarker& marker : design->markers) {
        scene_.markers.push_back({interaction::toGlm(marker.position), markerColour(marker.kind, marker.side), kMarkerRadiusMm});
        spheres.push_back({marker.position, kMarkerRadiusMm});
        refs.push_back({design->id, marker.id});
      }
  // The plates' screw holes picked one by one (the screw tool finds them by the bone under them).
  for (const Product& product : history_.plan().products)
    if (const auto* plate = std::get_if<PlateProduct>(&product))
      for (const Eigen::Vector3d& p : plate->screwPositions)
        scene_.markers.push_back({interaction::toGlm(p), interaction::kScrewColour, static_cast<float>(0.5 * plate->screwDiameterMm + 0.3)});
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
    for (const Eigen::Vector3d& p : measurement->points) line.points.push_back(interaction::toGlm(p));
    if (measurement->kind == MeasurementKind::ToReference)
      if (const Entity* reference = plan.findEntity(measurement->reference); reference && std::holds_alternative<ReferencePoint>(*reference))
        line.points.push_back(interaction::toGlm(std::get<ReferencePoint>(*reference).position));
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
      line.points.push_back(interaction::toGlm(onBone ? onBone->position : p));
    }
  }
  if (!path.closed) line.points.push_back(interaction::toGlm(path.points.back()));
  return line;
}

const std::vector<render::Polyline>& EditingSession::curvesOnBone(const CuttingPlaneEntity& cutting) {
  // Where the plane meets each bone as it lies now: the plane taken into the bone's own coordinates,
  // the curves brought back. Worked out again only when the plane or a bone moved.
  std::string signature = fmt::format("{},{},{},{},{},{}", cutting.plane.point.x(), cutting.plane.point.y(), cutting.plane.point.z(),
                                      cutting.plane.normal.x(), cutting.plane.normal.y(), cutting.plane.normal.z());
  for (const ShownBone& shown : shown_) {
    const glm::mat4& m = scene_.meshes[shown.sceneMesh].transform;
    signature += fmt::format("|{},{},{},{},{},{},{},{},{},{},{},{}", m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1],
                             m[2][2], m[3][0], m[3][1], m[3][2]);
  }
  PlaneCurves& kept = planeCurves_[cutting.id];
  if (kept.signature == signature) return kept.lines;
  kept.signature = std::move(signature);
  kept.lines.clear();
  for (const ShownBone& shown : shown_) {
    const glm::mat4& m = scene_.meshes[shown.sceneMesh].transform;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    for (int column = 0; column < 4; ++column)
      for (int row = 0; row < 3; ++row) pose.matrix()(row, column) = m[column][row];
    const Eigen::Isometry3d toLocal = pose.inverse();
    const Plane local{toLocal * cutting.plane.point, (toLocal.linear() * cutting.plane.normal).normalized()};
    PlaneSection section = planeSection(shown.surface->mesh(), local);
    for (SectionCurve& curve : section.curves)
      for (Eigen::Vector3d& p : curve.points) p = pose * p;
    for (render::Polyline& line : interaction::sectionPolylines(section, glm::vec3(1.0f, 0.9f, 0.25f), 3.0f)) kept.lines.push_back(std::move(line));
  }
  return kept.lines;
}

void EditingSession::showSelection() {
  // Cheap enough for every frame: the selection changes without a plan revision.
  const Selection& selected = context_.selection;
  for (const ShownBone& shown : shown_)
    scene_.meshes[shown.sceneMesh].highlight = shown.object == selected.object ? render::Highlight::Selected : render::Highlight::None;
  for (std::size_t k = 0; k < shownPlanes_.size() && k < scene_.planes.size(); ++k) {
    const bool chosen = shownPlanes_[k] == selected.entity;
    // Still the planes' blue, brighter (the yellow curve on the bone must stand out against it).
    scene_.planes[k].colour = chosen ? glm::vec3(0.45f, 0.9f, 1.0f) : glm::vec3(0.3f, 0.75f, 1.0f);
    scene_.planes[k].opacity = chosen ? 0.4f : 0.25f;
  }
  for (std::size_t k = 0; k < shownPaths_.size() && k < scene_.polylines.size(); ++k)
    scene_.polylines[k].width = shownPaths_[k] == selected.entity ? 5.0f : 3.0f;
  const auto refs = context_.markersOfObject.find(kMarkersObject);
  if (refs == context_.markersOfObject.end()) return;
  for (std::size_t k = 0; k < refs->second.size() && k < scene_.markers.size(); ++k) {
    const bool chosen = refs->second[k].design == selected.entity && refs->second[k].marker == selected.marker;
    scene_.markers[k].radius = chosen ? 1.8f : 1.0f;
  }
}

void EditingSession::select(const std::string& id) {
  Selection& selected = context_.selection;
  selected = {};
  const Entity* entity = history_.plan().findEntity(id);
  if (!entity) return;
  selected.entity = id;
  if (!std::holds_alternative<BoneSegmentEntity>(*entity)) return;
  for (const ShownBone& shown : shown_)
    if (const auto named = context_.entityOfObject.find(shown.object); named != context_.entityOfObject.end() && named->second == id)
      selectSceneMesh(shown.sceneMesh);
}

void EditingSession::selectSceneMesh(std::size_t sceneMesh) {
  for (const ShownBone& shown : shown_) {
    if (shown.sceneMesh != sceneMesh) continue;
    const TriMesh& mesh = shown.surface->mesh();
    Selection selected;
    selected.object = shown.object;
    selected.pointOnObject = 0.5 * (mesh.V.colwise().minCoeff() + mesh.V.colwise().maxCoeff()).transpose();
    if (const auto named = context_.entityOfObject.find(shown.object); named != context_.entityOfObject.end()) selected.entity = named->second;
    context_.selection = selected;
  }
}

std::optional<std::size_t> EditingSession::sceneMeshOf(ObjectId object) const {
  for (const ShownBone& shown : shown_)
    if (shown.object == object) return shown.sceneMesh;
  return std::nullopt;
}

render::Scene& EditingSession::scene() {
  // A drag moves the index itself; undo, redo and other edits are caught up with here, and a change
  // of the cuts cuts the bone again once no drag is running (a plane dragged would cut every frame).
  if (history_.revision() != shownRevision_) {
    if (!history_.dragging() && cutsOfPlan() != builtCuts_) {
      try {
        rebuild();
      } catch (const Error& error) {
        history_.undo();
        rebuild();
        notice_ = fmt::format("not cut: {} (the change is undone)", error.what());
      }
    } else {
      syncWithPlan();
    }
  }
  if (preview_) showPreview(preview_->take());
  if (platePreview_) showPlate(platePreview_->take());
  showSelection();
  return scene_;
}

void EditingSession::save() {
  savePlan(history_.plan(), planFile_);
  std::filesystem::remove(autosavePath(planFile_));
}

}  // namespace calvaria::interaction
