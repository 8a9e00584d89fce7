#include <memory>

#include "commands.hpp"
#include "positive_number.hpp"
#include "vr_session.hpp"

namespace calvaria::app {

void addVrCommand(CLI::App& app) {
  auto* command = app.add_subcommand("vr", "Plan in a headset (OpenXR)");
  command->footer(
      "Opens the plan in the headset through the OpenXR runtime that is active (Monado, SteamVR, a vendor's), the\n"
      "skull life size in front of you at working height. Without a plan it shows the bundled osteotomy plan.\n"
      "The right controller's ray and trigger work the tools as the mouse does in `calvaria view`; a grip holds a\n"
      "bone segment (1 mm and 1 degree snaps, one undo step a grab); both grips on nothing move, turn and scale\n"
      "the skull; the left menu button opens the menu on that hand; X undoes, Y redoes. --bindings (or\n"
      "~/.config/calvaria/vr_bindings.json) rebinds the controllers, e.g.\n"
      "  { \"/interaction_profiles/oculus/touch_controller\": { \"menu\": [\"/user/hand/right/input/b/click\"] } }\n"
      "Without a headset, the simulated one that the build makes can stand in (see the README):\n"
      "  XR_RUNTIME_JSON=build/release/tests/xr_runtime/calvaria_simulated_xr.json calvaria vr case.plan.json\n"
      "--spectator opens a desktop window beside the headset for a class or a colleague: the surgeon's left eye\n"
      "(eye) or the surgeon seen from behind the right shoulder (third). --frames ends the session after that\n"
      "many frames (for checks); Ctrl+C ends it.");
  auto options = std::make_shared<VrOptions>();
  command->add_option("PLAN", options->planFile, "the plan (.json)");
  command->add_option("--frames", options->frames, "end the session after this many frames")->check(kPositiveNumber);
  command->add_option("--bindings", options->bindingsFile, "controller bindings to use instead of the defaults (JSON)");
  command->add_option("--spectator", options->spectatorName, "a desktop window showing the left eye (eye) or the surgeon from behind (third)")
      ->check(CLI::IsMember({"eye", "third"}));
  command->add_option("--spectator-size", options->spectatorSize, "the spectator window's size WIDTHxHEIGHT (default 960x540)");
  command->add_option("--screenshot", options->screenshot, "write the spectator's last frame to this PNG file");
  command->add_option("--ct", options->ct, "the CT whose slices the menu shows (default: the plan's volume input)");
  command->add_option("--slice", options->slices, "show this CT slice from the start: axial, coronal, sagittal or AXIS:MM (repeatable)");
  command->add_option("--window", options->window, "the slices' window: bone, soft-tissue, brain, mask or CENTRE,WIDTH");
  command->add_flag("--vulkan-validation", options->validation, "run with the Vulkan validation layer (any error fails the run)");
  command->callback([options] { VrSession(*options).run(); });
}

}  // namespace calvaria::app
