#include "vr_controls.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include "calvaria/scene/camera.hpp"
#include "calvaria/interaction/render_interop.hpp"
#include "tool_keys.hpp"

namespace calvaria::app {
namespace {

constexpr float kRayLengthMetres = 1.0f;
constexpr float kSnapPulse = 0.35f, kContactPulse = 0.15f;
constexpr std::int64_t kPulseNanoseconds = 15'000'000;
constexpr float kThumbstickDeadZone = 0.2f, kThumbstickDegreesPerSecond = 90.0f;
constexpr float kSliceReachMetres = 0.015f;  // how near a slice's plane a grip takes it
// The plate's parameters on the menu (plate_parameters.hpp's order): the words before the value,
// shorter than the panel's labels.
constexpr const char* kPlateMenuWords[4] = {"overlap", "thickness", "screws every", "perforations every"};

int index(xr::Hand hand) { return static_cast<int>(hand); }

// A pose of the room in the plan's millimetres, as a rigid motion (the placement also scales).
Eigen::Isometry3d poseInPlan(const glm::mat4& planFromStage, const glm::mat4& stageFromPose) {
  const glm::mat4 pose = planFromStage * stageFromPose;
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  for (int column = 0; column < 3; ++column) {
    const glm::vec3 axis = glm::normalize(glm::vec3(pose[column]));
    result.linear().col(column) = interaction::toEigen(axis);
  }
  result.translation() = interaction::toEigen(glm::vec3(pose[3]));
  return result;
}

struct PlanRay {
  Eigen::Vector3d origin, direction;
};
PlanRay rayInPlan(const glm::mat4& planFromStage, const glm::mat4& stageFromAim) {
  const glm::vec3 origin(planFromStage * stageFromAim[3]);
  const glm::vec3 direction(planFromStage * -stageFromAim[2]);
  return {interaction::toEigen(origin), interaction::toEigen(glm::normalize(direction))};
}

}  // namespace

VrControls::VrControls(interaction::EditingSession& session, EditingControls& controls, CtSlices* ct)
    : session_(session), controls_(controls), ct_(ct) {}

std::optional<int> VrControls::sliceAtHand(const glm::vec3& handInPlan, float millimetresPerMetre) const {
  if (!ct_) return std::nullopt;
  std::optional<int> nearest;
  double nearestDistance = kSliceReachMetres * millimetresPerMetre;
  for (int a = 0; a < 3; ++a) {
    if (!ct_->shown[a]) continue;
    const SlicePlane plane = ctSlice(*ct_, a);
    const Eigen::Vector3d offset = interaction::toEigen(handInPlan) - plane.centre;
    const double distance = std::abs(offset.dot(plane.normal()));
    if (distance > nearestDistance || std::abs(offset.dot(plane.right)) > plane.halfWidthMm ||
        std::abs(offset.dot(plane.down)) > plane.halfHeightMm)
      continue;
    nearest = a, nearestDistance = distance;
  }
  return nearest;
}

std::optional<glm::vec2> VrControls::menuPixelUnderRay(const glm::mat4& stageFromAim) const {
  if (!menuOpen_) return std::nullopt;
  const glm::vec3 origin(stageFromAim[3]), direction(-stageFromAim[2]);
  const glm::vec3 corner(stageFromMenu_[3]), normal = glm::normalize(glm::vec3(stageFromMenu_[2]));
  const float facing = glm::dot(direction, normal);
  if (std::abs(facing) < 1e-6f) return std::nullopt;
  const float t = glm::dot(corner - origin, normal) / facing;
  if (t <= 0.0f) return std::nullopt;
  const glm::vec3 pixel(glm::inverse(stageFromMenu_) * glm::vec4(origin + t * direction, 1.0f));
  if (pixel.x < 0.0f || pixel.y < 0.0f || pixel.x >= kMenuWidthPixels || pixel.y >= menuHeightPixels()) return std::nullopt;
  return glm::vec2(pixel);
}

void VrControls::update(const std::array<xr::HandState, 2>& hands, glm::mat4& stageFromPlan, const render::CameraView& eye) {
  now_ = hands;
  const xr::HandState& left = now_[0];
  const xr::HandState& right = now_[1];
  const auto pressedNow = [&](int hand, bool xr::HandState::*button) { return now_[hand].*button && !(was_[hand].*button); };
  const auto releasedNow = [&](int hand, bool xr::HandState::*button) { return !(now_[hand].*button) && was_[hand].*button; };
  const glm::mat4 planFromStage = glm::inverse(stageFromPlan);
  interaction::ToolContext& context = session_.toolContext();

  // The menu hangs above the left hand, tilted toward the eyes.
  if (pressedNow(0, &xr::HandState::menu) || pressedNow(1, &xr::HandState::menu)) menuOpen_ = !menuOpen_;  // either, as bound
  if (left.gripTracked)
    stageFromMenu_ = left.stageFromGrip * glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.06f, -0.04f)) *
                     glm::rotate(glm::mat4(1.0f), glm::radians(-35.0f), glm::vec3(1, 0, 0)) *
                     glm::translate(glm::mat4(1.0f), glm::vec3(-0.5f * kMenuWidthPixels * kMenuMetresPerPixel,
                                                               menuHeightPixels() * kMenuMetresPerPixel, 0.0f)) *
                     glm::scale(glm::mat4(1.0f), glm::vec3(kMenuMetresPerPixel, -kMenuMetresPerPixel, kMenuMetresPerPixel));
  menuPointer_ = right.aimTracked ? menuPixelUnderRay(right.stageFromAim) : std::nullopt;
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = menuPointer_ ? ImVec2(menuPointer_->x, menuPointer_->y) : ImVec2(-FLT_MAX, -FLT_MAX);
  io.MouseDown[0] = menuPointer_ && right.select;
  if (menuOpen_) drawMenu();

  // Undo and redo on the left hand's buttons.
  EditCommands commands;
  commands.undo = pressedNow(0, &xr::HandState::primary);
  commands.redo = pressedNow(0, &xr::HandState::secondary);
  if (!grab_.holding()) controls_.apply(commands);

  // Grips: one holds a segment; both on nothing take the whole skull.
  for (int hand = 0; hand < 2; ++hand) {
    if (!pressedNow(hand, &xr::HandState::grab) || !now_[hand].gripTracked) continue;
    const int other = 1 - hand;
    if (now_[other].grab && !grab_.holding() && !sliceGrab_ && now_[other].gripTracked) {
      worldGrab_ = WorldGrab{glm::vec3(left.stageFromGrip[3]), glm::vec3(right.stageFromGrip[3]), stageFromPlan};
      continue;
    }
    if (grab_.holding() || worldGrab_ || sliceGrab_) continue;
    // A grip on a slice's plane takes the slice; elsewhere, the segment under the ray.
    const glm::vec3 handInPlan(planFromStage * now_[hand].stageFromGrip[3]);
    if (const std::optional<int> slice = sliceAtHand(handInPlan, glm::length(glm::vec3(planFromStage[0])))) {
      sliceGrab_ = SliceGrab{hand, *slice, ct_->position[*slice], handInPlan};
      pulses_.push_back({static_cast<xr::Hand>(hand), kContactPulse, kPulseNanoseconds});
      continue;
    }
    const PlanRay aim = rayInPlan(planFromStage, now_[hand].stageFromAim);
    if (grab_.close(poseInPlan(planFromStage, now_[hand].stageFromGrip), aim.origin, aim.direction, context))
      grabbingHand_ = static_cast<xr::Hand>(hand);
  }
  if (worldGrab_) {
    if (!left.grab || !right.grab || !left.gripTracked || !right.gripTracked) {
      worldGrab_.reset();
    } else {
      // Scale by the hands' spread, turn about the vertical by their turn, keep their midpoint.
      const glm::vec3 a0 = worldGrab_->left, b0 = worldGrab_->right;
      const glm::vec3 a(left.stageFromGrip[3]), b(right.stageFromGrip[3]);
      const float scale = std::clamp(glm::length(b - a) / std::max(glm::length(b0 - a0), 1e-3f), 0.2f, 5.0f);
      const float turn = std::atan2(-(b - a).z, (b - a).x) - std::atan2(-(b0 - a0).z, (b0 - a0).x);
      stageFromPlan = glm::translate(glm::mat4(1.0f), 0.5f * (a + b)) * glm::rotate(glm::mat4(1.0f), turn, glm::vec3(0, 1, 0)) *
                      glm::scale(glm::mat4(1.0f), glm::vec3(scale)) * glm::translate(glm::mat4(1.0f), -0.5f * (a0 + b0)) *
                      worldGrab_->stageFromPlan;
    }
  }
  // A thumbstick pushed sideways turns the skull about the vertical through its middle.
  const float stick = std::abs(left.thumbstick.x) > std::abs(right.thumbstick.x) ? left.thumbstick.x : right.thumbstick.x;
  if (std::abs(stick) > kThumbstickDeadZone && !worldGrab_) {
    if (!skullMiddle_) skullMiddle_ = render::sceneBounds(session_.scene()).centre();
    const glm::vec3 middle(stageFromPlan * glm::vec4(*skullMiddle_, 1.0f));
    const float turn = -stick * glm::radians(kThumbstickDegreesPerSecond) / 90.0f;  // one 90 Hz frame
    stageFromPlan = glm::translate(glm::mat4(1.0f), middle) * glm::rotate(glm::mat4(1.0f), turn, glm::vec3(0, 1, 0)) *
                    glm::translate(glm::mat4(1.0f), -middle) * stageFromPlan;
  }
  if (sliceGrab_) {
    const xr::HandState& holding = now_[sliceGrab_->hand];
    if (!holding.grab || !holding.gripTracked) {
      sliceGrab_.reset();
    } else {
      const glm::vec3 handInPlan(planFromStage * holding.stageFromGrip[3]);
      const int a = sliceGrab_->axis;
      moveSlice(*ct_, a, sliceGrab_->startPosition + positionAlong(a, interaction::toEigen(handInPlan)) -
                             positionAlong(a, interaction::toEigen(sliceGrab_->startHand)));
    }
  }
  if (grab_.holding() && grabbingHand_) {
    const int hand = index(*grabbingHand_);
    if (releasedNow(hand, &xr::HandState::grab) || !now_[hand].gripTracked) {
      grab_.open(context);
      grabbingHand_.reset();
    } else if (grab_.follow(poseInPlan(planFromStage, now_[hand].stageFromGrip), context)) {
      pulses_.push_back({*grabbingHand_, kSnapPulse, kPulseNanoseconds});
    }
  }

  // The right hand's ray: the tools' pointer, unless it is on the menu.
  controls_.sizeGizmoFor(eye);
  if (right.aimTracked && !menuPointer_ && !grab_.holding()) {
    const PlanRay aim = rayInPlan(planFromStage, right.stageFromAim);
    interaction::PointerEvent event;
    event.origin = aim.origin;
    event.direction = aim.direction;
    event.source = interaction::PointerSource::RightHand;
    event.action = pressedNow(1, &xr::HandState::select)    ? interaction::PointerAction::Press
                   : releasedNow(1, &xr::HandState::select) ? interaction::PointerAction::Release
                   : right.select                           ? interaction::PointerAction::Drag
                                                            : interaction::PointerAction::Hover;
    event.buttons = event.action == interaction::PointerAction::Hover ? 0u : interaction::button::kPrimary;
    controls_.pointer(event);
    const bool onBone = controls_.pointerOnBone().has_value();
    if (onBone && !rayOnBone_) pulses_.push_back({xr::Hand::Right, kContactPulse, kPulseNanoseconds});
    rayOnBone_ = onBone;
  }
  was_ = now_;
}

