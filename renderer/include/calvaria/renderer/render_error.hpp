#pragma once
// Vulkan results turned into exceptions that name the call, so that a failure says what failed.

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

namespace calvaria::render {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string vulkanResultName(VkResult result);

inline void checkVulkan(VkResult result, const char* call) {
  if (result != VK_SUCCESS) throw RenderError(std::string(call) + " failed: " + vulkanResultName(result));
}

}  // namespace calvaria::render

// Calls a Vulkan function and throws RenderError naming it unless it returns VK_SUCCESS.
#define CALVARIA_VK(call) ::calvaria::render::checkVulkan((call), #call)
