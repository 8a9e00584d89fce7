#include "calvaria/interaction/plan_scene.hpp"

#include <variant>

#include "calvaria/interaction/render_interop.hpp"
#include "calvaria/planning/error.hpp"
#include "calvaria/planning/mesh_io.hpp"

namespace calvaria::render {

SceneMesh meshFileObject(const std::filesystem::path& file, const glm::vec3& colour) {
  SceneMesh object;
  object.name = file.filename().string();
  object.mesh = meshData(readMesh(file));
  object.colour = colour;
  object.closed = true;  // skulls and implants are closed solids: capped in a section view
  return object;
}

Scene planScene(const Plan& plan, const std::filesystem::path& planFile, const std::filesystem::path& productsFolder) {
  Scene scene;
  if (productsFolder.empty()) {
    for (const PlanInput& input : plan.inputs)
      if (input.kind == InputKind::Mesh) scene.meshes.push_back(meshFileObject(resolveInputPath(planFile, input), kBoneColour));
    return scene;
  }
  for (const Product& product : plan.products) {
    if (const auto* osteotomy = std::get_if<OsteotomyProduct>(&product)) {
      // Each segment in its own tint, so that the pieces of the skull read apart.
      for (std::size_t n = 1;; ++n) {
        const std::filesystem::path path = productsFolder / segmentFileName(*osteotomy, n);
        if (!std::filesystem::exists(path)) {
          if (n == 1) throw FileError(path, "not made yet; run `calvaria run " + planFile.string() + " --out " + productsFolder.string() + "` first");
          break;
        }
        scene.meshes.push_back(meshFileObject(path, kSegmentColours[(n - 1) % kSegmentColours.size()]));
      }
      continue;
    }
    const bool implant = std::holds_alternative<ImplantProduct>(product);
    if (!implant && !std::holds_alternative<DefectProduct>(product)) continue;  // the skull shows once, with its defect
    const std::filesystem::path path = productsFolder / std::visit([](const auto& p) { return p.file; }, product);
    if (!std::filesystem::exists(path))
      throw FileError(path, "not made yet; run `calvaria run " + planFile.string() + " --out " + productsFolder.string() + "` first");
    scene.meshes.push_back(meshFileObject(path, implant ? kImplantColour : kBoneColour));
  }
  return scene;
}

}  // namespace calvaria::render
