#pragma once
// The viewer's editing tools for a plan: a palette (n navigate, v select, m move segment with its
// gizmo, c cutting plane by three points, p cutting plane perpendicular to the bone, Enter fits it,
// t adjusts the selected cutting plane with its gizmo, l cut path drawn on the
// bone (click the first point again to close it, Enter to leave it open), k cuts the bone along the
// newest plane or path; e edge markers, s surface markers, i the implant's outside or inside,
// Ctrl+click deletes a marker; u takes the implant preview's proposed markers into the plan; d measures a distance, a an angle, g the distance to the nearest
// reference point; x, y, z the move's axis, r rotate or translate), the left mouse button driving the active tool through pointer events,
// undo, redo and save, and a status bar saying what the tool wants and what is under the pointer.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "calvaria/interaction/adjust_plane_tool.hpp"
#include "calvaria/interaction/cut_path_tool.hpp"
#include "calvaria/interaction/cutting_plane_tool.hpp"
#include "calvaria/interaction/editing_session.hpp"
#include "calvaria/interaction/marker_tool.hpp"
#include "calvaria/interaction/measure_tool.hpp"
#include "calvaria/interaction/move_segment_tool.hpp"
#include "calvaria/interaction/plate_parameters.hpp"
#include "calvaria/interaction/screw_tool.hpp"
#include "calvaria/interaction/select_tool.hpp"
#include "calvaria/interaction/template_tool.hpp"
#include "calvaria/renderer/desktop_window.hpp"

namespace calvaria::app {

// What this frame asks of the plan besides pointer and keys (Ctrl+Z, Ctrl+Shift+Z or Ctrl+Y, Ctrl+S).
// A parameter of the plan's first plate product changed: by steps of its range (the headset's
// buttons) or to a value (scripts); one undo step each.
struct PlateChange {
  interaction::PlateParameter parameter = interaction::PlateParameter::Overlap;
  int steps = 0;
  std::optional<double> mm;  // instead of the steps; none with no steps: off
};

struct EditCommands {
  bool undo = false, redo = false, save = false;
  bool waitForImplant = false;  // scripts only: wait for the implant preview
  bool waitForPlate = false;    // scripts only: wait for the plate preview
  bool proposePlateOutline = false;  // the plate's outline as a closed cut path (EditingSession::proposePlateOutline)
  bool takeProposedScrews = false;   // the plate's proposed screw holes, to move one by one (EditingSession::takeProposedScrews)
  std::vector<PlateChange> plateChanges;
};

class EditingControls {
 public:
  explicit EditingControls(interaction::EditingSession& session);

  // This frame's input. Returns true when the left button belongs to a tool (the camera must not
  // orbit with it).
  bool handle(const render::WindowInput& input, const EditCommands& commands, const render::CameraView& camera, int width, int height);
  // The parts of handle() that are not the mouse, for the headset: undo, redo, save.
  void apply(const EditCommands& commands);
  // Keeps the gizmo a fixed share of what `camera` sees.
  void sizeGizmoFor(const render::CameraView& camera);
  // A pointer event from any source (the mouse, a controller's ray): what is under it (for the
  // status line and the highlight), then the active tool. True when a tool took it.
  bool pointer(const interaction::PointerEvent& event);
  // Where the last pointer met the bone (the headset draws its ray to there).
  const std::optional<Eigen::Vector3d>& pointerOnBone() const { return hoverPoint_; }
  // The status line: the tool's words, what is under the pointer, the last message.
  std::string statusLine() const;
  // What the active tool shows, drawn into this frame's copy of the scene: the points it has
  // collected, its gizmo, and the object under the pointer highlighted.
  void addToolOverlays(render::Scene& scene) const;
  // Between ImGui::NewFrame() and ImGui::Render(): the status bar along the bottom.
  void drawStatusBar(float width, float height) const;

  std::string_view activeTool() const { return tool_ ? tool_->name() : std::string_view("navigate"); }
  // What a key does (the palette's buttons press the same keys).
  void choose(char key);
  // A line for the status bar, from the panel.
  void say(std::string message) { message_ = std::move(message); }

 private:
  std::optional<render::Gizmo> toolGizmo() const;
  void changePlate(const PlateChange& change);

  interaction::EditingSession& session_;
  std::unique_ptr<interaction::Tool> tool_;  // null: navigate
  interaction::MoveMode moveMode_ = interaction::MoveMode::Translate;
  Eigen::Vector3d moveAxis_ = Eigen::Vector3d::UnitX();
  MarkerSide markerSide_ = MarkerSide::Outside;
  bool leftWasDown_ = false;
  std::optional<ObjectId> hovered_;
  std::optional<Eigen::Vector3d> hoverPoint_;
  std::string underPointer_, message_;
};

}  // namespace calvaria::app
