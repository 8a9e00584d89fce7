// The instance: negotiation with the loader, extensions, the system, paths, events and the names
// of results and structure types.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <openxr/openxr_reflection.h>

#include "loader_negotiation.hpp"
#include "runtime.hpp"

namespace calvaria::xr_runtime {
namespace {

struct ExtensionOffer {
  const char* name;
  std::uint32_t version;
};
constexpr ExtensionOffer kExtensions[] = {
    {XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME, XR_KHR_vulkan_enable2_SPEC_VERSION},
    {XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME, XR_KHR_composition_layer_depth_SPEC_VERSION},
    {XR_EXT_HAND_TRACKING_EXTENSION_NAME, XR_EXT_hand_tracking_SPEC_VERSION},
};

// Whether this headset, as its script has it, offers an extension.
bool offeredBy(const InputScript& script, const std::string& name) {
  if (name == XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME) return script.offerDepth;
  if (name == XR_EXT_HAND_TRACKING_EXTENSION_NAME) return script.offerHands;
  return true;
}

const FunctionTable& functionTable() {
  static const FunctionTable table = [] {
    FunctionTable made;
    addInstanceFunctions(made);
    addSessionFunctions(made);
    addSwapchainFunctions(made);
    addSpaceFunctions(made);
    addActionFunctions(made);
    addVulkanFunctions(made);
    addHandTrackingFunctions(made);
    return made;
  }();
  return table;
}

// Functions that an instance's extension brings are found only with that extension enabled.
const std::map<std::string, std::string>& extensionOfFunction() {
  static const std::map<std::string, std::string> owners = {
      {"xrGetVulkanGraphicsRequirements2KHR", XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME},
      {"xrCreateVulkanInstanceKHR", XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME},
      {"xrCreateVulkanDeviceKHR", XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME},
      {"xrGetVulkanGraphicsDevice2KHR", XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME},
      {"xrCreateHandTrackerEXT", XR_EXT_HAND_TRACKING_EXTENSION_NAME},
      {"xrDestroyHandTrackerEXT", XR_EXT_HAND_TRACKING_EXTENSION_NAME},
      {"xrLocateHandJointsEXT", XR_EXT_HAND_TRACKING_EXTENSION_NAME},
  };
  return owners;
}

XRAPI_ATTR XrResult XRAPI_CALL getInstanceProcAddr(XrInstance instance, const char* name, PFN_xrVoidFunction* function) {
  if (!name || !function) return XR_ERROR_VALIDATION_FAILURE;
  *function = nullptr;
  const std::string wanted(name);
  Instance* object = nullptr;
  {
    std::lock_guard lock(runtimeLock());
    object = live<Instance>(reinterpret_cast<std::uint64_t>(instance));
    if (instance != XR_NULL_HANDLE && !object) return XR_ERROR_HANDLE_INVALID;
    if (!object && wanted != "xrEnumerateInstanceExtensionProperties" && wanted != "xrEnumerateApiLayerProperties" &&
        wanted != "xrCreateInstance" && wanted != "xrGetInstanceProcAddr")
      return XR_ERROR_HANDLE_INVALID;
    if (const auto owner = extensionOfFunction().find(wanted); owner != extensionOfFunction().end())
      if (!object || !object->extensions.count(owner->second)) return XR_ERROR_FUNCTION_UNSUPPORTED;
  }
  const auto found = functionTable().find(wanted);
  if (found == functionTable().end()) return XR_ERROR_FUNCTION_UNSUPPORTED;
  *function = found->second;
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL enumerateApiLayerProperties(uint32_t, uint32_t* count, XrApiLayerProperties*) {
  if (!count) return XR_ERROR_VALIDATION_FAILURE;
  *count = 0;
  return XR_SUCCESS;
}

std::uint32_t environmentNumber(const char* name, std::uint32_t fallback) {
  const char* text = std::getenv(name);
  if (!text || !*text) return fallback;
  return static_cast<std::uint32_t>(std::strtoul(text, nullptr, 10));
}

// The script first, then the environment, which a test sets for one run.
Settings loadSettings() {
  Settings settings;
  if (const char* script = std::getenv("CALVARIA_XR_SCRIPT"); script && *script) settings.script = InputScript::load(script);
  const InputScript& script = settings.script;
  if (script.frameLimit) settings.frameLimit = *script.frameLimit;
  if (script.viewSize) {
    settings.viewWidth = static_cast<std::uint32_t>(script.viewSize->first);
    settings.viewHeight = static_cast<std::uint32_t>(script.viewSize->second);
  }
  settings.captureFrames = script.captureFrames;
  settings.frameLimit = environmentNumber("CALVARIA_XR_FRAMES", static_cast<std::uint32_t>(settings.frameLimit));
  if (const char* size = std::getenv("CALVARIA_XR_VIEW_SIZE"); size && *size) {
    unsigned width = 0, height = 0;
    if (std::sscanf(size, "%ux%u", &width, &height) != 2 || width == 0 || height == 0 || width > 4096 || height > 4096)
      throw std::runtime_error(std::string("CALVARIA_XR_VIEW_SIZE='") + size + "' is not WIDTHxHEIGHT");
    settings.viewWidth = width, settings.viewHeight = height;
  }
  if (const char* directory = std::getenv("CALVARIA_XR_CAPTURE_DIR")) settings.captureDirectory = directory;
  if (const char* frames = std::getenv("CALVARIA_XR_CAPTURE_FRAMES"); frames && *frames) {
    if (std::string(frames) == "all") settings.captureAll = true;
    for (const char* p = frames; *p;) {
      char* end = nullptr;
      const long frame = std::strtol(p, &end, 10);
      if (end == p) break;
      settings.captureFrames.insert(frame);
      p = *end ? end + 1 : end;
    }
  }
  if (const char* report = std::getenv("CALVARIA_XR_REPORT")) settings.reportPath = report;
  settings.realTime = environmentNumber("CALVARIA_XR_REAL_TIME", 0) != 0;
  return settings;
}

XRAPI_ATTR XrResult XRAPI_CALL enumerateInstanceExtensionProperties(const char* layerName, uint32_t capacity, uint32_t* count,
                                                                    XrExtensionProperties* properties) {
  if (layerName && *layerName) return XR_ERROR_API_LAYER_NOT_PRESENT;
  std::vector<XrExtensionProperties> offered;
  InputScript script;
  try {
    script = loadSettings().script;  // before any instance: the script says what the headset has
  } catch (const std::exception&) {
  }
  for (const ExtensionOffer& offer : kExtensions) {
    if (!offeredBy(script, offer.name)) continue;
    XrExtensionProperties item{XR_TYPE_EXTENSION_PROPERTIES};
    std::snprintf(item.extensionName, sizeof(item.extensionName), "%s", offer.name);
    item.extensionVersion = offer.version;
    offered.push_back(item);
  }
  if (properties)
    for (std::uint32_t k = 0; k < capacity; ++k)
      if (properties[k].type != XR_TYPE_EXTENSION_PROPERTIES) return XR_ERROR_VALIDATION_FAILURE;
  return enumerate(capacity, count, properties, offered);
}

XRAPI_ATTR XrResult XRAPI_CALL createInstance(const XrInstanceCreateInfo* info, XrInstance* instance) {
  if (!info || !instance || info->type != XR_TYPE_INSTANCE_CREATE_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (XR_VERSION_MAJOR(info->applicationInfo.apiVersion) != 1) return XR_ERROR_API_VERSION_UNSUPPORTED;
  if (info->applicationInfo.applicationName[0] == '\0') return XR_ERROR_NAME_INVALID;
  auto made = std::make_unique<Instance>();
  made->applicationName = info->applicationInfo.applicationName;
  for (std::uint32_t k = 0; k < info->enabledExtensionCount; ++k) {
    const std::string name = info->enabledExtensionNames[k];
    bool offered = false;
    for (const ExtensionOffer& offer : kExtensions) offered = offered || name == offer.name;
    if (!offered) return XR_ERROR_EXTENSION_NOT_PRESENT;
    made->extensions.insert(name);
  }
  try {
    made->settings = loadSettings();
  } catch (const std::exception& error) {
    std::fprintf(stderr, "calvaria simulated headset: %s\n", error.what());
    return XR_ERROR_INITIALIZATION_FAILED;
  }
  for (const std::string& name : made->extensions)
    if (!offeredBy(made->settings.script, name)) return XR_ERROR_EXTENSION_NOT_PRESENT;
  std::lock_guard lock(runtimeLock());
  *instance = reinterpret_cast<XrInstance>(track(made.release()));
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL destroyInstance(XrInstance handle) {
  std::lock_guard lock(runtimeLock());
  Instance* instance = live<Instance>(reinterpret_cast<std::uint64_t>(handle));
  if (!instance) return XR_ERROR_HANDLE_INVALID;
  while (!instance->sessions.empty()) destroySessionObjects(instance->sessions.back());
  while (!instance->actionSets.empty()) destroyActionSetObjects(instance->actionSets.back());
  writeReport(*instance);
  forget(instance);
  return XR_SUCCESS;
}

#define CALVARIA_INSTANCE(handle)                                                              \
  std::lock_guard lock(runtimeLock());                                                         \
  Instance* instance = live<Instance>(reinterpret_cast<std::uint64_t>(handle));               \
  if (!instance) return XR_ERROR_HANDLE_INVALID

XRAPI_ATTR XrResult XRAPI_CALL getInstanceProperties(XrInstance handle, XrInstanceProperties* properties) {
  CALVARIA_INSTANCE(handle);
  if (!properties || properties->type != XR_TYPE_INSTANCE_PROPERTIES) return XR_ERROR_VALIDATION_FAILURE;
  properties->runtimeVersion = XR_MAKE_VERSION(0, 1, 0);
  std::snprintf(properties->runtimeName, sizeof(properties->runtimeName), "Calvaria simulated headset");
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL pollEvent(XrInstance handle, XrEventDataBuffer* event) {
  CALVARIA_INSTANCE(handle);
  if (!event) return XR_ERROR_VALIDATION_FAILURE;
  if (instance->events.empty()) return XR_EVENT_UNAVAILABLE;
  *event = instance->events.front();
  instance->events.pop_front();
  return XR_SUCCESS;
}

// An enumerant's name from the reflection header's list, or `fallback` with its number.
const char* resultName(XrResult value) {
  switch (value) {
#define CALVARIA_ENUM_NAME(name, number) \
  case name: return #name;
    XR_LIST_ENUM_XrResult(CALVARIA_ENUM_NAME)
    default: return nullptr;
  }
}
const char* structureTypeName(XrStructureType value) {
  switch (value) {
    XR_LIST_ENUM_XrStructureType(CALVARIA_ENUM_NAME)
#undef CALVARIA_ENUM_NAME
    default: return nullptr;
  }
}

XRAPI_ATTR XrResult XRAPI_CALL resultToString(XrInstance handle, XrResult value, char buffer[XR_MAX_RESULT_STRING_SIZE]) {
  CALVARIA_INSTANCE(handle);
  if (const char* name = resultName(value)) std::snprintf(buffer, XR_MAX_RESULT_STRING_SIZE, "%s", name);
  else std::snprintf(buffer, XR_MAX_RESULT_STRING_SIZE, "XR_%s_%d", value < 0 ? "UNKNOWN_FAILURE" : "UNKNOWN_SUCCESS", static_cast<int>(value));
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL structureTypeToString(XrInstance handle, XrStructureType value, char buffer[XR_MAX_STRUCTURE_NAME_SIZE]) {
  CALVARIA_INSTANCE(handle);
  if (const char* name = structureTypeName(value)) std::snprintf(buffer, XR_MAX_STRUCTURE_NAME_SIZE, "%s", name);
  else std::snprintf(buffer, XR_MAX_STRUCTURE_NAME_SIZE, "XR_UNKNOWN_STRUCTURE_TYPE_%d", static_cast<int>(value));
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL getSystem(XrInstance handle, const XrSystemGetInfo* info, XrSystemId* system) {
  CALVARIA_INSTANCE(handle);
  if (!info || !system || info->type != XR_TYPE_SYSTEM_GET_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (info->formFactor != XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY) return XR_ERROR_FORM_FACTOR_UNSUPPORTED;
  *system = kSystemId;
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL getSystemProperties(XrInstance handle, XrSystemId system, XrSystemProperties* properties) {
  CALVARIA_INSTANCE(handle);
  if (system != kSystemId) return XR_ERROR_SYSTEM_INVALID;
  if (!properties || properties->type != XR_TYPE_SYSTEM_PROPERTIES) return XR_ERROR_VALIDATION_FAILURE;
  properties->systemId = kSystemId;
  properties->vendorId = 0;
  std::snprintf(properties->systemName, sizeof(properties->systemName), "Calvaria simulated headset");
  properties->graphicsProperties = {4096, 4096, XR_MIN_COMPOSITION_LAYERS_SUPPORTED};
  properties->trackingProperties = {XR_TRUE, XR_TRUE};
  for (auto* next = static_cast<XrBaseOutStructure*>(properties->next); next; next = next->next)
    if (next->type == XR_TYPE_SYSTEM_HAND_TRACKING_PROPERTIES_EXT)
      reinterpret_cast<XrSystemHandTrackingPropertiesEXT*>(next)->supportsHandTracking =
          instance->extensions.count(XR_EXT_HAND_TRACKING_EXTENSION_NAME) ? XR_TRUE : XR_FALSE;
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL enumerateEnvironmentBlendModes(XrInstance handle, XrSystemId system, XrViewConfigurationType type,
                                                              uint32_t capacity, uint32_t* count, XrEnvironmentBlendMode* modes) {
  CALVARIA_INSTANCE(handle);
  if (system != kSystemId) return XR_ERROR_SYSTEM_INVALID;
  if (type != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO) return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
  return enumerate(capacity, count, modes, std::vector<XrEnvironmentBlendMode>{XR_ENVIRONMENT_BLEND_MODE_OPAQUE});
}

XRAPI_ATTR XrResult XRAPI_CALL enumerateViewConfigurations(XrInstance handle, XrSystemId system, uint32_t capacity, uint32_t* count,
                                                           XrViewConfigurationType* types) {
  CALVARIA_INSTANCE(handle);
  if (system != kSystemId) return XR_ERROR_SYSTEM_INVALID;
  return enumerate(capacity, count, types, std::vector<XrViewConfigurationType>{XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO});
}

XRAPI_ATTR XrResult XRAPI_CALL getViewConfigurationProperties(XrInstance handle, XrSystemId system, XrViewConfigurationType type,
                                                              XrViewConfigurationProperties* properties) {
  CALVARIA_INSTANCE(handle);
  if (system != kSystemId) return XR_ERROR_SYSTEM_INVALID;
  if (type != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO) return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
  if (!properties || properties->type != XR_TYPE_VIEW_CONFIGURATION_PROPERTIES) return XR_ERROR_VALIDATION_FAILURE;
  properties->viewConfigurationType = type;
  properties->fovMutable = XR_TRUE;
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL enumerateViewConfigurationViews(XrInstance handle, XrSystemId system, XrViewConfigurationType type,
                                                               uint32_t capacity, uint32_t* count, XrViewConfigurationView* views) {
  CALVARIA_INSTANCE(handle);
  if (system != kSystemId) return XR_ERROR_SYSTEM_INVALID;
  if (type != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO) return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
  XrViewConfigurationView view{XR_TYPE_VIEW_CONFIGURATION_VIEW};
  view.recommendedImageRectWidth = instance->settings.viewWidth;
  view.recommendedImageRectHeight = instance->settings.viewHeight;
  view.maxImageRectWidth = view.maxImageRectHeight = 4096;
  view.recommendedSwapchainSampleCount = 1;
  view.maxSwapchainSampleCount = 4;
  return enumerate(capacity, count, views, std::vector<XrViewConfigurationView>{view, view});
}

// Paths: well-formed as section 6.1 says (lower-case letters, digits, -_. and / separators, no
// empty or dot-only parts, no trailing slash).
bool wellFormedPath(const std::string& path) {
  if (path.size() < 2 || path[0] != '/' || path.back() == '/' || path.size() >= XR_MAX_PATH_LENGTH) return false;
  std::size_t partStart = 1;
  for (std::size_t k = 1; k <= path.size(); ++k) {
    if (k == path.size() || path[k] == '/') {
      const std::string part = path.substr(partStart, k - partStart);
      if (part.empty() || part.find_first_not_of('.') == std::string::npos) return false;
      partStart = k + 1;
      continue;
    }
    const char c = path[k];
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.')) return false;
  }
  return true;
}

XRAPI_ATTR XrResult XRAPI_CALL stringToPath(XrInstance handle, const char* text, XrPath* path) {
  CALVARIA_INSTANCE(handle);
  if (!text || !path) return XR_ERROR_VALIDATION_FAILURE;
  if (!wellFormedPath(text)) return XR_ERROR_PATH_FORMAT_INVALID;
  *path = instance->pathOf(text);
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL pathToString(XrInstance handle, XrPath path, uint32_t capacity, uint32_t* count, char* buffer) {
  CALVARIA_INSTANCE(handle);
  if (path == XR_NULL_PATH || path >= instance->paths.size()) return XR_ERROR_PATH_INVALID;
  return enumerateString(capacity, count, buffer, instance->pathText(path));
}

}  // namespace

std::mutex& runtimeLock() {
  static std::mutex lock;
  return lock;
}

double frameAt(XrTime time) { return static_cast<double>(time - kFirstDisplayTime) / static_cast<double>(kFramePeriod); }
XrTime displayTimeOf(long frame) { return kFirstDisplayTime + frame * kFramePeriod; }

XrPath Instance::pathOf(const std::string& text) {
  if (const auto found = pathIds.find(text); found != pathIds.end()) return found->second;
  paths.push_back(text);
  return pathIds[text] = paths.size() - 1;
}

void Instance::pushEvent(const void* event, std::size_t size) {
  XrEventDataBuffer buffer{};
  std::memcpy(&buffer, event, size);
  events.push_back(buffer);
}

XrResult enumerateString(std::uint32_t capacity, std::uint32_t* count, char* out, const std::string& text) {
  if (!count) return XR_ERROR_VALIDATION_FAILURE;
  *count = static_cast<std::uint32_t>(text.size() + 1);
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < text.size() + 1) return XR_ERROR_SIZE_INSUFFICIENT;
  std::memcpy(out, text.c_str(), text.size() + 1);
  return XR_SUCCESS;
}

void addInstanceFunctions(FunctionTable& table) {
  table["xrGetInstanceProcAddr"] = entry(&getInstanceProcAddr);
  table["xrEnumerateApiLayerProperties"] = entry(&enumerateApiLayerProperties);
  table["xrEnumerateInstanceExtensionProperties"] = entry(&enumerateInstanceExtensionProperties);
  table["xrCreateInstance"] = entry(&createInstance);
  table["xrDestroyInstance"] = entry(&destroyInstance);
  table["xrGetInstanceProperties"] = entry(&getInstanceProperties);
  table["xrPollEvent"] = entry(&pollEvent);
  table["xrResultToString"] = entry(&resultToString);
  table["xrStructureTypeToString"] = entry(&structureTypeToString);
  table["xrGetSystem"] = entry(&getSystem);
  table["xrGetSystemProperties"] = entry(&getSystemProperties);
  table["xrEnumerateEnvironmentBlendModes"] = entry(&enumerateEnvironmentBlendModes);
  table["xrEnumerateViewConfigurations"] = entry(&enumerateViewConfigurations);
  table["xrGetViewConfigurationProperties"] = entry(&getViewConfigurationProperties);
  table["xrEnumerateViewConfigurationViews"] = entry(&enumerateViewConfigurationViews);
  table["xrStringToPath"] = entry(&stringToPath);
  table["xrPathToString"] = entry(&pathToString);
}

}  // namespace calvaria::xr_runtime

// The one symbol the library exports: the loader calls it to get xrGetInstanceProcAddr.
extern "C" __attribute__((visibility("default"))) XrResult
xrNegotiateLoaderRuntimeInterface(const calvaria::xr_runtime::XrNegotiateLoaderInfo* loaderInfo,
                                  calvaria::xr_runtime::XrNegotiateRuntimeRequest* request) {
  using namespace calvaria::xr_runtime;
  if (!loaderInfo || !request || loaderInfo->structType != XR_LOADER_INTERFACE_STRUCT_LOADER_INFO ||
      loaderInfo->structVersion != kLoaderInfoStructVersion || loaderInfo->structSize != sizeof(XrNegotiateLoaderInfo) ||
      request->structType != XR_LOADER_INTERFACE_STRUCT_RUNTIME_REQUEST || request->structVersion != kRuntimeInfoStructVersion ||
      request->structSize != sizeof(XrNegotiateRuntimeRequest))
    return XR_ERROR_INITIALIZATION_FAILED;
  if (loaderInfo->minInterfaceVersion > kLoaderRuntimeInterfaceVersion || loaderInfo->maxInterfaceVersion < kLoaderRuntimeInterfaceVersion ||
      XR_VERSION_MAJOR(loaderInfo->minApiVersion) > 1 || XR_VERSION_MAJOR(loaderInfo->maxApiVersion) < 1)
    return XR_ERROR_INITIALIZATION_FAILED;
  request->runtimeInterfaceVersion = kLoaderRuntimeInterfaceVersion;
  request->runtimeApiVersion = XR_CURRENT_API_VERSION;
  request->getInstanceProcAddr = &getInstanceProcAddr;
  return XR_SUCCESS;
}
