#include "input_script.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace calvaria::xr_runtime {
namespace {

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Yaw about +y, then pitch about +x, then roll about -z (the view direction), in degrees.
glm::quat fromYawPitchRoll(float yaw, float pitch, float roll) {
  const glm::quat yawTurn = glm::angleAxis(glm::radians(yaw), glm::vec3(0, 1, 0));
  const glm::quat pitchTurn = glm::angleAxis(glm::radians(pitch), glm::vec3(1, 0, 0));
  const glm::quat rollTurn = glm::angleAxis(glm::radians(roll), glm::vec3(0, 0, -1));
  return yawTurn * pitchTurn * rollTurn;
}

}  // namespace

bool InputScript::isPosePath(const std::string& path) {
  return path == "/user/head" || endsWith(path, "/pose") || path == "/user/hand/left/hand" || path == "/user/hand/right/hand";
}

InputScript InputScript::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the script");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

InputScript InputScript::parse(const std::string& text, const std::string& name) {
  InputScript script;
  std::istringstream lines(text);
  std::string line;
  int lineNumber = 0;
  double frame = 0.0;
  while (std::getline(lines, line)) {
    ++lineNumber;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string word;
    if (!(words >> word)) continue;
    const auto fail = [&](const std::string& problem) {
      throw std::runtime_error(name + ":" + std::to_string(lineNumber) + ": " + problem);
    };
    std::vector<float> numbers;
    std::vector<std::string> rest;
    for (std::string item; words >> item;) rest.push_back(item);
    const auto readNumbers = [&] {
      numbers.clear();
      for (const std::string& item : rest) {
        char* end = nullptr;
        const float value = std::strtof(item.c_str(), &end);
        if (end == item.c_str() || *end != '\0' || !std::isfinite(value)) fail("'" + item + "' is not a number");
        numbers.push_back(value);
      }
    };
    if (word == "frames") {
      readNumbers();
      if (numbers.size() != 1 || numbers[0] < 1) fail("frames takes one positive count");
      script.frameLimit = static_cast<long>(numbers[0]);
    } else if (word == "view_size") {
      readNumbers();
      if (numbers.size() != 2 || numbers[0] < 1 || numbers[1] < 1) fail("view_size takes a width and a height");
      script.viewSize = std::pair<int, int>(static_cast<int>(numbers[0]), static_cast<int>(numbers[1]));
    } else if (word == "profile") {
      if (rest.size() != 1 || rest[0].rfind("/interaction_profiles/", 0) != 0) fail("profile takes one /interaction_profiles/... path");
      script.profile = rest[0];
    } else if (word == "capture") {
      readNumbers();
      if (numbers.empty()) fail("capture takes frame numbers");
      for (float value : numbers) script.captureFrames.insert(static_cast<long>(value));
    } else if (word == "offer") {
      static const std::map<std::string, bool InputScript::*> offers = {{"stage", &InputScript::offerStage},
                                                                       {"depth", &InputScript::offerDepth},
                                                                       {"hands", &InputScript::offerHands},
                                                                       {"controllers", &InputScript::offerControllers}};
      if (rest.size() != 2 || !offers.count(rest[0]) || (rest[1] != "yes" && rest[1] != "no"))
        fail("offer takes stage, depth, hands or controllers, then yes or no");
      script.*offers.at(rest[0]) = rest[1] == "yes";
    } else if (word == "lose_session") {
      readNumbers();
      if (numbers.size() != 1 || numbers[0] < 0) fail("lose_session takes the frame after which the session is lost");
      script.loseSessionAfter = static_cast<long>(numbers[0]);
    } else if (word == "at") {
      readNumbers();
      if (numbers.size() != 1 || numbers[0] < 0) fail("at takes one frame number");
      if (numbers[0] < frame) fail("keyframes must not go back in time");
      frame = numbers[0];
    } else if (word[0] == '/') {
      readNumbers();
      std::vector<float> values = numbers;
      if (isPosePath(word)) {
        if (numbers.size() != 6) fail(word + " takes a pose: x y z yaw pitch roll");
        const glm::quat q = fromYawPitchRoll(numbers[3], numbers[4], numbers[5]);
        values = {numbers[0], numbers[1], numbers[2], q.x, q.y, q.z, q.w};
      } else if (numbers.empty() || numbers.size() > 2) {
        fail(word + " takes one value (or two for a 2D input)");
      }
      std::vector<Key>& keys = script.tracks_[word];
      if (!keys.empty() && keys.back().values.size() != values.size()) fail(word + " changes its number of values");
      if (!keys.empty() && keys.back().frame == frame) keys.back().values = values;
      else keys.push_back({frame, values});
    } else {
      fail("unknown word '" + word + "'");
    }
  }
  return script;
}

const std::vector<InputScript::Key>* InputScript::track(const std::string& path) const {
  const auto found = tracks_.find(path);
  return found == tracks_.end() ? nullptr : &found->second;
}

std::optional<std::vector<float>> InputScript::values(const std::string& path, double frame) const {
  const std::vector<Key>* keys = track(path);
  if (!keys) return std::nullopt;
  const auto after = std::upper_bound(keys->begin(), keys->end(), frame, [](double f, const Key& key) { return f < key.frame; });
  if (after == keys->begin()) return keys->front().values;
  if (after == keys->end()) return keys->back().values;
  const Key& before = *(after - 1);
  if (endsWith(path, "/click") || endsWith(path, "/touch")) return before.values;
  const float t = static_cast<float>((frame - before.frame) / (after->frame - before.frame));
  std::vector<float> result(before.values.size());
  for (std::size_t k = 0; k < result.size(); ++k) result[k] = before.values[k] + t * (after->values[k] - before.values[k]);
  if (isPosePath(path)) {  // orientation by slerp, not by lerp of the components
    const glm::quat a(before.values[6], before.values[3], before.values[4], before.values[5]);
    const glm::quat b(after->values[6], after->values[3], after->values[4], after->values[5]);
    const glm::quat q = glm::slerp(a, b, t);
    result[3] = q.x, result[4] = q.y, result[5] = q.z, result[6] = q.w;
  }
  return result;
}

std::optional<SimulatedPose> InputScript::pose(const std::string& path, double frame) const {
  const std::optional<std::vector<float>> v = values(path, frame);
  if (!v) return std::nullopt;
  const std::vector<float>& p = *v;
  return SimulatedPose{{p[0], p[1], p[2]}, glm::normalize(glm::quat(p[6], p[3], p[4], p[5]))};
}

}  // namespace calvaria::xr_runtime
