// The session: its state machine (idle, ready, synchronized, visible, focused, stopping, exiting),
// the simulated 90 Hz frame loop, the two eyes' views, and the report a test reads afterwards.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "runtime.hpp"

namespace calvaria::xr_runtime {
namespace {

// Each eye's field of view, in radians, as a current headset has it (wider towards the temple).
constexpr XrFovf kLeftEyeFov{-0.942f, 0.698f, 0.768f, -0.873f};
constexpr XrFovf kRightEyeFov{-0.698f, 0.942f, 0.768f, -0.873f};

const char* stateName(XrSessionState state) {
  switch (state) {
    case XR_SESSION_STATE_IDLE: return "idle";
    case XR_SESSION_STATE_READY: return "ready";
    case XR_SESSION_STATE_SYNCHRONIZED: return "synchronized";
    case XR_SESSION_STATE_VISIBLE: return "visible";
    case XR_SESSION_STATE_FOCUSED: return "focused";
    case XR_SESSION_STATE_STOPPING: return "stopping";
    case XR_SESSION_STATE_LOSS_PENDING: return "loss_pending";
    case XR_SESSION_STATE_EXITING: return "exiting";
    default: return "unknown";
  }
}

#define CALVARIA_SESSION(handle)                                                         \
  std::lock_guard lock(runtimeLock());                                                   \
  Session* session = live<Session>(reinterpret_cast<std::uint64_t>(handle));            \
  if (!session) return XR_ERROR_HANDLE_INVALID

XRAPI_ATTR XrResult XRAPI_CALL createSession(XrInstance instanceHandle, const XrSessionCreateInfo* info, XrSession* sessionHandle) {
  std::lock_guard lock(runtimeLock());
  Instance* instance = live<Instance>(reinterpret_cast<std::uint64_t>(instanceHandle));
  if (!instance) return XR_ERROR_HANDLE_INVALID;
  if (!info || !sessionHandle || info->type != XR_TYPE_SESSION_CREATE_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (info->systemId != kSystemId) return XR_ERROR_SYSTEM_INVALID;
  const auto* binding = static_cast<const XrGraphicsBindingVulkan2KHR*>(info->next);
  if (!binding || binding->type != XR_TYPE_GRAPHICS_BINDING_VULKAN2_KHR || !instance->extensions.count(XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME))
    return XR_ERROR_GRAPHICS_DEVICE_INVALID;
  if (!instance->graphicsRequirementsQueried) return XR_ERROR_GRAPHICS_REQUIREMENTS_CALL_MISSING;
  if (!binding->instance || !binding->physicalDevice || !binding->device) return XR_ERROR_GRAPHICS_DEVICE_INVALID;
  if (!instance->sessions.empty()) return XR_ERROR_LIMIT_REACHED;  // one session at a time, as on a headset

  auto* session = new Session;
  session->instance = instance;
  session->vulkanInstance = binding->instance;
  session->physicalDevice = binding->physicalDevice;
  session->device = binding->device;
  session->queueFamily = binding->queueFamilyIndex;
  session->queueIndex = binding->queueIndex;
  vkGetDeviceQueue(session->device, session->queueFamily, session->queueIndex, &session->queue);
  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  poolInfo.queueFamilyIndex = session->queueFamily;
  if (vkCreateCommandPool(session->device, &poolInfo, nullptr, &session->commandPool) != VK_SUCCESS) {
    delete session;
    return XR_ERROR_RUNTIME_FAILURE;
  }
  // LOCAL: where the head was at the start, turned only about the vertical.
  const SimulatedPose start = headPose(*instance, 0.0);
  const glm::vec3 ahead = start.orientation * glm::vec3(0, 0, -1);
  session->localOrigin = {start.position, glm::angleAxis(std::atan2(-ahead.x, -ahead.z), glm::vec3(0, 1, 0))};
  instance->sessions.push_back(session);
  *sessionHandle = reinterpret_cast<XrSession>(track(session));
  session->changeState(XR_SESSION_STATE_IDLE);
  session->changeState(XR_SESSION_STATE_READY);
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL destroySession(XrSession handle) {
  CALVARIA_SESSION(handle);
  destroySessionObjects(session);
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL beginSession(XrSession handle, const XrSessionBeginInfo* info) {
  CALVARIA_SESSION(handle);
  if (session->lost) return XR_ERROR_SESSION_LOST;
  if (!info || info->type != XR_TYPE_SESSION_BEGIN_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (info->primaryViewConfigurationType != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO) return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
  if (session->running) return XR_ERROR_SESSION_RUNNING;
  if (session->state != XR_SESSION_STATE_READY) return XR_ERROR_SESSION_NOT_READY;
  session->running = true;
  return XR_SUCCESS;
}

// Down the states one at a time, as a runtime reports them, to stopping.
void stop(Session& session) {
  if (session.state == XR_SESSION_STATE_FOCUSED) session.changeState(XR_SESSION_STATE_VISIBLE);
  if (session.state == XR_SESSION_STATE_VISIBLE) session.changeState(XR_SESSION_STATE_SYNCHRONIZED);
  if (session.state == XR_SESSION_STATE_SYNCHRONIZED || session.state == XR_SESSION_STATE_READY)
    session.changeState(XR_SESSION_STATE_STOPPING);
}

XRAPI_ATTR XrResult XRAPI_CALL endSession(XrSession handle) {
  CALVARIA_SESSION(handle);
  if (session->lost) return XR_ERROR_SESSION_LOST;
  if (!session->running) return XR_ERROR_SESSION_NOT_RUNNING;
  if (session->state != XR_SESSION_STATE_STOPPING) return XR_ERROR_SESSION_NOT_STOPPING;
  session->running = false;
  session->frameBegun = false;
  session->changeState(XR_SESSION_STATE_IDLE);
  if (session->exitPending) session->changeState(XR_SESSION_STATE_EXITING);
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL requestExitSession(XrSession handle) {
  CALVARIA_SESSION(handle);
  if (session->lost) return XR_ERROR_SESSION_LOST;
  if (!session->running) return XR_ERROR_SESSION_NOT_RUNNING;
  session->exitPending = true;
  stop(*session);
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL waitFrame(XrSession handle, const XrFrameWaitInfo* info, XrFrameState* state) {
  CALVARIA_SESSION(handle);
  if (session->lost) return XR_ERROR_SESSION_LOST;
  if (!state || state->type != XR_TYPE_FRAME_STATE || (info && info->type != XR_TYPE_FRAME_WAIT_INFO)) return XR_ERROR_VALIDATION_FAILURE;
  if (!session->running) return XR_ERROR_SESSION_NOT_RUNNING;
  if (session->instance->settings.realTime && session->waitedFrame >= 0) {
    const auto due = session->lastWait + std::chrono::nanoseconds(kFramePeriod);
    std::this_thread::sleep_until(due);
  }
  session->lastWait = std::chrono::steady_clock::now();
  ++session->waitedFrame;
  if (session->state == XR_SESSION_STATE_READY) session->changeState(XR_SESSION_STATE_SYNCHRONIZED);
  state->predictedDisplayTime = displayTimeOf(session->waitedFrame);
  state->predictedDisplayPeriod = kFramePeriod;
  state->shouldRender = session->state == XR_SESSION_STATE_VISIBLE || session->state == XR_SESSION_STATE_FOCUSED ? XR_TRUE : XR_FALSE;
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL beginFrame(XrSession handle, const XrFrameBeginInfo* info) {
  CALVARIA_SESSION(handle);
  if (session->lost) return XR_ERROR_SESSION_LOST;
  if (info && info->type != XR_TYPE_FRAME_BEGIN_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (!session->running) return XR_ERROR_SESSION_NOT_RUNNING;
  if (session->waitedFrame < 0) return XR_ERROR_CALL_ORDER_INVALID;
  const bool discarded = session->frameBegun;
  session->frameBegun = true;
  return discarded ? XR_FRAME_DISCARDED : XR_SUCCESS;
}

// A projection layer is valid when both views show released images within their swapchains.
XrResult checkProjection(Session& session, const XrCompositionLayerProjection& layer, bool& withDepth) {
  if (layer.viewCount != 2 || !layer.views) return XR_ERROR_VALIDATION_FAILURE;
  if (!live<Space>(reinterpret_cast<std::uint64_t>(layer.space))) return XR_ERROR_HANDLE_INVALID;
  withDepth = true;
  for (std::uint32_t v = 0; v < 2; ++v) {
    const XrCompositionLayerProjectionView& view = layer.views[v];
    if (view.type != XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW) return XR_ERROR_VALIDATION_FAILURE;
    Swapchain* swapchain = live<Swapchain>(reinterpret_cast<std::uint64_t>(view.subImage.swapchain));
    if (!swapchain || swapchain->session != &session) return XR_ERROR_HANDLE_INVALID;
    if (swapchain->lastReleased < 0) return XR_ERROR_LAYER_INVALID;
    const XrRect2Di& rect = view.subImage.imageRect;
    if (rect.offset.x < 0 || rect.offset.y < 0 || rect.extent.width <= 0 || rect.extent.height <= 0 ||
        static_cast<std::uint32_t>(rect.offset.x + rect.extent.width) > swapchain->info.width ||
        static_cast<std::uint32_t>(rect.offset.y + rect.extent.height) > swapchain->info.height)
      return XR_ERROR_SWAPCHAIN_RECT_INVALID;
    if (view.subImage.imageArrayIndex >= swapchain->info.arraySize) return XR_ERROR_VALIDATION_FAILURE;
    bool depthHere = false;
    for (auto* next = static_cast<const XrBaseInStructure*>(view.next); next; next = next->next) {
      if (next->type != XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR) continue;
      if (!session.instance->extensions.count(XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME)) return XR_ERROR_VALIDATION_FAILURE;
      const auto* depth = reinterpret_cast<const XrCompositionLayerDepthInfoKHR*>(next);
      Swapchain* depthSwapchain = live<Swapchain>(reinterpret_cast<std::uint64_t>(depth->subImage.swapchain));
      if (!depthSwapchain || !depthSwapchain->depth || depthSwapchain->lastReleased < 0) return XR_ERROR_LAYER_INVALID;
      if (!(depth->minDepth >= 0.0f && depth->minDepth < depth->maxDepth && depth->maxDepth <= 1.0f) || depth->nearZ == depth->farZ)
        return XR_ERROR_VALIDATION_FAILURE;
      depthHere = true;
    }
    withDepth = withDepth && depthHere;
  }
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL endFrame(XrSession handle, const XrFrameEndInfo* info) {
  CALVARIA_SESSION(handle);
  if (session->lost) return XR_ERROR_SESSION_LOST;
  if (!info || info->type != XR_TYPE_FRAME_END_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (!session->running) return XR_ERROR_SESSION_NOT_RUNNING;
  if (!session->frameBegun) return XR_ERROR_CALL_ORDER_INVALID;
  if (info->displayTime <= 0) return XR_ERROR_TIME_INVALID;
  if (info->environmentBlendMode != XR_ENVIRONMENT_BLEND_MODE_OPAQUE) return XR_ERROR_ENVIRONMENT_BLEND_MODE_UNSUPPORTED;
  if (info->layerCount > XR_MIN_COMPOSITION_LAYERS_SUPPORTED) return XR_ERROR_LAYER_LIMIT_EXCEEDED;
  Report& report = session->instance->report;
  const XrCompositionLayerProjection* firstProjection = nullptr;
  bool withDepth = false;
  for (std::uint32_t k = 0; k < info->layerCount; ++k) {
    const XrCompositionLayerBaseHeader* layer = info->layers[k];
    if (!layer) return XR_ERROR_LAYER_INVALID;
    if (layer->type == XR_TYPE_COMPOSITION_LAYER_PROJECTION) {
      const auto& projection = *reinterpret_cast<const XrCompositionLayerProjection*>(layer);
      bool depth = false;
      if (const XrResult checked = checkProjection(*session, projection, depth); checked != XR_SUCCESS) return checked;
      if (!firstProjection) firstProjection = &projection, withDepth = depth;
      ++report.projectionLayers;
    } else if (layer->type == XR_TYPE_COMPOSITION_LAYER_QUAD) {
      const auto& quad = *reinterpret_cast<const XrCompositionLayerQuad*>(layer);
      Swapchain* swapchain = live<Swapchain>(reinterpret_cast<std::uint64_t>(quad.subImage.swapchain));
      if (!swapchain || swapchain->lastReleased < 0) return XR_ERROR_LAYER_INVALID;
      ++report.quadLayers;
    } else {
      return XR_ERROR_LAYER_INVALID;
    }
  }
  session->frameBegun = false;
  const long frame = session->framesEnded++;
  if (firstProjection) {
    ++report.framesSubmitted;
    if (withDepth) ++report.framesWithDepth;
    const Settings& settings = session->instance->settings;
    if (!settings.captureDirectory.empty() && (settings.captureAll || settings.captureFrames.count(frame)))
      captureSubmittedViews(*session, *firstProjection, frame);
  }
  // The first submitted frame makes the application visible and focused.
  if (session->state == XR_SESSION_STATE_SYNCHRONIZED && !session->exitPending) {
    session->changeState(XR_SESSION_STATE_VISIBLE);
    session->changeState(XR_SESSION_STATE_FOCUSED);
  }
  // A headset unplugged, as the script asks: the session is lost after this frame.
  const std::optional<long> lose = session->instance->settings.script.loseSessionAfter;
  if (lose && frame >= *lose) {
    session->lost = true;
    session->running = false;
    session->changeState(XR_SESSION_STATE_LOSS_PENDING);
    return XR_SUCCESS;
  }
  const long limit = session->instance->settings.frameLimit;
  if (limit > 0 && session->framesEnded >= limit && !session->exitPending) {
    session->exitPending = true;
    stop(*session);
  }
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL locateViews(XrSession handle, const XrViewLocateInfo* info, XrViewState* state, uint32_t capacity,
                                           uint32_t* count, XrView* views) {
  CALVARIA_SESSION(handle);
  if (session->lost) return XR_ERROR_SESSION_LOST;
  if (!info || !state || info->type != XR_TYPE_VIEW_LOCATE_INFO || state->type != XR_TYPE_VIEW_STATE) return XR_ERROR_VALIDATION_FAILURE;
  if (info->viewConfigurationType != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO) return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
  if (info->displayTime <= 0) return XR_ERROR_TIME_INVALID;
  Space* space = live<Space>(reinterpret_cast<std::uint64_t>(info->space));
  if (!space || space->session != session) return XR_ERROR_HANDLE_INVALID;
  if (!count) return XR_ERROR_VALIDATION_FAILURE;
  *count = 2;
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < 2) return XR_ERROR_SIZE_INSUFFICIENT;
  Report& report = session->instance->report;
  ++(info->displayTime == displayTimeOf(session->waitedFrame) ? report.posesAtPredictedTime : report.posesAtOtherTimes);
  const double frame = frameAt(info->displayTime);
  const std::optional<SimulatedPose> base = spacePose(*space, frame);
  if (!base) {
    state->viewStateFlags = 0;
    return XR_SUCCESS;
  }
  const SimulatedPose head = headPose(*session->instance, frame);
  for (std::uint32_t v = 0; v < 2; ++v) {
    if (views[v].type != XR_TYPE_VIEW) return XR_ERROR_VALIDATION_FAILURE;
    const SimulatedPose eye = compose(head, {{(v == 0 ? -0.5f : 0.5f) * kInterpupillaryDistance, 0.0f, 0.0f}, {1, 0, 0, 0}});
    views[v].pose = toXr(compose(inverse(*base), eye));
    views[v].fov = v == 0 ? kLeftEyeFov : kRightEyeFov;
  }
  state->viewStateFlags = XR_VIEW_STATE_ORIENTATION_VALID_BIT | XR_VIEW_STATE_POSITION_VALID_BIT |
                          XR_VIEW_STATE_ORIENTATION_TRACKED_BIT | XR_VIEW_STATE_POSITION_TRACKED_BIT;
  return XR_SUCCESS;
}

}  // namespace

void Session::changeState(XrSessionState next) {
  state = next;
  XrEventDataSessionStateChanged event{XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED};
  event.session = reinterpret_cast<XrSession>(this);
  event.state = next;
  event.time = displayTimeOf(std::max(0L, waitedFrame));
  instance->pushEvent(&event, sizeof(event));
  instance->report.sessionStates.push_back(stateName(next));
  writeReport(*instance);  // so that a test can follow the session while it runs
}

void destroySessionObjects(Session* session) {
  if (session->device) vkDeviceWaitIdle(session->device);
  while (!session->swapchains.empty()) {
    destroySwapchainImages(session->swapchains.back());
    forget(session->swapchains.back());
    session->swapchains.pop_back();
  }
  for (Space* space : session->spaces) forget(space);
  for (HandTracker* tracker : session->handTrackers) forget(tracker);
  if (session->commandPool) vkDestroyCommandPool(session->device, session->commandPool, nullptr);
  std::erase(session->instance->sessions, session);
  // Events of a destroyed session are no longer delivered.
  std::erase_if(session->instance->events, [&](const XrEventDataBuffer& event) {
    return event.type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED &&
           reinterpret_cast<const XrEventDataSessionStateChanged&>(event).session == reinterpret_cast<XrSession>(session);
  });
  forget(session);
}

void writeReport(const Instance& instance) {
  const std::string& path = instance.settings.reportPath;
  if (path.empty()) return;
  const Report& report = instance.report;
  nlohmann::json json = {{"frames_submitted", report.framesSubmitted},
                         {"frames_with_depth", report.framesWithDepth},
                         {"projection_layers", report.projectionLayers},
                         {"quad_layers", report.quadLayers},
                         {"poses_at_predicted_time", report.posesAtPredictedTime},
                         {"poses_at_other_times", report.posesAtOtherTimes},
                         {"session_states", report.sessionStates},
                         {"interaction_profile", report.interactionProfile},
                         {"haptics", nlohmann::json::array()}};
  for (const Report::Haptic& haptic : report.haptics)
    json["haptics"].push_back({{"frame", haptic.frame},
                               {"action", haptic.action},
                               {"subaction_path", haptic.subactionPath},
                               {"amplitude", haptic.amplitude},
                               {"duration_ns", haptic.duration}});
  const std::string temporary = path + ".tmp";
  std::ofstream(temporary) << json.dump(2) << "\n";
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) std::fprintf(stderr, "calvaria simulated headset: cannot write %s: %s\n", path.c_str(), error.message().c_str());
}

void addSessionFunctions(FunctionTable& table) {
  table["xrCreateSession"] = entry(&createSession);
  table["xrDestroySession"] = entry(&destroySession);
  table["xrBeginSession"] = entry(&beginSession);
  table["xrEndSession"] = entry(&endSession);
  table["xrRequestExitSession"] = entry(&requestExitSession);
  table["xrWaitFrame"] = entry(&waitFrame);
  table["xrBeginFrame"] = entry(&beginFrame);
  table["xrEndFrame"] = entry(&endFrame);
  table["xrLocateViews"] = entry(&locateViews);
}

}  // namespace calvaria::xr_runtime
