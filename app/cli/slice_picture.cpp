#include "slice_picture.hpp"

#include <charconv>
#include <filesystem>

#include "calvaria/interaction/slice_scene.hpp"
#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/plan/plan_evaluation.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "calvaria/planning/plan/plan_run.hpp"

namespace calvaria::app {
namespace {

bool isPlanPath(const std::string& input) { return std::filesystem::path(input).extension() == ".json"; }

double number(const std::string& text, const std::string& spec) {
  double x = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(x))
    throw Error("--slice: '" + spec + "': expected a position in mm after the colon, as in axial:42.5");
  return x;
}

}  // namespace

std::optional<Volume> ctOfInputs(const std::vector<std::string>& inputs, const std::string& ct) {
  if (!ct.empty()) return readVolume(ct);
  for (const std::string& input : inputs) {
    if (!isPlanPath(input)) continue;
    const Plan plan = loadPlan(input);
    for (const PlanInput& planInput : plan.inputs)
      if (planInput.kind == InputKind::Volume) return readVolume(resolveInputPath(input, planInput), volumeReadOptions(planInput));
  }
  return std::nullopt;
}

Volume sliceVolume(const std::vector<std::string>& inputs, const std::string& ct) {
  std::optional<Volume> volume = ctOfInputs(inputs, ct);
  if (!volume) throw Error("--slice: no CT to slice: give --ct VOLUME, or a plan with a volume input");
  return std::move(*volume);
}

SlicePlane parseSlice(const std::string& spec, const Volume& volume, const std::vector<std::string>& inputs) {
  const std::size_t colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  if (kind == "plane") {
    // plane:ID, a cutting plane; plane:TEMPLATE (its main plane) or plane:TEMPLATE/STRIP (H, V1, …):
    // a strip template's plane where the template lies on the bone as cut, as the CT shows it.
    const std::string named = colon == std::string::npos ? "" : spec.substr(colon + 1);
    const std::size_t slash = named.find('/');
    const std::string id = named.substr(0, slash), strip = slash == std::string::npos ? "" : named.substr(slash + 1);
    for (const std::string& input : inputs) {
      if (!isPlanPath(input)) continue;
      const Plan plan = loadPlan(input);
      const Entity* entity = plan.findEntity(id);
      if (!entity) continue;
      if (const auto* cuttingPlane = std::get_if<CuttingPlaneEntity>(entity); cuttingPlane && strip.empty())
        return obliqueSlice(volume, cuttingPlane->plane.point, cuttingPlane->plane.normal);
      if (const auto* stripTemplate = std::get_if<StripTemplateEntity>(entity)) {
        PlanEvaluation evaluation(input);
        const StripTemplate& strips = evaluation.stripTemplate(plan, *stripTemplate).made->strips;
        if (strip.empty()) return obliqueSlice(volume, strips.mainPlane.point, strips.mainPlane.normal);
        std::string known;
        for (const TemplateStrip& each : strips.strips) {
          if (each.id == strip) return obliqueSlice(volume, each.plane.point, each.plane.normal);
          known += (known.empty() ? "" : ", ") + each.id;
        }
        throw Error("--slice: '" + spec + "': strip template '" + id + "' has no strip '" + strip + "' (it has " + known + ")");
      }
    }
    throw Error("--slice: '" + spec + "': no cutting plane or strip template '" + id + "' in the plans given");
  }
  const auto axis = sliceAxisNamed(kind);
  if (!axis) throw Error("--slice: '" + spec + "': expected axial:Z, coronal:Y, sagittal:X or plane:ID");
  if (colon == std::string::npos) return middleSlice(volume, *axis);
  const double position = number(spec.substr(colon + 1), spec);
  const auto [low, high] = sliceRange(volume, *axis);
  if (position < low - 1e-6 || position > high + 1e-6)
    throw Error("--slice: '" + spec + "': the volume spans " + sliceAxisName(*axis) + " " + std::to_string(low) + " to " +
                std::to_string(high) + " mm");
  return standardSlice(volume, *axis, position);
}

DisplayWindow parseWindow(const std::string& text, const Volume& volume) {
  if (text.empty()) return defaultWindow(volume);
  if (text == "bone") return boneWindow();
  if (text == "soft-tissue") return softTissueWindow();
  if (text == "brain") return brainWindow();
  if (text == "mask") return maskWindow();
  const std::size_t comma = text.find(',');
  double centre = 0.0, width = 0.0;
  if (comma != std::string::npos) {
    const std::string a = text.substr(0, comma), b = text.substr(comma + 1);
    const auto r1 = std::from_chars(a.data(), a.data() + a.size(), centre);
    const auto r2 = std::from_chars(b.data(), b.data() + b.size(), width);
    if (r1.ec == std::errc() && r1.ptr == a.data() + a.size() && r2.ec == std::errc() && r2.ptr == b.data() + b.size() &&
        std::isfinite(centre) && std::isfinite(width) && width > 0.0)
      return {centre, width, "custom"};
  }
  throw Error("--window: '" + text + "': expected bone, soft-tissue, brain, mask or CENTRE,WIDTH (width > 0)");
}

render::Scene sliceScene(const render::Scene& meshes, const Volume& volume, const SlicePlane& plane, const DisplayWindow& window,
                         std::optional<double> threshold) {
  render::Scene scene;
  scene.background = glm::vec3(0.0f);
  scene.volume = interaction::volumeImage(volume);
  scene.slices.push_back(interaction::sceneSlice(plane, window, threshold));
  scene.polylines = interaction::sliceSectionCurves(meshes, plane);
  return scene;
}

}  // namespace calvaria::app
