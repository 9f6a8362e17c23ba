#include "sessions.h"

#include <algorithm>
#include <array>
#include <memory>
#include <string>

#include "host/emulator/device.h"
#include "protocol/axis_map.h"

namespace ballmouse::sim {

namespace {

using emulator::kMillisecond;
using emulator::Micros;
using Canonical = std::array<double, kAxisCount>;  // fractions of the family's full range

// The time a session leaves at rest after its last step: three zero rounds at the longest
// report period (64 ms) and the device's own last packet, with room to spare.
constexpr Micros kClosingRest = 700 * kMillisecond;

struct Range {
  double translation;
  double rotation;
  double wire_limit;  // what the wire can carry at all
};

// docs/protocols.md §1.9 (the ranges Linux declares), 2.4, 3.4.
Range native_range(Family family) {
  switch (family) {
    case Family::spaceball:
      return {8000, 1600, 32767};
    case Family::magellan:
      return {400, 400, 2047};
    case Family::spaceorb:
      return {508, 508, 511};
    case Family::unknown:
      break;
  }
  return {1, 1, 1};
}

Family family_of(std::string_view model) {
  const auto device = emulator::make_device(model);
  return device ? device->family() : Family::unknown;
}

// docs/protocols.md §5: canonical to wire order, the inverse of the family's default map.
std::array<std::int16_t, kAxisCount> wire_values(Family family, const Canonical& fractions) {
  const Range range = native_range(family);
  const AxisMap& map = family == Family::magellan ? kMagellanAxisMap : kIdentityAxisMap;
  std::array<std::int16_t, kAxisCount> raw{};
  for (int i = 0; i < kAxisCount; ++i) {
    const double full = i < 3 ? range.translation : range.rotation;
    const double value = std::clamp(fractions[static_cast<std::size_t>(i)] * full,
                                    -range.wire_limit, range.wire_limit);
    const auto wire = static_cast<std::int16_t>(value);
    raw[map.source[i]] = map.sign[i] < 0 ? saturating_negate(wire) : wire;
  }
  return raw;
}

emulator::ScriptStep motion_step(Micros at, Family family, const Canonical& fractions) {
  emulator::ScriptStep step;
  step.at = at;
  step.raw = wire_values(family, fractions);
  return step;
}

emulator::ScriptStep button_step(Micros at, std::uint16_t buttons) {
  emulator::ScriptStep step;
  step.at = at;
  step.buttons = buttons;
  return step;
}

// docs/protocols.md §6: a plain button, a second one, and the model's special key.
std::vector<std::uint16_t> session_buttons(std::string_view model) {
  if (model == "3003") return {1u << 9, 1u << 10, 1u << 11};          // Left, Right (sets pick), Z
  if (model == "2003") return {1u << 0, 1u << 7, 1u << 8};            // B1, pick, rezero
  if (model == "4000flx") return {1u << 0, 1u << 1, 1u << 11};        // 1, 2, C
  if (model == "spaceball5000") return {1u << 0, 1u << 8, 1u << 11};  // 1, *, QuickTip
  if (model == "spaceorb") return {1u << 0, 1u << 5, 1u << 6};        // A, F, rezero
  return {1u << 0, 1u << 8, 1u << 9};                                 // Magellan: 1, *, +
}

}  // namespace

std::vector<emulator::ScriptStep> motion_session(std::string_view model) {
  const Family family = family_of(model);
  const std::vector<std::uint16_t> buttons = session_buttons(model);
  const auto ms = [](Micros value) { return value * kMillisecond; };
  return {
      motion_step(ms(0), family, {0.4, 0, 0, 0, 0, 0}),
      motion_step(ms(300), family, {0.4, -0.6, 0, 0, 0, 0}),
      motion_step(ms(600), family, {0.4, -0.6, 0, 0.5, 0, 0}),
      motion_step(ms(900), family, {0, 0.2, 0.3, 0.5, -0.7, 0.25}),
      motion_step(ms(1200), family, {1.15, 0, -1.15, 1.2, 0, -0.9}),
      motion_step(ms(1500), family, {0, 0, 0, 0, 0, 0}),
      button_step(ms(2000), buttons[0]),
      button_step(ms(2200), static_cast<std::uint16_t>(buttons[0] | buttons[1])),
      button_step(ms(2400), 0),
      button_step(ms(2600), buttons[2]),
      button_step(ms(2800), 0),
      motion_step(ms(3000), family, {-0.3, 0, 0, 0, 0, -0.3}),
      button_step(ms(3100), buttons[0]),
      motion_step(ms(3300), family, {0, 0, 0, 0, 0, 0}),
      button_step(ms(3400), 0),
  };
}

std::vector<emulator::ScriptStep> button_session(std::string_view model, Micros interval,
                                                 Micros duration) {
  const std::vector<std::uint16_t> buttons = session_buttons(model);
  std::vector<emulator::ScriptStep> steps;
  std::size_t i = 0;
  for (Micros at = 0; at < duration; at += interval, ++i) {
    steps.push_back(button_step(at, i % 2 == 0 ? buttons[(i / 2) % buttons.size()] : 0));
  }
  return steps;
}

Micros session_length(const std::vector<emulator::ScriptStep>& session) {
  return (session.empty() ? 0 : session.back().at) + kClosingRest;
}

}  // namespace ballmouse::sim
