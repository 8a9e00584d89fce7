#include <cstdio>
#include <filesystem>

#include "calvaria/planning/common/error.hpp"
#include "commands.hpp"
#include "picture.hpp"
#include "picture_inputs.hpp"

namespace calvaria::app {

void addRenderCommand(CLI::App& app) {
  auto* command = app.add_subcommand("render", "Render meshes or a plan to a PNG picture");
  command->footer(
      "Draws with Vulkan (on a machine without a GPU through Mesa's lavapipe). A plan shows its mesh inputs,\n"
      "or with --products what `calvaria run` made: the skull with its defect and the implant, the segments of an\n"
      "osteotomy where the plan moves them (with --as-cut where the cut left them) and the strip templates on\n"
      "them. Examples:\n"
      "  calvaria render skull.stl --view left --out left.png\n"
      "  calvaria render case.plan.json --products out/ --view anterior --size 1600x1200 --out a.png");
  static std::vector<std::string> inputs;
  static std::string output, view = "anterior", size = "1600x1200", products;
  static bool orthographic = false, asCut = false;
  static float opacity = 1.0f;
  command->add_option("INPUT", inputs, "meshes (.stl, .obj, .ply) and plans (.json)")->required();
  command->add_option("--out", output, "the picture (.png)")->required();
  command->add_option("--view", view, "anterior, posterior, left, right, superior or inferior")
      ->check(CLI::IsMember({"anterior", "posterior", "left", "right", "superior", "inferior"}));
  command->add_option("--size", size, "WIDTHxHEIGHT in pixels (default 1600x1200)");
  command->add_option("--products", products, "folder where `calvaria run` put the plan's products");
  command->add_flag("--orthographic", orthographic, "parallel projection instead of perspective");
  command->add_flag("--as-cut", asCut, "bone segments where the cut left them, before they are moved (with --products)");
  command->add_option("--bone-opacity", opacity, "opacity of the bone, 0..1 (below 1 an implant shows through)")
      ->check(CLI::Range(0.05f, 1.0f));
  command->callback([] {
    if (std::filesystem::path(output).extension() != ".png") throw Error("--out: " + output + ": the picture must be a .png file");
    const auto [width, height] = parsePictureSize(size, "--size");
    const render::Scene scene =
        sceneOfInputs(inputs, products, opacity, asCut ? interaction::SegmentPlacement::AsCut : interaction::SegmentPlacement::Planned);
    PictureOptions options;
    options.view = *render::anatomicalViewNamed(view);
    options.width = width, options.height = height;
    options.orthographic = orthographic;
    PictureWriter pictures;
    pictures.write(scene, options, output);
    std::printf("%s: %dx%d, %s view, %zu mesh%s, drawn on %s\n", output.c_str(), width, height, view.c_str(), scene.meshes.size(),
                scene.meshes.size() == 1 ? "" : "es", pictures.deviceName().c_str());
  });
}

}  // namespace calvaria::app