void VrControls::drawMenu() {
  ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f));
  ImGui::SetNextWindowSize(ImVec2(kMenuWidthPixels, menuHeightPixels()));
  ImGui::Begin("Calvaria", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
  int column = 0;
  for (const ToolKey& tool : kToolKeys) {
    if (column++ % 3 != 0) ImGui::SameLine();
    if (ImGui::Button(tool.menuLabel, ImVec2(130.0f, 28.0f))) controls_.choose(tool.key);
  }
  ImGui::Separator();
  interaction::PlanHistory& history = session_.history();
  EditCommands commands;
  if (ImGui::Button("Undo", ImVec2(95.0f, 30.0f))) commands.undo = true;
  ImGui::SameLine();
  if (ImGui::Button("Redo", ImVec2(95.0f, 30.0f))) commands.redo = true;
  ImGui::SameLine();
  if (ImGui::Button("Save", ImVec2(95.0f, 30.0f))) commands.save = true;
  ImGui::SameLine();
  if (ImGui::Button("Reset view", ImVec2(95.0f, 30.0f))) resetView_ = true;
  // The plan's first plate: its outline proposed, its proposed screw holes taken to move one by one,
  // its parameters a step at a time (the plate follows in the background); what the plate preview
  // says under them.
  if (const PlateProduct* plate = interaction::plateOver(history.plan())) {
    ImGui::Separator();
    ImGui::Text("Plate %s", plate->id.c_str());
    ImGui::SameLine(210.0f);
    if (ImGui::Button("Plate outline", ImVec2(100.0f, 24.0f))) commands.proposePlateOutline = true;
    ImGui::SameLine();
    if (ImGui::Button("Take screws", ImVec2(95.0f, 24.0f))) commands.takeProposedScrews = true;
    int column = 0;
    for (const interaction::PlateParameter parameter : interaction::kPlateParameters) {
      if (column++ % 2 == 1) ImGui::SameLine(210.0f);
      const interaction::PlateParameterRange& range = interaction::plateParameterRange(parameter);
      ImGui::PushID(range.name);
      const bool applies = interaction::plateParameterApplies(*plate, parameter);
      ImGui::BeginDisabled(!applies);
      // Arrows, not "-" and "+": a glyph one pixel high can fall between the menu texture's texels.
      if (ImGui::ArrowButton("less", ImGuiDir_Left)) commands.plateChanges.push_back({parameter, -1, std::nullopt});
      ImGui::SameLine();
      if (ImGui::ArrowButton("more", ImGuiDir_Right)) commands.plateChanges.push_back({parameter, +1, std::nullopt});
      ImGui::EndDisabled();
      ImGui::SameLine();
      const std::optional<double> mm = interaction::plateParameter(*plate, parameter);
      if (!applies) ImGui::TextUnformatted("overlap: outline");
      else if (!mm && parameter == interaction::PlateParameter::ScrewSpacing && !plate->screwPositions.empty())
        ImGui::Text("%zu screws picked", plate->screwPositions.size());
      else if (!mm) ImGui::TextUnformatted(range.offWords);
      else ImGui::Text("%s %.*f mm", kPlateMenuWords[static_cast<int>(parameter)], range.decimals, *mm);
      ImGui::PopID();
    }
    ImGui::TextWrapped("%s", session_.plateStatus().c_str());
  }
  if (!grab_.holding()) controls_.apply(commands);
  // Parameters: the grip's snapping; and what is shown.
  bool snapping = snap_;
  if (ImGui::Checkbox("Snap 1 mm, 1 deg", &snapping)) {
    snap_ = snapping;
    grab_.setSnap(snap_ ? interaction::MoveSnap{} : interaction::MoveSnap{0.0, 0.0});
  }
  std::vector<render::SceneMesh>& meshes = session_.scene().meshes;
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    if (k % 2 == 1) ImGui::SameLine(210.0f);  // two to a row, in columns
    ImGui::PushID(static_cast<int>(k));
    ImGui::Checkbox(meshes[k].name.empty() ? "bone" : meshes[k].name.c_str(), &meshes[k].visible);
    ImGui::PopID();
  }
  if (ct_) {  // the CT's slices in the room, and their window
    ImGui::Separator();
    ImGui::TextUnformatted("CT slices");
    constexpr const char* kNames[3] = {"axial", "coronal", "sagittal"};
    for (int a = 0; a < 3; ++a) {
      ImGui::SameLine();
      ImGui::Checkbox(kNames[a], &ct_->shown[a]);
    }
    for (int preset = 0; preset < 4; ++preset) {
      if (preset > 0) ImGui::SameLine();
      if (ImGui::Button(kWindowPresetNames[preset], ImVec2(95.0f, 24.0f))) setWindowPreset(*ct_, preset);
    }
  }
  ImGui::Text("%zu step%s, at %zu", history.stepNames().size(), history.stepNames().size() == 1 ? "" : "s", history.currentStep() + 1);
  ImGui::TextWrapped("%s", controls_.statusLine().c_str());
  ImGui::End();
}

