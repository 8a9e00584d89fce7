#include "vr_session.hpp"

#include <imgui.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <fmt/format.h>

#include "asset_location.hpp"
#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "calvaria/renderer/render_error.hpp"
#include "calvaria/xr/world_placement.hpp"
#include "calvaria/xr/xr_error.hpp"
#include "commands.hpp"
#include "scan_surface_notice.hpp"
#include "picture_inputs.hpp"

namespace calvaria::app {
namespace {

// The bindings file: --bindings, else $XDG_CONFIG_HOME/calvaria/vr_bindings.json (~/.config) when it is there.
xr::BindingTable bindingsFor(const std::string& given) {
  if (!given.empty()) return xr::bindingsWithFile(given);
  std::filesystem::path config;
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) config = xdg;
  else if (const char* home = std::getenv("HOME"); home && *home) config = std::filesystem::path(home) / ".config";
  const std::filesystem::path file = config / "calvaria" / "vr_bindings.json";
  if (!config.empty() && std::filesystem::exists(file)) return xr::bindingsWithFile(file);
  return xr::defaultBindings();
}

// Ctrl+C ends the session the way the runtime expects (stopping, then exiting), not by a kill.
std::atomic<bool> interrupted = false;
void onInterrupt(int) { interrupted = true; }

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

}  // namespace

VrSession::VrSession(VrOptions options) : options_(std::move(options)) {
  if (!options_.planFile.empty()) {
    Plan plan = loadPlan(options_.planFile);
    announceScanSurface(options_.planFile, plan);
    session_.emplace(options_.planFile, std::move(plan));
  }
  else if (!options_.ct.empty() || !options_.slices.empty()) throw Error("--ct and --slice go with a plan: give the plan first");
  else looked_ = sceneOfInputs({(assetFolder() / "plans" / "osteotomy.plan.json").string()}, "", 1.0f);

  if (session_) ct_ = openCtSlices({options_.planFile}, options_.ct, options_.window, options_.slices);
  if (!ct_ && (!options_.slices.empty() || !options_.window.empty()))
    throw Error(std::string(options_.slices.empty() ? "--window" : "--slice") + ": no CT to show: give --ct VOLUME, or a plan with a volume input");
  if (!options_.screenshot.empty() && options_.spectatorName.empty()) throw Error("--screenshot: it is the spectator's picture: give --spectator too");
  if (!options_.screenshot.empty() && std::filesystem::path(options_.screenshot).extension() != ".png")
    throw Error("--screenshot: " + options_.screenshot + ": the picture must be a .png file");
  // The spectator's window first: the Vulkan the runtime makes must be able to show it.
  xr::HeadsetOptions headsetOptions;
  headsetOptions.vulkanValidation = options_.validation;
  if (!options_.spectatorName.empty()) {
    const auto [width, height] = parsePictureSize(options_.spectatorSize, "--spectator-size");
    try {
      window_.emplace("Calvaria — spectator", width, height);
    } catch (const render::RenderError& e) {
      throw Error(std::string("--spectator: ") + e.what());
    }
    headsetOptions.instanceExtensions = render::DesktopWindow::requiredInstanceExtensions();
    headsetOptions.deviceExtensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
    headsetOptions.canPresent = &render::DesktopWindow::canPresent;
  }
  try {
    headset_.emplace(headsetOptions);
  } catch (const xr::NoRuntimeError& e) {
    throw Error(e.what());
  } catch (const xr::XrError& e) {
    if (e.result() == XR_ERROR_FORM_FACTOR_UNAVAILABLE) throw Error(e.what());
    throw;
  }
  hands_.emplace(headset_->instance(), headset_->session(), bindingsFor(options_.bindingsFile));
  if (headset_->tracksHands()) bareHands_.emplace(headset_->instance(), headset_->session());
  IMGUI_CHECKVERSION();
  ui_ = ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::GetIO().Fonts->Build();
  ImGui::GetIO().DeltaTime = 1.0f / 90.0f;
  if (session_) {
    controls_.emplace(*session_);
    vr_.emplace(*session_, *controls_, ct_ ? &*ct_ : nullptr);
  }
  ImGui::GetIO().DisplaySize = ImVec2(kMenuWidthPixels, vr_ ? vr_->menuHeightPixels() : kMenuHeightPixels);
  if (window_) spectator_.emplace(*spectatorViewNamed(options_.spectatorName), *window_, headset_->gpu());
}

VrSession::~VrSession() {
  if (ui_) ImGui::DestroyContext(ui_);
}

