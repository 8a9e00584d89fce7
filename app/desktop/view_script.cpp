#include "view_script.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"

namespace calvaria::app {

ViewScript::ViewScript(const std::filesystem::path& file) {
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(readFileBytes(file));
  } catch (const nlohmann::json::exception& e) {
    throw Error(file.string() + ": not JSON (" + e.what() + ")");
  }
  if (!json.is_object() || !json.contains("events") || !json["events"].is_array())
    throw Error(file.string() + ": expected {\"events\": [...]}");
  for (std::size_t k = 0; k < json["events"].size(); ++k) {
    const nlohmann::json& entry = json["events"][k];
    const std::string where = file.string() + ": events[" + std::to_string(k) + "]";
    if (!entry.is_object() || !entry.contains("frame") || !entry["frame"].is_number_integer() || entry["frame"].get<int>() < 1)
      throw Error(where + ": needs \"frame\", a whole number from 1");
    Event event;
    event.frame = entry["frame"].get<int>();
    for (const auto& [key, value] : entry.items()) {
      if (key == "frame") continue;
      if (key == "cursor" && value.is_array() && value.size() == 2 && value[0].is_number() && value[1].is_number())
        event.cursor = std::pair(value[0].get<double>(), value[1].get<double>());
      else if (key == "left" && value.is_boolean())
        event.left = value.get<bool>();
      else if (key == "drop" && value.is_array() && std::all_of(value.begin(), value.end(), [](const auto& v) { return v.is_string(); }))
        event.dropped = value.get<std::vector<std::string>>();
      else if (key == "scroll" && value.is_number())
        event.scroll = value.get<double>();
      else if (key == "keys" && value.is_string())
        event.keys = value.get<std::string>();
      else if (key == "command" && value.is_string() &&
               (value == "undo" || value == "redo" || value == "save" || value == "wait_for_implant" || value == "wait_for_plate" ||
                value == "propose_plate_outline" || value == "take_proposed_screws"))
        event.command = value.get<std::string>();
      else if (key == "plate" && value.is_object())
        for (const auto& [name, mm] : value.items()) {
          const std::optional<interaction::PlateParameter> parameter = interaction::plateParameterNamed(name);
          if (!parameter || !(mm.is_number() || mm.is_null()))
            throw Error(where + ".plate." + name + ": not understood (overlap, thickness, screw_spacing, perforation_spacing: mm, or null for none)");
          event.plateChanges.push_back({*parameter, 0, mm.is_null() ? std::nullopt : std::optional(mm.get<double>())});
        }
      else
        throw Error(where + "." + key +
                    ": not understood (cursor [x, y], left true/false, scroll N, drop [paths], keys \"…\", plate {name: mm}, command "
                    "undo/redo/save/wait_for_implant/wait_for_plate/propose_plate_outline/take_proposed_screws)");
    }
    if (!events_.empty() && event.frame < events_.back().frame) throw Error(where + ": frames must not go backwards");
    events_.push_back(std::move(event));
  }
}

render::WindowInput ViewScript::input(int frame, EditCommands& commands) {
  render::WindowInput input;
  const double fromX = cursorX_, fromY = cursorY_;
  for (const Event& event : events_) {
    if (event.frame != frame) continue;
    if (event.cursor) cursorX_ = event.cursor->first, cursorY_ = event.cursor->second;
    if (event.left) left_ = *event.left;
    input.typed += event.keys;
    input.scroll += event.scroll;
    input.dropped.insert(input.dropped.end(), event.dropped.begin(), event.dropped.end());
    commands.undo |= event.command == "undo";
    commands.redo |= event.command == "redo";
    commands.save |= event.command == "save";
    commands.waitForImplant |= event.command == "wait_for_implant";
    commands.waitForPlate |= event.command == "wait_for_plate";
    commands.proposePlateOutline |= event.command == "propose_plate_outline";
    commands.takeProposedScrews |= event.command == "take_proposed_screws";
    commands.plateChanges.insert(commands.plateChanges.end(), event.plateChanges.begin(), event.plateChanges.end());
  }
  input.cursorX = cursorX_, input.cursorY = cursorY_;
  input.left = left_;
  if (left_) input.dragX = cursorX_ - fromX, input.dragY = cursorY_ - fromY;
  return input;
}

int ViewScript::lastFrame() const { return events_.empty() ? 0 : events_.back().frame; }

}  // namespace calvaria::app
