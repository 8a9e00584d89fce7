#include "shader_code.hpp"

namespace calvaria::render::shader_code {
namespace {

constexpr std::uint32_t kMeshVertex[] = {
#include "mesh.vert.spv.inc"
};
constexpr std::uint32_t kMarkerVertex[] = {
#include "marker.vert.spv.inc"
};
constexpr std::uint32_t kLineVertex[] = {
#include "line.vert.spv.inc"
};
constexpr std::uint32_t kScreenVertex[] = {
#include "screen.vert.spv.inc"
};
constexpr std::uint32_t kWorldVertex[] = {
#include "world.vert.spv.inc"
};
constexpr std::uint32_t kLitFragment[] = {
#include "lit.frag.spv.inc"
};
constexpr std::uint32_t kLitSectionFragment[] = {
#include "lit_section.frag.spv.inc"
};
constexpr std::uint32_t kLitMarkerFragment[] = {
#include "lit_marker.frag.spv.inc"
};
constexpr std::uint32_t kLitMarkerSectionFragment[] = {
#include "lit_marker_section.frag.spv.inc"
};
constexpr std::uint32_t kFlatFragment[] = {
#include "flat.frag.spv.inc"
};

constexpr std::uint32_t kImguiVertex[] = {
#include "imgui.vert.spv.inc"
};
constexpr std::uint32_t kImguiWorldVertex[] = {
#include "imgui_world.vert.spv.inc"
};
constexpr std::uint32_t kImguiFragment[] = {
#include "imgui.frag.spv.inc"
};
constexpr std::uint32_t kSliceVertex[] = {
#include "slice.vert.spv.inc"
};
constexpr std::uint32_t kSliceScreenVertex[] = {
#include "slice_screen.vert.spv.inc"
};
constexpr std::uint32_t kSliceFragment[] = {
#include "slice.frag.spv.inc"
};

}  // namespace

std::span<const std::uint32_t> meshVertex() { return kMeshVertex; }
std::span<const std::uint32_t> markerVertex() { return kMarkerVertex; }
std::span<const std::uint32_t> lineVertex() { return kLineVertex; }
std::span<const std::uint32_t> screenVertex() { return kScreenVertex; }
std::span<const std::uint32_t> worldVertex() { return kWorldVertex; }
std::span<const std::uint32_t> litFragment() { return kLitFragment; }
std::span<const std::uint32_t> litSectionFragment() { return kLitSectionFragment; }
std::span<const std::uint32_t> litMarkerFragment() { return kLitMarkerFragment; }
std::span<const std::uint32_t> litMarkerSectionFragment() { return kLitMarkerSectionFragment; }
std::span<const std::uint32_t> flatFragment() { return kFlatFragment; }
std::span<const std::uint32_t> imguiVertex() { return kImguiVertex; }
std::span<const std::uint32_t> imguiWorldVertex() { return kImguiWorldVertex; }
std::span<const std::uint32_t> imguiFragment() { return kImguiFragment; }
std::span<const std::uint32_t> sliceVertex() { return kSliceVertex; }
std::span<const std::uint32_t> sliceScreenVertex() { return kSliceScreenVertex; }
std::span<const std::uint32_t> sliceFragment() { return kSliceFragment; }

}  // namespace calvaria::render::shader_code
