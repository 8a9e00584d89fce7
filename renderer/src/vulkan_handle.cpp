#include "calvaria/renderer/vulkan_handle.hpp"

#include "calvaria/renderer/render_error.hpp"

namespace calvaria::render {

OwnedCommandBuffer::OwnedCommandBuffer(VkDevice device, VkCommandPool pool) : device_(device), pool_(pool) {
  VkCommandBufferAllocateInfo allocateInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocateInfo.commandPool = pool;
  allocateInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocateInfo.commandBufferCount = 1;
  CALVARIA_VK(vkAllocateCommandBuffers(device, &allocateInfo, &commands_));
}

}  // namespace calvaria::render
