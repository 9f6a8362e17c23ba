#include "host/app/view_pointer.h"

namespace ballmouse::app {
namespace {

template <typename Input>
sculpt::SessionEvent session_event(Input input) {
  return sculpt::SessionEvent{std::nullopt, std::move(input)};
}

}  // namespace

void ViewPointer::route(const WindowInput& input, const InterfaceAt& interface_at,
                        const sculpt::Session& session,
                        std::vector<sculpt::SessionEvent>& session_events) {
  const auto send_cursor = [&] {
    if (sent_cursor_ == cursor_) return;
    sent_cursor_ = cursor_;
    session_events.push_back(session_event(sculpt::MouseEvent{cursor_.x, cursor_.y}));
  };
  const size_t index = static_cast<size_t>(input.button);
  switch (input.kind) {
    case WindowInput::Kind::cursor:
      cursor_ = input.cursor;
      if (!any_held() && interface_at(cursor_)) return;
      send_cursor();
      if (auto motion = navigation_.move(cursor_, session))
        session_events.push_back(session_event(*motion));
      return;
    case WindowInput::Kind::press:
      if (held_[index] || interface_at(cursor_)) return;
      send_cursor();
      held_[index] = true;
      navigation_.press(input.button, session.tool(), cursor_);
      session_events.push_back(session_event(sculpt::PressEvent{input.button}));
      return;
    case WindowInput::Kind::release:
      if (!held_[index]) return;
      held_[index] = false;
      navigation_.release(input.button);
      session_events.push_back(session_event(sculpt::ReleaseEvent{input.button}));
      return;
    case WindowInput::Kind::scroll:
      if (interface_at(cursor_)) return;
      if (auto motion = navigation_.scroll(input.scroll, session))
        session_events.push_back(session_event(*motion));
      return;
  }
}

}  // namespace ballmouse::app
