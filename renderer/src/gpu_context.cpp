#include "calvaria/renderer/gpu_context.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "calvaria/renderer/render_error.hpp"

namespace calvaria::render {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool environmentFlag(const char* name) {
  const char* value = std::getenv(name);
  return value && std::strcmp(value, "0") != 0 && *value != '\0';
}

bool layerAvailable(const char* name) {
  std::uint32_t count = 0;
  CALVARIA_VK(vkEnumerateInstanceLayerProperties(&count, nullptr));
  std::vector<VkLayerProperties> layers(count);
  CALVARIA_VK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
  return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& layer) { return std::strcmp(layer.layerName, name) == 0; });
}

int deviceRank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
  }
}

std::vector<const char*> cStrings(const std::vector<std::string>& strings) {
  std::vector<const char*> pointers;
  for (const std::string& s : strings) pointers.push_back(s.c_str());
  return pointers;
}

}  // namespace

GpuContext::GpuContext(const GpuContextOptions& options) {
  const bool validation = options.validation || environmentFlag("CALVARIA_VULKAN_VALIDATION");
  std::vector<const char*> layers;
  std::vector<std::string> instanceExtensions = options.instanceExtensions;
  if (validation) {
    if (!layerAvailable(kValidationLayer))
      throw RenderError("the Vulkan validation layer VK_LAYER_KHRONOS_validation is not installed (Debian: vulkan-validationlayers)");
    layers.push_back(kValidationLayer);
    instanceExtensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  const std::vector<const char*> instanceExtensionNames = cStrings(instanceExtensions);

  VkApplicationInfo application{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  application.pApplicationName = "Calvaria";
  application.pEngineName = "Calvaria";
  application.apiVersion = VK_API_VERSION_1_3;
  VkDebugUtilsMessengerCreateInfoEXT messengerInfo{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messengerInfo.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                              VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messengerInfo.pfnUserCallback = &GpuContext::onValidationMessage;
  messengerInfo.pUserData = this;

  VkInstanceCreateInfo instanceInfo{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  instanceInfo.pApplicationInfo = &application;
  instanceInfo.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
  instanceInfo.ppEnabledLayerNames = layers.data();
  instanceInfo.enabledExtensionCount = static_cast<std::uint32_t>(instanceExtensionNames.size());
  instanceInfo.ppEnabledExtensionNames = instanceExtensionNames.data();
  if (validation) instanceInfo.pNext = &messengerInfo;  // also reports on instance creation itself
  if (options.createInstance) {
    instance_ = options.createInstance(instanceInfo);
  } else {
    const VkResult created = vkCreateInstance(&instanceInfo, nullptr, instance_.create());
    if (created == VK_ERROR_INCOMPATIBLE_DRIVER)
      throw RenderError("no Vulkan 1.3 driver found (on a machine without a GPU install Mesa's lavapipe: mesa-vulkan-drivers)");
    checkVulkan(created, "vkCreateInstance");
  }

  if (validation) {
    const auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(vkGetInstanceProcAddr(instance_.get(), "vkCreateDebugUtilsMessengerEXT"));
    CALVARIA_VK(create(instance_.get(), &messengerInfo, nullptr, messenger_.create(instance_.get())));
  }

  // The device: Vulkan 1.3, a graphics queue, and the requested name if any.
  std::string wanted = options.deviceNameContains;
  if (const char* fromEnvironment = std::getenv("CALVARIA_GPU"); fromEnvironment && *fromEnvironment) wanted = fromEnvironment;
  std::vector<VkPhysicalDevice> devices;
  if (options.choosePhysicalDevice) {
    devices = {options.choosePhysicalDevice(instance_.get())};
    wanted.clear();  // the headset's GPU, whatever its name
  } else {
    std::uint32_t count = 0;
    CALVARIA_VK(vkEnumeratePhysicalDevices(instance_.get(), &count, nullptr));
    devices.resize(count);
    CALVARIA_VK(vkEnumeratePhysicalDevices(instance_.get(), &count, devices.data()));
  }
  int bestRank = 1 << 30;
  std::string seen;
  for (VkPhysicalDevice candidate : devices) {
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(candidate, &properties);
    seen += (seen.empty() ? "" : ", ") + std::string(properties.deviceName);
    if (properties.apiVersion < VK_API_VERSION_1_3) continue;
    if (!wanted.empty() && std::string(properties.deviceName).find(wanted) == std::string::npos) continue;
    std::uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(candidate, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(candidate, &familyCount, families.data());
    for (std::uint32_t family = 0; family < familyCount; ++family) {
      if (!(families[family].queueFlags & VK_QUEUE_GRAPHICS_BIT)) continue;
      if (options.canPresent && !options.canPresent(instance_.get(), candidate, family)) continue;
      if (deviceRank(properties.deviceType) < bestRank) {
        bestRank = deviceRank(properties.deviceType);
        physicalDevice_ = candidate;
        queueFamily_ = family;
        deviceName_ = properties.deviceName;
      }
      break;
    }
  }
  if (physicalDevice_ == VK_NULL_HANDLE)
    throw RenderError("no Vulkan 1.3 device with graphics" + (wanted.empty() ? std::string() : " named like '" + wanted + "'") +
                      " (devices: " + (seen.empty() ? "none" : seen) + ")");

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueFamilyIndex = queueFamily_;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;
  VkPhysicalDeviceVulkan11Features features11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  features11.multiview = VK_TRUE;
  VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  features13.dynamicRendering = VK_TRUE;
  features13.synchronization2 = VK_TRUE;
  features11.pNext = &features13;
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  features.pNext = &features11;
  const std::vector<const char*> deviceExtensionNames = cStrings(options.deviceExtensions);
  VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  deviceInfo.pNext = &features;
  deviceInfo.queueCreateInfoCount = 1;
  deviceInfo.pQueueCreateInfos = &queueInfo;
  deviceInfo.enabledExtensionCount = static_cast<std::uint32_t>(deviceExtensionNames.size());
  deviceInfo.ppEnabledExtensionNames = deviceExtensionNames.data();
  if (options.createDevice) device_ = options.createDevice(physicalDevice_, deviceInfo);
  else CALVARIA_VK(vkCreateDevice(physicalDevice_, &deviceInfo, nullptr, device_.create()));
  vkGetDeviceQueue(device_.get(), queueFamily_, 0, &queue_);

  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  poolInfo.queueFamilyIndex = queueFamily_;
  CALVARIA_VK(vkCreateCommandPool(device_.get(), &poolInfo, nullptr, commandPool_.create(device_.get())));
}

GpuContext::~GpuContext() {
  // The command pool, the device, the messenger and the instance go after this, in that order.
  if (device_.get()) vkDeviceWaitIdle(device_.get());
}

VKAPI_ATTR VkBool32 VKAPI_CALL GpuContext::onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                               VkDebugUtilsMessageTypeFlagsEXT, const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                               void* self) {
  if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
    auto* context = static_cast<GpuContext*>(self);
    const std::lock_guard lock(context->messagesMutex_);
    context->validationErrors_.emplace_back(data && data->pMessage ? data->pMessage : "(no message)");
  }
  return VK_FALSE;
}

std::vector<std::string> GpuContext::validationErrors() const {
  const std::lock_guard lock(messagesMutex_);
  return validationErrors_;
}

void GpuContext::checkValidation() const {
  const std::vector<std::string> errors = validationErrors();
  if (!errors.empty())
    throw RenderError("the Vulkan validation layer reported " + std::to_string(errors.size()) + " error(s), the first: " + errors.front());
}

std::uint32_t GpuContext::memoryType(std::uint32_t typeBits, VkMemoryPropertyFlags properties) const {
  VkPhysicalDeviceMemoryProperties memory;
  vkGetPhysicalDeviceMemoryProperties(physicalDevice_, &memory);
  for (std::uint32_t type = 0; type < memory.memoryTypeCount; ++type)
    if ((typeBits & (1u << type)) && (memory.memoryTypes[type].propertyFlags & properties) == properties) return type;
  throw RenderError("no Vulkan memory type with the properties a resource needs");
}

void GpuContext::submitAndWait(const std::function<void(VkCommandBuffer)>& record, const std::function<void()>& submitted) const {
  const OwnedCommandBuffer commands(device_.get(), commandPool_.get());
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  CALVARIA_VK(vkBeginCommandBuffer(commands.get(), &begin));
  record(commands.get());
  CALVARIA_VK(vkEndCommandBuffer(commands.get()));
  OwnedFence fence;
  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  CALVARIA_VK(vkCreateFence(device_.get(), &fenceInfo, nullptr, fence.create(device_.get())));
  VkCommandBufferSubmitInfo commandInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  commandInfo.commandBuffer = commands.get();
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &commandInfo;
  CALVARIA_VK(vkQueueSubmit2(queue_, 1, &submit, fence.get()));
  if (submitted) submitted();
  CALVARIA_VK(vkWaitForFences(device_.get(), 1, fence.address(), VK_TRUE, UINT64_MAX));
}

std::string vulkanResultName(VkResult result) {
  switch (result) {
#define CALVARIA_RESULT(name) \
  case name: return #name;
    CALVARIA_RESULT(VK_NOT_READY)
    CALVARIA_RESULT(VK_TIMEOUT)
    CALVARIA_RESULT(VK_INCOMPLETE)
    CALVARIA_RESULT(VK_SUBOPTIMAL_KHR)
    CALVARIA_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
    CALVARIA_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    CALVARIA_RESULT(VK_ERROR_INITIALIZATION_FAILED)
    CALVARIA_RESULT(VK_ERROR_DEVICE_LOST)
    CALVARIA_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
    CALVARIA_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
    CALVARIA_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
    CALVARIA_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
    CALVARIA_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
    CALVARIA_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
    CALVARIA_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
    CALVARIA_RESULT(VK_ERROR_SURFACE_LOST_KHR)
    CALVARIA_RESULT(VK_ERROR_OUT_OF_DATE_KHR)
#undef CALVARIA_RESULT
    default: return "VkResult " + std::to_string(static_cast<int>(result));
  }
}

}  // namespace calvaria::render
