#include "calvaria/interaction/plan_scene.hpp"

#include <variant>

#include "calvaria/interaction/render_interop.hpp"
#include "calvaria/planning/error.hpp"
#include "calvaria/planning/mesh_io.hpp"
#include "calvaria/planning/surface_index.hpp"

namespace calvaria::render {

namespace {

SceneMesh meshObject(const TriMesh& mesh, const std::filesystem::path& file, const glm::vec3& colour) {
  SceneMesh object;
  object.name = file.filename().string();
  object.mesh = meshData(mesh);
  object.colour = colour;
  object.closed = true;  // skulls and implants are closed solids: capped in a section view
  return object;
}

std::filesystem::path madeFile(const std::filesystem::path& path, const std::filesystem::path& planFile, const std::filesystem::path& productsFolder) {
  if (!std::filesystem::exists(path))
    throw FileError(path, "not made yet; run `calvaria run " + planFile.string() + " --out " + productsFolder.string() + "` first");
  return path;
}

// The bone_segment entity whose seed, moved as the plan moves it, lies inside the segment.
const BoneSegmentEntity* namedSegment(const Plan& plan, const OsteotomyProduct& osteotomy, const TriMesh& moved) {
  const SurfaceIndex index(moved);
  for (const Entity& entity : plan.entities)
    if (const auto* segment = std::get_if<BoneSegmentEntity>(&entity); segment && segment->osteotomy == osteotomy.id)
      if (index.contains(segment->pose() * segment->seed)) return segment;
  return nullptr;
}

// A strip template's mesh, lifted by the foil's thickness off the bone.
SceneMesh templateObject(const std::filesystem::path& file) {
  TriMesh mesh = readMesh(file);
  mesh.V += kTemplateFoilMm * vertexNormals(mesh);
  SceneMesh object = meshObject(mesh, file, kTemplateColour);
  object.closed = false;  // a sheet, not a solid
  object.backColour = kTemplateColour * 0.6f;
  return object;
}

}  // namespace

SceneMesh meshFileObject(const std::filesystem::path& file, const glm::vec3& colour) { return meshObject(readMesh(file), file, colour); }

Scene planScene(const Plan& plan, const std::filesystem::path& planFile, const std::filesystem::path& productsFolder, SegmentPlacement placement) {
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
        const TriMesh mesh = readMesh(path);
        SceneMesh object = meshObject(mesh, path, kSegmentColours[(n - 1) % kSegmentColours.size()]);
        if (placement == SegmentPlacement::AsCut)
          if (const BoneSegmentEntity* segment = namedSegment(plan, *osteotomy, mesh)) object.transform = toGlm(segment->pose().inverse());
        scene.meshes.push_back(std::move(object));
      }
      continue;
    }
    if (const auto* strips = std::get_if<StripTemplateProduct>(&product)) {
      // Made where the segment was cut out; it moves with the segment.
      SceneMesh object = templateObject(madeFile(productsFolder / templateFiles(*strips).stl, planFile, productsFolder));
      const auto& entity = std::get<StripTemplateEntity>(*plan.findEntity(strips->design));
      if (placement == SegmentPlacement::Planned) object.transform = toGlm(std::get<BoneSegmentEntity>(*plan.findEntity(entity.segment)).pose());
      scene.meshes.push_back(std::move(object));
      continue;
    }
    const bool implant = std::holds_alternative<ImplantProduct>(product);
    if (!implant && !std::holds_alternative<DefectProduct>(product)) continue;  // the skull shows once, with its defect
    const std::filesystem::path path = madeFile(productsFolder / std::visit([](const auto& p) { return p.file; }, product), planFile, productsFolder);
    scene.meshes.push_back(meshFileObject(path, implant ? kImplantColour : kBoneColour));
  }
  return scene;
}

}  // namespace calvaria::render
