// The mouse in the 3D view: what the interface does not take becomes the session's pointer
// events, for the tools, and mouse navigation's motion events. A button pressed in the view is
// released in the view, wherever the pointer has gone, so the session never sees it stuck.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <vector>

#include "host/app/mouse_navigation.h"
#include "host/app/window_input.h"
#include "host/sculpt/session.h"

namespace ballmouse::app {

class ViewPointer {
 public:
  // Whether the interface takes the mouse at a window position (a panel is there, a popup is
  // open or a drag on a panel goes on).
  using InterfaceAt = std::function<bool(glm::dvec2)>;

  /// @param[in] input            one mouse event of the window
  /// @param[in] interface_at     asked where the event happens: a press goes to the interface
  ///                             or the view by where it happens, whatever the frames before saw
  /// @param[in] session          the tool and the view, for navigation
  /// @param[out] session_events  what the session gets, in order
  void route(const WindowInput& input, const InterfaceAt& interface_at,
             const sculpt::Session& session, std::vector<sculpt::SessionEvent>& session_events);

 private:
  bool any_held() const { return held_[0] || held_[1] || held_[2]; }

  MouseNavigation navigation_;
  std::array<bool, 3> held_{};             // by MouseButton: pressed in the view
  glm::dvec2 cursor_{0.0};                 // where the pointer is
  std::optional<glm::dvec2> sent_cursor_;  // where the session believes it is
};

}  // namespace ballmouse::app
