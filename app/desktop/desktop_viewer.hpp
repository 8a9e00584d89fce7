#pragma once
// `calvaria view`: a window on meshes, a plan's products, or a plan open for editing, and its frame
// loop. Each frame takes the window's mouse and keys (or a script's), lets the panels and the tools
// act on them, moves the camera, and draws the scene with the tools' overlays and the panels.

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "calvaria/interaction/editing_session.hpp"
#include "calvaria/planning/spatial/scene_index.hpp"
#include "calvaria/renderer/desktop_window.hpp"
#include "calvaria/renderer/gpu_context.hpp"
#include "calvaria/renderer/window_target.hpp"
#include "calvaria/scene/camera.hpp"
#include "command_keys.hpp"
#include "editing_controls.hpp"
#include "minimise_check.hpp"
#include "planning_panel.hpp"
#include "view_script.hpp"
#include "viewer_panel.hpp"

struct ImGuiContext;

namespace calvaria::app {

// What `calvaria view` was asked for on the command line.
struct ViewOptions {
  std::vector<std::string> inputs;  // meshes, or one plan
  std::string view = "anterior", size = "1280x960", products, screenshot, resizeTo, scriptFile;
  std::string ct;                   // the CT whose slices the panel shows (default: the plan's volume input)
  std::vector<std::string> slices;  // slices shown from the start: axial, coronal, sagittal, or AXIS:MM
  std::string window;               // bone, soft-tissue, brain, mask or CENTRE,WIDTH
  int frames = 0, minimiseAfter = 0;
  bool noVsync = false, hidePanel = false, recover = false;
  bool sliceViews = false;          // the three 2D slice views from the start
  std::string deviationFrom;        // colour the one mesh input by its deviation from this surface
  bool deviationAlign = false;      // ICP the mesh onto it first
};

class DesktopViewer {
 public:
  // Opens what the options name (a plan alone for editing), then the window. Throws Error for bad
  // input or no display, before any window opens where it can.
  explicit DesktopViewer(ViewOptions options);
  ~DesktopViewer();
  DesktopViewer(const DesktopViewer&) = delete;
  DesktopViewer& operator=(const DesktopViewer&) = delete;

  // Frames until the window closes, the user quits, or --frames or the script ends; then the checks
  // (validation, --minimise-after) and --screenshot.
  void run();

 private:
  enum class Turn { Drawn, Skipped, Close };
  Turn frame();  // one turn of the loop
  render::Scene& currentScene() { return session_ ? session_->scene() : looked_; }
  void openCt();  // the CT of --ct or of the plan, for the panel's slices
  // File ▸ Open or a drop: a plan, meshes, a scan (see opened_files.hpp) replace what is shown; the
  // panel says what was opened or why not. `aspect`: the picture's, to fit the camera to.
  void open(const std::vector<std::string>& paths, float aspect);
  std::optional<glm::vec3> boneUnderMouse(const render::WindowInput& input, float pixelsWide, float pixelsHigh) const;
  // A left click that did not drag, on the bone in 3D: the CT views' crosshair goes there.
  void crosshairToClickedBone(const render::WindowInput& input, float pixelsWide, float pixelsHigh);

  ViewOptions options_;
  std::optional<std::pair<int, int>> resized_;
  std::optional<ViewScript> script_;
  // A plan alone opens for editing; meshes, or a plan's products, are for looking at.
  std::unique_ptr<interaction::EditingSession> session_;
  std::optional<EditingControls> controls_;
  render::Scene looked_;
  mutable std::unique_ptr<SceneIndex> lookedIndex_;  // what the mouse picks in `looked_`, made at the first pick
  // Destroyed in reverse: the window's target, the GPU, then the window.
  std::optional<render::DesktopWindow> window_;
  std::unique_ptr<render::GpuContext> gpu_;
  std::unique_ptr<render::WindowTarget> target_;
  render::Bounds bounds_;
  render::OrbitCamera camera_;
  ImGuiContext* ui_ = nullptr;
  ViewerPanelState panel_;
  PlanningPanelState planning_;
  CommandKeys commandKeys_;
  std::optional<glm::vec3> orbitAnchor_;  // the bone under the mouse where the orbit began
  bool orbiting_ = false;
  double pressX_ = 0.0, pressY_ = 0.0;     // where the left button went down
  int drawn_ = 0;
  MinimiseCheck minimiseCheck_{0};
  std::chrono::steady_clock::time_point lastFrame_;
};

}  // namespace calvaria::app
