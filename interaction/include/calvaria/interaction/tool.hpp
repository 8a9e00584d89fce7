#pragma once
// A tool is a state machine over pointer events (hover, press, drag, release) that edits the plan
// through its history and picks through the scene index. The desktop and the headset drive the same
// tools; the viewer draws what a tool reports (its points, its status line).

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "calvaria/interaction/plan_history.hpp"
#include "calvaria/interaction/pointer_event.hpp"
#include "calvaria/planning/spatial/scene_index.hpp"
#include "calvaria/scene/scene.hpp"

namespace calvaria::interaction {

// A piece an osteotomy cut that no bone_segment entity names yet: the move tool names it (with this
// seed) in the same step that first moves it.
struct UnnamedSegment {
  std::string osteotomy;
  Eigen::Vector3d seed = Eigen::Vector3d::Zero();
};

// An implant marker that a sphere of the index shows.
struct MarkerRef {
  std::string design;  // id of the implant_design entity
  std::string marker;  // the marker's id in it
};

// What the user has selected, by a click or in the panel's list: an object of the index (a bone
// segment or an uncut bone) and the point on it clicked (in the object's own, unmoved coordinates:
// where a move's pivot goes), a plan entity (a segment, a cutting plane, a path, a measurement), or
// one marker of an implant design. Empty fields: none of that.
struct Selection {
  ObjectId object = 0;
  std::optional<Eigen::Vector3d> pointOnObject;
  std::string entity;  // plan entity id; for a marker, its implant design's
  std::string marker;  // the marker's id in that design
  bool empty() const { return object == 0 && entity.empty(); }
};

struct ToolContext {
  PlanHistory& history;
  SceneIndex& index;
  // The plan entity each index object shows (a bone segment's id), for the tools that edit it.
  std::map<ObjectId, std::string> entityOfObject;
  std::map<ObjectId, UnnamedSegment> unnamedSegments;
  // The markers each sphere object of the index shows, one per sphere, in the spheres' order.
  std::map<ObjectId, std::vector<MarkerRef>> markersOfObject;
  Selection selection;
};

// The marker a ray meets: a marker lies on the bone, half sunk, so it counts as met when its ball
// is met first, or within its own size of the bone beside it. nullopt: none.
std::optional<MarkerRef> markerUnderRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, const ToolContext& context);

// The plan entity of kind T with this id; null when there is none (or it is of another kind).
template <typename T, typename P>
auto* entityNamed(P& plan, const std::string& id) {
  using Found = std::conditional_t<std::is_const_v<P>, const T, T>;
  for (auto& entity : plan.entities)
    if (Found* found = std::get_if<T>(&entity); found && found->id == id) return found;
  return static_cast<Found*>(nullptr);
}

// Where the plan puts an index object: its bone_segment's pose; identity for a piece no entity
// names yet and for an uncut bone.
Eigen::Isometry3d poseOfObject(ObjectId object, const ToolContext& context);

class Tool {
 public:
  virtual ~Tool() = default;
  virtual std::string_view name() const = 0;
  virtual void handle(const PointerEvent& event, ToolContext& context) = 0;
  // Escape: drops what is half done (a drag is undone, collected points are forgotten).
  virtual void cancel(ToolContext& context) = 0;
  // One line for the status bar: what the tool wants next, or what it just did.
  const std::string& status() const { return status_; }

  // What the desktop and the headset ask of every tool; a tool that has none of it keeps these.
  // Enter: completes what the tool collects (a plane from its points, an open cut path, a strip).
  // The id of the entity it made, when it made one.
  virtual std::optional<std::string> finish(ToolContext&) { return std::nullopt; }
  // The points it has collected so far, drawn over the bone; joined: as a line too, in order.
  struct CollectedPoints {
    std::vector<Eigen::Vector3d> points;
    bool joined = false;
  };
  virtual CollectedPoints collectedPoints(const ToolContext&) const { return {}; }
  // Its gizmo (nullopt: none), and the gizmo's arrow length in mm (the viewer keeps it a fixed
  // share of the view).
  virtual std::optional<render::Gizmo> gizmo(const ToolContext&) const { return std::nullopt; }
  virtual void setGizmoSize(double) {}
  // Whether the object under the pointer lights up: the tool takes whole objects, not points.
  virtual bool takesObjects() const { return false; }
  // The status bar's line while it is active: status(), or more where the tool has more to say.
  virtual std::string statusLine(const ToolContext&) const { return status_; }

 protected:
  // Where a primary-button press meets the objects on `layers`; nullopt for any other event, and
  // for a press that meets nothing (the status then says so).
  std::optional<PickResult> clickedOn(const PointerEvent& event, const ToolContext& context, LayerMask layers) {
    if (event.action != PointerAction::Press || (event.buttons & button::kPrimary) == 0) return std::nullopt;
    std::optional<PickResult> hit = context.index.pick(event.origin, event.direction, layers);
    if (!hit) status_ = "no bone under the pointer";
    return hit;
  }

  std::string status_;
};

}  // namespace calvaria::interaction
