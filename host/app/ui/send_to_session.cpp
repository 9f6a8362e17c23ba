#include <utility>

#include "host/app/ui/ui_parts.h"

namespace ballmouse::app {

void send_command(UiRequests& requests, std::string name, nlohmann::json arguments) {
  requests.events.push_back(sculpt::SessionEvent{
      std::nullopt, sculpt::CommandEvent{std::move(name), std::move(arguments)}});
}

void send_key(UiRequests& requests, std::string key, uint8_t modifiers) {
  requests.events.push_back(
      sculpt::SessionEvent{std::nullopt, sculpt::KeyEvent{std::move(key), modifiers}});
}

}  // namespace ballmouse::app
