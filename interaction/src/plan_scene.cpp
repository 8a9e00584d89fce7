#include "calvaria/interaction/plan_scene.hpp"

#include <variant>

#include "calvaria/interaction/render_interop.hpp"
#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/plan/plan_evaluation.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria::interaction {

namespace {

render::SceneMesh meshObject(const TriMesh& mesh, const std::filesystem::path& file, const glm::vec3& colour) {
  render::SceneMesh object;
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

// A strip template's mesh, lifted by the foil's thickness off the bone.
render::SceneMesh templateObject(const std::filesystem::path& file) {
  TriMesh mesh = readMesh(file);
  mesh.V += kTemplateFoilMm * vertexNormals(mesh);
  render::SceneMesh object = meshObject(mesh, file, kTemplateColour);
  object.closed = false;  // a sheet, not a solid
  object.backColour = kTemplateColour * 0.6f;
  return object;
}

}  // namespace

render::SceneMesh meshFileObject(const std::filesystem::path& file, const glm::vec3& colour) { return meshObject(readMesh(file), file, colour); }

render::Scene planScene(const Plan& plan, const std::filesystem::path& planFile, const std::filesystem::path& productsFolder, SegmentPlacement placement) {
  render::Scene scene;
  if (productsFolder.empty()) {
    for (const PlanInput& input : plan.inputs)
      if (input.kind == InputKind::Mesh) scene.meshes.push_back(meshFileObject(resolveInputPath(planFile, input), kBoneColour));
    return scene;
  }
  bool boneShown = false;              // a defect or an osteotomy's segments show the skull
  const Product* firstSurface = nullptr;  // the first skull surface the plan makes
  for (const Product& product : plan.products) {
    if (const auto* osteotomy = std::get_if<OsteotomyProduct>(&product)) {
      boneShown = true;
      // The segments as the run wrote them, each where the plan moves it.
      std::vector<std::filesystem::path> files;
      std::vector<TriMesh> meshes;
      for (std::size_t n = 1;; ++n) {
        const std::filesystem::path path = productsFolder / segmentFileName(*osteotomy, n);
        if (!std::filesystem::exists(path)) {
          if (n == 1) throw FileError(path, "not made yet; run `calvaria run " + planFile.string() + " --out " + productsFolder.string() + "` first");
          break;
        }
        files.push_back(path);
        meshes.push_back(readMesh(path));
      }
      std::vector<const BoneSegmentEntity*> named(meshes.size(), nullptr);
      if (placement == SegmentPlacement::AsCut) {
        // Put back where the cut left them: each by the entity the plan's evaluation names it by.
        std::vector<SurfaceIndex> indexes(meshes.begin(), meshes.end());
        std::vector<const SurfaceIndex*> segments;
        for (const SurfaceIndex& index : indexes) segments.push_back(&index);
        named = segmentEntities(plan, *osteotomy, segments, true);
      }
      // Each segment in its own tint, so that the pieces of the skull read apart.
      for (std::size_t k = 0; k < meshes.size(); ++k) {
        render::SceneMesh object = meshObject(meshes[k], files[k], kSegmentColours[k % kSegmentColours.size()]);
        if (named[k]) object.transform = toGlm(named[k]->pose().inverse());
        scene.meshes.push_back(std::move(object));
      }
      continue;
    }
    if (const auto* strips = std::get_if<StripTemplateProduct>(&product)) {
      // Made where the segment was cut out; it moves with the segment.
      render::SceneMesh object = templateObject(madeFile(productsFolder / templateFiles(*strips).stl, planFile, productsFolder));
      const auto& entity = std::get<StripTemplateEntity>(*plan.findEntity(strips->design));
      if (placement == SegmentPlacement::Planned) object.transform = toGlm(std::get<BoneSegmentEntity>(*plan.findEntity(entity.segment)).pose());
      scene.meshes.push_back(std::move(object));
      continue;
    }
    if (const auto* plate = std::get_if<PlateProduct>(&product)) {
      render::SceneMesh object = meshFileObject(madeFile(productsFolder / plate->file, planFile, productsFolder), kPlateColour);
      object.opacity = kPlateOpacity;
      scene.meshes.push_back(std::move(object));
      continue;
    }
    if (const auto* outer = std::get_if<OuterSurfaceProduct>(&product)) {
      render::SceneMesh object = meshFileObject(madeFile(productsFolder / outer->file, planFile, productsFolder), kOuterSurfaceColour);
      object.opacity = kOuterSurfaceOpacity;
      scene.meshes.push_back(std::move(object));
      continue;
    }
    if (std::holds_alternative<DieProduct>(product)) continue;
    const bool implant = std::holds_alternative<ImplantProduct>(product);
    const bool surface = std::holds_alternative<MeshFromVolumeProduct>(product) || std::holds_alternative<CleanMeshProduct>(product);
    if (surface && !firstSurface) firstSurface = &product;
    if (!implant && !std::holds_alternative<DefectProduct>(product)) continue;  // the skull shows once, with its defect
    boneShown = boneShown || !implant;
    const std::filesystem::path path = madeFile(productsFolder / std::visit([](const auto& p) { return p.file; }, product), planFile, productsFolder);
    scene.meshes.push_back(meshFileObject(path, implant ? kImplantColour : kBoneColour));
  }
  // A plan that only makes the skull's surface (a new plan from a scan) shows that surface.
  if (!boneShown && firstSurface) {
    const std::filesystem::path path =
        madeFile(productsFolder / std::visit([](const auto& p) { return p.file; }, *firstSurface), planFile, productsFolder);
    scene.meshes.insert(scene.meshes.begin(), meshFileObject(path, kBoneColour));
  }
  return scene;
}

}  // namespace calvaria::interaction
