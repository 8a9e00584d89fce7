#pragma once
// What a plan looks like: the Scene of its meshes, for `calvaria render`, the demo's pictures and (with
// their issues) the desktop viewer and the headset.

#include <array>
#include <filesystem>

#include "calvaria/scene/scene.hpp"
#include "calvaria/planning/plan/plan.hpp"

namespace calvaria::interaction {

// Colours the scenes give bone and implants (linear RGB).
inline constexpr glm::vec3 kBoneColour{0.89f, 0.85f, 0.76f};
inline constexpr glm::vec3 kImplantColour{0.35f, 0.55f, 0.85f};
// Bone segments of an osteotomy, one tint each (bone first), in turn.
inline constexpr std::array<glm::vec3, 6> kSegmentColours{{{0.89f, 0.85f, 0.76f},
                                                          {0.95f, 0.72f, 0.55f},
                                                          {0.62f, 0.80f, 0.62f},
                                                          {0.70f, 0.72f, 0.92f},
                                                          {0.92f, 0.66f, 0.75f},
                                                          {0.85f, 0.85f, 0.55f}}};

inline constexpr glm::vec3 kTemplateColour{0.30f, 0.62f, 0.78f};
// A titanium cranioplasty plate, drawn see-through over the skull so that the bone under its
// overlap shows.
inline constexpr glm::vec3 kPlateColour{0.72f, 0.74f, 0.80f};
inline constexpr float kPlateOpacity = 0.7f;
// The outer table from CT contours (an outer_surface product): a pale blue film over the bone, see-through
// so that where it leaves the bone (bridging a hole) shows.
inline constexpr glm::vec3 kOuterSurfaceColour{0.62f, 0.76f, 0.95f};
inline constexpr float kOuterSurfaceOpacity = 0.6f;
// A screw hole of the plate picked in the viewer: a dark ball, seen against the bone and through the plate.
inline constexpr glm::vec3 kScrewColour{0.20f, 0.24f, 0.32f};
// The aluminium foil a strip template is copied onto (template paper): drawn this far out from
// the bone, so that it lies on it instead of flickering through it.
inline constexpr double kTemplateFoilMm = 0.3;

// Where the bone segments of an osteotomy are shown: where the plan moves them, or where the cut
// left them (before they are repositioned, which is where the templates go on the patient).
enum class SegmentPlacement { Planned, AsCut };

// Without `productsFolder`: the plan's mesh inputs, as bone. With it: what `calvaria run` made there
// (the skull with its defect as bone, each implant in the implant colour, each plate see-through
// over it, each outer surface from contours as a see-through film, each segment of an osteotomy in
// its own tint, each strip template on its segment; a hydroforming die is no part of the patient and
// is not shown). Throws FileError for a
// product that is not made yet, naming it and how to make it.
render::Scene planScene(const Plan& plan, const std::filesystem::path& planFile, const std::filesystem::path& productsFolder = {},
                SegmentPlacement placement = SegmentPlacement::Planned);

// A mesh file as a scene mesh of the given colour.
render::SceneMesh meshFileObject(const std::filesystem::path& file, const glm::vec3& colour);

}  // namespace calvaria::interaction
