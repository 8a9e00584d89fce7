#include "desktop_viewer.hpp"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "calvaria/interaction/pointer_ray.hpp"
#include "calvaria/interaction/render_interop.hpp"
#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "calvaria/renderer/render_error.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/volume/mesh_from_volume.hpp"
#include "commands.hpp"
#include "opened_files.hpp"
#include "scan_surface_notice.hpp"
#include "deviation_views.hpp"
#include "picture_inputs.hpp"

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

bool isPlanFile(const std::string& input) { return std::filesystem::path(input).extension() == ".json"; }

// A scan opened without a plan or meshes: its bone at the volume's threshold, the largest piece, to
// look at (a plan from it is `calvaria new`).
render::SceneMesh boneOfScan(const Volume& volume, const std::string& scan) {
  MeshFromVolumeOptions options;
  options.iso = defaultBoneThreshold(volume);
  options.largestComponentOnly = true;
  render::SceneMesh bone;
  bone.name = std::filesystem::path(scan).filename().string() + " bone";
  bone.mesh = interaction::meshData(meshFromVolume(volume, options).mesh);
  bone.colour = interaction::kBoneColour;
  bone.closed = true;
  return bone;
}

}  // namespace

DesktopViewer::DesktopViewer(ViewOptions options) : options_(std::move(options)), minimiseCheck_(options_.minimiseAfter) {
  if (!options_.screenshot.empty() && std::filesystem::path(options_.screenshot).extension() != ".png")
    throw Error("--screenshot: " + options_.screenshot + ": the picture must be a .png file");
  const auto [width, height] = parsePictureSize(options_.size, "--size");
  if (!options_.resizeTo.empty()) resized_ = parsePictureSize(options_.resizeTo, "--resize-to");
  if (!options_.scriptFile.empty()) script_.emplace(options_.scriptFile);
  if (!options_.deviationFrom.empty()) {
    if (options_.inputs.size() != 1 || isPlanFile(options_.inputs[0]))
      throw Error("--deviation-from colours one mesh by its deviation from another: give one mesh, not " +
                  std::to_string(options_.inputs.size()) + " inputs or a plan");
    looked_ = deviationSceneOfFiles(options_.inputs[0], options_.deviationFrom, options_.deviationAlign);
  } else if (options_.inputs.size() == 1 && isPlanFile(options_.inputs[0]) && options_.products.empty()) {
    const std::filesystem::path planFile = options_.inputs[0];
    std::optional<Plan> opened;
    if (options_.recover) {
      opened = interaction::recoverableAutosave(planFile);
      if (!opened) throw Error(planFile.string() + ": there is no autosave with changes to recover");
    } else {
      opened = loadPlan(planFile);
      if (interaction::recoverableAutosave(planFile))
        std::fprintf(stderr, "%s: a session ended without saving its changes; `calvaria view %s --recover` opens them\n",
                     planFile.string().c_str(), planFile.string().c_str());
    }
    announceScanSurface(planFile, *opened);
    session_ = std::make_unique<interaction::EditingSession>(planFile, std::move(*opened));
    controls_.emplace(*session_);
  } else {
    looked_ = sceneOfInputs(options_.inputs, options_.products, 1.0f);
  }
  openCt();
  const render::Scene& scene = currentScene();
  if (script_ && options_.frames == 0) options_.frames = script_->lastFrame() + 1;

  // No display is the user's situation to change (exit 2), not a failure of ours.
  try {
    window_.emplace("Calvaria", width, height);
  } catch (const render::RenderError& e) {
    throw Error(e.what());
  }
  render::GpuContextOptions gpuOptions;
  gpuOptions.instanceExtensions = render::DesktopWindow::requiredInstanceExtensions();
  gpuOptions.deviceExtensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
  gpuOptions.canPresent = &render::DesktopWindow::canPresent;
  gpu_ = std::make_unique<render::GpuContext>(gpuOptions);
  target_ = std::make_unique<render::WindowTarget>(*gpu_, window_->createSurface(gpu_->instance()), !options_.noVsync);

  bounds_ = render::sceneBounds(scene);
  camera_.setView(*render::anatomicalViewNamed(options_.view));
  camera_.fitTo(bounds_, float(width) / float(height));
  // The panel: an ImGui context fed by the window's mouse and keys (ImGui's GLFW backend, which
  // passes the events on to the window's own handlers).
  IMGUI_CHECKVERSION();
  ui_ = ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the user's folder
  // The renderer's ImGui pass honours each command's vertex offset: long curves (a skull's section
  // on a slice view) may pass the 65,536 vertices of 16-bit indices.
  ImGui::GetIO().BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
  ImGui::GetIO().Fonts->Build();         // the font atlas the renderer's ImGui pass uploads
  ImGui_ImplGlfw_InitForVulkan(window_->handle(), true);
}

DesktopViewer::~DesktopViewer() {
  if (!ui_) return;
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext(ui_);
}

