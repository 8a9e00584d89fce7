// The simulated headset through the Khronos loader, as any application meets it: instance and
// paths, bindings checked against the interaction profiles, the session's states up to exiting after
// the scripted number of frames, scripted poses and buttons read back at the predicted display
// time, haptics in the report.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>
#define XR_USE_GRAPHICS_API_VULKAN
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

#include <nlohmann/json.hpp>

namespace {

#define XR_OK(call) ASSERT_EQ((call), XR_SUCCESS) << #call

template <class F>
F function(XrInstance instance, const char* name) {
  PFN_xrVoidFunction found = nullptr;
  EXPECT_EQ(xrGetInstanceProcAddr(instance, name, &found), XR_SUCCESS) << name;
  return reinterpret_cast<F>(found);
}

class SimulatedRuntime : public ::testing::Test {
 protected:
  void SetUp() override {
    work_ = std::filesystem::temp_directory_path() / ("calvaria_xr_" + std::to_string(::getpid()) + "_" +
                                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(work_);
    setenv("XR_RUNTIME_JSON", CALVARIA_SIMULATED_XR_MANIFEST, 1);
    setenv("CALVARIA_XR_REPORT", (work_ / "report.json").c_str(), 1);
    unsetenv("CALVARIA_XR_SCRIPT");
    unsetenv("CALVARIA_XR_FRAMES");
  }
  void TearDown() override {
    if (session_) xrDestroySession(session_);
    if (device_) vkDestroyDevice(device_, nullptr);
    if (vulkan_) vkDestroyInstance(vulkan_, nullptr);
    if (instance_) xrDestroyInstance(instance_);
    std::filesystem::remove_all(work_);
  }

  void useScript(const std::string& text) {
    const std::filesystem::path path = work_ / "script.txt";
    std::ofstream(path) << text;
    setenv("CALVARIA_XR_SCRIPT", path.c_str(), 1);
  }

  XrResult createInstance(std::vector<const char*> extensions = {XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME}) {
    XrInstanceCreateInfo info{XR_TYPE_INSTANCE_CREATE_INFO};
    std::snprintf(info.applicationInfo.applicationName, sizeof(info.applicationInfo.applicationName), "calvaria runtime test");
    info.applicationInfo.apiVersion = XR_CURRENT_API_VERSION;
    info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
    info.enabledExtensionNames = extensions.data();
    return xrCreateInstance(&info, &instance_);
  }

  // Vulkan through the runtime (XR_KHR_vulkan_enable2), then the session.
  void createSession() {
    XrSystemGetInfo systemInfo{XR_TYPE_SYSTEM_GET_INFO};
    systemInfo.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
    XR_OK(xrGetSystem(instance_, &systemInfo, &system_));
    XrGraphicsRequirementsVulkan2KHR requirements{XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN2_KHR};
    XR_OK(function<PFN_xrGetVulkanGraphicsRequirements2KHR>(instance_, "xrGetVulkanGraphicsRequirements2KHR")(instance_, system_, &requirements));
    VkApplicationInfo application{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    application.apiVersion = VK_API_VERSION_1_1;
    VkInstanceCreateInfo vulkanInfo{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    vulkanInfo.pApplicationInfo = &application;
    XrVulkanInstanceCreateInfoKHR instanceInfo{XR_TYPE_VULKAN_INSTANCE_CREATE_INFO_KHR};
    instanceInfo.systemId = system_;
    instanceInfo.pfnGetInstanceProcAddr = &vkGetInstanceProcAddr;
    instanceInfo.vulkanCreateInfo = &vulkanInfo;
    VkResult vulkanResult = VK_ERROR_UNKNOWN;
    XR_OK(function<PFN_xrCreateVulkanInstanceKHR>(instance_, "xrCreateVulkanInstanceKHR")(instance_, &instanceInfo, &vulkan_, &vulkanResult));
    ASSERT_EQ(vulkanResult, VK_SUCCESS);
    XrVulkanGraphicsDeviceGetInfoKHR deviceGet{XR_TYPE_VULKAN_GRAPHICS_DEVICE_GET_INFO_KHR};
    deviceGet.systemId = system_;
    deviceGet.vulkanInstance = vulkan_;
    XR_OK(function<PFN_xrGetVulkanGraphicsDevice2KHR>(instance_, "xrGetVulkanGraphicsDevice2KHR")(instance_, &deviceGet, &physical_));
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = 0;  // lavapipe's one family does graphics
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    VkDeviceCreateInfo vulkanDevice{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    vulkanDevice.queueCreateInfoCount = 1;
    vulkanDevice.pQueueCreateInfos = &queueInfo;
    XrVulkanDeviceCreateInfoKHR deviceInfo{XR_TYPE_VULKAN_DEVICE_CREATE_INFO_KHR};
    deviceInfo.systemId = system_;
    deviceInfo.pfnGetInstanceProcAddr = &vkGetInstanceProcAddr;
    deviceInfo.vulkanPhysicalDevice = physical_;
    deviceInfo.vulkanCreateInfo = &vulkanDevice;
    XR_OK(function<PFN_xrCreateVulkanDeviceKHR>(instance_, "xrCreateVulkanDeviceKHR")(instance_, &deviceInfo, &device_, &vulkanResult));
    ASSERT_EQ(vulkanResult, VK_SUCCESS);
    XrGraphicsBindingVulkan2KHR binding{XR_TYPE_GRAPHICS_BINDING_VULKAN2_KHR};
    binding.instance = vulkan_;
    binding.physicalDevice = physical_;
    binding.device = device_;
    XrSessionCreateInfo sessionInfo{XR_TYPE_SESSION_CREATE_INFO};
    sessionInfo.next = &binding;
    sessionInfo.systemId = system_;
    XR_OK(xrCreateSession(instance_, &sessionInfo, &session_));
  }

  XrPath path(const char* text) {
    XrPath made = XR_NULL_PATH;
    EXPECT_EQ(xrStringToPath(instance_, text, &made), XR_SUCCESS) << text;
    return made;
  }

  std::vector<XrSessionState> pollStates() {
    std::vector<XrSessionState> states;
    XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
    while (xrPollEvent(instance_, &event) == XR_SUCCESS) {
      if (event.type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED)
        states.push_back(reinterpret_cast<XrEventDataSessionStateChanged&>(event).state);
      event = {XR_TYPE_EVENT_DATA_BUFFER};
    }
    return states;
  }

  nlohmann::json report() {
    xrDestroySession(session_);
    session_ = XR_NULL_HANDLE;
    xrDestroyInstance(instance_);
    instance_ = XR_NULL_HANDLE;
    return nlohmann::json::parse(std::ifstream(work_ / "report.json"));
  }

  std::filesystem::path work_;
  XrInstance instance_ = XR_NULL_HANDLE;
  XrSystemId system_ = XR_NULL_SYSTEM_ID;
  VkInstance vulkan_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  XrSession session_ = XR_NULL_HANDLE;
};

TEST_F(SimulatedRuntime, InstanceNamesItselfAndRefusesWhatItLacks) {
  ASSERT_EQ(createInstance({"XR_KHR_no_such_extension"}), XR_ERROR_EXTENSION_NOT_PRESENT);
  XR_OK(createInstance({XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME, XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME}));
  XrInstanceProperties properties{XR_TYPE_INSTANCE_PROPERTIES};
  XR_OK(xrGetInstanceProperties(instance_, &properties));
  EXPECT_STREQ(properties.runtimeName, "Calvaria simulated headset");
  XrSystemGetInfo handheld{XR_TYPE_SYSTEM_GET_INFO};
  handheld.formFactor = XR_FORM_FACTOR_HANDHELD_DISPLAY;
  XrSystemId system = XR_NULL_SYSTEM_ID;
  EXPECT_EQ(xrGetSystem(instance_, &handheld, &system), XR_ERROR_FORM_FACTOR_UNSUPPORTED);

  // Paths round-trip; malformed ones are refused.
  const XrPath aim = path("/user/hand/right/input/aim/pose");
  EXPECT_EQ(path("/user/hand/right/input/aim/pose"), aim);
  char text[XR_MAX_PATH_LENGTH];
  std::uint32_t length = 0;
  XR_OK(xrPathToString(instance_, aim, sizeof(text), &length, text));
  EXPECT_STREQ(text, "/user/hand/right/input/aim/pose");
  XrPath bad = XR_NULL_PATH;
  for (const char* malformed : {"user/hand", "/user/Hand", "/user//hand", "/user/hand/", "/user/./hand"})
    EXPECT_EQ(xrStringToPath(instance_, malformed, &bad), XR_ERROR_PATH_FORMAT_INVALID) << malformed;

  // Views: two, at the recommended size the environment asks for.
  setenv("CALVARIA_XR_VIEW_SIZE", "320x240", 1);
  xrDestroyInstance(instance_);
  XR_OK(createInstance());
  unsetenv("CALVARIA_XR_VIEW_SIZE");
  XrSystemGetInfo hmd{XR_TYPE_SYSTEM_GET_INFO};
  hmd.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
  XR_OK(xrGetSystem(instance_, &hmd, &system));
  std::uint32_t count = 0;
  XR_OK(xrEnumerateViewConfigurationViews(instance_, system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 0, &count, nullptr));
  ASSERT_EQ(count, 2u);
  std::vector<XrViewConfigurationView> views(2, {XR_TYPE_VIEW_CONFIGURATION_VIEW});
  EXPECT_EQ(xrEnumerateViewConfigurationViews(instance_, system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 1, &count, views.data()),
            XR_ERROR_SIZE_INSUFFICIENT);
  XR_OK(xrEnumerateViewConfigurationViews(instance_, system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 2, &count, views.data()));
  EXPECT_EQ(views[1].recommendedImageRectWidth, 320u);
  EXPECT_EQ(views[1].recommendedImageRectHeight, 240u);
}

TEST_F(SimulatedRuntime, BindingsAreCheckedAgainstTheProfile) {
  XR_OK(createInstance());
  XrActionSetCreateInfo setInfo{XR_TYPE_ACTION_SET_CREATE_INFO};
  std::snprintf(setInfo.actionSetName, sizeof(setInfo.actionSetName), "planning");
  std::snprintf(setInfo.localizedActionSetName, sizeof(setInfo.localizedActionSetName), "Planning");
  XrActionSet set = XR_NULL_HANDLE;
  XR_OK(xrCreateActionSet(instance_, &setInfo, &set));
  EXPECT_EQ(xrCreateActionSet(instance_, &setInfo, &set), XR_ERROR_NAME_DUPLICATED);
  XrActionCreateInfo actionInfo{XR_TYPE_ACTION_CREATE_INFO};
  actionInfo.actionType = XR_ACTION_TYPE_BOOLEAN_INPUT;
  std::snprintf(actionInfo.actionName, sizeof(actionInfo.actionName), "select");
  std::snprintf(actionInfo.localizedActionName, sizeof(actionInfo.localizedActionName), "Select");
  XrAction select = XR_NULL_HANDLE;
  XR_OK(xrCreateAction(set, &actionInfo, &select));

  XrActionSuggestedBinding binding{select, path("/user/hand/right/input/a/click")};
  XrInteractionProfileSuggestedBinding suggested{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
  suggested.countSuggestedBindings = 1;
  suggested.suggestedBindings = &binding;
  suggested.interactionProfile = path("/interaction_profiles/oculus/touch_controller");
  XR_OK(xrSuggestInteractionProfileBindings(instance_, &suggested));
  binding.binding = path("/user/hand/left/input/a/click");  // A is on the right controller only
  EXPECT_EQ(xrSuggestInteractionProfileBindings(instance_, &suggested), XR_ERROR_PATH_UNSUPPORTED);
  suggested.interactionProfile = path("/interaction_profiles/khr/simple_controller");
  binding.binding = path("/user/hand/left/input/select/click");
  XR_OK(xrSuggestInteractionProfileBindings(instance_, &suggested));
  suggested.interactionProfile = path("/interaction_profiles/acme/no_such_controller");
  EXPECT_EQ(xrSuggestInteractionProfileBindings(instance_, &suggested), XR_ERROR_PATH_UNSUPPORTED);
}

TEST_F(SimulatedRuntime, ScriptedSessionRunsToExitingWithPosesButtonsAndHaptics) {
  useScript(
      "frames 40\n"
      "at 0\n"
      "/user/head 0 1.6 0  0 0 0\n"
      "/user/hand/right/input/aim/pose 0.2 1.4 -0.3  0 0 0\n"
      "/user/hand/right/input/trigger/value 0\n"
      "at 20\n"
      "/user/hand/right/input/aim/pose 0.2 1.4 -0.5  90 0 0\n"
      "/user/hand/right/input/trigger/value 1\n");
  XR_OK(createInstance({XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME}));
  createSession();
  ASSERT_NE(session_, XR_NULL_HANDLE);

  XrActionSetCreateInfo setInfo{XR_TYPE_ACTION_SET_CREATE_INFO};
  std::snprintf(setInfo.actionSetName, sizeof(setInfo.actionSetName), "planning");
  std::snprintf(setInfo.localizedActionSetName, sizeof(setInfo.localizedActionSetName), "Planning");
  XrActionSet set = XR_NULL_HANDLE;
  XR_OK(xrCreateActionSet(instance_, &setInfo, &set));
  const XrPath right = path("/user/hand/right");
  const auto makeAction = [&](XrActionType type, const char* name) {
    XrActionCreateInfo info{XR_TYPE_ACTION_CREATE_INFO};
    info.actionType = type;
    std::snprintf(info.actionName, sizeof(info.actionName), "%s", name);
    std::snprintf(info.localizedActionName, sizeof(info.localizedActionName), "%s", name);
    info.countSubactionPaths = 1;
    info.subactionPaths = &right;
    XrAction action = XR_NULL_HANDLE;
    EXPECT_EQ(xrCreateAction(set, &info, &action), XR_SUCCESS);
    return action;
  };
  const XrAction trigger = makeAction(XR_ACTION_TYPE_BOOLEAN_INPUT, "trigger");
  const XrAction aim = makeAction(XR_ACTION_TYPE_POSE_INPUT, "aim");
  const XrAction buzz = makeAction(XR_ACTION_TYPE_VIBRATION_OUTPUT, "buzz");
  std::vector<XrActionSuggestedBinding> bindings{{trigger, path("/user/hand/right/input/trigger/value")},
                                                 {aim, path("/user/hand/right/input/aim/pose")},
                                                 {buzz, path("/user/hand/right/output/haptic")}};
  XrInteractionProfileSuggestedBinding suggested{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
  suggested.interactionProfile = path("/interaction_profiles/oculus/touch_controller");
  suggested.countSuggestedBindings = static_cast<std::uint32_t>(bindings.size());
  suggested.suggestedBindings = bindings.data();
  XR_OK(xrSuggestInteractionProfileBindings(instance_, &suggested));
  XrSessionActionSetsAttachInfo attach{XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO};
  attach.countActionSets = 1;
  attach.actionSets = &set;
  XR_OK(xrAttachSessionActionSets(session_, &attach));

  XrReferenceSpaceCreateInfo stageInfo{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
  stageInfo.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_STAGE;
  stageInfo.poseInReferenceSpace.orientation.w = 1.0f;
  XrSpace stage = XR_NULL_HANDLE;
  XR_OK(xrCreateReferenceSpace(session_, &stageInfo, &stage));
  XrActionSpaceCreateInfo aimInfo{XR_TYPE_ACTION_SPACE_CREATE_INFO};
  aimInfo.action = aim;
  aimInfo.subactionPath = right;
  aimInfo.poseInActionSpace.orientation.w = 1.0f;
  XrSpace aimSpace = XR_NULL_HANDLE;
  XR_OK(xrCreateActionSpace(session_, &aimInfo, &aimSpace));

  EXPECT_EQ(pollStates(), (std::vector<XrSessionState>{XR_SESSION_STATE_IDLE, XR_SESSION_STATE_READY}));
  XrSessionBeginInfo begin{XR_TYPE_SESSION_BEGIN_INFO};
  begin.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  XR_OK(xrBeginSession(session_, &begin));

  std::vector<XrSessionState> states;
  int frames = 0;
  bool pressedSeen = false;
  for (; frames < 100; ++frames) {
    for (XrSessionState state : pollStates()) states.push_back(state);
    if (!states.empty() && states.back() == XR_SESSION_STATE_STOPPING) break;
    XrFrameState frame{XR_TYPE_FRAME_STATE};
    XR_OK(xrWaitFrame(session_, nullptr, &frame));
    EXPECT_EQ(frame.predictedDisplayPeriod, 11'111'111);
    XR_OK(xrBeginFrame(session_, nullptr));
    XrActiveActionSet active{set, XR_NULL_PATH};
    XrActionsSyncInfo sync{XR_TYPE_ACTIONS_SYNC_INFO};
    sync.countActiveActionSets = 1;
    sync.activeActionSets = &active;
    const XrResult synced = xrSyncActions(session_, &sync);
    EXPECT_TRUE(synced == XR_SUCCESS || synced == XR_SESSION_NOT_FOCUSED);
    XrActionStateGetInfo get{XR_TYPE_ACTION_STATE_GET_INFO};
    get.action = trigger;
    XrActionStateBoolean pressed{XR_TYPE_ACTION_STATE_BOOLEAN};
    XR_OK(xrGetActionStateBoolean(session_, &get, &pressed));
    if (synced == XR_SUCCESS) {
      // The trigger ramps 0 -> 1 over frames 0..20; pressed from value 0.5, frame 10.
      EXPECT_EQ(pressed.currentState == XR_TRUE, frames >= 10) << "frame " << frames;
      EXPECT_TRUE(pressed.isActive);
      if (pressed.currentState && !pressedSeen) {
        EXPECT_TRUE(pressed.changedSinceLastSync);
        XrHapticActionInfo hapticInfo{XR_TYPE_HAPTIC_ACTION_INFO};
        hapticInfo.action = buzz;
        XrHapticVibration vibration{XR_TYPE_HAPTIC_VIBRATION};
        vibration.amplitude = 0.6f;
        vibration.duration = 20'000'000;
        vibration.frequency = XR_FREQUENCY_UNSPECIFIED;
        XR_OK(xrApplyHapticFeedback(session_, &hapticInfo, reinterpret_cast<XrHapticBaseHeader*>(&vibration)));
        pressedSeen = true;
      }
    }
    if (frames == 20) {  // the aim pose at the predicted time is the keyframe's
      XrSpaceLocation location{XR_TYPE_SPACE_LOCATION};
      XR_OK(xrLocateSpace(aimSpace, stage, frame.predictedDisplayTime, &location));
      EXPECT_TRUE(location.locationFlags & XR_SPACE_LOCATION_POSITION_VALID_BIT);
      EXPECT_NEAR(location.pose.position.z, -0.5f, 1e-5f);
      EXPECT_NEAR(location.pose.position.x, 0.2f, 1e-5f);
      EXPECT_NEAR(std::abs(location.pose.orientation.y), std::sqrt(0.5f), 1e-5f);  // turned 90 degrees about up
      XrViewLocateInfo viewInfo{XR_TYPE_VIEW_LOCATE_INFO};
      viewInfo.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
      viewInfo.displayTime = frame.predictedDisplayTime;
      viewInfo.space = stage;
      XrViewState viewState{XR_TYPE_VIEW_STATE};
      std::vector<XrView> views(2, {XR_TYPE_VIEW});
      std::uint32_t count = 0;
      XR_OK(xrLocateViews(session_, &viewInfo, &viewState, 2, &count, views.data()));
      EXPECT_NEAR(views[1].pose.position.x - views[0].pose.position.x, 0.063f, 1e-5f);
      EXPECT_NEAR(views[0].pose.position.y, 1.6f, 1e-5f);
    }
    XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
    end.displayTime = frame.predictedDisplayTime;
    end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
    XR_OK(xrEndFrame(session_, &end));
  }
  EXPECT_EQ(frames, 40);
  EXPECT_TRUE(pressedSeen);
  XR_OK(xrEndSession(session_));
  for (XrSessionState state : pollStates()) states.push_back(state);
  EXPECT_EQ(states, (std::vector<XrSessionState>{XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_VISIBLE, XR_SESSION_STATE_FOCUSED,
                                                 XR_SESSION_STATE_VISIBLE, XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_STOPPING,
                                                 XR_SESSION_STATE_IDLE, XR_SESSION_STATE_EXITING}));
  const nlohmann::json written = report();
  ASSERT_EQ(written["haptics"].size(), 1u);
  EXPECT_EQ(written["haptics"][0]["action"], "buzz");
  EXPECT_EQ(written["haptics"][0]["frame"], 10);
  EXPECT_EQ(written["interaction_profile"], "/interaction_profiles/oculus/touch_controller");
  EXPECT_EQ(written["poses_at_other_times"], 0);
  EXPECT_EQ(written["poses_at_predicted_time"], 2);
}

TEST_F(SimulatedRuntime, FrameCallsOutOfOrderAreRefused) {
  XR_OK(createInstance());
  createSession();
  XrFrameState frame{XR_TYPE_FRAME_STATE};
  EXPECT_EQ(xrWaitFrame(session_, nullptr, &frame), XR_ERROR_SESSION_NOT_RUNNING);
  XrSessionBeginInfo begin{XR_TYPE_SESSION_BEGIN_INFO};
  begin.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  XR_OK(xrBeginSession(session_, &begin));
  EXPECT_EQ(xrBeginSession(session_, &begin), XR_ERROR_SESSION_RUNNING);
  EXPECT_EQ(xrBeginFrame(session_, nullptr), XR_ERROR_CALL_ORDER_INVALID);
  XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
  end.displayTime = 1;
  end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  EXPECT_EQ(xrEndFrame(session_, &end), XR_ERROR_CALL_ORDER_INVALID);
  EXPECT_EQ(xrEndSession(session_), XR_ERROR_SESSION_NOT_STOPPING);
  XR_OK(xrRequestExitSession(session_));
  XR_OK(xrEndSession(session_));
}

// The core validation layer, as the VR tests run it, reports misuse into its file: so an empty file
// after a test means the application used OpenXR correctly.
TEST_F(SimulatedRuntime, CoreValidationLayerReportsMisuse) {
  const std::filesystem::path messages = work_ / "validation.txt";
  setenv("XR_ENABLE_API_LAYERS", "XR_APILAYER_LUNARG_core_validation", 1);
  setenv("XR_CORE_VALIDATION_EXPORT_TYPE", "text", 1);
  setenv("XR_CORE_VALIDATION_FILE_NAME", messages.c_str(), 1);
  const XrResult created = createInstance();
  unsetenv("XR_ENABLE_API_LAYERS");
  XR_OK(created);
  XrSystemGetInfo correct{XR_TYPE_SYSTEM_GET_INFO};
  correct.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
  XrSystemId system = XR_NULL_SYSTEM_ID;
  XR_OK(xrGetSystem(instance_, &correct, &system));
  EXPECT_FALSE(std::filesystem::exists(messages));
  XrSystemGetInfo wrongType{XR_TYPE_SESSION_BEGIN_INFO};
  wrongType.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
  EXPECT_EQ(xrGetSystem(instance_, &wrongType, &system), XR_ERROR_VALIDATION_FAILURE);
  ASSERT_TRUE(std::filesystem::exists(messages));
  std::stringstream text;
  text << std::ifstream(messages).rdbuf();
  EXPECT_NE(text.str().find("VALID_ERROR"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("xrGetSystem"), std::string::npos) << text.str();
}

}  // namespace
