#pragma once
// A plan open for editing (on the desktop, later in the headset): its history, the bone it shows,
// the scene index the tools pick through, and the Scene the renderer draws, kept in step with the
// plan. The bone is the plan's mesh inputs; an osteotomy's input is shown as its segments, cut here
// from the plan (unmoved) and each placed by its bone_segment pose, so that moving a segment, or
// undoing the move, changes only a transform.

#include <filesystem>
#include <string>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "calvaria/interaction/implant_preview.hpp"
#include "calvaria/interaction/plate_preview.hpp"
#include "calvaria/scene/scene.hpp"
#include "calvaria/interaction/tool.hpp"
#include "calvaria/planning/plan/plan_evaluation.hpp"
#include "calvaria/planning/strip_template/strip_template.hpp"
#include "calvaria/planning/strip_template/template_unfolding.hpp"

namespace calvaria::interaction {

// The colour the viewer draws a marker kind in (the renderer's golden images use the same four).
glm::vec3 markerColour(MarkerKind kind, MarkerSide side);

// The index object that holds every marker's ball, and the implant preview's template surface
// (surface markers go onto it inside the defect).
inline constexpr ObjectId kMarkersObject = ~ObjectId(0);
inline constexpr ObjectId kTemplateObject = ~ObjectId(0) - 1;

// The product whose surface a plan without mesh inputs is edited on (a plan made from a scan by
// `calvaria new`): its first mesh_from_volume product; null when the plan has a mesh input or none.
const MeshFromVolumeProduct* scanSurfaceOf(const Plan& plan);

inline constexpr double kProposedOutlineSpacingMm = 5.0;

class EditingSession {
 public:
  // Reads the mesh inputs (or, for a plan from a scan, meshes its scanSurfaceOf) and cuts the
  // osteotomies (whose inputs must be those meshes). Pieces no bone_segment entity names can be
  // grabbed all the same: the first move names them. Throws Error naming what cannot be read or cut.
  EditingSession(const std::filesystem::path& planFile, Plan plan);

  // Cuts the bone along a cutting plane or a cut path of the plan, as one undo step: it joins the
  // plan's osteotomy of the first mesh input (one is made, with a 1 mm kerf, when there is none).
  // Returns false (and changes nothing) when it is already cut, there is no mesh to cut, or the cut
  // cannot be made (cutProblem() says why: a path the saw cannot follow, a kerf of 0 on a path).
  bool cutAlong(const std::string& cuttingPlaneOrPath);
  const std::string& cutProblem() const { return cutProblem_; }

  PlanHistory& history() { return history_; }
  const std::filesystem::path& planFile() const { return planFile_; }
  ToolContext& toolContext() { return context_; }
  const SceneIndex& index() const { return index_; }

  // The Scene with every segment where the current plan puts it, the plan's cutting planes with the
  // curves they draw on the bone, its cut paths, markers and measurements, and the selection
  // highlighted. Also moves the index's objects after an undo or redo, and cuts the bone again when
  // the cuts changed (after a drag, not during it). When that cut cannot be made the change is
  // undone and cutProblem() says why.
  render::Scene& scene();

  // Selects a plan entity (from the panel's list): a bone segment with the middle of its bounding
  // box as the pivot, or any other entity by its id. Unknown ids select nothing.
  void select(const std::string& entity);
  // Selects what a scene mesh shows (a segment, a piece, an uncut bone), pivot as select() does.
  void selectSceneMesh(std::size_t sceneMesh);
  // The scene mesh that shows an index object (a segment or an uncut bone).
  std::optional<std::size_t> sceneMeshOf(ObjectId object) const;

  // The implant of the plan's first implant design, made again in the background whenever its
  // markers or parameters change and drawn see-through when done: what it is doing, or how the
  // last design went (its time, volume, markers) or why it could not be made.
  const std::string& previewStatus() const { return previewStatus_; }
  // Blocks until the design asked for by the plan as it is now is done and shown (tests).
  void waitForPreview();
  // Puts the markers of the design last shown into the plan's implant design, with ids, and the
  // defect centre and symmetry plane it used, as one step: a design that proposed its own markers
  // then has markers to move one by one. False when no design is shown or its design has markers.
  bool takeProposedMarkers();
  // The outline of the plan's plate over the design last shown, as the plate's defaults draw it (the
  // defect grown by its overlap), as a closed cut path on the bone with a point every
  // kProposedOutlineSpacingMm, made that plate product's outline: a curve to move point by point.
  // One step. The new path's id, or nullopt (plateProblem() says why: no plate product over the
  // design shown, no design shown yet, the plate refused).
  std::optional<std::string> proposePlateOutline();
  const std::string& plateProblem() const { return plateProblem_; }
  // The plate of the plan's first plate product over the design shown, made again in the background
  // whenever its parameters, its outline or the design change, and drawn see-through over the bone
  // when done: what it is doing, how the last plate went (its time, overlap, gap, holes) or why it
  // could not be made; empty when the plan has no plate over the design shown.
  const std::string& plateStatus() const { return plateStatus_; }
  // The plate shown; nullopt when none is (none asked for, or the last one asked for was refused).
  const std::optional<CranioplastyPlate>& shownPlate() const { return shownPlate_; }
  // Blocks until the plate the plan asks for as it is now is done and shown (tests, scripts).
  void waitForPlate();
  // The screw holes of the plate shown, proposed every N mm along its overlap, into its plate
  // product as holes picked one by one (each on the bone under it), its spacing dropped: one step,
  // after which the screw tool moves them one by one. False (plateProblem() says why) when the plate
  // shown has no proposed holes.
  bool takeProposedScrews();

