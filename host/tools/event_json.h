// The JSON-lines schema of `ballmouse decode` (and of every command that prints events).
#pragma once

#include <nlohmann/json.hpp>

#include "protocol/event.h"

namespace ballmouse {

// One decoder event as a JSON object, "type" first.
nlohmann::ordered_json event_to_json(const Event& event);

}  // namespace ballmouse
