#include <cstdio>
#include <filesystem>

#include "calvaria/planning/common/error.hpp"
#include "commands.hpp"
#include "picture.hpp"
#include "picture_inputs.hpp"
#include "slice_picture.hpp"
#include "calvaria/interaction/slice_scene.hpp"

namespace calvaria::app {

void addRenderCommand(CLI::App& app) {
  auto* command = app.add_subcommand("render", "Render meshes or a plan to a PNG picture");
  command->footer(
      "Draws with Vulkan (on a machine without a GPU through Mesa's lavapipe). A plan shows its mesh inputs,\n"
      "or with --products what `calvaria run` made: the skull with its defect and the implant, the segments of an\n"
      "osteotomy where the plan moves them (with --as-cut where the cut left them) and the strip templates on\n"
      "them. Examples:\n"
      "  calvaria render skull.stl --view left --out left.png\n"
      "  calvaria render case.plan.json --products out/ --view anterior --size 1600x1200 --out a.png\n"
      "With --slice, one CT slice instead (axial from the feet, coronal from the front, sagittal from the\n"
      "patient's left; or along a cutting plane of the plan), every mesh drawn on it as its section curve:\n"
      "  calvaria render case.plan.json --products out/ --slice axial:40 --out axial.png\n"
      "  calvaria render skull.stl implant.stl --ct DICOM/ --slice coronal:-12 --window bone --out c.png\n"
      "  calvaria render case.plan.json --slice plane:cutting-plane-2 --out along_the_cut.png");
  static std::vector<std::string> inputs;
  static std::string output, view = "anterior", size = "1600x1200", products;
  static std::string slice, ct, window;
  static bool orthographic = false, asCut = false;
  static float opacity = 1.0f;
  static double threshold = 0.0;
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
  command->add_option("--slice", slice, "one CT slice: axial:Z, coronal:Y, sagittal:X (mm, LPS; alone: the middle) or plane:ID (a cutting plane, a strip template's main plane, or TEMPLATE/STRIP)");
  command->add_option("--ct", ct, "the CT to slice (default: the plan's volume input)");
  auto* thresholdOption = command->add_option("--threshold", threshold, "with --slice: tint the voxels above this value (a bone threshold previewed)");
  command->add_option("--window", window, "window for --slice: bone, soft-tissue, brain, mask or CENTRE,WIDTH (default: bone for a CT)");
  command->callback([thresholdOption] {
    if (std::filesystem::path(output).extension() != ".png") throw Error("--out: " + output + ": the picture must be a .png file");
    const auto [width, height] = parsePictureSize(size, "--size");
    const render::Scene scene =
        sceneOfInputs(inputs, products, opacity, asCut ? interaction::SegmentPlacement::AsCut : interaction::SegmentPlacement::Planned);
    if (!slice.empty()) {
      const Volume volume = sliceVolume(inputs, ct);
      const SlicePlane plane = parseSlice(slice, volume, inputs);
      const DisplayWindow shown = parseWindow(window, volume);
      const render::Scene picture =
          sliceScene(scene, volume, plane, shown, thresholdOption->count() ? std::optional<double>(threshold) : std::nullopt);
      PictureWriter pictures;
      pictures.write(picture, interaction::sliceCamera(plane, float(width) / float(height)), width, height, output);
      const Eigen::Vector3d normal = plane.normal();
      std::printf("%s: %dx%d, %s slice through (%.2f, %.2f, %.2f) mm, normal (%.4f, %.4f, %.4f), window %s (L %g, W %g), "
                  "%zu section curve%s, drawn on %s\n",
                  output.c_str(), width, height, slice.c_str(), plane.centre.x(), plane.centre.y(), plane.centre.z(), normal.x(),
                  normal.y(), normal.z(), shown.name.c_str(), shown.centre, shown.width, picture.polylines.size(),
                  picture.polylines.size() == 1 ? "" : "s", pictures.deviceName().c_str());
      return;
    }
    if (!ct.empty() || !window.empty() || thresholdOption->count()) throw Error("--ct, --window and --threshold go with --slice");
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
