#pragma once
// The keys that choose the editing tools and actions, one list for the desktop and the headset: the
// viewer's palette shows them with their key, the headset's menu as buttons (it has no keyboard),
// and both hand the key to EditingControls::choose.

#include <array>
#include <string_view>

namespace calvaria::app {

struct ToolKey {
  char key;
  const char* paletteLabel;  // the desktop's plan panel; nullptr: not in its palette (shown beside what it acts on)
  const char* menuLabel;     // the headset's menu
  std::string_view tool;     // the name the tool it makes active reports (to show it pressed); empty for an action
};

inline constexpr std::array<ToolKey, 18> kToolKeys{{
    {'n', "navigate (n)", "Navigate", "navigate"},
    {'v', "select (v)", "Select", "select"},
    {'m', "move segment (m)", "Move", "move segment"},
    {'c', "plane, 3 points (c)", "Plane: 3 points", "cutting plane"},
    {'p', "plane along cut (p)", "Plane: along cut", "cutting plane"},
    {'t', "adjust plane (t)", "Adjust plane", "adjust plane"},
    {'l', "cut path (l)", "Cut path", "cut path"},
    {'k', "cut (k)", "Cut", ""},
    {'w', "strip template (w)", "Template", "strip template"},
    {'e', "edge markers (e)", "Edge markers", "markers"},
    {'s', "surface markers (s)", "Surface markers", "markers"},
    {'i', "outside/inside (i)", "Inside/outside", ""},
    {'b', "screw holes (b)", "Screw holes", "screw holes"},  // the plate's, picked one by one (h hides the panel)
    {'d', "distance (d)", "Distance", "measure"},
    {'a', "angle (a)", "Angle", "measure"},
    {'g', "to reference (g)", "To landmark", "measure"},
    {'u', nullptr, "Take proposed", ""},  // the implant's proposed markers into the plan
    {'\n', "finish (Enter)", "Finish", ""},
}};

}  // namespace calvaria::app
