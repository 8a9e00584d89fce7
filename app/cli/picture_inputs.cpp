#include "picture_inputs.hpp"

#include <cstdio>
#include <filesystem>

#include "calvaria/interaction/plan_scene.hpp"
#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/plan/plan_file.hpp"

namespace calvaria::app {

std::pair<int, int> parsePictureSize(const std::string& text, const char* option) {
  int width = 0, height = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &x, &height, &rest) != 3 || (x != 'x' && x != 'X') || width < 1 ||
      height < 1 || width > 16384 || height > 16384)
    throw Error(std::string(option) + ": expected WIDTHxHEIGHT in pixels (1 to 16384 each), got '" + text + "'");
  return {width, height};
}

render::Scene sceneOfInputs(const std::vector<std::string>& inputs, const std::string& productsFolder, float boneOpacity,
                            interaction::SegmentPlacement placement) {
  render::Scene scene;
  for (const std::string& input : inputs) {
    if (std::filesystem::path(input).extension() == ".json") {
      const render::Scene planned = interaction::planScene(loadPlan(input), input, productsFolder, placement);
      scene.meshes.insert(scene.meshes.end(), planned.meshes.begin(), planned.meshes.end());
    } else {
      scene.meshes.push_back(interaction::meshFileObject(input, scene.meshes.empty() ? interaction::kBoneColour : interaction::kImplantColour));
    }
  }
  for (render::SceneMesh& object : scene.meshes)
    if (object.colour == interaction::kBoneColour) object.opacity = boneOpacity;
  return scene;
}

}  // namespace calvaria::app
