#pragma once
// The one Embree device of the process (creating one starts its worker threads), with an error
// callback that keeps Embree's message so that a failure is reported with its reason.

#include <embree3/rtcore.h>

#include <string>

namespace calvaria {

RTCDevice embreeDevice();

// Throws Error("<what>: <Embree's message>") when Embree reported an error since the last call.
void throwOnEmbreeError(const std::string& what);

}  // namespace calvaria
