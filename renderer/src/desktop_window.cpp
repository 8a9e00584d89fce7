#include "calvaria/renderer/desktop_window.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <string>

#include "calvaria/renderer/render_error.hpp"

namespace calvaria::render {
namespace {

int openWindows = 0;
std::string lastGlfwError;

void startWindowSystem() {
  if (openWindows > 0) return;
  glfwSetErrorCallback([](int, const char* description) { lastGlfwError = description ? description : ""; });
  if (!glfwInit())
    throw RenderError("no display to open a window on (" + lastGlfwError +
                      "); set DISPLAY, or use `calvaria render` for pictures without a window");
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    throw RenderError("the window system offers no Vulkan surfaces (is a Vulkan driver installed? Debian: mesa-vulkan-drivers)");
  }
}

}  // namespace

DesktopWindow::DesktopWindow(const std::string& title, int width, int height) {
  startWindowSystem();
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);  // Vulkan draws, not OpenGL
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    if (openWindows == 0) glfwTerminate();
    throw RenderError("could not open a window: " + lastGlfwError);
  }
  ++openWindows;
  glfwSetWindowUserPointer(window_, &input_);
  glfwSetCursorPosCallback(window_, [](GLFWwindow* window, double x, double y) {
    auto& input = *static_cast<WindowInput*>(glfwGetWindowUserPointer(window));
    if (input.left || input.right || input.middle) input.dragX += x - input.cursorX, input.dragY += y - input.cursorY;
    input.cursorX = x, input.cursorY = y;
  });
  glfwSetMouseButtonCallback(window_, [](GLFWwindow* window, int button, int action, int) {
    auto& input = *static_cast<WindowInput*>(glfwGetWindowUserPointer(window));
    const bool down = action == GLFW_PRESS;
    if (button == GLFW_MOUSE_BUTTON_LEFT) input.left = down;
    if (button == GLFW_MOUSE_BUTTON_RIGHT) input.right = down;
    if (button == GLFW_MOUSE_BUTTON_MIDDLE) input.middle = down;
  });
  glfwSetDropCallback(window_, [](GLFWwindow* window, int count, const char** paths) {
    auto& input = *static_cast<WindowInput*>(glfwGetWindowUserPointer(window));
    for (int k = 0; k < count; ++k) input.dropped.emplace_back(paths[k]);
  });
  glfwSetScrollCallback(window_, [](GLFWwindow* window, double, double y) {
    static_cast<WindowInput*>(glfwGetWindowUserPointer(window))->scroll += y;
  });
  glfwSetCharCallback(window_, [](GLFWwindow* window, unsigned int codepoint) {
    if (codepoint < 128) static_cast<WindowInput*>(glfwGetWindowUserPointer(window))->typed += static_cast<char>(codepoint);
  });
  glfwSetKeyCallback(window_, [](GLFWwindow* window, int key, int, int action, int) {
    if (key == GLFW_KEY_ESCAPE && action == GLFW_PRESS) static_cast<WindowInput*>(glfwGetWindowUserPointer(window))->escape = true;
  });
}

WindowInput DesktopWindow::takeInput() {
  WindowInput taken = input_;
  const auto held = [&](int key) { return glfwGetKey(window_, key) == GLFW_PRESS; };
  taken.shift = held(GLFW_KEY_LEFT_SHIFT) || held(GLFW_KEY_RIGHT_SHIFT);
  taken.control = held(GLFW_KEY_LEFT_CONTROL) || held(GLFW_KEY_RIGHT_CONTROL);
  input_.dragX = input_.dragY = input_.scroll = 0.0;
  input_.typed.clear();
  input_.dropped.clear();
  input_.escape = false;
  return taken;
}

DesktopWindow::~DesktopWindow() {
  glfwDestroyWindow(window_);
  if (--openWindows == 0) glfwTerminate();
}

std::vector<std::string> DesktopWindow::requiredInstanceExtensions() {
  std::uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  return {names, names + count};
}

bool DesktopWindow::canPresent(VkInstance instance, VkPhysicalDevice device, std::uint32_t family) {
  return glfwGetPhysicalDevicePresentationSupport(instance, device, family) == GLFW_TRUE;
}

VkSurfaceKHR DesktopWindow::createSurface(VkInstance instance) const {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  CALVARIA_VK(glfwCreateWindowSurface(instance, window_, nullptr, &surface));
  return surface;
}

VkExtent2D DesktopWindow::framebufferSize() const {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  return {static_cast<std::uint32_t>(std::max(width, 0)), static_cast<std::uint32_t>(std::max(height, 0))};
}

bool DesktopWindow::minimised() const {
  const VkExtent2D size = framebufferSize();
  return glfwGetWindowAttrib(window_, GLFW_ICONIFIED) == GLFW_TRUE || size.width == 0 || size.height == 0;
}

void DesktopWindow::minimise() { glfwIconifyWindow(window_); }
void DesktopWindow::restore() { glfwRestoreWindow(window_); }

bool DesktopWindow::shouldClose() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }
void DesktopWindow::setSize(int width, int height) { glfwSetWindowSize(window_, width, height); }

void pollWindowEvents() { glfwPollEvents(); }
void waitWindowEvents(double seconds) { glfwWaitEventsTimeout(seconds); }

}  // namespace calvaria::render
