// The bundled demo (--demo): demo/penguin.jsonl, compiled into the program at build time.
#pragma once

#include <string_view>

namespace ballmouse::app {

/// The session log's bytes.
std::string_view demo_session_log();

}  // namespace ballmouse::app