  // What the session did on its own since it was last asked (a change undone because the bone
  // could not be cut after it), for the status bar; empty when nothing.
  std::string takeNotice() { return std::exchange(notice_, {}); }

  // Writes the plan to its file, atomically, and drops the autosave.
  void save();

  // A strip template as the plan lays it out now, on its segment: its strips (where the cut left the
  // segment) and flat pattern, or why it cannot be made (which point, which strip).
  struct TemplateView {
    std::optional<StripTemplate> strips;
    std::optional<FlatPattern> pattern;
    std::string problem;
  };
  // nullptr: no strip_template entity of that id.
  const TemplateView* templateView(const std::string& entity);

 private:
  // A segment of an osteotomy, or a bone no osteotomy cuts, as drawn and as picked.
  struct ShownBone {
    ObjectId object = 0;
    std::size_t sceneMesh = 0;
    std::shared_ptr<const SurfaceIndex> surface;
  };
  // A cutting plane's curves on the bone, kept while neither the plane nor the bone moves.
  struct PlaneCurves {
    std::string signature;
    std::vector<render::Polyline> lines;
  };
  void syncWithPlan();
  render::Polyline pathOnBone(const CutPathEntity& path) const;
  const std::vector<render::Polyline>& curvesOnBone(const CuttingPlaneEntity& plane);
  void showMarkers();
  void showMeasurements();
  void showTemplates();
  void showSelection();
  void askForPreview();
  void showPreview(std::optional<PreviewResult> result);
  void askForPlate();
  void showPlate(std::optional<PlatePreviewResult> result);
  // Puts `shown` into the scene at `slot` (appended the first time), keeping the visibility and
  // opacity the panel gave the one it replaces.
  void showInSlot(render::SceneMesh shown, std::optional<std::size_t>& slot);
  void rebuild();  // the bone and its segments, from the plan's osteotomies
  // What the segments depend on: each osteotomy's input and its planes, paths and kerf.
  struct CutOf {
    std::string osteotomy, input;
    OsteotomyCuts cuts;
    bool operator==(const CutOf&) const = default;
  };
  std::vector<CutOf> cutsOfPlan() const;

  std::filesystem::path planFile_;
  PlanHistory history_;
  PlanEvaluation evaluation_;  // the segments and templates, as the products make them
  SceneIndex index_;
  ToolContext context_;
  render::Scene scene_;
  std::vector<ShownBone> shown_;
  std::vector<std::string> shownPlanes_;  // the cutting plane entity of each scene plane
  std::vector<std::string> shownPaths_;   // the cut path entity of each of the first scene polylines
  std::map<std::string, PlaneCurves> planeCurves_;
  struct ShownTemplate {
    std::shared_ptr<const SegmentTemplate> made;  // as the evaluation laid it out
    TemplateView view;
  };
  std::map<std::string, ShownTemplate> templates_;
  std::string notice_;
  std::uint64_t shownRevision_ = 0;
  std::vector<CutOf> builtCuts_;  // what the segments shown were cut by
  std::string cutProblem_;
  std::string plateProblem_;
  std::map<std::string, std::shared_ptr<const TriMesh>> inputMeshes_;  // read once
  std::unique_ptr<ImplantPreview> preview_;  // made for the first design
  std::optional<ImplantDesignEntity> previewAsked_;  // the design last asked for, as the plan had it
  std::string previewStatus_;
  std::uint64_t previewRequest_ = 0, previewShown_ = 0;  // the last asked for, the last shown
  std::optional<render::SceneMesh> previewMesh_;
  std::optional<ImplantDesign> previewDesign_;  // the design shown
  std::string previewDesignOf_;                 // its implant_design entity
  std::string previewRequestOf_;                // the entity of the design asked for last
  std::optional<std::size_t> previewSceneMesh_;
  std::uint64_t previewDesignRequest_ = 0;      // the request previewDesign_ answered
  std::shared_ptr<const TriMesh> previewOuterSurface_;  // its outer surface across the defect, for the plate
  // What the plate shown depends on: the product, its outline's points, the design it spans.
  struct PlateAsked {
    PlateProduct product;
    std::vector<Eigen::Vector3d> outline;
    std::uint64_t design = 0;
    bool operator==(const PlateAsked&) const = default;
  };
  std::unique_ptr<PlatePreview> platePreview_;
  std::optional<PlateAsked> plateAsked_;
  std::string plateStatus_;
  std::uint64_t plateRequest_ = 0, plateShown_ = 0;
  std::optional<render::SceneMesh> plateMesh_;
  std::optional<std::size_t> plateSceneMesh_;
  std::optional<CranioplastyPlate> shownPlate_;
};

}  // namespace calvaria::interaction
