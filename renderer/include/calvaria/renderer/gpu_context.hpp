#pragma once
// The Vulkan instance, device and queue that every pass and target share. Vulkan 1.3 with dynamic
// rendering and synchronization2, and multiview for the two eyes of a headset.

#include <vulkan/vulkan.h>

#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "calvaria/renderer/vulkan_handle.hpp"

namespace calvaria::render {

struct GpuContextOptions {
  // The Khronos validation layer, its errors counted and kept (tests fail on any). Also switched on
  // by CALVARIA_VULKAN_VALIDATION=1 in the environment.
  bool validation = false;
  // Only devices whose name contains this (e.g. "llvmpipe", Mesa's CPU device, for exact golden
  // images). Empty: the first discrete GPU, else integrated, else any. CALVARIA_GPU overrides it.
  std::string deviceNameContains;
  std::vector<std::string> instanceExtensions;  // e.g. what GLFW needs for a window surface
  std::vector<std::string> deviceExtensions;    // e.g. VK_KHR_swapchain
  // When set, only a queue family for which this says yes is taken (one that can present to a window).
  std::function<bool(VkInstance, VkPhysicalDevice, std::uint32_t family)> canPresent;
  // A headset's runtime makes the instance and the device itself (OpenXR's XR_KHR_vulkan_enable2) and
  // names the GPU the headset is on: when set, these replace vkCreateInstance, the choice of device
  // and vkCreateDevice, with the create infos the context would have used.
  std::function<VkInstance(const VkInstanceCreateInfo&)> createInstance;
  std::function<VkPhysicalDevice(VkInstance)> choosePhysicalDevice;
  std::function<VkDevice(VkPhysicalDevice, const VkDeviceCreateInfo&)> createDevice;
};

class GpuContext {
 public:
  explicit GpuContext(const GpuContextOptions& options = {});
  ~GpuContext();
  GpuContext(const GpuContext&) = delete;
  GpuContext& operator=(const GpuContext&) = delete;

  VkInstance instance() const { return instance_.get(); }
  VkPhysicalDevice physicalDevice() const { return physicalDevice_; }
  VkDevice device() const { return device_.get(); }
  VkQueue queue() const { return queue_; }
  std::uint32_t queueFamily() const { return queueFamily_; }
  const std::string& deviceName() const { return deviceName_; }
  bool validationEnabled() const { return static_cast<bool>(messenger_); }

  // Messages of severity error that the validation layer reported so far.
  std::vector<std::string> validationErrors() const;
  // Throws RenderError with the first of them, if any (for programs run with validation on).
  void checkValidation() const;

  // A memory type allowed by `typeBits` with all of `properties`; throws RenderError if none.
  std::uint32_t memoryType(std::uint32_t typeBits, VkMemoryPropertyFlags properties) const;

  // Records commands into a fresh command buffer, submits them and waits until the GPU is done;
  // `submitted`, if given, is called between the submission and the wait (to time the two apart).
  void submitAndWait(const std::function<void(VkCommandBuffer)>& record, const std::function<void()>& submitted = {}) const;

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                            VkDebugUtilsMessageTypeFlagsEXT types,
                                                            const VkDebugUtilsMessengerCallbackDataEXT* data, void* self);

  // Destroyed in reverse: the pool, the device, the messenger, the instance.
  OwnedInstance instance_;
  OwnedMessenger messenger_;
  VkPhysicalDevice physicalDevice_ = VK_NULL_HANDLE;
  OwnedDevice device_;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queueFamily_ = 0;
  OwnedCommandPool commandPool_;
  std::string deviceName_;
  mutable std::mutex messagesMutex_;
  std::vector<std::string> validationErrors_;
};

}  // namespace calvaria::render
