#pragma once
// The viewer's edit shortcuts, read from the window's keys as they are pressed.

#include <GLFW/glfw3.h>

#include "editing_controls.hpp"

namespace calvaria::app {

// Ctrl+Z undo, Ctrl+Shift+Z or Ctrl+Y redo, Ctrl+S save, each once per key press.
class CommandKeys {
 public:
  EditCommands take(GLFWwindow* window) {
    const bool control = glfwGetKey(window, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS || glfwGetKey(window, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
    const bool shift = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    const bool z = pressedNow(window, GLFW_KEY_Z, zDown_), y = pressedNow(window, GLFW_KEY_Y, yDown_), s = pressedNow(window, GLFW_KEY_S, sDown_);
    EditCommands commands;
    commands.undo = control && z && !shift;
    commands.redo = control && ((z && shift) || y);
    commands.save = control && s;
    return commands;
  }

 private:
  static bool pressedNow(GLFWwindow* window, int key, bool& wasDown) {
    const bool down = glfwGetKey(window, key) == GLFW_PRESS;
    const bool now = down && !wasDown;
    wasDown = down;
    return now;
  }
  bool zDown_ = false, yDown_ = false, sDown_ = false;
};

}  // namespace calvaria::app
