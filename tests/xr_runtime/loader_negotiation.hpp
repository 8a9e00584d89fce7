// The loader-runtime negotiation ABI of the OpenXR loader (loader_interfaces.h in the OpenXR SDK).
// Debian's libopenxr-dev does not ship that header, so the three declarations the runtime needs are
// written out here, exactly as the loader lays them out.
#pragma once

#include <cstddef>
#include <cstdint>

#include <openxr/openxr.h>

namespace calvaria::xr_runtime {

enum XrLoaderInterfaceStructs {
  XR_LOADER_INTERFACE_STRUCT_UNINTIALIZED = 0,
  XR_LOADER_INTERFACE_STRUCT_LOADER_INFO,
  XR_LOADER_INTERFACE_STRUCT_API_LAYER_REQUEST,
  XR_LOADER_INTERFACE_STRUCT_RUNTIME_REQUEST,
  XR_LOADER_INTERFACE_STRUCT_API_LAYER_CREATE_INFO,
  XR_LOADER_INTERFACE_STRUCT_API_LAYER_NEXT_INFO,
};

constexpr std::uint32_t kLoaderInfoStructVersion = 1;
constexpr std::uint32_t kRuntimeInfoStructVersion = 1;
constexpr std::uint32_t kLoaderRuntimeInterfaceVersion = 1;

struct XrNegotiateLoaderInfo {
  XrLoaderInterfaceStructs structType;  // XR_LOADER_INTERFACE_STRUCT_LOADER_INFO
  std::uint32_t structVersion;          // kLoaderInfoStructVersion
  std::size_t structSize;               // sizeof(XrNegotiateLoaderInfo)
  std::uint32_t minInterfaceVersion;
  std::uint32_t maxInterfaceVersion;
  XrVersion minApiVersion;
  XrVersion maxApiVersion;
};

struct XrNegotiateRuntimeRequest {
  XrLoaderInterfaceStructs structType;  // XR_LOADER_INTERFACE_STRUCT_RUNTIME_REQUEST
  std::uint32_t structVersion;          // kRuntimeInfoStructVersion
  std::size_t structSize;               // sizeof(XrNegotiateRuntimeRequest)
  std::uint32_t runtimeInterfaceVersion;
  XrVersion runtimeApiVersion;
  PFN_xrGetInstanceProcAddr getInstanceProcAddr;  // filled in by the runtime
};

}  // namespace calvaria::xr_runtime
