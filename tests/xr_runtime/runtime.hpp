// The state of the simulated OpenXR runtime: its handles (instance, session, swapchain, space,
// action set, action) and what they hold. Each entry point (entry_points.cpp) takes the one runtime
// lock, checks its handles against the live ones and works on these structs.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>
#define XR_USE_GRAPHICS_API_VULKAN
#define XR_NO_PROTOTYPES
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

#include "input_script.hpp"

namespace calvaria::xr_runtime {

// The simulated display runs at 90 Hz; frame k is shown at kFirstDisplayTime + k * kFramePeriod.
constexpr XrDuration kFramePeriod = 11'111'111;
constexpr XrTime kFirstDisplayTime = 1'000'000'000;
constexpr float kInterpupillaryDistance = 0.063f;  // metres
constexpr std::uint32_t kDefaultViewWidth = 1832, kDefaultViewHeight = 1920;
constexpr XrSystemId kSystemId = 1;

double frameAt(XrTime time);
XrTime displayTimeOf(long frame);

struct Session;
struct ActionSet;
struct Action;

// What a test reads afterwards (written as JSON where CALVARIA_XR_REPORT points).
struct Report {
  long framesSubmitted = 0, framesWithDepth = 0, projectionLayers = 0, quadLayers = 0;
  long posesAtPredictedTime = 0, posesAtOtherTimes = 0;
  std::vector<std::string> sessionStates;
  std::string interactionProfile;
  struct Haptic {
    long frame;
    std::string action, subactionPath;
    float amplitude;
    XrDuration duration;
  };
  std::vector<Haptic> haptics;
};

// Where the simulation's settings come from: the script, then the environment, which wins.
struct Settings {
  InputScript script;
  long frameLimit = 0;  // 0: the session runs until the application ends it
  std::uint32_t viewWidth = kDefaultViewWidth, viewHeight = kDefaultViewHeight;
  std::string captureDirectory;
  std::set<long> captureFrames;
  bool captureAll = false;
  std::string reportPath;
  bool realTime = false;  // pace xrWaitFrame at 90 Hz of wall time
};

struct Instance {
  std::string applicationName;
  std::set<std::string> extensions;
  Settings settings;
  std::vector<std::string> paths{""};  // XrPath k names paths[k]; 0 is XR_NULL_PATH
  std::map<std::string, XrPath> pathIds;
  std::deque<XrEventDataBuffer> events;
  bool graphicsRequirementsQueried = false;
  VkInstance vulkanInstance = VK_NULL_HANDLE;  // the one xrCreateVulkanInstanceKHR made or xrGetVulkanGraphicsDevice2KHR saw
  VkPhysicalDevice vulkanPhysicalDevice = VK_NULL_HANDLE;
  std::vector<Session*> sessions;
  std::vector<ActionSet*> actionSets;
  std::map<std::string, std::vector<std::pair<Action*, std::string>>> suggestedBindings;  // profile -> action, path
  Report report;

  XrPath pathOf(const std::string& text);
  const std::string& pathText(XrPath path) const { return paths.at(path); }
  void pushEvent(const void* event, std::size_t size);
};

struct ActionSet {
  Instance* instance;
  std::string name, localizedName;
  std::uint32_t priority;
  std::vector<Action*> actions;
  bool attached = false;
};

struct Action {
  ActionSet* set;
  std::string name, localizedName;
  XrActionType type;
  std::vector<XrPath> subactionPaths;
};

struct Swapchain {
  Session* session;
  XrSwapchainCreateInfo info;
  bool depth = false;
  std::vector<VkImage> images;
  std::vector<VkDeviceMemory> memory;
  std::deque<std::uint32_t> acquired;
  bool waited = false;
  std::uint32_t nextImage = 0;
  int lastReleased = -1;
};

struct Space {
  Session* session;
  std::optional<XrReferenceSpaceType> reference;  // or an action space:
  Action* action = nullptr;
  XrPath subactionPath = XR_NULL_PATH;
  XrPosef offset;
};

struct HandTracker {
  Session* session;
  XrHandEXT hand;
};

struct ActionInput {
  bool active = false;
  float value[2] = {0.0f, 0.0f};  // boolean as 0/1, float, or a 2D vector
  bool changed = false;
  XrTime lastChange = 0;
};

struct Session {
  Instance* instance;
  XrSessionState state = XR_SESSION_STATE_UNKNOWN;
  bool running = false, exitPending = false;
  bool lost = false;  // after LOSS_PENDING every call on the session answers XR_ERROR_SESSION_LOST
  VkInstance vulkanInstance;
  VkPhysicalDevice physicalDevice;
  VkDevice device;
  std::uint32_t queueFamily, queueIndex;
  VkQueue queue = VK_NULL_HANDLE;
  VkCommandPool commandPool = VK_NULL_HANDLE;
  long waitedFrame = -1;  // the frame of the last xrWaitFrame
  bool frameBegun = false;
  long framesEnded = 0;
  double inputFrame = 0.0;  // the frame the inputs were last synchronised for
  SimulatedPose localOrigin;
  std::vector<Swapchain*> swapchains;
  std::vector<Space*> spaces;
  std::vector<HandTracker*> handTrackers;
  std::vector<ActionSet*> attachedSets;
  std::string profile;  // the interaction profile the simulated controllers are, once attached
  bool profileAnnounced = false;
  std::map<std::pair<const Action*, XrPath>, ActionInput> inputs;
  std::chrono::steady_clock::time_point lastWait{};

