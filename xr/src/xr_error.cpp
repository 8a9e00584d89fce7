#include "calvaria/xr/xr_error.hpp"

#include <openxr/openxr_reflection.h>

namespace calvaria::xr {

std::string resultName(XrResult result) {
  switch (result) {
#define CALVARIA_RESULT_NAME(name, value) \
  case name: return #name;
    XR_LIST_ENUM_XrResult(CALVARIA_RESULT_NAME)
#undef CALVARIA_RESULT_NAME
    default: return "XrResult " + std::to_string(static_cast<int>(result));
  }
}

void checkXr(XrResult result, const char* call) {
  if (XR_FAILED(result)) {
    std::string name(call);
    name = name.substr(0, name.find('('));
    throw XrError(name + " failed: " + resultName(result), result);
  }
}

}  // namespace calvaria::xr
