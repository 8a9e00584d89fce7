#pragma once
// OpenXR results turned into exceptions that name the call, as the renderer does for Vulkan.

#include <stdexcept>
#include <string>

#include <openxr/openxr.h>

namespace calvaria::xr {

class XrError : public std::runtime_error {
 public:
  XrError(const std::string& message, XrResult result) : std::runtime_error(message), result_(result) {}
  XrResult result() const { return result_; }

 private:
  XrResult result_;
};

// The enumerant's name (XR_ERROR_RUNTIME_UNAVAILABLE), without needing an instance.
std::string resultName(XrResult result);
void checkXr(XrResult result, const char* call);

}  // namespace calvaria::xr

#define CALVARIA_XR(call) ::calvaria::xr::checkXr((call), #call)
