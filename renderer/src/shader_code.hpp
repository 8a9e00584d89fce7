#pragma once
// Internal: the SPIR-V of the shaders, compiled in at build time (see shaders/CMakeLists.txt).

#include <cstdint>
#include <span>

namespace calvaria::render::shader_code {

std::span<const std::uint32_t> meshVertex();
std::span<const std::uint32_t> markerVertex();
std::span<const std::uint32_t> lineVertex();
std::span<const std::uint32_t> screenVertex();
std::span<const std::uint32_t> worldVertex();
std::span<const std::uint32_t> litFragment();
std::span<const std::uint32_t> litSectionFragment();        // lit.frag with SECTION_VIEW
std::span<const std::uint32_t> litMarkerFragment();         // lit.frag with MARKER
std::span<const std::uint32_t> litMarkerSectionFragment();  // lit.frag with MARKER and SECTION_VIEW
std::span<const std::uint32_t> flatFragment();
std::span<const std::uint32_t> imguiVertex();
std::span<const std::uint32_t> imguiWorldVertex();  // a panel placed in the world
std::span<const std::uint32_t> imguiFragment();
std::span<const std::uint32_t> sliceVertex();
std::span<const std::uint32_t> sliceScreenVertex();  // slice.vert with ON_SCREEN
std::span<const std::uint32_t> sliceFragment();

}  // namespace calvaria::render::shader_code
