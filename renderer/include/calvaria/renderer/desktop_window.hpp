#pragma once
// A desktop window (GLFW) with a Vulkan surface, for `calvaria view`. The window system is started
// with the first window and stopped with the last.

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

struct GLFWwindow;

namespace calvaria::render {

// What the user did with mouse and keyboard since the last look.
struct WindowInput {
  double cursorX = 0.0, cursorY = 0.0;      // pixels from the top-left corner
  double dragX = 0.0, dragY = 0.0;          // cursor travel while a button was held
  bool left = false, right = false, middle = false;  // held now
  double scroll = 0.0;                      // wheel steps, up positive
  std::string typed;                        // characters typed, in order
  bool escape = false;
  bool shift = false, control = false;      // held now
  std::vector<std::string> dropped;         // files and folders dropped on the window, in order
};

class DesktopWindow {
 public:
  // Throws RenderError when there is no display to open a window on.
  DesktopWindow(const std::string& title, int width, int height);
  ~DesktopWindow();
  DesktopWindow(const DesktopWindow&) = delete;
  DesktopWindow& operator=(const DesktopWindow&) = delete;

  GLFWwindow* handle() const { return window_; }
  // The instance extensions a surface of this window system needs.
  static std::vector<std::string> requiredInstanceExtensions();
  // Whether `family` of `device` can present to this window system's windows.
  static bool canPresent(VkInstance instance, VkPhysicalDevice device, std::uint32_t family);
  // A surface for `instance`; the caller (a WindowTarget) owns it.
  VkSurfaceKHR createSurface(VkInstance instance) const;

  VkExtent2D framebufferSize() const;  // 0 x 0 while minimised (on most window systems)
  // Minimised (iconified): on X11 the framebuffer keeps its size, so this asks the window manager.
  bool minimised() const;
  void minimise();  // as the user would; needs a window manager on X11
  void restore();
  bool shouldClose() const;
  void setSize(int width, int height);

  // The input gathered since the last call (by pollWindowEvents), and a fresh start.
  WindowInput takeInput();

 private:
  GLFWwindow* window_ = nullptr;
  WindowInput input_;
};

// Handles the window system's events that arrived (input, resizes); returns at once.
void pollWindowEvents();
// Sleeps until an event arrives or `seconds` have passed, then handles the events (while minimised:
// nothing to draw, so no reason to spin).
void waitWindowEvents(double seconds);

}  // namespace calvaria::render
