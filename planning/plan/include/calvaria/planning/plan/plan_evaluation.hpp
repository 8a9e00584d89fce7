#pragma once
// One evaluation of a plan: from its entities to what its products are made of. An osteotomy's bone
// cut into segments, each segment named by the plan's bone_segment entities under one rule; a strip
// template on its segment; an implant design; each with where the plan moves it. `calvaria run`,
// the editing session, the plan scene and the headset all ask this, so that a plan means one thing
// wherever it is opened.
//
// Each result is kept with the value of what it was made from (the mesh, the planes and paths, the
// entity's fields) and made again only when that value changes: an edit that moves a segment moves
// it, one that drags a plane cuts again, and one that touches neither costs nothing.

#include <Eigen/Geometry>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "calvaria/planning/ct/outer_bone_surface.hpp"
#include "calvaria/planning/cutting/bone_cut.hpp"
#include "calvaria/planning/implant/defect.hpp"
#include "calvaria/planning/implant/implant_design.hpp"
#include "calvaria/planning/plan/osteotomy_cuts.hpp"
#include "calvaria/planning/plan/plan.hpp"
#include "calvaria/planning/plan/segment_template.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"
#include "calvaria/planning/volume/mesh_from_volume.hpp"

namespace calvaria {

// Which bone_segment entity each segment of an osteotomy is: the one whose seed lies inside it.
// `segments[k]` is the k-th segment; with `moved`, each is where its entity moves it (the files a
// run wrote) and each seed is tested where it moves too. Null where no entity names the segment.
// Throws Error naming both entities when two seeds lie in one segment, and naming the entity when
// its seed lies in no segment.
std::vector<const BoneSegmentEntity*> segmentEntities(const Plan& plan, const OsteotomyProduct& osteotomy,
                                                      std::span<const SurfaceIndex* const> segments, bool moved = false);

// A segment of an osteotomy, where the cut left it.
struct EvaluatedSegment {
  std::size_t number = 0;                     // from 1, largest first, as segmentFileName numbers the files
  const TriMesh* mesh = nullptr;              // closed, outward; lives as long as the evaluation's cut
  std::shared_ptr<const SurfaceIndex> index;  // of mesh
  const BoneSegmentEntity* entity = nullptr;  // in the plan evaluated; null: a piece no entity names yet
  Eigen::Isometry3d pose() const { return entity ? entity->pose() : Eigen::Isometry3d::Identity(); }
};

struct EvaluatedOsteotomy {
  const OsteotomyProduct* product = nullptr;  // in the plan evaluated
  std::shared_ptr<const TriMesh> bone;        // what was cut
  OsteotomyCuts cuts;
  std::shared_ptr<const BoneCut> cut;         // its figures; the segments' meshes
  std::vector<EvaluatedSegment> segments;
  const EvaluatedSegment* segmentOf(const std::string& entityId) const;  // null: none is that entity's
};

// A strip_template entity's template on its segment, and where the plan moves it with the segment.
struct EvaluatedTemplate {
  std::shared_ptr<const SegmentTemplate> made;  // laid out on the segment where the cut left it
  std::size_t segmentNumber = 0;                // in its osteotomy, from 1
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

// How a mesh_from_volume product meshes `volume`: its fields, the threshold by the volume's units
// where the product gives none.
MeshFromVolumeOptions meshFromVolumeOptions(const MeshFromVolumeProduct& product, const Volume& volume);

class PlanEvaluation {
 public:
  // Input files are found beside `planFile`.
  explicit PlanEvaluation(std::filesystem::path planFile);

  // A mesh input of the plan (read once), or the mesh an earlier product made (made()).
  std::shared_ptr<const TriMesh> mesh(const Plan& plan, const std::string& id);
  // What a product of a run made, for the products after it: a mesh under the product's id, a
  // defect with the bone it removed.
  void made(const std::string& productId, TriMesh mesh);
  void made(const std::string& productId, DefectResult defect);
  // The surface a mesh_from_volume product makes, meshed here once (not written) unless a run made
  // it: what the editing session shows of a plan whose bone comes from a scan.
  std::shared_ptr<const TriMesh> surface(const Plan& plan, const MeshFromVolumeProduct& product);
  // The outer table an outer_surface product makes, from its volume's slices or its mesh resliced, and
  // its triangles kept for the templates laid on it (made here once unless a run made it).
  OuterBoneSurface outerBoneSurfaceOf(const Plan& plan, const OuterSurfaceProduct& product,
                                      const std::function<void(double, const char*)>& progress = {});
  std::shared_ptr<const TriMesh> outerSurface(const Plan& plan, const OuterSurfaceProduct& product);
  // The defect a defect product made (the skull with the hole, the removed bone); throws Error when
  // it has not been made.
  const DefectResult& defect(const std::string& productId) const;

  // The osteotomy cut and its segments named. Throws Error (the cut cannot be made; a seed in no
  // segment, or two in one) naming the osteotomy. What it returns points into the plan and stays
  // valid until the next call for the same osteotomy.
  const EvaluatedOsteotomy& osteotomy(const Plan& plan, const OsteotomyProduct& product);
  // Cuts to evaluate osteotomies with in place of the plan's own, by osteotomy id: the editing
  // session holds the cuts its segments were made with, so that a plane being dragged is not cut
  // again every frame (the segments are named by the plan as it is all the same).
  void holdCuts(std::map<std::string, OsteotomyCuts> cuts) { heldCuts_ = std::move(cuts); }
  // The template on its segment. Throws Error naming the template and its segment.
  EvaluatedTemplate stripTemplate(const Plan& plan, const StripTemplateEntity& entity);
  // The implant of an implant_design entity, on the skull it names.
  std::shared_ptr<const ImplantDesign> implant(const Plan& plan, const ImplantDesignEntity& entity);

 private:
  struct CutEntry {
    std::shared_ptr<const TriMesh> bone;
    OsteotomyCuts cuts;
    std::shared_ptr<const BoneCut> cut;
    std::vector<std::shared_ptr<const SurfaceIndex>> indexes;
  };
  struct TemplateEntry {
    std::shared_ptr<const BoneCut> cut;
    std::size_t segment = 0;
    StripTemplateEntity entity;  // its fields as laid out; the id, name and references aside
    std::shared_ptr<const SegmentTemplate> made;
    std::string problem;  // why it could not be made, when it could not
  };
  struct ImplantEntry {
    std::shared_ptr<const TriMesh> skull;
    ImplantDesignEntity entity;  // its fields as designed; the id and name aside
    std::shared_ptr<const ImplantDesign> design;
  };

  std::filesystem::path planFile_;
  std::map<std::string, OsteotomyCuts> heldCuts_;
  std::map<std::string, std::pair<std::filesystem::path, std::shared_ptr<const TriMesh>>> inputs_;  // by id, with the file read
  std::map<std::string, std::shared_ptr<const TriMesh>> madeMeshes_;
  std::map<std::string, std::shared_ptr<const DefectResult>> defects_;
  std::map<std::string, CutEntry> cuts_;               // by osteotomy id, the latest
  std::map<std::string, EvaluatedOsteotomy> osteotomies_;
  std::map<std::string, TemplateEntry> templates_;     // by strip_template id, the latest
  std::map<std::string, ImplantEntry> implants_;       // by implant_design id, the latest
};

}  // namespace calvaria
