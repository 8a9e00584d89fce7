#pragma once
// The headset's hands on a plan. The right hand's ray is the desktop's mouse: its trigger drives
// the active tool through the same pointer events (cutting planes, cuts, markers, measurements,
// templates). Either grip holds a bone segment in six degrees of freedom (one undo step a grab,
// 1 mm and 1 degree snaps, the move read out beside it); both grips closed on nothing move, turn
// and scale the whole skull (world in hand), a thumbstick pushed sideways turns it. The left hand's menu button opens the menu, an ImGui
// panel on that hand worked with the ray (tools, undo, redo, save, reset view, snapping, what is shown); X
// undoes and Y redoes. Haptic pulses on every snap step and when the ray first meets the bone.
// With a CT, the menu turns its axial, coronal and sagittal slices on as planes through the skull,
// and a grip closed on a slice's plane carries the slice along its normal.

#include <array>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>

#include "calvaria/interaction/editing_session.hpp"
#include "calvaria/interaction/hand_grab.hpp"
#include "calvaria/xr/controller_actions.hpp"
#include "ct_slices.hpp"
#include "editing_controls.hpp"

namespace calvaria::app {

// The menu panel: its pixels, and its size on the hand.
inline constexpr float kMenuWidthPixels = 420.0f, kMenuHeightPixels = 380.0f;
inline constexpr float kMenuCtRowsPixels = 60.0f;  // the CT slices' rows, added below when the plan has a CT
inline constexpr float kMenuPlateRowsPixels = 150.0f;  // the plate's rows, added when the plan has a plate
inline constexpr float kMenuMetresPerPixel = 0.0005f;  // 21 cm x 19 cm

struct HapticPulse {
  xr::Hand hand;
  float amplitude;
  std::int64_t nanoseconds;
};

class VrControls {
 public:
  // `ct`: the plan's CT slices, shown as planes in the room and grabbed there (none: no CT).
  VrControls(interaction::EditingSession& session, EditingControls& controls, CtSlices* ct = nullptr);

  float menuHeightPixels() const {
    return kMenuHeightPixels + (ct_ ? kMenuCtRowsPixels : 0.0f) + (interaction::plateOver(session_.history().plan()) ? kMenuPlateRowsPixels : 0.0f);
  }

  // This frame's hands (in the room) acting on the plan, which `stageFromPlan` places in the room
  // (world in hand changes it). `eye` sizes the gizmo. Call between ImGui::NewFrame and Render,
  // with ImGui's display size at the menu's.
  // `hands`: the controllers, or the tracked hands standing in for them.
  void update(const std::array<xr::HandState, 2>& hands, glm::mat4& stageFromPlan, const render::CameraView& eye);
  // The rays, the hands (with `joints`, a tracked hand's joints in the room), the held segment's
  // read-out, and the menu's place, in this frame's scene.
  void addOverlays(render::Scene& scene, const glm::mat4& stageFromPlan,
                   const std::array<const std::array<glm::vec3, 26>*, 2>& joints = {}) const;

  std::vector<HapticPulse> takePulses() { return std::exchange(pulses_, {}); }
  bool menuOpen() const { return menuOpen_; }
  // The menu asked to put the skull back in front of the head.
  bool takeResetView() { return std::exchange(resetView_, false); }

 private:
  struct WorldGrab {  // both hands on the skull
    glm::vec3 left, right;
    glm::mat4 stageFromPlan;
  };
  struct SliceGrab {  // a grip holding a CT slice: the slice follows the hand along its normal
    int hand = 0, axis = 0;
    float startPosition = 0.0f;
    glm::vec3 startHand{0.0f};  // plan mm
  };
  void drawMenu();
  // The shown slice whose plane the hand at `handInPlan` touches (within kSliceReachMetres), if any.
  std::optional<int> sliceAtHand(const glm::vec3& handInPlan, float millimetresPerMetre) const;
  std::optional<glm::vec2> menuPixelUnderRay(const glm::mat4& stageFromAim) const;

  interaction::EditingSession& session_;
  EditingControls& controls_;
  CtSlices* ct_ = nullptr;
  std::optional<SliceGrab> sliceGrab_;
  interaction::HandGrab grab_;
  std::optional<xr::Hand> grabbingHand_;
  std::optional<WorldGrab> worldGrab_;
  std::array<xr::HandState, 2> was_{};
  bool menuOpen_ = false, resetView_ = false, rayOnBone_ = false, snap_ = true;
  std::optional<glm::vec2> menuPointer_;
  std::optional<glm::vec3> skullMiddle_;  // plan mm, what the thumbstick turns the skull about
  glm::mat4 stageFromMenu_{1.0f};
  std::array<xr::HandState, 2> now_{};
  std::vector<HapticPulse> pulses_;
};

}  // namespace calvaria::app
