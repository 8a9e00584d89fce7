#pragma once
// Owned Vulkan objects: every object the renderer makes is held by one of these (buffers and images
// with their memory by gpu_resources.hpp), so that a throw half-way through a constructor, an early
// return or a move destroys each exactly once, on the instance or device that made it, in the
// reverse order of the members that hold them. No vkDestroy* or vkFree* is called anywhere else.
//
// When it is destroyed is the holder's to say: every target waits for its frame's fence before it
// touches that frame's objects again, and for the device to go idle before it drops a swapchain or
// itself, so nothing the GPU may still use is destroyed under it.

#include <vulkan/vulkan.h>

#include <utility>

namespace calvaria::render {

// An object made by `Parent` (a VkDevice or a VkInstance) and destroyed by `Destroy`.
template <typename Parent, typename Handle, void (*Destroy)(Parent, Handle, const VkAllocationCallbacks*)>
class VulkanHandle {
 public:
  VulkanHandle() = default;
  VulkanHandle(Parent parent, Handle handle) : parent_(parent), handle_(handle) {}
  ~VulkanHandle() { reset(); }
  VulkanHandle(VulkanHandle&& other) noexcept : parent_(other.parent_), handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
  VulkanHandle& operator=(VulkanHandle&& other) noexcept {
    if (this != &other) {
      reset();
      parent_ = other.parent_;
      handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
    }
    return *this;
  }
  VulkanHandle(const VulkanHandle&) = delete;
  VulkanHandle& operator=(const VulkanHandle&) = delete;

  // Where a vkCreate* call puts the new object: what was held is destroyed first.
  Handle* create(Parent parent) {
    reset();
    parent_ = parent;
    return &handle_;
  }
  void reset() {
    if (handle_ != VK_NULL_HANDLE) Destroy(parent_, handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
  }

  Handle get() const { return handle_; }
  const Handle* address() const { return &handle_; }  // for the create-info fields that take arrays
  explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }

 private:
  Parent parent_ = VK_NULL_HANDLE;
  Handle handle_ = VK_NULL_HANDLE;
};

// The instance and the device, which nothing made but the loader.
template <typename Handle, void (*Destroy)(Handle, const VkAllocationCallbacks*)>
class VulkanRoot {
 public:
  VulkanRoot() = default;
  explicit VulkanRoot(Handle handle) : handle_(handle) {}
  ~VulkanRoot() { reset(); }
  VulkanRoot(const VulkanRoot&) = delete;
  VulkanRoot& operator=(const VulkanRoot&) = delete;
  VulkanRoot& operator=(Handle handle) {
    reset();
    handle_ = handle;
    return *this;
  }
  void reset() {
    if (handle_ != VK_NULL_HANDLE) Destroy(handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
  }
  Handle* create() {
    reset();
    return &handle_;
  }
  Handle get() const { return handle_; }

 private:
  Handle handle_ = VK_NULL_HANDLE;
};

using OwnedInstance = VulkanRoot<VkInstance, vkDestroyInstance>;
using OwnedDevice = VulkanRoot<VkDevice, vkDestroyDevice>;
using OwnedSurface = VulkanHandle<VkInstance, VkSurfaceKHR, vkDestroySurfaceKHR>;
using OwnedSwapchain = VulkanHandle<VkDevice, VkSwapchainKHR, vkDestroySwapchainKHR>;
using OwnedSemaphore = VulkanHandle<VkDevice, VkSemaphore, vkDestroySemaphore>;
using OwnedFence = VulkanHandle<VkDevice, VkFence, vkDestroyFence>;
using OwnedCommandPool = VulkanHandle<VkDevice, VkCommandPool, vkDestroyCommandPool>;
using OwnedSampler = VulkanHandle<VkDevice, VkSampler, vkDestroySampler>;
using OwnedShaderModule = VulkanHandle<VkDevice, VkShaderModule, vkDestroyShaderModule>;
using OwnedPipeline = VulkanHandle<VkDevice, VkPipeline, vkDestroyPipeline>;
using OwnedPipelineLayout = VulkanHandle<VkDevice, VkPipelineLayout, vkDestroyPipelineLayout>;
using OwnedDescriptorSetLayout = VulkanHandle<VkDevice, VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
// Destroying the pool frees the sets allocated from it.
using OwnedDescriptorPool = VulkanHandle<VkDevice, VkDescriptorPool, vkDestroyDescriptorPool>;

// A command buffer allocated from a pool, given back to it.
class OwnedCommandBuffer {
 public:
  OwnedCommandBuffer() = default;
  // Allocates one primary command buffer; throws RenderError as CALVARIA_VK does.
  OwnedCommandBuffer(VkDevice device, VkCommandPool pool);
  ~OwnedCommandBuffer() { reset(); }
  OwnedCommandBuffer(OwnedCommandBuffer&& other) noexcept
      : device_(other.device_), pool_(other.pool_), commands_(std::exchange(other.commands_, VK_NULL_HANDLE)) {}
  OwnedCommandBuffer& operator=(OwnedCommandBuffer&& other) noexcept {
    if (this != &other) {
      reset();
      device_ = other.device_, pool_ = other.pool_;
      commands_ = std::exchange(other.commands_, VK_NULL_HANDLE);
    }
    return *this;
  }
  void reset() {
    if (commands_ != VK_NULL_HANDLE) vkFreeCommandBuffers(device_, pool_, 1, &commands_);
    commands_ = VK_NULL_HANDLE;
  }
  VkCommandBuffer get() const { return commands_; }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer commands_ = VK_NULL_HANDLE;
};

// The validation layer's messenger, destroyed through the instance's own entry point (an extension's).
class OwnedMessenger {
 public:
  OwnedMessenger() = default;
  ~OwnedMessenger() { reset(); }
  OwnedMessenger(const OwnedMessenger&) = delete;
  OwnedMessenger& operator=(const OwnedMessenger&) = delete;
  VkDebugUtilsMessengerEXT* create(VkInstance instance) {
    reset();
    instance_ = instance;
    return &messenger_;
  }
  void reset() {
    if (messenger_ != VK_NULL_HANDLE) {
      const auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
      if (destroy) destroy(instance_, messenger_, nullptr);
    }
    messenger_ = VK_NULL_HANDLE;
  }
  explicit operator bool() const { return messenger_ != VK_NULL_HANDLE; }

 private:
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
};

}  // namespace calvaria::render