void DesktopViewer::openCt() {
  panel_.ct = openCtSlices(options_.inputs, options_.ct, options_.window, options_.slices);
  if (!panel_.ct && (!options_.slices.empty() || !options_.window.empty() || options_.sliceViews))
    throw Error(std::string(options_.sliceViews ? "--slice-views" : options_.slices.empty() ? "--window" : "--slice") +
                ": no CT to show: give --ct VOLUME, or a plan with a volume input");
  panel_.views.shown = options_.sliceViews;
}

void DesktopViewer::run() {
  lastFrame_ = std::chrono::steady_clock::now();
  while (!window_->shouldClose())
    if (frame() == Turn::Close) break;
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext(ui_);
  ui_ = nullptr;
  gpu_->checkValidation();
  minimiseCheck_.report();
  if (!options_.screenshot.empty()) {
    writeFileAtomically(options_.screenshot, render::encodePng(target_->screenshot()));
    std::printf("%s: %ux%u, frame %d, %zu swapchain%s made, drawn on %s\n", options_.screenshot.c_str(), target_->extent().width,
                target_->extent().height, drawn_, target_->swapchainsMade(), target_->swapchainsMade() == 1 ? "" : "s",
                gpu_->deviceName().c_str());
  }
}

std::optional<glm::vec3> DesktopViewer::boneUnderMouse(const render::WindowInput& input, float pixelsWide, float pixelsHigh) const {
  if (!session_ && !lookedIndex_) {  // meshes looked at: index them once, as bone
    lookedIndex_ = std::make_unique<SceneIndex>();
    for (std::size_t k = 0; k < looked_.meshes.size(); ++k)
      if (looked_.meshes[k].mesh && !looked_.meshes[k].mesh->indices.empty())
        lookedIndex_->addMesh(k + 1, std::make_shared<const SurfaceIndex>(interaction::triMesh(*looked_.meshes[k].mesh, looked_.meshes[k].transform)),
                              layer::kBone);
  }
  const interaction::Ray ray = interaction::rayThroughPixel(camera_.cameraView(pixelsWide / pixelsHigh), input.cursorX + 0.5,
                                                            input.cursorY + 0.5, int(pixelsWide), int(pixelsHigh));
  const std::optional<PickResult> hit = (session_ ? session_->index() : *lookedIndex_).pick(ray.origin, ray.direction, layer::kBone);
  if (!hit) return std::nullopt;
  return interaction::toGlm(hit->position);
}

void DesktopViewer::crosshairToClickedBone(const render::WindowInput& input, float pixelsWide, float pixelsHigh) {
  if (!panel_.ct || std::hypot(input.cursorX - pressX_, input.cursorY - pressY_) > 3.0) return;
  if (const std::optional<glm::vec3> bone = boneUnderMouse(input, pixelsWide, pixelsHigh))
    moveSlicesTo(*panel_.ct, interaction::toEigen(*bone));
}

void DesktopViewer::open(const std::vector<std::string>& paths, float aspect) {
  // Everything is made before anything is replaced: what cannot be opened leaves the view as it was.
  try {
    const OpenRequest request = classifyOpened(paths);
    std::unique_ptr<interaction::EditingSession> session;
    render::Scene looked;
    std::optional<CtSlices> ct;
    bool keepPlan = false;
    if (!request.plan.empty()) {
      Plan plan = loadPlan(request.plan);
      announceScanSurface(request.plan, plan);
      session = std::make_unique<interaction::EditingSession>(request.plan, std::move(plan));
      ct = openCtSlices({request.plan}, "", "", {});
    } else {
      if (!request.meshes.empty()) looked = sceneOfInputs(request.meshes, "", 1.0f);
      if (!request.scan.empty()) {
        Volume volume = readVolume(request.scan);
        keepPlan = request.meshes.empty() && session_;  // a scan alone, while a plan is open: its CT for the slices
        if (request.meshes.empty() && !session_) looked.meshes.push_back(boneOfScan(volume, request.scan));
        ct = ctSlicesOf(std::move(volume));
      }
    }
    if (!keepPlan) {
      controls_.reset();
      session_ = std::move(session);
      if (session_) controls_.emplace(*session_);
      looked_ = std::move(looked);
      lookedIndex_.reset();
      planning_.moveBy = planning_.turnBy = Eigen::Vector3f::Zero();
      bounds_ = render::sceneBounds(currentScene());
      camera_.fitTo(bounds_, aspect);
    }
    panel_.ct = std::move(ct);
    panel_.views = {};
    panel_.views.shown = panel_.ct.has_value();
    panel_.notice = "opened " + (paths.size() == 1 ? paths[0] : std::to_string(paths.size()) + " files");
  } catch (const std::exception& e) {
    panel_.notice = std::string("could not open: ") + e.what();
    std::fprintf(stderr, "calvaria view: %s\n", panel_.notice.c_str());
  }
}

