#pragma once
// A check of the viewer's minimised path, for the tests: --minimise-after N.

#include <chrono>
#include <cstdio>
#include <string>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/renderer/desktop_window.hpp"

namespace calvaria::app {

// --minimise-after N: after frame N the window is minimised as a user would, left so for a few of the
// viewer's own waits (which must draw nothing), then restored; the viewer then draws on. Checks
// that minimising is handled where the framebuffer keeps its size (X11).
class MinimiseCheck {
 public:
  explicit MinimiseCheck(int afterFrame) : afterFrame_(afterFrame) {}

  // Whether this turn of the loop is the check's (so nothing is drawn in it).
  bool step(render::DesktopWindow& window, int drawn) {
    using namespace std::chrono;
    switch (state_) {
      case State::Off: return false;
      case State::Waiting:
        if (drawn < afterFrame_) return false;
        window.minimise();
        asked_ = steady_clock::now();
        state_ = State::Asked;
        return true;
      case State::Asked:
        if (window.minimised()) {
          state_ = State::Minimised;
          drawnWhenMinimised_ = drawn;
          return false;  // the viewer's own minimised path takes it from here
        }
        waitOrGiveUp("minimised");
        return true;
      case State::Minimised:
        if (drawn != drawnWhenMinimised_) throw Error("--minimise-after: a frame was drawn while the window was minimised");
        if (++waits_ < 5) return false;
        window.restore();
        asked_ = steady_clock::now();
        state_ = State::Restoring;
        return true;
      case State::Restoring:
        if (!window.minimised()) {
          state_ = State::Done;
          return false;
        }
        waitOrGiveUp("restored");
        return true;
      case State::Done: return false;
    }
    return false;
  }

  void report() const {
    if (state_ == State::Off) return;
    if (state_ != State::Done) throw Error("--minimise-after: the viewer closed before the window was minimised and restored");
    std::printf("minimised after frame %d: %d waits without drawing, then restored\n", afterFrame_, waits_);
  }

 private:
  enum class State { Off, Waiting, Asked, Minimised, Restoring, Done };

  void waitOrGiveUp(const char* what) const {
    if (std::chrono::steady_clock::now() - asked_ > std::chrono::seconds(5))
      throw Error(std::string("--minimise-after: the window was not ") + what + " within 5 s (is a window manager running?)");
    render::waitWindowEvents(0.05);
  }

  int afterFrame_;
  State state_ = afterFrame_ > 0 ? State::Waiting : State::Off;
  std::chrono::steady_clock::time_point asked_;
  int drawnWhenMinimised_ = 0, waits_ = 0;
};

}  // namespace calvaria::app
