#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <GLFW/glfw3.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "calvaria/scene/camera.hpp"
#include "calvaria/interaction/editing_session.hpp"
#include "calvaria/interaction/plan_scene.hpp"
#include "calvaria/interaction/pointer_ray.hpp"
#include "calvaria/interaction/render_interop.hpp"
#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "calvaria/renderer/desktop_window.hpp"
#include "calvaria/renderer/gpu_context.hpp"
#include "calvaria/renderer/render_error.hpp"
#include "calvaria/renderer/window_target.hpp"
#include "commands.hpp"
#include "editing_controls.hpp"
#include "planning_panel.hpp"
#include "picture_inputs.hpp"
#include "view_script.hpp"
#include "viewer_panel.hpp"

namespace calvaria::app {
namespace {

// The viewer's mouse and keys: left drag orbits, right or middle drag pans, the wheel zooms; 1-6 the
// anatomical views (anterior, posterior, left, right, superior, inferior), o orthographic, f fit,
// h hides the panel, Esc or q closes.
// `anchor` is the bone picked under the mouse where the drag began (or, for the wheel, now): the
// camera orbits about it and zooms toward it; without one, about the pivot.
void navigate(render::OrbitCamera& camera, const render::WindowInput& input, const render::Bounds& bounds, float pixelsWide,
              float pixelsHigh, const std::optional<glm::vec3>& orbitAnchor, const std::optional<glm::vec3>& zoomAnchor) {
  if (input.left) {
    if (orbitAnchor) camera.orbitAbout(*orbitAnchor, float(input.dragX) * 0.01f, float(input.dragY) * 0.01f);
    else camera.orbit(float(input.dragX) * 0.01f, float(input.dragY) * 0.01f);
  }
  if (input.right || input.middle) {
    const float millimetresPerPixel = 2.0f * camera.distance() * std::tan(0.5f * glm::radians(30.0f)) / pixelsHigh;
    camera.pan(glm::vec2(-float(input.dragX), float(input.dragY)) * millimetresPerPixel);
  }
  if (input.scroll != 0.0) {
    if (zoomAnchor) camera.zoomToward(*zoomAnchor, std::pow(1.1f, float(input.scroll)));
    else camera.zoom(std::pow(1.1f, float(input.scroll)));
  }
  for (const char key : input.typed) {
    if (key >= '1' && key <= '6') {
      camera.setView(static_cast<render::AnatomicalView>(key - '1'));
      camera.fitTo(bounds, pixelsWide / pixelsHigh);
    }
    if (key == 'o') camera.setOrthographic(!camera.orthographic());
    if (key == 'f') camera.fitTo(bounds, pixelsWide / pixelsHigh);
  }
}

// Ctrl+Z undo, Ctrl+Shift+Z or Ctrl+Y redo, Ctrl+S save, each once per key press.
class CommandKeys {
 public:
  EditCommands take(GLFWwindow* window) {
    const bool control = glfwGetKey(window, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS || glfwGetKey(window, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
    const bool shift = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    const bool z = pressedNow(window, GLFW_KEY_Z, zDown_), y = pressedNow(window, GLFW_KEY_Y, yDown_), s = pressedNow(window, GLFW_KEY_S, sDown_);
    EditCommands commands;
    commands.undo = control && z && !shift;
    commands.redo = control && ((z && shift) || y);
    commands.save = control && s;
    return commands;
  }

 private:
  static bool pressedNow(GLFWwindow* window, int key, bool& wasDown) {
    const bool down = glfwGetKey(window, key) == GLFW_PRESS;
    const bool now = down && !wasDown;
    wasDown = down;
    return now;
  }
  bool zDown_ = false, yDown_ = false, sDown_ = false;
};

bool isPlanFile(const std::string& input) { return std::filesystem::path(input).extension() == ".json"; }

// --minimise-after N: after frame N the window is minimised as a user would, left so for a few of the
// viewer's own waits (which must draw nothing), then restored; the viewer then draws on. Checks
// that minimising is handled where the framebuffer keeps its size (X11).
class MinimiseCheck {
 public:
  explicit MinimiseCheck(int afterFrame) : afterFrame_(afterFrame) {}

  // Whether this turn of the loop is the check's (so nothing is drawn in it).
  bool step(render::DesktopWindow& window, int drawn) {
    using namespace std::chrono;
    switch (state_) {
      case State::Off: return false;
      case State::Waiting:
        if (drawn < afterFrame_) return false;
        window.minimise();
        asked_ = steady_clock::now();
        state_ = State::Asked;
        return true;
      case State::Asked:
        if (window.minimised()) {
          state_ = State::Minimised;
          drawnWhenMinimised_ = drawn;
          return false;  // the viewer's own minimised path takes it from here
        }
        waitOrGiveUp("minimised");
        return true;
      case State::Minimised:
        if (drawn != drawnWhenMinimised_) throw Error("--minimise-after: a frame was drawn while the window was minimised");
        if (++waits_ < 5) return false;
        window.restore();
        asked_ = steady_clock::now();
        state_ = State::Restoring;
        return true;
      case State::Restoring:
        if (!window.minimised()) {
          state_ = State::Done;
          return false;
        }
        waitOrGiveUp("restored");
        return true;
      case State::Done: return false;
    }
    return false;
  }

  void report() const {
    if (state_ == State::Off) return;
    if (state_ != State::Done) throw Error("--minimise-after: the viewer closed before the window was minimised and restored");
    std::printf("minimised after frame %d: %d waits without drawing, then restored\n", afterFrame_, waits_);
  }

 private:
  enum class State { Off, Waiting, Asked, Minimised, Restoring, Done };

  void waitOrGiveUp(const char* what) const {
    if (std::chrono::steady_clock::now() - asked_ > std::chrono::seconds(5))
      throw Error(std::string("--minimise-after: the window was not ") + what + " within 5 s (is a window manager running?)");
    render::waitWindowEvents(0.05);
  }

  int afterFrame_;
  State state_ = afterFrame_ > 0 ? State::Waiting : State::Off;
  std::chrono::steady_clock::time_point asked_;
  int drawnWhenMinimised_ = 0, waits_ = 0;
};

}  // namespace

void addViewCommand(CLI::App& app) {
  auto* command = app.add_subcommand("view", "Look at meshes or a plan in a window");
  command->footer(
      "Left drag orbits, right or middle drag pans, the wheel zooms (with a plan open, about the bone under\n"
      "the mouse); keys 1-6 give the anterior, posterior, left, right, superior and inferior views, o switches\n"
      "to orthographic, f fits, h hides the panels, Esc or q closes. The panel sets views, each object's\n"
      "visibility and opacity, and a section plane.\n"
      "A plan given alone (without --products) opens for editing, with a second panel: the tools, the plan's\n"
      "entities to select, the selection's numbers, the undo history and a button that makes the products.\n"
      "n navigates, v selects, m moves a bone segment (its gizmo's arrows translate, its rings rotate; pressed on\n"
      "the bone, x, y, z pick the axis and r rotating; 1 mm and 1 degree snaps, Shift drags freely), c draws a\n"
      "cutting plane by three points, p by points along the cut (Enter fits it perpendicular to the bone), t moves\n"
      "or tilts the selected plane with its gizmo (its curve on the bone shown live), l draws a cut path on the\n"
      "bone (click the first point again to close it, Enter leaves it open), k cuts the bone along the newest\n"
      "plane or path into segments; w lays out a strip cutting template on a segment (click the segment and\n"
      "points along it for the main strip, Enter, then points on its curve for the vertical strips, Enter; the\n"
      "panel sets the strip width and shows the flat pattern); e and s place edge and surface markers of the plan's implant design (i: the\n"
      "implant's outside or inside), a drag moves one along the bone, Ctrl+click deletes it, u takes the\n"
      "proposed markers of the implant (made again in the background after every change, drawn see-through)\n"
      "into the plan; d, a and g measure a distance, an angle, and the distance to the nearest reference point;\n"
      "Ctrl+Z undoes, Ctrl+Shift+Z or Ctrl+Y redoes, Ctrl+S saves. Every change is autosaved beside the plan;\n"
      "--recover opens that autosave after a session that ended without saving.\n"
      "--frames and --screenshot draw a set number of frames and keep the last one as a PNG; --script replays\n"
      "mouse and keys (for checks and documentation). Example:\n"
      "  calvaria view case.plan.json --products out/ --view left");
  static std::vector<std::string> inputs;
  static std::string view = "anterior", size = "1280x960", products, screenshot, resizeTo, scriptFile;
  static int frames = 0, minimiseAfter = 0;
  static bool noVsync = false, hidePanel = false, recover = false;
  command->add_option("INPUT", inputs, "meshes (.stl, .obj, .ply) and plans (.json)")->required();
  command->add_option("--view", view, "the view to start from")
      ->check(CLI::IsMember({"anterior", "posterior", "left", "right", "superior", "inferior"}));
  command->add_option("--size", size, "window size WIDTHxHEIGHT (default 1280x960)");
  command->add_option("--products", products, "folder where `calvaria run` put the plan's products");
  command->add_option("--frames", frames, "close after this many frames")->check(CLI::PositiveNumber);
  command->add_option("--screenshot", screenshot, "write the last frame to this PNG file");
  command->add_option("--resize-to", resizeTo, "resize the window to WIDTHxHEIGHT after the first frame");
  command->add_option("--minimise-after", minimiseAfter, "minimise the window after this frame, and restore it a moment later")
      ->check(CLI::PositiveNumber);
  command->add_flag("--no-vsync", noVsync, "draw as fast as possible instead of at the display's rate");
  command->add_flag("--hide-panel", hidePanel, "start without the panel (h shows it)");
  command->add_option("--script", scriptFile, "replay mouse and keys from this JSON file (see the docs), then close");
  command->add_flag("--recover", recover, "open the plan's autosave (changes a session did not save)");
  command->callback([] {
    if (!screenshot.empty() && std::filesystem::path(screenshot).extension() != ".png")
      throw Error("--screenshot: " + screenshot + ": the picture must be a .png file");
    const auto [width, height] = parsePictureSize(size, "--size");
    std::optional<std::pair<int, int>> resized;
    if (!resizeTo.empty()) resized = parsePictureSize(resizeTo, "--resize-to");
    std::optional<ViewScript> script;
    if (!scriptFile.empty()) script.emplace(scriptFile);
    // A plan alone opens for editing; meshes, or a plan's products, are for looking at.
    std::optional<interaction::EditingSession> session;
    std::optional<EditingControls> controls;
    render::Scene looked;
    if (inputs.size() == 1 && isPlanFile(inputs[0]) && products.empty()) {
      const std::filesystem::path planFile = inputs[0];
      std::optional<Plan> opened;
      if (recover) {
        opened = interaction::recoverableAutosave(planFile);
        if (!opened) throw Error(planFile.string() + ": there is no autosave with changes to recover");
      } else {
        opened = loadPlan(planFile);
        if (interaction::recoverableAutosave(planFile))
          std::fprintf(stderr, "%s: a session ended without saving its changes; `calvaria view %s --recover` opens them\n",
                       planFile.string().c_str(), planFile.string().c_str());
      }
      session.emplace(planFile, std::move(*opened));
      controls.emplace(*session);
    } else {
      looked = sceneOfInputs(inputs, products, 1.0f);
    }
    const auto currentScene = [&]() -> render::Scene& { return session ? session->scene() : looked; };
    render::Scene& scene = currentScene();
    if (script && frames == 0) frames = script->lastFrame() + 1;

    // No display is the user's situation to change (exit 2), not a failure of ours.
    std::optional<render::DesktopWindow> opened;
    try {
      opened.emplace("Calvaria", width, height);
    } catch (const render::RenderError& e) {
      throw Error(e.what());
    }
    render::DesktopWindow& window = *opened;
    render::GpuContextOptions gpuOptions;
    gpuOptions.instanceExtensions = render::DesktopWindow::requiredInstanceExtensions();
    gpuOptions.deviceExtensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
    gpuOptions.canPresent = &render::DesktopWindow::canPresent;
    const render::GpuContext gpu(gpuOptions);
    render::WindowTarget target(gpu, window.createSurface(gpu.instance()), !noVsync);

    const render::Bounds bounds = render::sceneBounds(scene);
    render::OrbitCamera camera;
    camera.setView(*render::anatomicalViewNamed(view));
    camera.fitTo(bounds, float(width) / float(height));
    // The panel: an ImGui context fed by the window's mouse and keys (ImGui's GLFW backend, which
    // passes the events on to the window's own handlers).
    IMGUI_CHECKVERSION();
    ImGuiContext* ui = ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the user's folder
    ImGui::GetIO().Fonts->Build();         // the font atlas the renderer's ImGui pass uploads
    ImGui_ImplGlfw_InitForVulkan(window.handle(), true);
    ViewerPanelState panel;
    PlanningPanelState planning;
    CommandKeys commandKeys;
    std::optional<glm::vec3> orbitAnchor;  // the bone under the mouse where the orbit began
    bool orbiting = false;
    int drawn = 0;
    MinimiseCheck minimiseCheck{minimiseAfter};
    auto lastFrame = std::chrono::steady_clock::now();
    while (!window.shouldClose()) {
      render::pollWindowEvents();
      if (minimiseCheck.step(window, drawn)) continue;
      if (window.minimised()) {  // nothing to see: wait for the window to come back, without drawing
        render::waitWindowEvents(0.1);
        continue;
      }
      render::WindowInput input = window.takeInput();
      EditCommands commands = commandKeys.take(window.handle());
      if (script) input = script->input(drawn + 1, commands);  // the script's input replaces the window's
      ImGui_ImplGlfw_NewFrame();
      if (script) {  // the scripted pointer works the panel too
        ImGuiIO& feed = ImGui::GetIO();
        feed.MousePos = ImVec2(float(input.cursorX), float(input.cursorY));
        feed.MouseDown[0] = input.left;
      }
      ImGui::NewFrame();
      const ImGuiIO& io = ImGui::GetIO();
      if (io.WantCaptureMouse) input.dragX = input.dragY = input.scroll = 0.0, input.left = input.right = input.middle = false;
      if (io.WantCaptureKeyboard && !script) input.typed.clear();
      // Escape closes the viewer, or, while a tool is active, drops what the tool is doing.
      const bool toolActive = controls && controls->activeTool() != "navigate";
      if ((input.escape && !toolActive) || input.typed.find('q') != std::string::npos) break;
      if (input.typed.find('h') != std::string::npos) hidePanel = !hidePanel;
      const VkExtent2D framebuffer = window.framebufferSize();
      const float pixelsWide = float(std::max(framebuffer.width, 1u)), pixelsHigh = float(std::max(framebuffer.height, 1u));
      if (controls && controls->handle(input, commands, camera.cameraView(pixelsWide / pixelsHigh), int(pixelsWide), int(pixelsHigh)))
        input.left = false;  // the left button went to the tool: no orbiting with it
      // Orbit and zoom about the bone under the mouse (when a plan is open: its index picks it).
      const auto boneUnderMouse = [&]() -> std::optional<glm::vec3> {
        if (!session) return std::nullopt;
        const interaction::Ray ray = interaction::rayThroughPixel(camera.cameraView(pixelsWide / pixelsHigh), input.cursorX + 0.5,
                                                                  input.cursorY + 0.5, int(pixelsWide), int(pixelsHigh));
        const std::optional<PickResult> hit = session->index().pick(ray.origin, ray.direction, layer::kBone);
        if (!hit) return std::nullopt;
        return interaction::toGlm(hit->position);
      };
      if (input.left && !orbiting) orbitAnchor = boneUnderMouse();
      orbiting = input.left;
      navigate(camera, input, bounds, pixelsWide, pixelsHigh, orbitAnchor, input.scroll != 0.0 ? boneUnderMouse() : std::nullopt);
      render::Scene& shown = currentScene();
      if (!hidePanel) drawViewerPanel(shown, camera, bounds, pixelsWide / pixelsHigh, panel);
      if (controls && !hidePanel) {
        // A narrow window starts with the plan panel folded, so that it leaves the bone to the mouse.
        if (drawn == 0 && pixelsWide < 1000.0f) ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
        drawPlanningPanel(*controls, *session, planning, pixelsWide);
        controls->drawStatusBar(pixelsWide, pixelsHigh);
      }
      ImGui::Render();
      const auto now = std::chrono::steady_clock::now();
      panel.frameMilliseconds = std::chrono::duration<double, std::milli>(now - lastFrame).count();
      lastFrame = now;
      // The tools' half-drawn points go into a copy (cheap: the meshes are shared) drawn this frame.
      render::Scene drawnScene = shown;
      if (controls) controls->addToolOverlays(drawnScene);
      if (!target.drawFrame(drawnScene, camera.cameraView(pixelsWide / pixelsHigh), framebuffer, hidePanel ? nullptr : ImGui::GetDrawData()))
        continue;  // minimised
      ++drawn;
      if (drawn == 1 && resized) window.setSize(resized->first, resized->second);
      if (frames > 0 && drawn >= frames) break;
    }
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(ui);
    gpu.checkValidation();
    minimiseCheck.report();
    if (!screenshot.empty()) {
      writeFileAtomically(screenshot, render::encodePng(target.screenshot()));
      std::printf("%s: %ux%u, frame %d, %zu swapchain%s made, drawn on %s\n", screenshot.c_str(), target.extent().width,
                  target.extent().height, drawn, target.swapchainsMade(), target.swapchainsMade() == 1 ? "" : "s",
                  gpu.deviceName().c_str());
    }
  });
}

}  // namespace calvaria::app
