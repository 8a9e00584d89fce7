#include "embree_device.hpp"

#include <mutex>

#include "calvaria/planning/common/error.hpp"

namespace calvaria {
namespace {

std::mutex errorMutex;
std::string lastError;  // guarded by errorMutex

void keepEmbreeError(void*, RTCError code, const char* message) {
  if (code == RTC_ERROR_NONE) return;
  const std::lock_guard lock(errorMutex);
  lastError = message != nullptr && *message != '\0' ? message : "error code " + std::to_string(int(code));
}

}  // namespace

RTCDevice embreeDevice() {
  static const RTCDevice device = [] {
    RTCDevice created = rtcNewDevice("threads=0");
    if (created == nullptr) throw Error("Embree could not create a device (error code " + std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
    rtcSetDeviceErrorFunction(created, keepEmbreeError, nullptr);
    return created;
  }();
  return device;
}

void throwOnEmbreeError(const std::string& what) {
  std::string message;
  {
    const std::lock_guard lock(errorMutex);
    message.swap(lastError);
  }
  if (rtcGetDeviceError(embreeDevice()) != RTC_ERROR_NONE && message.empty()) message = "unknown error";
  if (!message.empty()) throw Error(what + ": " + message);
}

}  // namespace calvaria