void VrControls::addOverlays(render::Scene& scene, const glm::mat4& stageFromPlan,
                             const std::array<const std::array<glm::vec3, 26>*, 2>& joints) const {
  const glm::mat4 planFromStage = glm::inverse(stageFromPlan);
  const auto inPlan = [&](const glm::vec3& stagePoint) { return glm::vec3(planFromStage * glm::vec4(stagePoint, 1.0f)); };
  const float millimetresPerMetre = glm::length(glm::vec3(planFromStage[0]));
  for (int hand = 0; hand < 2; ++hand) {
    const xr::HandState& state = now_[hand];
    if (joints[hand]) {  // a tracked hand: a small ball at each joint
      for (const glm::vec3& joint : *joints[hand]) scene.markers.push_back({inPlan(joint), glm::vec3(0.9f, 0.75f, 0.65f), 0.006f * millimetresPerMetre});
    } else if (state.gripTracked) {
      scene.markers.push_back({inPlan(glm::vec3(state.stageFromGrip[3])), glm::vec3(0.85f, 0.85f, 0.9f), 6.0f});
    }
    if (!state.aimTracked || hand != 1) continue;
    // The ray to what it meets: the menu, the bone, or a metre out.
    const glm::vec3 start(state.stageFromAim[3]), direction(-state.stageFromAim[2]);
    glm::vec3 end = inPlan(start + kRayLengthMetres * direction);
    if (menuPointer_) end = inPlan(glm::vec3(stageFromMenu_ * glm::vec4(menuPointer_->x, menuPointer_->y, 0.0f, 1.0f)));
    else if (controls_.pointerOnBone()) end = interaction::toGlm(*controls_.pointerOnBone());
    render::Polyline ray;
    ray.points = {inPlan(start), end};
    ray.colour = menuPointer_ ? glm::vec3(0.4f, 0.8f, 1.0f) : glm::vec3(1.0f, 1.0f, 1.0f);
    ray.width = 2.0f;
    scene.polylines.push_back(std::move(ray));
  }
  if (const std::optional<Eigen::Vector3d> held = grab_.heldPoint()) {
    const interaction::SegmentDisplacement shown = *grab_.displacement();
    scene.labels.push_back({interaction::toGlm(*held), fmt::format("{:.1f} mm, {:.1f}°", shown.millimetres, shown.degrees), glm::vec3(1.0f)});
  }
  if (menuOpen_) scene.panelInWorld = planFromStage * stageFromMenu_;
}

}  // namespace calvaria::app
