#pragma once
// The headset through OpenXR: the instance with XR_KHR_vulkan_enable2 (the runtime makes the
// renderer's Vulkan instance and device), the session and its state machine, the room's reference
// space (STAGE, else LOCAL), one two-layer colour swapchain and, where the runtime takes depth
// (XR_KHR_composition_layer_depth), a depth swapchain; the frame loop around the renderer's
// multiview pass. Any conformant runtime, no runtime-specific code.

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>
#define XR_USE_GRAPHICS_API_VULKAN
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

#include <glm/mat4x4.hpp>

#include "calvaria/scene/scene.hpp"
#include "calvaria/renderer/gpu_context.hpp"
#include "calvaria/renderer/headset_target.hpp"

namespace calvaria::xr {

// No runtime installed or active: the user's situation to change, not a failure of ours.
class NoRuntimeError : public std::runtime_error {
 public:
  NoRuntimeError();
};

struct HeadsetOptions {
  bool vulkanValidation = false;
  // What a desktop window beside the headset (the spectator) needs of the Vulkan the runtime makes.
  std::vector<std::string> instanceExtensions, deviceExtensions;
  std::function<bool(VkInstance, VkPhysicalDevice, std::uint32_t family)> canPresent;
};

// One frame as the runtime predicts it: when it will be shown and where the eyes will be then.
struct HeadsetFrame {
  XrTime displayTime = 0;
  bool shouldRender = false;
  std::array<glm::mat4, 2> stageFromEye{};
  std::array<XrFovf, 2> fov{};
  std::array<XrPosef, 2> eyePoses{};
  glm::mat4 stageFromHead{1.0f};
};

class Headset {
 public:
  explicit Headset(const HeadsetOptions& options = {});
  ~Headset();
  Headset(const Headset&) = delete;
  Headset& operator=(const Headset&) = delete;

  // Handles the runtime's events; false once the session is over (exiting, or lost): leave the loop.
  bool pollEvents();
  bool running() const { return running_; }
  // The runtime lost the session (the headset unplugged, the runtime stopped): the loop ends.
  bool lost() const { return lost_; }
  // xrWaitFrame, xrBeginFrame and the views at the predicted display time (only while running).
  HeadsetFrame beginFrame();
  // Draws `scene` for the frame's eyes (when it should render) and submits it with its depth; `ui`:
  // ImGui panels, on the scene's panelInWorld.
  render::FrameTiming endFrame(const HeadsetFrame& frame, const render::Scene& scene, const std::array<render::CameraView, 2>& eyes,
                               const ImDrawData* ui = nullptr);
  // Asks the runtime to end the session; the loop ends when its events say so.
  void requestExit();

  XrInstance instance() const { return instance_; }
  XrSession session() const { return session_; }
  XrSpace roomSpace() const { return roomSpace_; }
  const std::string& roomSpaceName() const { return roomSpaceName_; }
  const std::string& runtimeName() const { return runtimeName_; }
  const render::GpuContext& gpu() const { return *gpu_; }
  VkExtent2D eyeExtent() const { return eyeExtent_; }
  bool submitsDepth() const { return depthSwapchain_ != XR_NULL_HANDLE; }
  // XR_EXT_hand_tracking is on and the system tracks hands.
  bool tracksHands() const { return handTracking_; }
  std::uint64_t framesSubmitted() const { return framesSubmitted_; }

 private:
  void createInstance();
  void createGpu(const HeadsetOptions& options);
  void createSession();
  void createSwapchains();
  void destroy();

  XrInstance instance_ = XR_NULL_HANDLE;
  XrSystemId system_ = XR_NULL_SYSTEM_ID;
  bool depthOffered_ = false, handTracking_ = false;
  std::string runtimeName_;
  std::unique_ptr<render::GpuContext> gpu_;
  XrSession session_ = XR_NULL_HANDLE;
  XrSessionState state_ = XR_SESSION_STATE_UNKNOWN;
  bool running_ = false, over_ = false, lost_ = false;
  XrSpace roomSpace_ = XR_NULL_HANDLE;
  std::string roomSpaceName_;
  VkExtent2D eyeExtent_{};
  XrSwapchain colourSwapchain_ = XR_NULL_HANDLE, depthSwapchain_ = XR_NULL_HANDLE;
  std::unique_ptr<render::HeadsetTarget> target_;
  std::uint64_t framesSubmitted_ = 0;
};

}  // namespace calvaria::xr