DesktopViewer::Turn DesktopViewer::frame() {
  render::DesktopWindow& window = *window_;
  render::pollWindowEvents();
  if (minimiseCheck_.step(window, drawn_)) return Turn::Skipped;
  if (window.minimised()) {  // nothing to see: wait for the window to come back, without drawing
    render::waitWindowEvents(0.1);
    return Turn::Skipped;
  }
  render::WindowInput input = window.takeInput();
  EditCommands commands = commandKeys_.take(window.handle());
  if (script_) input = script_->input(drawn_ + 1, commands);  // the script's input replaces the window's
  ImGui_ImplGlfw_NewFrame();
  if (script_) {  // the scripted pointer works the panel too
    ImGuiIO& feed = ImGui::GetIO();
    feed.MousePos = ImVec2(float(input.cursorX), float(input.cursorY));
    feed.MouseDown[0] = input.left;
    feed.MouseWheel = float(input.scroll);
  }
  ImGui::NewFrame();
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse) input.dragX = input.dragY = input.scroll = 0.0, input.left = input.right = input.middle = false;
  if (io.WantCaptureKeyboard && !script_) input.typed.clear();
  // Escape closes the viewer, or, while a tool is active, drops what the tool is doing.
  const bool toolActive = controls_ && controls_->activeTool() != "navigate";
  if ((input.escape && !toolActive) || input.typed.find('q') != std::string::npos) return Turn::Close;
  if (input.typed.find('h') != std::string::npos) options_.hidePanel = !options_.hidePanel;
  const VkExtent2D framebuffer = window.framebufferSize();
  const float pixelsWide = float(std::max(framebuffer.width, 1u)), pixelsHigh = float(std::max(framebuffer.height, 1u));
  if (controls_ && controls_->handle(input, commands, camera_.cameraView(pixelsWide / pixelsHigh), int(pixelsWide), int(pixelsHigh)))
    input.left = false;  // the left button went to the tool: no orbiting with it
  // Orbit and zoom about the bone under the mouse (when a plan is open: its index picks it).
  if (input.left && !orbiting_) {
    orbitAnchor_ = boneUnderMouse(input, pixelsWide, pixelsHigh);
    pressX_ = input.cursorX, pressY_ = input.cursorY;
  }
  if (!input.left && orbiting_) crosshairToClickedBone(input, pixelsWide, pixelsHigh);
  orbiting_ = input.left;
  navigate(camera_, input, bounds_, pixelsWide, pixelsHigh, orbitAnchor_,
           input.scroll != 0.0 ? boneUnderMouse(input, pixelsWide, pixelsHigh) : std::nullopt);
  render::Scene& shown = currentScene();
  if (!options_.hidePanel) drawViewerPanel(shown, camera_, bounds_, pixelsWide / pixelsHigh, panel_);
  std::optional<std::vector<std::string>> toOpen;
  if (panel_.browser.shown) toOpen = drawFileBrowser(panel_.browser);
  if (!input.dropped.empty()) toOpen = input.dropped;  // dropped on the window
  // The 2D views are part of the picture: they stay when the panels are hidden.
  const bool sliceViews = panel_.ct && panel_.views.shown;
  if (sliceViews) drawSliceViews(*panel_.ct, panel_.views, shown, pixelsWide, pixelsHigh);
  else if (panel_.ct) panel_.ct->onScreen = {};
  if (controls_ && !options_.hidePanel) {
    // A narrow window starts with the plan panel folded, so that it leaves the bone to the mouse.
    if (drawn_ == 0 && pixelsWide < 1000.0f) ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
    drawPlanningPanel(*controls_, *session_, planning_, pixelsWide);
    controls_->drawStatusBar(pixelsWide, pixelsHigh);
  }
  ImGui::Render();
  // After the panels are made (their draw data holds what they show): the scene they were drawn
  // for may be replaced here; the frame draws the new one.
  if (toOpen) open(*toOpen, pixelsWide / pixelsHigh);
  const auto now = std::chrono::steady_clock::now();
  panel_.frameMilliseconds = std::chrono::duration<double, std::milli>(now - lastFrame_).count();
  lastFrame_ = now;
  // The tools' half-drawn points go into a copy (cheap: the meshes are shared) drawn this frame.
  render::Scene drawnScene = currentScene();
  if (controls_) controls_->addToolOverlays(drawnScene);
  if (panel_.ct) applyCtSlices(*panel_.ct, drawnScene);
  if (!target_->drawFrame(drawnScene, camera_.cameraView(pixelsWide / pixelsHigh), framebuffer,
                          options_.hidePanel && !sliceViews ? nullptr : ImGui::GetDrawData()))
    return Turn::Skipped;  // minimised
  ++drawn_;
  if (drawn_ == 1 && resized_) window.setSize(resized_->first, resized_->second);
  if (options_.frames > 0 && drawn_ >= options_.frames) return Turn::Close;
  return Turn::Drawn;
}

}  // namespace calvaria::app