void VrSession::run() {
  xr::Headset& headset = *headset_;
  interrupted = false;
  std::signal(SIGINT, &onInterrupt);
  std::signal(SIGTERM, &onInterrupt);
  while (headset.pollEvents()) {
    if (interrupted && !headset.running()) break;  // not begun yet: nothing to end
    if (interrupted && !exitRequested_) {
      headset.requestExit();
      exitRequested_ = true;
    }
    if (!headset.running()) {  // idle until the runtime says the session is ready
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    frame();
    if (options_.frames > 0 && shown_ >= options_.frames && !exitRequested_) {
      headset.requestExit();
      exitRequested_ = true;
    }
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (headset.lost())
    throw Error("the OpenXR runtime lost the session after " + std::to_string(shown_) +
                " frames (the headset was unplugged or the runtime stopped)" +
                (session_ && interaction::recoverableAutosave(options_.planFile)
                     ? "; the changes not saved are autosaved: `calvaria view " + options_.planFile + " --recover` opens them"
                     : ""));
  ImGui::DestroyContext(ui_);
  ui_ = nullptr;
  if (spectator_ && !options_.screenshot.empty()) {
    if (spectator_->framesDrawn() == 0) throw Error("--screenshot: the spectator window drew no frame");
    writeFileAtomically(options_.screenshot, render::encodePng(spectator_->target().screenshot()));
  }
  headset.gpu().checkValidation();
  // Medians: the whole frame, and the part outside the GPU wait (the hands and tools, the scene, and
  // the recording; the rest is the runtime's own frame calls).
  std::printf("calvaria vr: %d frames on %s (%s space), eyes %ux%u%s, drawn on %s; median frame %.1f ms, of it %.2f ms on the CPU "
              "(hands and tools %.3f ms, recording %.3f ms)\n",
              shown_, headset.runtimeName().c_str(), headset.roomSpaceName().c_str(), headset.eyeExtent().width,
              headset.eyeExtent().height, headset.submitsDepth() ? " with depth" : "", headset.gpu().deviceName().c_str(),
              median(frameMilliseconds_), median(cpuMilliseconds_), median(inputMilliseconds_), median(recordMilliseconds_));
  if (ct_) {  // where the slices were left
    constexpr const char* kNames[3] = {"axial S", "coronal P", "sagittal L"};
    std::string shown;
    for (int a = 0; a < 3; ++a)
      if (ct_->shown[a]) shown += std::string(shown.empty() ? "" : ", ") + kNames[a] + " " + fmt::format("{:.1f}", ct_->position[a]) + " mm";
    std::printf("CT slices: %s; window %s (L %g, W %g)\n", shown.empty() ? "none shown" : shown.c_str(), ct_->window.name.c_str(),
                ct_->window.centre, ct_->window.width);
  }
}

void VrSession::frame() {
  xr::Headset& headset = *headset_;
  const auto start = std::chrono::steady_clock::now();
  const xr::HeadsetFrame frame = headset.beginFrame();
  const auto began = std::chrono::steady_clock::now();
  render::Scene scene;
  std::array<render::CameraView, 2> eyes{};
  const ImDrawData* menu = nullptr;
  if (frame.shouldRender) {
    if (!stageFromPlan_) stageFromPlan_ = xr::placeInFrontOf(frame.stageFromHead, render::sceneBounds(currentScene()));
    // Inputs and poses for the time this frame will be seen.
    hands_->sync(headset.roomSpace(), frame.displayTime);
    std::array<xr::HandState, 2> held{hands_->hand(xr::Hand::Left), hands_->hand(xr::Hand::Right)};
    if (bareHands_) {  // a hand without its controller stands in for it
      bareHands_->locate(headset.roomSpace(), frame.displayTime);
      bareHands_->standIn(held);
    }
    if (vr_) ImGui::GetIO().DisplaySize = ImVec2(kMenuWidthPixels, vr_->menuHeightPixels());  // the plan's rows come and go
    ImGui::NewFrame();
    if (vr_) {
      vr_->update(held, *stageFromPlan_, xr::eyeView(frame.stageFromEye[0], frame.fov[0], *stageFromPlan_));
      for (const HapticPulse& pulse : vr_->takePulses()) hands_->pulse(pulse.hand, pulse.amplitude, pulse.nanoseconds);
      if (vr_->takeResetView()) stageFromPlan_ = xr::placeInFrontOf(frame.stageFromHead, render::sceneBounds(currentScene()));
    }
    ImGui::Render();
    scene = currentScene();  // a copy for this frame (cheap: the meshes are shared)
    if (ct_) applyCtSlices(*ct_, scene);
    if (vr_) {
      controls_->addToolOverlays(scene);
      std::array<const std::array<glm::vec3, 26>*, 2> joints{};
      for (xr::Hand hand : {xr::Hand::Left, xr::Hand::Right})
        if (bareHands_ && bareHands_->joints(hand) && !hands_->hand(hand).aimTracked) joints[static_cast<int>(hand)] = &*bareHands_->joints(hand);
      vr_->addOverlays(scene, *stageFromPlan_, joints);
      if (vr_->menuOpen()) menu = ImGui::GetDrawData();
    }
    for (std::size_t eye = 0; eye < 2; ++eye) eyes[eye] = xr::eyeView(frame.stageFromEye[eye], frame.fov[eye], *stageFromPlan_);
  }
  const auto ready = std::chrono::steady_clock::now();
  const render::FrameTiming timing = headset.endFrame(frame, scene, eyes, menu);
  if (frame.shouldRender) {
    ++shown_;
    inputMilliseconds_.push_back(std::chrono::duration<double, std::milli>(ready - began).count());
    recordMilliseconds_.push_back(timing.cpuMilliseconds);
    frameMilliseconds_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    cpuMilliseconds_.push_back(frameMilliseconds_.back() - timing.gpuWaitMilliseconds);
    if (spectator_) spectator_->draw(scene, frame, *stageFromPlan_);  // after the headset's frame, outside its time
  }
}

}  // namespace calvaria::app
