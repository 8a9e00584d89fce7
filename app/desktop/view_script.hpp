#pragma once
// `calvaria view --script EVENTS.json`: mouse and keys replayed frame by frame in the real window, for
// end-to-end checks and for recording a demonstration. The file:
//   {"events": [{"frame": 2, "keys": "mz"},
//               {"frame": 3, "cursor": [190, 120], "left": true},
//               {"frame": 5, "cursor": [190, 80], "left": false},
//               {"frame": 6, "command": "save"}]}
// Each event sets that frame's input: the cursor (pixels from the top-left), whether the left button
// is held (kept until an event changes it), wheel steps ("scroll": 3, this frame only), files dropped
// on the window ("drop": ["case.plan.json"]), characters typed, the plate's parameters set ("plate":
// {"overlap": 12, "screw_spacing": null}, plate_parameters.hpp's names, null turning holes off), and
// "undo", "redo", "save", "propose_plate_outline", "take_proposed_screws", "wait_for_implant" or "wait_for_plate" (the frame
// waits until the implant or the plate preview of the plan as it is now is done, so that a
// screenshot shows it whatever the machine's speed).

#include <filesystem>
#include <vector>

#include "calvaria/renderer/desktop_window.hpp"
#include "editing_controls.hpp"

namespace calvaria::app {

class ViewScript {
 public:
  // Throws Error naming the file and the event at fault.
  explicit ViewScript(const std::filesystem::path& file);
  // The input of frame `frame` (from 1), replacing the window's.
  render::WindowInput input(int frame, EditCommands& commands);
  int lastFrame() const;

 private:
  struct Event {
    int frame = 0;
    std::optional<std::pair<double, double>> cursor;
    std::optional<bool> left;
    double scroll = 0.0;  // wheel steps this frame, up positive
    std::vector<std::string> dropped;  // files and folders dropped on the window this frame
    std::string keys, command;
    std::vector<PlateChange> plateChanges;
  };
  std::vector<Event> events_;
  double cursorX_ = 0.0, cursorY_ = 0.0;
  bool left_ = false;
};

}  // namespace calvaria::app
