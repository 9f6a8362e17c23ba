#include "script.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

#include "host/common/json_text.h"
#include "protocol/families.h"

namespace ballmouse::emulator {

namespace {

// Canonical to wire order: the inverse of the family's default map (section 5).
std::array<std::int16_t, kAxisCount> wire_from_canonical(Family family,
                                                         const std::array<int, kAxisCount>& axes) {
  const AxisMap& map = family_row(family)->wire_axis_map;
  std::array<std::int16_t, kAxisCount> raw{};
  for (int i = 0; i < kAxisCount; ++i) {
    const auto value = static_cast<std::int16_t>(axes[i]);
    raw[map.source[i]] = map.sign[i] < 0 ? saturating_negate(value) : value;
  }
  return raw;
}

// An integer from lo to hi; a JSON integer past INT64_MAX is unsigned and must not wrap.
bool is_integer_in(const nlohmann::json& value, std::int64_t lo, std::int64_t hi) {
  if (value.is_number_unsigned()) {
    return value.get<std::uint64_t>() <= static_cast<std::uint64_t>(hi) &&
           static_cast<std::int64_t>(value.get<std::uint64_t>()) >= lo;
  }
  return value.is_number_integer() && value.get<std::int64_t>() >= lo &&
         value.get<std::int64_t>() <= hi;
}

std::array<int, kAxisCount> read_axes(const nlohmann::json& values, const char* key) {
  if (!values.is_array() || values.size() != kAxisCount) {
    throw std::invalid_argument(std::string("\"") + key + "\" must be an array of 6 integers");
  }
  std::array<int, kAxisCount> axes{};
  for (int i = 0; i < kAxisCount; ++i) {
    if (!is_integer_in(values[i], -32768, 32767)) {
      throw std::invalid_argument(std::string("\"") + key +
                                  "\" values must be integers in -32768..32767");
    }
    axes[i] = values[i].get<int>();
  }
  return axes;
}

ScriptAction read_action(const std::string& name) {
  if (name == "power-on") return ScriptAction::power_on;
  if (name == "power-off") return ScriptAction::power_off;
  if (name == "self-reset") return ScriptAction::self_reset;
  throw std::invalid_argument("unknown \"event\" \"" + name +
                              "\" (expected power-on, power-off or self-reset)");
}

ScriptStep read_step(const nlohmann::json& line, Family family) {
  if (!line.is_object()) throw std::invalid_argument("each line must be a JSON object");
  ScriptStep step;
  const auto t = line.find("t");
  // The latest time that still fits Micros, with room to spare.
  constexpr double kLatestSeconds = 1e12;
  if (t == line.end() || !t->is_number() || t->get<double>() < 0 ||
      t->get<double>() > kLatestSeconds) {
    throw std::invalid_argument("\"t\" (seconds, not negative, at most 1e12) is required");
  }
  step.at = static_cast<Micros>(std::llround(t->get<double>() * kSecond));
  if (line.contains("raw") && line.contains("axes")) {
    throw std::invalid_argument("give either \"raw\" or \"axes\", not both");
  }
  if (line.contains("raw")) {
    const auto axes = read_axes(line["raw"], "raw");
    std::array<std::int16_t, kAxisCount> raw{};
    std::copy(axes.begin(), axes.end(), raw.begin());
    step.raw = raw;
  } else if (line.contains("axes")) {
    step.raw = wire_from_canonical(family, read_axes(line["axes"], "axes"));
  }
  if (line.contains("buttons")) {
    const auto& buttons = line["buttons"];
    if (!is_integer_in(buttons, 0, 0xFFFF)) {
      throw std::invalid_argument("\"buttons\" must be an integer mask in 0..65535");
    }
    step.buttons = buttons.get<std::uint16_t>();
  }
  if (line.contains("event")) {
    if (!line["event"].is_string()) throw std::invalid_argument("\"event\" must be a string");
    step.action = read_action(line["event"].get<std::string>());
  }
  if (!step.raw && !step.buttons && step.action == ScriptAction::none) {
    throw std::invalid_argument("the line sets nothing (expected raw, axes, buttons or event)");
  }
  return step;
}

}  // namespace

std::vector<ScriptStep> parse_script(std::istream& input, Family family) {
  std::vector<ScriptStep> steps;
  std::string text;
  for (int number = 1; std::getline(input, text); ++number) {
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    nlohmann::json line;
    try {
      line = parse_json(text);
    } catch (const nlohmann::json::parse_error& error) {
      throw ScriptError(describe_json_syntax_error(error, text, number));
    }
    try {
      steps.push_back(read_step(line, family));
    } catch (const std::invalid_argument& error) {
      throw ScriptError(std::to_string(number) + ": " + error.what());
    }
  }
  std::stable_sort(steps.begin(), steps.end(),
                   [](const ScriptStep& a, const ScriptStep& b) { return a.at < b.at; });
  return steps;
}

PhysicalState generated_state(Family family, Micros now) {
  constexpr Micros kAxisSlot = 2 * kSecond;  // push + rest, pull + rest
  constexpr Micros kPush = 750 * kMillisecond;
  const double amplitude = family == Family::spaceball ? 2000.0 : 300.0;

  // A half sine over [start, start + length), zero outside it.
  const auto bump = [](Micros t, Micros start, Micros length) {
    if (t < start || t >= start + length) return 0.0;
    return std::sin(std::numbers::pi * static_cast<double>(t - start) /
                    static_cast<double>(length));
  };

  PhysicalState state;
  const Micros t = now % kGeneratedTourLength;
  if (t < kAxisCount * kAxisSlot) {
    const auto axis = static_cast<std::size_t>(t / kAxisSlot);
    const Micros in_slot = t % kAxisSlot;
    const double value = bump(in_slot, 0, kPush) - bump(in_slot, kSecond, kPush);
    state.raw[axis] = static_cast<std::int16_t>(std::lround(amplitude * value));
  } else if (t < 14 * kSecond) {
    const double value = bump(t, 12 * kSecond, 1500 * kMillisecond);
    state.raw[3] = static_cast<std::int16_t>(std::lround(amplitude * value));
    state.raw[5] = static_cast<std::int16_t>(std::lround(-amplitude * value));
  } else if (t >= 14200 * kMillisecond && t < 14600 * kMillisecond) {
    state.buttons = 0x1;
  } else if (t >= 15 * kSecond && t < 15400 * kMillisecond) {
    state.buttons = 0x2;
  }
  return state;
}

Player::Player(Device& device, std::vector<ScriptStep> script)
    : device_(device), script_(std::move(script)) {}

void Player::advance(Micros now) {
  if (script_.empty()) {
    const PhysicalState state = generated_state(device_.family(), now);
    if (state != state_) device_.set_state(state, now);
    state_ = state;
    return;
  }
  for (; next_ < script_.size() && script_[next_].at <= now; ++next_) {
    const ScriptStep& step = script_[next_];
    switch (step.action) {
      case ScriptAction::power_on:
        device_.power_on(now);
        break;
      case ScriptAction::power_off:
        device_.power_off(now);
        break;
      case ScriptAction::self_reset:
        device_.self_reset(now);
        break;
      case ScriptAction::none:
        break;
    }
    if (step.raw) state_.raw = *step.raw;
    if (step.buttons) state_.buttons = *step.buttons;
    if (step.raw || step.buttons) device_.set_state(state_, now);
  }
}

Micros Player::end() const {
  return script_.empty() ? 0 : script_.back().at;
}

bool Player::finished(Micros now) const {
  return !script_.empty() && now >= end();
}

}  // namespace ballmouse::emulator