  void changeState(XrSessionState next);
};

// The live handles of each kind: a handle is the address of its struct, checked before use.
template <class T>
std::set<T*>& liveObjects() {
  static std::set<T*> objects;
  return objects;
}
template <class T>
T* live(std::uint64_t handle) {
  T* object = reinterpret_cast<T*>(handle);
  return liveObjects<T>().count(object) ? object : nullptr;
}
template <class T>
std::uint64_t track(T* object) {
  liveObjects<T>().insert(object);
  return reinterpret_cast<std::uint64_t>(object);
}
template <class T>
void forget(T* object) {
  liveObjects<T>().erase(object);
  delete object;
}

// The table xrGetInstanceProcAddr answers from; each part of the runtime adds its functions.
using FunctionTable = std::map<std::string, PFN_xrVoidFunction>;
void addInstanceFunctions(FunctionTable& table);
void addSessionFunctions(FunctionTable& table);
void addSwapchainFunctions(FunctionTable& table);
void addSpaceFunctions(FunctionTable& table);
void addActionFunctions(FunctionTable& table);
void addVulkanFunctions(FunctionTable& table);
void addHandTrackingFunctions(FunctionTable& table);

template <class F>
PFN_xrVoidFunction entry(F* function) {
  return reinterpret_cast<PFN_xrVoidFunction>(function);
}

// Every entry point holds this lock: the runtime is simple rather than concurrent.
std::mutex& runtimeLock();

// The two-call idiom of OpenXR enumerations: the count, then the items if there is room.
template <class T>
XrResult enumerate(std::uint32_t capacity, std::uint32_t* count, T* out, const std::vector<T>& items) {
  if (!count) return XR_ERROR_VALIDATION_FAILURE;
  *count = static_cast<std::uint32_t>(items.size());
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < items.size()) return XR_ERROR_SIZE_INSUFFICIENT;
  if (!out) return XR_ERROR_VALIDATION_FAILURE;
  for (std::size_t k = 0; k < items.size(); ++k) out[k] = items[k];
  return XR_SUCCESS;
}
XrResult enumerateString(std::uint32_t capacity, std::uint32_t* count, char* out, const std::string& text);

// The session's destruction, with its swapchains and spaces (xrDestroyInstance destroys its sessions).
void destroySessionObjects(Session* session);
void destroyActionSetObjects(ActionSet* set);
void destroySwapchainImages(Swapchain* swapchain);
void writeReport(const Instance& instance);
void captureSubmittedViews(Session& session, const XrCompositionLayerProjection& layer, long frame);

// Poses in the simulated tracking space (the stage: floor at y = 0, -z ahead).
SimulatedPose headPose(const Instance& instance, double frame);
std::optional<SimulatedPose> inputPose(const Instance& instance, const std::string& path, double frame);
std::vector<float> inputValues(const Instance& instance, const std::string& path, double frame);
std::optional<SimulatedPose> spacePose(const Space& space, double frame);
// The binding paths of an action in the session's interaction profile, for one subaction path or all.
std::vector<std::string> boundPaths(const Session& session, const Action& action, XrPath subactionPath);
SimulatedPose fromXr(const XrPosef& pose);
XrPosef toXr(const SimulatedPose& pose);
SimulatedPose compose(const SimulatedPose& a, const SimulatedPose& b);
SimulatedPose inverse(const SimulatedPose& pose);

}  // namespace calvaria::xr_runtime
