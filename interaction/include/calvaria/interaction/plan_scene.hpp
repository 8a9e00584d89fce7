#pragma once
// What a plan looks like: the Scene of its meshes, for `calvaria render`, the demo's pictures and (with
// their issues) the desktop viewer and the headset.

#include <filesystem>

#include "calvaria/interaction/scene.hpp"
#include "calvaria/planning/plan.hpp"

namespace calvaria::render {

// Colours the scenes give bone and implants (linear RGB).
inline constexpr glm::vec3 kBoneColour{0.89f, 0.85f, 0.76f};
inline constexpr glm::vec3 kImplantColour{0.35f, 0.55f, 0.85f};

// Without `productsFolder`: the plan's mesh inputs, as bone. With it: what `calvaria run` made there
// (the skull with its defect as bone, each implant in the implant colour). Throws FileError for a
// product that is not made yet, naming it and how to make it.
Scene planScene(const Plan& plan, const std::filesystem::path& planFile, const std::filesystem::path& productsFolder = {});

// A mesh file as a scene mesh of the given colour.
SceneMesh meshFileObject(const std::filesystem::path& file, const glm::vec3& colour);

}  // namespace calvaria::render
