#include <memory>

#include "commands.hpp"
#include "positive_number.hpp"
#include "desktop_viewer.hpp"

namespace calvaria::app {

void addViewCommand(CLI::App& app) {
  auto* command = app.add_subcommand("view", "Look at meshes or a plan in a window");
  command->footer(
      "Left drag orbits, right or middle drag pans, the wheel zooms (with a plan open, about the bone under\n"
      "the mouse); keys 1-6 give the anterior, posterior, left, right, superior and inferior views, o switches\n"
      "to orthographic, f fits, h hides the panels, Esc or q closes. The panel sets views, each object's\n"
      "visibility and opacity, and a section plane.\n"
      "A plan given alone (without --products) opens for editing, with a second panel: the tools, the plan's\n"
      "entities to select, the selection's numbers, the undo history and a button that makes the products.\n"
      "n navigates, v selects, m moves a bone segment (its gizmo's arrows translate, its rings rotate; pressed on\n"
      "the bone, x, y, z pick the axis and r rotating; 1 mm and 1 degree snaps, Shift drags freely), c draws a\n"
      "cutting plane by three points, p by points along the cut (Enter fits it perpendicular to the bone), t moves\n"
      "or tilts the selected plane with its gizmo (its curve on the bone shown live), l draws a cut path on the\n"
      "bone (click the first point again to close it, Enter leaves it open), k cuts the bone along the newest\n"
      "plane or path into segments; w lays out a strip cutting template on a segment (click the segment and\n"
      "points along it for the main strip, Enter, then points on its curve for the vertical strips, Enter; the\n"
      "panel sets the strip width and shows the flat pattern); e and s place edge and surface markers of the plan's implant design (i: the\n"
      "implant's outside or inside), a drag moves one along the bone, Ctrl+click deletes it, u takes the\n"
      "proposed markers of the implant (made again in the background after every change, drawn see-through)\n"
      "into the plan; d, a and g measure a distance, an angle, and the distance to the nearest reference point;\n"
      "Ctrl+Z undoes, Ctrl+Shift+Z or Ctrl+Y redoes, Ctrl+S saves. Every change is autosaved beside the plan;\n"
      "--recover opens that autosave after a session that ended without saving.\n"
      "--frames and --screenshot draw a set number of frames and keep the last one as a PNG; --script replays\n"
      "mouse and keys (for checks and documentation). Example:\n"
      "  calvaria view case.plan.json --products out/ --view left");
  auto options = std::make_shared<ViewOptions>();
  command->add_option("INPUT", options->inputs, "meshes (.stl, .obj, .ply) and plans (.json)")->required();
  command->add_option("--view", options->view, "the view to start from")
      ->check(CLI::IsMember({"anterior", "posterior", "left", "right", "superior", "inferior"}));
  command->add_option("--size", options->size, "window size WIDTHxHEIGHT (default 1280x960)");
  command->add_option("--products", options->products, "folder where `calvaria run` put the plan's products");
  command->add_option("--frames", options->frames, "close after this many frames")->check(kPositiveNumber);
  command->add_option("--screenshot", options->screenshot, "write the last frame to this PNG file");
  command->add_option("--resize-to", options->resizeTo, "resize the window to WIDTHxHEIGHT after the first frame");
  command->add_option("--minimise-after", options->minimiseAfter, "minimise the window after this frame, and restore it a moment later")
      ->check(kPositiveNumber);
  command->add_flag("--no-vsync", options->noVsync, "draw as fast as possible instead of at the display's rate");
  command->add_flag("--hide-panel", options->hidePanel, "start without the panel (h shows it)");
  command->add_option("--script", options->scriptFile, "replay mouse and keys from this JSON file (see the docs), then close");
  command->add_flag("--recover", options->recover, "open the plan's autosave (changes a session did not save)");
  command->add_option("--ct", options->ct, "the CT to show slices of (default: the plan's volume input)");
  command->add_option("--slice", options->slices, "show this CT slice from the start: axial, coronal, sagittal or AXIS:MM (repeatable)");
  command->add_flag("--slice-views", options->sliceViews,
                    "show the three 2D slice views (the wheel scrolls a view, a click puts the crosshair there)");
  command->add_option("--window", options->window, "the slices' window: bone, soft-tissue, brain, mask or CENTRE,WIDTH");
  command->add_option("--deviation-from", options->deviationFrom,
                      "colour the mesh by its signed deviation from this mesh or cloud (as calvaria compare measures it)");
  command->add_flag("--deviation-align", options->deviationAlign, "with --deviation-from: move the mesh onto it by ICP first");
  command->callback([options] { DesktopViewer(*options).run(); });
}

}  // namespace calvaria::app
