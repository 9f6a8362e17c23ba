// The scripted sessions the firmware-in-the-loop tests play on each emulated model: what a user
// does with the cap and the buttons, in the device's own ranges (docs/protocols.md §1.9, §2.4,
// 3.4), so that every scaling path of protocol/bridge_mapping.h is exercised.
#pragma once

#include <string_view>
#include <vector>

#include "host/emulator/script.h"

namespace ballmouse::sim {

// Every model the emulator offers (host/emulator/device.h).
constexpr std::string_view kAllModels[] = {"4000flx",        "3003",          "2003",    "magellan",
                                           "magellan-turbo", "spaceball5000", "spaceorb"};

// Translation alone, then with rotation, a rotation-only change, both changing at once, values
// past the end of the range (they saturate), negative values, returns to rest, and the model's
// buttons one at a time and together; it ends at rest. Times count from the session's start.
std::vector<emulator::ScriptStep> motion_session(std::string_view model);
// Only the buttons: one change every `interval`, for `duration`, the cap never touched.
std::vector<emulator::ScriptStep> button_session(std::string_view model, emulator::Micros interval,
                                                 emulator::Micros duration);
// The last step's time plus the rest a session needs for its zero rounds to go out.
emulator::Micros session_length(const std::vector<emulator::ScriptStep>& session);

}  // namespace ballmouse::sim
