#pragma once
// What `calvaria render` and `calvaria view` share: the size option and the scene of their inputs.

#include <string>
#include <utility>
#include <vector>

#include "calvaria/interaction/plan_scene.hpp"
#include "calvaria/scene/scene.hpp"

namespace calvaria::app {

// WIDTHxHEIGHT in pixels, 1 to 16384 each; throws Error naming `option` otherwise.
std::pair<int, int> parsePictureSize(const std::string& text, const char* option);

// Meshes and plans given on the command line as one scene: a plan shows its mesh inputs, or with
// `productsFolder` what `calvaria run` made there; of loose meshes the first is bone and the others
// implants. Bone is drawn at `boneOpacity`; an osteotomy's segments where `placement` says.
render::Scene sceneOfInputs(const std::vector<std::string>& inputs, const std::string& productsFolder, float boneOpacity,
                            interaction::SegmentPlacement placement = interaction::SegmentPlacement::Planned);

}  // namespace calvaria::app
