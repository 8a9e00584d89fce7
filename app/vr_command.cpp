#include <imgui.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <vector>

#include "asset_location.hpp"
#include "calvaria/scene/camera.hpp"
#include "calvaria/interaction/editing_session.hpp"
#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "calvaria/xr/controller_actions.hpp"
#include "calvaria/xr/hand_tracking.hpp"
#include "calvaria/xr/headset.hpp"
#include "calvaria/xr/world_placement.hpp"
#include "calvaria/xr/xr_error.hpp"
#include "commands.hpp"
#include "editing_controls.hpp"
#include "picture_inputs.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/renderer/render_error.hpp"
#include "vr_controls.hpp"
#include "vr_spectator.hpp"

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

void addVrCommand(CLI::App& app) {
  auto* command = app.add_subcommand("vr", "Plan in a headset (OpenXR)");
  command->footer(
      "Opens the plan in the headset through the OpenXR runtime that is active (Monado, SteamVR, a vendor's), the\n"
      "skull life size in front of you at working height. Without a plan it shows the bundled osteotomy plan.\n"
      "The right controller's ray and trigger work the tools as the mouse does in `calvaria view`; a grip holds a\n"
      "bone segment (1 mm and 1 degree snaps, one undo step a grab); both grips on nothing move, turn and scale\n"
      "the skull; the left menu button opens the menu on that hand; X undoes, Y redoes. --bindings (or\n"
      "~/.config/calvaria/vr_bindings.json) rebinds the controllers, e.g.\n"
      "  { \"/interaction_profiles/oculus/touch_controller\": { \"menu\": [\"/user/hand/right/input/b/click\"] } }\n"
      "Without a headset, the simulated one that the build makes can stand in (see the README):\n"
      "  XR_RUNTIME_JSON=build/release/tests/xr_runtime/calvaria_simulated_xr.json calvaria vr case.plan.json\n"
      "--spectator opens a desktop window beside the headset for a class or a colleague: the surgeon's left eye\n"
      "(eye) or the surgeon seen from behind the right shoulder (third). --frames ends the session after that\n"
      "many frames (for checks); Ctrl+C ends it.");
  static std::string planFile, bindingsFile, spectatorName, spectatorSize = "960x540", screenshot;
  static int frames = 0;
  static bool validation = false;
  command->add_option("PLAN", planFile, "the plan (.json)");
  command->add_option("--frames", frames, "end the session after this many frames")->check(CLI::PositiveNumber);
  command->add_option("--bindings", bindingsFile, "controller bindings to use instead of the defaults (JSON)");
  command->add_option("--spectator", spectatorName, "a desktop window showing the left eye (eye) or the surgeon from behind (third)")
      ->check(CLI::IsMember({"eye", "third"}));
  command->add_option("--spectator-size", spectatorSize, "the spectator window's size WIDTHxHEIGHT (default 960x540)");
  command->add_option("--screenshot", screenshot, "write the spectator's last frame to this PNG file");
  command->add_flag("--vulkan-validation", validation, "run with the Vulkan validation layer (any error fails the run)");
  command->callback([] {
    std::optional<interaction::EditingSession> session;
    render::Scene looked;
    if (!planFile.empty()) session.emplace(planFile, loadPlan(planFile));
    else looked = sceneOfInputs({(assetFolder() / "plans" / "osteotomy.plan.json").string()}, "", 1.0f);
    const auto currentScene = [&]() -> const render::Scene& { return session ? session->scene() : looked; };

    if (!screenshot.empty() && spectatorName.empty()) throw Error("--screenshot: it is the spectator's picture: give --spectator too");
    if (!screenshot.empty() && std::filesystem::path(screenshot).extension() != ".png")
      throw Error("--screenshot: " + screenshot + ": the picture must be a .png file");
    // The spectator's window first: the Vulkan the runtime makes must be able to show it.
    std::optional<render::DesktopWindow> window;
    xr::HeadsetOptions options;
    options.vulkanValidation = validation;
    if (!spectatorName.empty()) {
      const auto [width, height] = parsePictureSize(spectatorSize, "--spectator-size");
      try {
        window.emplace("Calvaria — spectator", width, height);
      } catch (const render::RenderError& e) {
        throw Error(std::string("--spectator: ") + e.what());
      }
      options.instanceExtensions = render::DesktopWindow::requiredInstanceExtensions();
      options.deviceExtensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
      options.canPresent = &render::DesktopWindow::canPresent;
    }
    std::optional<xr::Headset> opened;
    try {
      opened.emplace(options);
    } catch (const xr::NoRuntimeError& e) {
      throw Error(e.what());
    } catch (const xr::XrError& e) {
      if (e.result() == XR_ERROR_FORM_FACTOR_UNAVAILABLE) throw Error(e.what());
      throw;
    }
    xr::Headset& headset = *opened;
    xr::ControllerActions hands(headset.instance(), headset.session(), bindingsFor(bindingsFile));
    std::optional<xr::HandTracking> bareHands;
    if (headset.tracksHands()) bareHands.emplace(headset.instance(), headset.session());
    // The menu's ImGui, its display the panel on the left hand.
    IMGUI_CHECKVERSION();
    ImGuiContext* ui = ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::GetIO().Fonts->Build();
    ImGui::GetIO().DisplaySize = ImVec2(kMenuWidthPixels, kMenuHeightPixels);
    ImGui::GetIO().DeltaTime = 1.0f / 90.0f;
    std::optional<EditingControls> controls;
    std::optional<VrControls> vr;
    if (session) {
      controls.emplace(*session);
      vr.emplace(*session, *controls);
    }
    std::optional<Spectator> spectator;
    if (window) spectator.emplace(*spectatorViewNamed(spectatorName), *window, headset.gpu());
    std::optional<glm::mat4> stageFromPlan;  // placed in front of the head at the first frame shown
    std::vector<double> frameMilliseconds, cpuMilliseconds, inputMilliseconds, recordMilliseconds;
    int shown = 0;
    bool exitRequested = false;
    interrupted = false;
    std::signal(SIGINT, &onInterrupt);
    std::signal(SIGTERM, &onInterrupt);
    while (headset.pollEvents()) {
      if (interrupted && !headset.running()) break;  // not begun yet: nothing to end
      if (interrupted && !exitRequested) {
        headset.requestExit();
        exitRequested = true;
      }
      if (!headset.running()) {  // idle until the runtime says the session is ready
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        continue;
      }
      const auto start = std::chrono::steady_clock::now();
      const xr::HeadsetFrame frame = headset.beginFrame();
      const auto began = std::chrono::steady_clock::now();
      render::Scene scene;
      std::array<render::CameraView, 2> eyes{};
      const ImDrawData* menu = nullptr;
      if (frame.shouldRender) {
        if (!stageFromPlan) stageFromPlan = xr::placeInFrontOf(frame.stageFromHead, render::sceneBounds(currentScene()));
        // Inputs and poses for the time this frame will be seen.
        hands.sync(headset.roomSpace(), frame.displayTime);
        std::array<xr::HandState, 2> held{hands.hand(xr::Hand::Left), hands.hand(xr::Hand::Right)};
        if (bareHands) {  // a hand without its controller stands in for it
          bareHands->locate(headset.roomSpace(), frame.displayTime);
          bareHands->standIn(held);
        }
        ImGui::NewFrame();
        if (vr) {
          vr->update(held, *stageFromPlan, xr::eyeView(frame.stageFromEye[0], frame.fov[0], *stageFromPlan));
          for (const HapticPulse& pulse : vr->takePulses()) hands.pulse(pulse.hand, pulse.amplitude, pulse.nanoseconds);
          if (vr->takeResetView()) stageFromPlan = xr::placeInFrontOf(frame.stageFromHead, render::sceneBounds(currentScene()));
        }
        ImGui::Render();
        scene = currentScene();  // a copy for this frame (cheap: the meshes are shared)
        if (vr) {
          controls->addToolOverlays(scene);
          std::array<const std::array<glm::vec3, 26>*, 2> joints{};
          for (xr::Hand hand : {xr::Hand::Left, xr::Hand::Right})
            if (bareHands && bareHands->joints(hand) && !hands.hand(hand).aimTracked) joints[static_cast<int>(hand)] = &*bareHands->joints(hand);
          vr->addOverlays(scene, *stageFromPlan, joints);
          if (vr->menuOpen()) menu = ImGui::GetDrawData();
        }
        for (std::size_t eye = 0; eye < 2; ++eye) eyes[eye] = xr::eyeView(frame.stageFromEye[eye], frame.fov[eye], *stageFromPlan);
      }
      const auto ready = std::chrono::steady_clock::now();
      const render::FrameTiming timing = headset.endFrame(frame, scene, eyes, menu);
      if (frame.shouldRender) {
        ++shown;
        inputMilliseconds.push_back(std::chrono::duration<double, std::milli>(ready - began).count());
        recordMilliseconds.push_back(timing.cpuMilliseconds);
        frameMilliseconds.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        cpuMilliseconds.push_back(frameMilliseconds.back() - timing.gpuWaitMilliseconds);
        if (spectator) spectator->draw(scene, frame, *stageFromPlan);  // after the headset's frame, outside its time
      }
      if (frames > 0 && shown >= frames && !exitRequested) {
        headset.requestExit();
        exitRequested = true;
      }
    }
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    if (headset.lost()) {
      ImGui::DestroyContext(ui);
      throw Error("the OpenXR runtime lost the session after " + std::to_string(shown) + " frames (the headset was unplugged or the runtime stopped)" +
                  (session && interaction::recoverableAutosave(planFile)
                       ? "; the changes not saved are autosaved: `calvaria view " + planFile + " --recover` opens them"
                       : ""));
    }
    ImGui::DestroyContext(ui);
    if (spectator && !screenshot.empty()) {
      if (spectator->framesDrawn() == 0) throw Error("--screenshot: the spectator window drew no frame");
      writeFileAtomically(screenshot, render::encodePng(spectator->target().screenshot()));
    }
    headset.gpu().checkValidation();
    // Medians: the whole frame, and the part outside the GPU wait (the hands and tools, the scene, and
    // the recording; the rest is the runtime's own frame calls).
    std::printf("calvaria vr: %d frames on %s (%s space), eyes %ux%u%s, drawn on %s; median frame %.1f ms, of it %.2f ms on the CPU "
                "(hands and tools %.3f ms, recording %.3f ms)\n",
                shown, headset.runtimeName().c_str(), headset.roomSpaceName().c_str(), headset.eyeExtent().width,
                headset.eyeExtent().height, headset.submitsDepth() ? " with depth" : "", headset.gpu().deviceName().c_str(),
                median(frameMilliseconds), median(cpuMilliseconds), median(inputMilliseconds), median(recordMilliseconds));
  });
}

}  // namespace calvaria::app
