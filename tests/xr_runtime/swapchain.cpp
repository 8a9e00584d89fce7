// Vulkan for the application (XR_KHR_vulkan_enable2: requirements, instance, physical device, device)
// and swapchains whose images live on the application's device, with the submitted eye images
// written to PNG when asked.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <stb/stb_image_write.h>

#include "runtime.hpp"

namespace calvaria::xr_runtime {
namespace {

constexpr std::uint32_t kImagesPerSwapchain = 3;
// Colour first (sRGB preferred), then depth; as 64-bit integers, as OpenXR passes formats.
constexpr VkFormat kColourFormats[] = {VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_B8G8R8A8_UNORM};
constexpr VkFormat kDepthFormats[] = {VK_FORMAT_D32_SFLOAT, VK_FORMAT_D16_UNORM};

bool isColourFormat(std::int64_t format) {
  return std::find(std::begin(kColourFormats), std::end(kColourFormats), static_cast<VkFormat>(format)) != std::end(kColourFormats);
}
bool isDepthFormat(std::int64_t format) {
  return std::find(std::begin(kDepthFormats), std::end(kDepthFormats), static_cast<VkFormat>(format)) != std::end(kDepthFormats);
}

#define CALVARIA_INSTANCE(handle)                                                              \
  std::lock_guard lock(runtimeLock());                                                         \
  Instance* instance = live<Instance>(reinterpret_cast<std::uint64_t>(handle));               \
  if (!instance) return XR_ERROR_HANDLE_INVALID

XRAPI_ATTR XrResult XRAPI_CALL getVulkanGraphicsRequirements2(XrInstance handle, XrSystemId system, XrGraphicsRequirementsVulkanKHR* requirements) {
  CALVARIA_INSTANCE(handle);
  if (system != kSystemId) return XR_ERROR_SYSTEM_INVALID;
  if (!requirements || requirements->type != XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN2_KHR) return XR_ERROR_VALIDATION_FAILURE;
  requirements->minApiVersionSupported = XR_MAKE_VERSION(1, 0, 0);
  requirements->maxApiVersionSupported = XR_MAKE_VERSION(1, 3, 0);
  instance->graphicsRequirementsQueried = true;
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL createVulkanInstance(XrInstance handle, const XrVulkanInstanceCreateInfoKHR* info, VkInstance* vulkanInstance,
                                                    VkResult* vulkanResult) {
  CALVARIA_INSTANCE(handle);
  if (!info || !vulkanInstance || !vulkanResult || info->type != XR_TYPE_VULKAN_INSTANCE_CREATE_INFO_KHR || !info->pfnGetInstanceProcAddr ||
      !info->vulkanCreateInfo)
    return XR_ERROR_VALIDATION_FAILURE;
  if (info->systemId != kSystemId) return XR_ERROR_SYSTEM_INVALID;
  if (!instance->graphicsRequirementsQueried) return XR_ERROR_GRAPHICS_REQUIREMENTS_CALL_MISSING;
  const auto create = reinterpret_cast<PFN_vkCreateInstance>(info->pfnGetInstanceProcAddr(VK_NULL_HANDLE, "vkCreateInstance"));
  if (!create) return XR_ERROR_RUNTIME_FAILURE;
  *vulkanResult = create(info->vulkanCreateInfo, info->vulkanAllocator, vulkanInstance);
  if (*vulkanResult == VK_SUCCESS) instance->vulkanInstance = *vulkanInstance;
  return XR_SUCCESS;
}

// The headset's GPU: the one CALVARIA_GPU names, else the first discrete, integrated, virtual or CPU device.
XRAPI_ATTR XrResult XRAPI_CALL getVulkanGraphicsDevice2(XrInstance handle, const XrVulkanGraphicsDeviceGetInfoKHR* info, VkPhysicalDevice* device) {
  CALVARIA_INSTANCE(handle);
  if (!info || !device || info->type != XR_TYPE_VULKAN_GRAPHICS_DEVICE_GET_INFO_KHR || !info->vulkanInstance) return XR_ERROR_VALIDATION_FAILURE;
  if (info->systemId != kSystemId) return XR_ERROR_SYSTEM_INVALID;
  if (!instance->graphicsRequirementsQueried) return XR_ERROR_GRAPHICS_REQUIREMENTS_CALL_MISSING;
  std::uint32_t count = 0;
  if (vkEnumeratePhysicalDevices(info->vulkanInstance, &count, nullptr) != VK_SUCCESS || count == 0) return XR_ERROR_RUNTIME_FAILURE;
  std::vector<VkPhysicalDevice> devices(count);
  vkEnumeratePhysicalDevices(info->vulkanInstance, &count, devices.data());
  const char* wanted = std::getenv("CALVARIA_GPU");
  const auto rank = [](VkPhysicalDeviceType type) {
    switch (type) {
      case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
      case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
      case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
      case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
      default: return 4;
    }
  };
  VkPhysicalDevice best = VK_NULL_HANDLE;
  int bestRank = 1 << 20;
  for (VkPhysicalDevice candidate : devices) {
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(candidate, &properties);
    if (wanted && *wanted && std::string(properties.deviceName).find(wanted) == std::string::npos) continue;
    if (rank(properties.deviceType) < bestRank) best = candidate, bestRank = rank(properties.deviceType);
  }
  if (!best) return XR_ERROR_RUNTIME_FAILURE;
  instance->vulkanInstance = info->vulkanInstance;
  instance->vulkanPhysicalDevice = *device = best;
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL createVulkanDevice(XrInstance handle, const XrVulkanDeviceCreateInfoKHR* info, VkDevice* device, VkResult* vulkanResult) {
  CALVARIA_INSTANCE(handle);
  if (!info || !device || !vulkanResult || info->type != XR_TYPE_VULKAN_DEVICE_CREATE_INFO_KHR || !info->pfnGetInstanceProcAddr ||
      !info->vulkanCreateInfo)
    return XR_ERROR_VALIDATION_FAILURE;
  if (info->systemId != kSystemId) return XR_ERROR_SYSTEM_INVALID;
  if (!instance->graphicsRequirementsQueried) return XR_ERROR_GRAPHICS_REQUIREMENTS_CALL_MISSING;
  if (!instance->vulkanPhysicalDevice || info->vulkanPhysicalDevice != instance->vulkanPhysicalDevice) return XR_ERROR_GRAPHICS_DEVICE_INVALID;
  const auto create = reinterpret_cast<PFN_vkCreateDevice>(info->pfnGetInstanceProcAddr(instance->vulkanInstance, "vkCreateDevice"));
  if (!create) return XR_ERROR_RUNTIME_FAILURE;
  *vulkanResult = create(info->vulkanPhysicalDevice, info->vulkanCreateInfo, info->vulkanAllocator, device);
  return XR_SUCCESS;
}

#define CALVARIA_SESSION(handle)                                                         \
  std::lock_guard lock(runtimeLock());                                                   \
  Session* session = live<Session>(reinterpret_cast<std::uint64_t>(handle));            \
  if (!session) return XR_ERROR_HANDLE_INVALID

XRAPI_ATTR XrResult XRAPI_CALL enumerateSwapchainFormats(XrSession handle, uint32_t capacity, uint32_t* count, int64_t* formats) {
  CALVARIA_SESSION(handle);
  std::vector<std::int64_t> offered;
  for (VkFormat format : kColourFormats) offered.push_back(format);
  for (VkFormat format : kDepthFormats) offered.push_back(format);
  return enumerate(capacity, count, formats, offered);
}

std::uint32_t memoryType(const Session& session, std::uint32_t allowed, VkMemoryPropertyFlags wanted) {
  VkPhysicalDeviceMemoryProperties memory;
  vkGetPhysicalDeviceMemoryProperties(session.physicalDevice, &memory);
  for (std::uint32_t type = 0; type < memory.memoryTypeCount; ++type)
    if ((allowed & (1u << type)) && (memory.memoryTypes[type].propertyFlags & wanted) == wanted) return type;
  return UINT32_MAX;
}

// Records commands, submits them on the application's queue after its own work, and waits.
bool submitAndWait(const Session& session, const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocate.commandPool = session.commandPool;
  allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocate.commandBufferCount = 1;
  VkCommandBuffer commands = VK_NULL_HANDLE;
  if (vkAllocateCommandBuffers(session.device, &allocate, &commands) != VK_SUCCESS) return false;
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vkBeginCommandBuffer(commands, &begin);
  record(commands);
  vkEndCommandBuffer(commands);
  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  vkCreateFence(session.device, &fenceInfo, nullptr, &fence);
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &commands;
  const bool submitted = vkQueueSubmit(session.queue, 1, &submit, fence) == VK_SUCCESS &&
                         vkWaitForFences(session.device, 1, &fence, VK_TRUE, UINT64_MAX) == VK_SUCCESS;
  vkDestroyFence(session.device, fence, nullptr);
  vkFreeCommandBuffers(session.device, session.commandPool, 1, &commands);
  return submitted;
}

void imageBarrier(VkCommandBuffer commands, VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to,
                  VkPipelineStageFlags sourceStage, VkAccessFlags sourceAccess, VkPipelineStageFlags targetStage, VkAccessFlags targetAccess) {
  VkImageMemoryBarrier barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  barrier.srcAccessMask = sourceAccess;
  barrier.dstAccessMask = targetAccess;
  barrier.oldLayout = from;
  barrier.newLayout = to;
  barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image;
  barrier.subresourceRange = {aspect, 0, VK_REMAINING_MIP_LEVELS, 0, VK_REMAINING_ARRAY_LAYERS};
  vkCmdPipelineBarrier(commands, sourceStage, targetStage, 0, 0, nullptr, 0, nullptr, 1, &barrier);
}

XRAPI_ATTR XrResult XRAPI_CALL createSwapchain(XrSession handle, const XrSwapchainCreateInfo* info, XrSwapchain* swapchainHandle) {
  CALVARIA_SESSION(handle);
  if (!info || !swapchainHandle || info->type != XR_TYPE_SWAPCHAIN_CREATE_INFO) return XR_ERROR_VALIDATION_FAILURE;
  const bool depth = isDepthFormat(info->format);
  if (!depth && !isColourFormat(info->format)) return XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED;
  if (info->width == 0 || info->height == 0 || info->width > 4096 || info->height > 4096 || info->arraySize == 0 || info->mipCount == 0 ||
      info->sampleCount == 0 || info->sampleCount > 4 || info->faceCount != 1)
    return XR_ERROR_VALIDATION_FAILURE;
  if ((depth && (info->usageFlags & XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT)) ||
      (!depth && (info->usageFlags & XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT)))
    return XR_ERROR_FEATURE_UNSUPPORTED;
  VkImageUsageFlags usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT;  // so that submitted images can be captured
  if (info->usageFlags & XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT) usage |= VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  if (info->usageFlags & XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT) usage |= VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
  if (info->usageFlags & XR_SWAPCHAIN_USAGE_UNORDERED_ACCESS_BIT) usage |= VK_IMAGE_USAGE_STORAGE_BIT;
  if (info->usageFlags & XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT) usage |= VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  if (info->usageFlags & XR_SWAPCHAIN_USAGE_SAMPLED_BIT) usage |= VK_IMAGE_USAGE_SAMPLED_BIT;

  auto* swapchain = new Swapchain{session, *info, depth, {}, {}, {}, false, 0, -1};
  swapchain->info.next = nullptr;
  bool made = true;
  for (std::uint32_t k = 0; k < kImagesPerSwapchain && made; ++k) {
    VkImageCreateInfo imageInfo{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    imageInfo.flags = (info->usageFlags & XR_SWAPCHAIN_USAGE_MUTABLE_FORMAT_BIT) ? VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT : 0;
    imageInfo.imageType = VK_IMAGE_TYPE_2D;
    imageInfo.format = static_cast<VkFormat>(info->format);
    imageInfo.extent = {info->width, info->height, 1};
    imageInfo.mipLevels = info->mipCount;
    imageInfo.arrayLayers = info->arraySize;
    imageInfo.samples = static_cast<VkSampleCountFlagBits>(info->sampleCount);
    imageInfo.tiling = VK_IMAGE_TILING_OPTIMAL;
    imageInfo.usage = usage;
    imageInfo.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImage image = VK_NULL_HANDLE;
    made = vkCreateImage(session->device, &imageInfo, nullptr, &image) == VK_SUCCESS;
    if (!made) break;
    swapchain->images.push_back(image);
    VkMemoryRequirements needs;
    vkGetImageMemoryRequirements(session->device, image, &needs);
    VkMemoryAllocateInfo allocate{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    allocate.allocationSize = needs.size;
    allocate.memoryTypeIndex = memoryType(*session, needs.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    VkDeviceMemory memory = VK_NULL_HANDLE;
    made = allocate.memoryTypeIndex != UINT32_MAX && vkAllocateMemory(session->device, &allocate, nullptr, &memory) == VK_SUCCESS;
    if (!made) break;
    swapchain->memory.push_back(memory);
    made = vkBindImageMemory(session->device, image, memory, 0) == VK_SUCCESS;
  }
  // The images start in the layout the application expects after each acquire.
  const bool attachment = info->usageFlags & (XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
  if (made && attachment)
    made = submitAndWait(*session, [&](VkCommandBuffer commands) {
      for (VkImage image : swapchain->images)
        imageBarrier(commands, image, depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     depth ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL : VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0);
    });
  if (!made) {
    destroySwapchainImages(swapchain);
    delete swapchain;
    return XR_ERROR_RUNTIME_FAILURE;
  }
  session->swapchains.push_back(swapchain);
  *swapchainHandle = reinterpret_cast<XrSwapchain>(track(swapchain));
  return XR_SUCCESS;
}

#define CALVARIA_SWAPCHAIN(handle)                                                         \
  std::lock_guard lock(runtimeLock());                                                     \
  Swapchain* swapchain = live<Swapchain>(reinterpret_cast<std::uint64_t>(handle));        \
  if (!swapchain) return XR_ERROR_HANDLE_INVALID

XRAPI_ATTR XrResult XRAPI_CALL destroySwapchain(XrSwapchain handle) {
  CALVARIA_SWAPCHAIN(handle);
  destroySwapchainImages(swapchain);
  std::erase(swapchain->session->swapchains, swapchain);
  forget(swapchain);
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL enumerateSwapchainImages(XrSwapchain handle, uint32_t capacity, uint32_t* count, XrSwapchainImageBaseHeader* images) {
  CALVARIA_SWAPCHAIN(handle);
  if (!count) return XR_ERROR_VALIDATION_FAILURE;
  *count = static_cast<std::uint32_t>(swapchain->images.size());
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < swapchain->images.size()) return XR_ERROR_SIZE_INSUFFICIENT;
  auto* vulkanImages = reinterpret_cast<XrSwapchainImageVulkan2KHR*>(images);
  for (std::size_t k = 0; k < swapchain->images.size(); ++k) {
    if (vulkanImages[k].type != XR_TYPE_SWAPCHAIN_IMAGE_VULKAN2_KHR) return XR_ERROR_VALIDATION_FAILURE;
    vulkanImages[k].image = swapchain->images[k];
  }
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL acquireSwapchainImage(XrSwapchain handle, const XrSwapchainImageAcquireInfo* info, uint32_t* index) {
  CALVARIA_SWAPCHAIN(handle);
  if (!index || (info && info->type != XR_TYPE_SWAPCHAIN_IMAGE_ACQUIRE_INFO)) return XR_ERROR_VALIDATION_FAILURE;
  if (swapchain->acquired.size() == swapchain->images.size()) return XR_ERROR_CALL_ORDER_INVALID;
  *index = swapchain->nextImage;
  swapchain->acquired.push_back(swapchain->nextImage);
  swapchain->nextImage = (swapchain->nextImage + 1) % swapchain->images.size();
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL waitSwapchainImage(XrSwapchain handle, const XrSwapchainImageWaitInfo* info) {
  CALVARIA_SWAPCHAIN(handle);
  if (!info || info->type != XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (swapchain->acquired.empty() || swapchain->waited) return XR_ERROR_CALL_ORDER_INVALID;
  swapchain->waited = true;  // the simulated compositor is done with an image as soon as it is submitted
  return XR_SUCCESS;
}

XRAPI_ATTR XrResult XRAPI_CALL releaseSwapchainImage(XrSwapchain handle, const XrSwapchainImageReleaseInfo* info) {
  CALVARIA_SWAPCHAIN(handle);
  if (info && info->type != XR_TYPE_SWAPCHAIN_IMAGE_RELEASE_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (!swapchain->waited) return XR_ERROR_CALL_ORDER_INVALID;
  swapchain->lastReleased = static_cast<int>(swapchain->acquired.front());
  swapchain->acquired.pop_front();
  swapchain->waited = false;
  return XR_SUCCESS;
}

}  // namespace

void destroySwapchainImages(Swapchain* swapchain) {
  VkDevice device = swapchain->session->device;
  for (VkImage image : swapchain->images) vkDestroyImage(device, image, nullptr);
  for (VkDeviceMemory memory : swapchain->memory) vkFreeMemory(device, memory, nullptr);
  swapchain->images.clear();
  swapchain->memory.clear();
}

// Copies each view's rectangle of its last released image to the host and writes it as
// frame_NNNNN_eyeK.png (opaque, as the compositor shows it).
void captureSubmittedViews(Session& session, const XrCompositionLayerProjection& layer, long frame) {
  for (std::uint32_t v = 0; v < layer.viewCount; ++v) {
    const XrSwapchainSubImage& sub = layer.views[v].subImage;
    Swapchain* swapchain = live<Swapchain>(reinterpret_cast<std::uint64_t>(sub.swapchain));
    if (!swapchain || swapchain->depth || swapchain->info.sampleCount != 1) continue;
    const auto width = static_cast<std::uint32_t>(sub.imageRect.extent.width), height = static_cast<std::uint32_t>(sub.imageRect.extent.height);
    const VkDeviceSize size = VkDeviceSize(width) * height * 4;
    VkBufferCreateInfo bufferInfo{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bufferInfo.size = size;
    bufferInfo.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    VkBuffer buffer = VK_NULL_HANDLE;
    if (vkCreateBuffer(session.device, &bufferInfo, nullptr, &buffer) != VK_SUCCESS) continue;
    VkMemoryRequirements needs;
    vkGetBufferMemoryRequirements(session.device, buffer, &needs);
    VkMemoryAllocateInfo allocate{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    allocate.allocationSize = needs.size;
    allocate.memoryTypeIndex = memoryType(session, needs.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    VkDeviceMemory memory = VK_NULL_HANDLE;
    if (allocate.memoryTypeIndex == UINT32_MAX || vkAllocateMemory(session.device, &allocate, nullptr, &memory) != VK_SUCCESS) {
      vkDestroyBuffer(session.device, buffer, nullptr);
      continue;
    }
    vkBindBufferMemory(session.device, buffer, memory, 0);
    const VkImage image = swapchain->images[static_cast<std::size_t>(swapchain->lastReleased)];
    const bool copied = submitAndWait(session, [&](VkCommandBuffer commands) {
      imageBarrier(commands, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                   VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                   VK_ACCESS_TRANSFER_READ_BIT);
      VkBufferImageCopy region{};
      region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, sub.imageArrayIndex, 1};
      region.imageOffset = {sub.imageRect.offset.x, sub.imageRect.offset.y, 0};
      region.imageExtent = {width, height, 1};
      vkCmdCopyImageToBuffer(commands, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
      imageBarrier(commands, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_PIPELINE_STAGE_TRANSFER_BIT, 0, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT);
    });
    void* mapped = nullptr;
    if (copied && vkMapMemory(session.device, memory, 0, size, 0, &mapped) == VK_SUCCESS) {
      std::vector<unsigned char> pixels(static_cast<const unsigned char*>(mapped), static_cast<const unsigned char*>(mapped) + size);
      vkUnmapMemory(session.device, memory);
      const auto format = static_cast<VkFormat>(swapchain->info.format);
      const bool blueFirst = format == VK_FORMAT_B8G8R8A8_SRGB || format == VK_FORMAT_B8G8R8A8_UNORM;
      for (std::size_t p = 0; p < pixels.size(); p += 4) {
        if (blueFirst) std::swap(pixels[p], pixels[p + 2]);
        pixels[p + 3] = 255;
      }
      char name[64];
      std::snprintf(name, sizeof(name), "/frame_%05ld_eye%u.png", frame, v);
      const std::string path = session.instance->settings.captureDirectory + name;
      if (!stbi_write_png(path.c_str(), int(width), int(height), 4, pixels.data(), int(width) * 4))
        std::fprintf(stderr, "calvaria simulated headset: cannot write %s\n", path.c_str());
    }
    vkFreeMemory(session.device, memory, nullptr);
    vkDestroyBuffer(session.device, buffer, nullptr);
  }
}

void addSwapchainFunctions(FunctionTable& table) {
  table["xrEnumerateSwapchainFormats"] = entry(&enumerateSwapchainFormats);
  table["xrCreateSwapchain"] = entry(&createSwapchain);
  table["xrDestroySwapchain"] = entry(&destroySwapchain);
  table["xrEnumerateSwapchainImages"] = entry(&enumerateSwapchainImages);
  table["xrAcquireSwapchainImage"] = entry(&acquireSwapchainImage);
  table["xrWaitSwapchainImage"] = entry(&waitSwapchainImage);
  table["xrReleaseSwapchainImage"] = entry(&releaseSwapchainImage);
}

void addVulkanFunctions(FunctionTable& table) {
  table["xrGetVulkanGraphicsRequirements2KHR"] = entry(&getVulkanGraphicsRequirements2);
  table["xrCreateVulkanInstanceKHR"] = entry(&createVulkanInstance);
  table["xrGetVulkanGraphicsDevice2KHR"] = entry(&getVulkanGraphicsDevice2);
  table["xrCreateVulkanDeviceKHR"] = entry(&createVulkanDevice);
}

}  // namespace calvaria::xr_runtime
