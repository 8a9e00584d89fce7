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
#include <vector>

#include "calvaria/interaction/scene.hpp"
#include "calvaria/interaction/tool.hpp"

namespace calvaria::interaction {

// The colour the viewer draws a marker kind in (the renderer's golden images use the same four).
glm::vec3 markerColour(MarkerKind kind, MarkerSide side);

// The index object that holds every marker's ball.
inline constexpr ObjectId kMarkersObject = ~ObjectId(0);

class EditingSession {
 public:
  // Reads the mesh inputs and cuts the osteotomies (whose inputs must be mesh inputs). Pieces no
  // bone_segment entity names can be grabbed all the same: the first move names them. Throws Error
  // naming what cannot be read or cut.
  EditingSession(const std::filesystem::path& planFile, Plan plan);

  // Cuts the bone along a cutting plane or a cut path of the plan, as one undo step: it joins the
  // plan's osteotomy of the first mesh input (one is made, with a 1 mm kerf, when there is none).
  // Returns false (and changes nothing) when it is already cut, there is no mesh to cut, or the cut
  // cannot be made (cutProblem() says why: a path the saw cannot follow, a kerf of 0 on a path).
  bool cutAlong(const std::string& cuttingPlaneOrPath);
  const std::string& cutProblem() const { return cutProblem_; }

  PlanHistory& history() { return history_; }
  ToolContext& toolContext() { return context_; }
  const SceneIndex& index() const { return index_; }

  // The Scene with every segment where the current plan puts it, the plan's cutting planes and cut
  // paths as overlays. Also moves the index's objects after an undo or redo.
  render::Scene& scene();

  // Writes the plan to its file, atomically, and drops the autosave.
  void save();

 private:
  struct ShownSegment {
    ObjectId object = 0;
    std::size_t sceneMesh = 0;
  };
  void syncWithPlan();
  render::Polyline pathOnBone(const CutPathEntity& path) const;
  void showMarkers();
  void showMeasurements();
  void rebuild();                     // the bone and its segments, from the plan's osteotomies
  std::string cutSignature() const;  // what the segments depend on: the osteotomies and their planes

  std::filesystem::path planFile_;
  PlanHistory history_;
  SceneIndex index_;
  ToolContext context_;
  render::Scene scene_;
  std::vector<ShownSegment> segments_;
  std::uint64_t shownRevision_ = 0;
  std::string builtSignature_;
  std::string cutProblem_;
  std::map<std::string, TriMesh> inputMeshes_;  // read once
};

}  // namespace calvaria::interaction
