#include "calvaria/xr/headset.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "calvaria/renderer/render_error.hpp"
#include "calvaria/renderer/scene_images.hpp"
#include "calvaria/xr/world_placement.hpp"
#include "calvaria/xr/xr_error.hpp"

namespace calvaria::xr {
namespace {

template <class F>
F instanceFunction(XrInstance instance, const char* name) {
  PFN_xrVoidFunction function = nullptr;
  CALVARIA_XR(xrGetInstanceProcAddr(instance, name, &function));
  return reinterpret_cast<F>(function);
}

template <class T>
std::vector<T> enumerated(const std::function<XrResult(std::uint32_t, std::uint32_t*, T*)>& call, T blank, const char* name) {
  std::uint32_t count = 0;
  checkXr(call(0, &count, nullptr), name);
  std::vector<T> items(count, blank);
  checkXr(call(count, &count, items.data()), name);
  items.resize(count);
  return items;
}

// The first of `wanted` that the runtime offers, or nothing.
std::optional<VkFormat> firstOffered(const std::vector<std::int64_t>& offered, std::initializer_list<VkFormat> wanted) {
  for (VkFormat format : wanted)
    if (std::find(offered.begin(), offered.end(), static_cast<std::int64_t>(format)) != offered.end()) return format;
  return std::nullopt;
}

}  // namespace

NoRuntimeError::NoRuntimeError()
    : std::runtime_error("no OpenXR runtime found — install Monado or SteamVR, or use `calvaria view`") {}

Headset::Headset(const HeadsetOptions& options) {
  try {
    createInstance();
    createGpu(options);
    createSession();
    createSwapchains();
  } catch (...) {
    destroy();
    throw;
  }
}

Headset::~Headset() { destroy(); }

void Headset::destroy() {
  target_.reset();
  if (depthSwapchain_) xrDestroySwapchain(depthSwapchain_), depthSwapchain_ = XR_NULL_HANDLE;
  if (colourSwapchain_) xrDestroySwapchain(colourSwapchain_), colourSwapchain_ = XR_NULL_HANDLE;
  if (roomSpace_) xrDestroySpace(roomSpace_), roomSpace_ = XR_NULL_HANDLE;
  if (session_) xrDestroySession(session_), session_ = XR_NULL_HANDLE;  // before the device it draws with
  gpu_.reset();
  if (instance_) xrDestroyInstance(instance_), instance_ = XR_NULL_HANDLE;
}

void Headset::createInstance() {
  // The loader prints its own errors when no runtime is found; we say it once, in our words.
  setenv("XR_LOADER_DEBUG", "none", 0);
  std::uint32_t count = 0;
  if (XR_FAILED(xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr))) throw NoRuntimeError();
  const std::vector<XrExtensionProperties> extensions = enumerated<XrExtensionProperties>(
      [](std::uint32_t capacity, std::uint32_t* n, XrExtensionProperties* out) {
        return xrEnumerateInstanceExtensionProperties(nullptr, capacity, n, out);
      },
      {XR_TYPE_EXTENSION_PROPERTIES}, "xrEnumerateInstanceExtensionProperties");
  const auto offered = [&](const char* name) {
    return std::any_of(extensions.begin(), extensions.end(), [&](const XrExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
  };
  if (!offered(XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME))
    throw XrError("the OpenXR runtime does not offer Vulkan (XR_KHR_vulkan_enable2), which Calvaria draws with", XR_ERROR_EXTENSION_NOT_PRESENT);
  depthOffered_ = offered(XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME);
  const bool handsOffered = offered(XR_EXT_HAND_TRACKING_EXTENSION_NAME);
  std::vector<const char*> enabled{XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME};
  if (depthOffered_) enabled.push_back(XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME);
  if (handsOffered) enabled.push_back(XR_EXT_HAND_TRACKING_EXTENSION_NAME);

  XrInstanceCreateInfo info{XR_TYPE_INSTANCE_CREATE_INFO};
  std::snprintf(info.applicationInfo.applicationName, sizeof(info.applicationInfo.applicationName), "Calvaria");
  std::snprintf(info.applicationInfo.engineName, sizeof(info.applicationInfo.engineName), "Calvaria");
  info.applicationInfo.applicationVersion = 1;
  info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);
  info.enabledExtensionCount = static_cast<std::uint32_t>(enabled.size());
  info.enabledExtensionNames = enabled.data();
  const XrResult created = xrCreateInstance(&info, &instance_);
  if (created == XR_ERROR_RUNTIME_UNAVAILABLE) throw NoRuntimeError();
  CALVARIA_XR(created);
  XrInstanceProperties properties{XR_TYPE_INSTANCE_PROPERTIES};
  CALVARIA_XR(xrGetInstanceProperties(instance_, &properties));
  runtimeName_ = properties.runtimeName;

  XrSystemGetInfo systemInfo{XR_TYPE_SYSTEM_GET_INFO};
  systemInfo.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
  const XrResult system = xrGetSystem(instance_, &systemInfo, &system_);
  if (system == XR_ERROR_FORM_FACTOR_UNAVAILABLE)
    throw XrError("the OpenXR runtime " + runtimeName_ + " sees no headset: connect one and try again", system);
  CALVARIA_XR(system);
  if (handsOffered) {
    XrSystemHandTrackingPropertiesEXT hands{XR_TYPE_SYSTEM_HAND_TRACKING_PROPERTIES_EXT};
    XrSystemProperties properties{XR_TYPE_SYSTEM_PROPERTIES};
    properties.next = &hands;
    CALVARIA_XR(xrGetSystemProperties(instance_, system_, &properties));
    handTracking_ = hands.supportsHandTracking == XR_TRUE;
  }
}

void Headset::createGpu(const HeadsetOptions& options) {
  XrGraphicsRequirementsVulkan2KHR requirements{XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN2_KHR};
  CALVARIA_XR(instanceFunction<PFN_xrGetVulkanGraphicsRequirements2KHR>(instance_, "xrGetVulkanGraphicsRequirements2KHR")(instance_, system_,
                                                                                                                       &requirements));
  if (requirements.minApiVersionSupported > XR_MAKE_VERSION(1, 3, 0))
    throw XrError("the OpenXR runtime needs a Vulkan newer than 1.3", XR_ERROR_GRAPHICS_DEVICE_INVALID);
  const auto createInstance = instanceFunction<PFN_xrCreateVulkanInstanceKHR>(instance_, "xrCreateVulkanInstanceKHR");
  const auto graphicsDevice = instanceFunction<PFN_xrGetVulkanGraphicsDevice2KHR>(instance_, "xrGetVulkanGraphicsDevice2KHR");
  const auto createDevice = instanceFunction<PFN_xrCreateVulkanDeviceKHR>(instance_, "xrCreateVulkanDeviceKHR");

  render::GpuContextOptions gpuOptions;
  gpuOptions.validation = options.vulkanValidation;
  gpuOptions.instanceExtensions = options.instanceExtensions;
  gpuOptions.deviceExtensions = options.deviceExtensions;
  gpuOptions.canPresent = options.canPresent;
  gpuOptions.createInstance = [&](const VkInstanceCreateInfo& vulkanInfo) {
    XrVulkanInstanceCreateInfoKHR info{XR_TYPE_VULKAN_INSTANCE_CREATE_INFO_KHR};
    info.systemId = system_;
    info.pfnGetInstanceProcAddr = &vkGetInstanceProcAddr;
    info.vulkanCreateInfo = &vulkanInfo;
    VkInstance instance = VK_NULL_HANDLE;
    VkResult result = VK_SUCCESS;
    CALVARIA_XR(createInstance(instance_, &info, &instance, &result));
    render::checkVulkan(result, "vkCreateInstance (through xrCreateVulkanInstanceKHR)");
    return instance;
  };
  gpuOptions.choosePhysicalDevice = [&](VkInstance instance) {
    XrVulkanGraphicsDeviceGetInfoKHR info{XR_TYPE_VULKAN_GRAPHICS_DEVICE_GET_INFO_KHR};
    info.systemId = system_;
    info.vulkanInstance = instance;
    VkPhysicalDevice device = VK_NULL_HANDLE;
    CALVARIA_XR(graphicsDevice(instance_, &info, &device));
    return device;
  };
  gpuOptions.createDevice = [&](VkPhysicalDevice physical, const VkDeviceCreateInfo& vulkanInfo) {
    XrVulkanDeviceCreateInfoKHR info{XR_TYPE_VULKAN_DEVICE_CREATE_INFO_KHR};
    info.systemId = system_;
    info.pfnGetInstanceProcAddr = &vkGetInstanceProcAddr;
    info.vulkanPhysicalDevice = physical;
    info.vulkanCreateInfo = &vulkanInfo;
    VkDevice device = VK_NULL_HANDLE;
    VkResult result = VK_SUCCESS;
    CALVARIA_XR(createDevice(instance_, &info, &device, &result));
    render::checkVulkan(result, "vkCreateDevice (through xrCreateVulkanDeviceKHR)");
    return device;
  };
  gpu_ = std::make_unique<render::GpuContext>(gpuOptions);
}

void Headset::createSession() {
  XrGraphicsBindingVulkan2KHR binding{XR_TYPE_GRAPHICS_BINDING_VULKAN2_KHR};
  binding.instance = gpu_->instance();
  binding.physicalDevice = gpu_->physicalDevice();
  binding.device = gpu_->device();
  binding.queueFamilyIndex = gpu_->queueFamily();
  binding.queueIndex = 0;
  XrSessionCreateInfo info{XR_TYPE_SESSION_CREATE_INFO};
  info.next = &binding;
  info.systemId = system_;
  CALVARIA_XR(xrCreateSession(instance_, &info, &session_));

  // The room: STAGE (the floor at y = 0) where the runtime has it, else LOCAL (seated).
  const std::vector<XrReferenceSpaceType> spaces = enumerated<XrReferenceSpaceType>(
      [&](std::uint32_t capacity, std::uint32_t* n, XrReferenceSpaceType* out) { return xrEnumerateReferenceSpaces(session_, capacity, n, out); },
      XR_REFERENCE_SPACE_TYPE_VIEW, "xrEnumerateReferenceSpaces");
  const bool stage = std::find(spaces.begin(), spaces.end(), XR_REFERENCE_SPACE_TYPE_STAGE) != spaces.end();
  XrReferenceSpaceCreateInfo spaceInfo{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
  spaceInfo.referenceSpaceType = stage ? XR_REFERENCE_SPACE_TYPE_STAGE : XR_REFERENCE_SPACE_TYPE_LOCAL;
  spaceInfo.poseInReferenceSpace.orientation.w = 1.0f;
  CALVARIA_XR(xrCreateReferenceSpace(session_, &spaceInfo, &roomSpace_));
  roomSpaceName_ = stage ? "stage" : "local";
}

void Headset::createSwapchains() {
  std::vector<XrViewConfigurationView> views = enumerated<XrViewConfigurationView>(
      [&](std::uint32_t capacity, std::uint32_t* n, XrViewConfigurationView* out) {
        return xrEnumerateViewConfigurationViews(instance_, system_, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, capacity, n, out);
      },
      {XR_TYPE_VIEW_CONFIGURATION_VIEW}, "xrEnumerateViewConfigurationViews");
  if (views.size() != 2) throw XrError("the headset does not have two eyes", XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED);
  eyeExtent_ = {views[0].recommendedImageRectWidth, views[0].recommendedImageRectHeight};
  const std::vector<std::int64_t> formats = enumerated<std::int64_t>(
      [&](std::uint32_t capacity, std::uint32_t* n, std::int64_t* out) { return xrEnumerateSwapchainFormats(session_, capacity, n, out); }, 0,
      "xrEnumerateSwapchainFormats");
  const std::optional<VkFormat> colour = firstOffered(formats, {VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_B8G8R8A8_SRGB});
  if (!colour) throw XrError("the OpenXR runtime offers no sRGB swapchain format", XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED);
  const std::optional<VkFormat> depth = depthOffered_ ? firstOffered(formats, {render::kSceneDepthFormat}) : std::nullopt;

  // One swapchain per kind with a layer per eye, so that multiview draws both at once.
  const auto makeSwapchain = [&](VkFormat format, XrSwapchainUsageFlags usage, XrSwapchain& swapchain) {
    XrSwapchainCreateInfo info{XR_TYPE_SWAPCHAIN_CREATE_INFO};
    info.usageFlags = usage;
    info.format = format;
    info.sampleCount = 1;
    info.width = eyeExtent_.width;
    info.height = eyeExtent_.height;
    info.faceCount = 1;
    info.arraySize = 2;
    info.mipCount = 1;
    CALVARIA_XR(xrCreateSwapchain(session_, &info, &swapchain));
    const std::vector<XrSwapchainImageVulkan2KHR> images = enumerated<XrSwapchainImageVulkan2KHR>(
        [&](std::uint32_t capacity, std::uint32_t* n, XrSwapchainImageVulkan2KHR* out) {
          return xrEnumerateSwapchainImages(swapchain, capacity, n, reinterpret_cast<XrSwapchainImageBaseHeader*>(out));
        },
        {XR_TYPE_SWAPCHAIN_IMAGE_VULKAN2_KHR}, "xrEnumerateSwapchainImages");
    std::vector<VkImage> handles;
    for (const XrSwapchainImageVulkan2KHR& image : images) handles.push_back(image.image);
    return handles;
  };
  const std::vector<VkImage> colourImages = makeSwapchain(*colour, XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT, colourSwapchain_);
  std::vector<VkImage> depthImages;
  if (depth) depthImages = makeSwapchain(*depth, XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, depthSwapchain_);
  target_ = std::make_unique<render::HeadsetTarget>(*gpu_, eyeExtent_, *colour, colourImages, depthImages);
}

bool Headset::pollEvents() {
  XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
  while (xrPollEvent(instance_, &event) == XR_SUCCESS) {
    if (event.type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED) {
      state_ = reinterpret_cast<const XrEventDataSessionStateChanged&>(event).state;
      if (state_ == XR_SESSION_STATE_READY) {
        XrSessionBeginInfo begin{XR_TYPE_SESSION_BEGIN_INFO};
        begin.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
        CALVARIA_XR(xrBeginSession(session_, &begin));
        running_ = true;
      } else if (state_ == XR_SESSION_STATE_STOPPING) {
        CALVARIA_XR(xrEndSession(session_));
        running_ = false;
      } else if (state_ == XR_SESSION_STATE_EXITING || state_ == XR_SESSION_STATE_LOSS_PENDING) {
        running_ = false;
        over_ = true;
        lost_ = state_ == XR_SESSION_STATE_LOSS_PENDING;
      }
    } else if (event.type == XR_TYPE_EVENT_DATA_INSTANCE_LOSS_PENDING) {
      running_ = false;
      over_ = lost_ = true;
    }
    event = {XR_TYPE_EVENT_DATA_BUFFER};
  }
  return !over_;
}

HeadsetFrame Headset::beginFrame() {
  XrFrameState state{XR_TYPE_FRAME_STATE};
  CALVARIA_XR(xrWaitFrame(session_, nullptr, &state));
  CALVARIA_XR(xrBeginFrame(session_, nullptr));
  HeadsetFrame frame;
  frame.displayTime = state.predictedDisplayTime;
  frame.shouldRender = state.shouldRender == XR_TRUE;
  if (!frame.shouldRender) return frame;
  XrViewLocateInfo locate{XR_TYPE_VIEW_LOCATE_INFO};
  locate.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  locate.displayTime = state.predictedDisplayTime;
  locate.space = roomSpace_;
  XrViewState viewState{XR_TYPE_VIEW_STATE};
  std::array<XrView, 2> views{XrView{XR_TYPE_VIEW}, XrView{XR_TYPE_VIEW}};
  std::uint32_t count = 0;
  CALVARIA_XR(xrLocateViews(session_, &locate, &viewState, 2, &count, views.data()));
  const XrViewStateFlags needed = XR_VIEW_STATE_ORIENTATION_VALID_BIT | XR_VIEW_STATE_POSITION_VALID_BIT;
  if ((viewState.viewStateFlags & needed) != needed) {
    frame.shouldRender = false;  // tracking lost: show nothing rather than a wrong picture
    return frame;
  }
  for (std::size_t eye = 0; eye < 2; ++eye) {
    frame.eyePoses[eye] = views[eye].pose;
    frame.fov[eye] = views[eye].fov;
    frame.stageFromEye[eye] = toGlm(views[eye].pose);
  }
  // The head between the eyes, looking where they look.
  frame.stageFromHead = frame.stageFromEye[0];
  frame.stageFromHead[3] = 0.5f * (frame.stageFromEye[0][3] + frame.stageFromEye[1][3]);
  return frame;
}

render::FrameTiming Headset::endFrame(const HeadsetFrame& frame, const render::Scene& scene, const std::array<render::CameraView, 2>& eyes,
                                     const ImDrawData* ui) {
  XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
  end.displayTime = frame.displayTime;
  end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  render::FrameTiming timing;
  XrCompositionLayerProjection layer{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
  std::array<XrCompositionLayerProjectionView, 2> views{};
  std::array<XrCompositionLayerDepthInfoKHR, 2> depths{};
  const XrCompositionLayerBaseHeader* layers[] = {reinterpret_cast<const XrCompositionLayerBaseHeader*>(&layer)};
  if (frame.shouldRender) {
    const auto acquire = [](XrSwapchain swapchain) {
      std::uint32_t index = 0;
      CALVARIA_XR(xrAcquireSwapchainImage(swapchain, nullptr, &index));
      XrSwapchainImageWaitInfo wait{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
      wait.timeout = XR_INFINITE_DURATION;
      CALVARIA_XR(xrWaitSwapchainImage(swapchain, &wait));
      return index;
    };
    const std::uint32_t colour = acquire(colourSwapchain_);
    std::optional<std::uint32_t> depth;
    if (depthSwapchain_) depth = acquire(depthSwapchain_);
    timing = target_->drawFrame(scene, eyes, colour, depth, ui);
    CALVARIA_XR(xrReleaseSwapchainImage(colourSwapchain_, nullptr));
    if (depthSwapchain_) CALVARIA_XR(xrReleaseSwapchainImage(depthSwapchain_, nullptr));
    const XrRect2Di rect{{0, 0}, {static_cast<std::int32_t>(eyeExtent_.width), static_cast<std::int32_t>(eyeExtent_.height)}};
    for (std::uint32_t eye = 0; eye < 2; ++eye) {
      views[eye] = {XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW};
      views[eye].pose = frame.eyePoses[eye];
      views[eye].fov = frame.fov[eye];
      views[eye].subImage = {colourSwapchain_, rect, eye};
      if (depthSwapchain_) {
        depths[eye] = {XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR};
        depths[eye].subImage = {depthSwapchain_, rect, eye};
        depths[eye].minDepth = 0.0f;
        depths[eye].maxDepth = 1.0f;
        depths[eye].nearZ = kNearClipMetres;
        depths[eye].farZ = kFarClipMetres;
        views[eye].next = &depths[eye];
      }
    }
    layer.space = roomSpace_;
    layer.viewCount = 2;
    layer.views = views.data();
    end.layerCount = 1;
    end.layers = layers;
    ++framesSubmitted_;
  }
  CALVARIA_XR(xrEndFrame(session_, &end));
  return timing;
}

void Headset::requestExit() {
  if (running_) CALVARIA_XR(xrRequestExitSession(session_));
}

}  // namespace calvaria::xr
