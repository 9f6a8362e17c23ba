#include "magellan_device.h"

#include <algorithm>
#include <cstdlib>
#include <initializer_list>

#include "protocol/magellan_wire.h"

namespace ballmouse::emulator {

namespace {

// The `v` texts of docs/protocols.md §2.6. The Spaceball 5000's is truncated in the source after
// "3Dconn"; it is completed with the company name only.
constexpr MagellanModelSpec kModels[] = {
    {"magellan", "  MAGELLAN  Version 5.79  by LOGITECH INC. 10/10/97", false, 0x07FF},
    {"magellan-turbo", " MAGELLAN Version 5.49 by LOGITECH INC. 10/22/96", true, 0x07FF},
    {"spaceball5000", " SPACEBALL Version 8.20 3Dconnexion", true, 0x0FFF},
};

struct CommandSpec {
  char letter;
  std::uint8_t argument_count;  // nibble characters after the letter when setting
  bool settable;
  bool queryable;  // `<letter>Q`
};

// docs/protocols.md §2.3.
constexpr CommandSpec kCommands[] = {
    {'m', 1, true, true},  {'c', 2, true, true},  {'p', 2, true, true},  {'q', 2, true, true},
    {'n', 1, true, true},  {'l', 3, true, true},  {'z', 0, true, false}, {'b', 1, true, false},
    {'f', 1, true, false}, {'k', 0, false, true}, {'v', 0, false, true}, {'d', 0, false, true},
};

const CommandSpec* find_command(char letter) {
  for (const CommandSpec& spec : kCommands) {
    if (spec.letter == letter) return &spec;
  }
  return nullptr;
}

// docs/protocols.md §2.3: the device cannot send faster than every 40 ms.
constexpr Micros kShortestPeriod = 40 * kMillisecond;

// docs/protocols.md §2.5: with extkey off, `+` and `-` arrive as keys 6 and 7.
constexpr std::uint16_t kPlusKey = 1 << 9;
constexpr std::uint16_t kMinusKey = 1 << 10;
constexpr std::uint16_t kKey6 = 1 << 5;
constexpr std::uint16_t kKey7 = 1 << 6;

constexpr std::size_t kMaxCommandLength = 16;
// The longest packet the device sends (its version text) with room to spare, CR included.
constexpr std::size_t kMaxPacketBytes = 80;

}  // namespace

MagellanDevice::MagellanDevice(const MagellanModelSpec& model) : model_(model) {}

void MagellanDevice::power_on(Micros now) {
  restart(now);
}

void MagellanDevice::power_off(Micros) {
  powered_ = false;
  command_.clear();
}

void MagellanDevice::self_reset(Micros now) {
  restart(now);
}

void MagellanDevice::restart(Micros now) {
  powered_ = true;
  ready_at_ = now + kStartupDelay;
  settings_ = Settings{};
  if (model_.compressed_by_default) settings_.options = kMagellanOptionCompress;
  command_.clear();
  rest_position_ = {};
  last_sent_ = {};
  last_motion_at_.reset();
  data_query_at_.reset();
  last_input_at_ = now;
}

template <typename Encoder>
void MagellanDevice::send_packet(Encoder encode) {
  std::array<std::uint8_t, kMaxPacketBytes> packet{};
  const std::size_t length = encode(packet.data(), packet.size());
  send({reinterpret_cast<const char*>(packet.data()), length});
}

void MagellanDevice::receive(std::uint8_t byte, Micros now) {
  if (!listening(now)) return;
  advance(now);
  last_input_at_ = now;
  if (byte == '\r') {
    execute_command();
    command_.clear();
    advance(now);  // a dQ may be due at once
  } else if (command_.size() < kMaxCommandLength) {
    command_.push_back(static_cast<char>(byte));
  }
}

void MagellanDevice::set_state(const PhysicalState& state, Micros now) {
  advance(now);
  last_input_at_ = now;
  const std::uint16_t keys_before = reported_keys(state_.buttons);
  state_ = state;
  const std::uint16_t keys = reported_keys(state_.buttons);
  if (listening(now) && keys != keys_before) {
    send_packet([keys](std::uint8_t* out, std::size_t capacity) {
      return magellan_encode_keys(keys, out, capacity);
    });
  }
  advance(now);  // new values may be due at once
}

void MagellanDevice::advance(Micros now) {
  for (auto due = next_motion_due(); due && *due <= now; due = next_motion_due()) {
    send_motion(*due);
  }
}

void MagellanDevice::execute_command() {
  if (command_.empty()) return;
  const char letter = command_[0];
  const CommandSpec* spec = find_command(letter);
  if (spec == nullptr) {
    send_illegal_command(letter);
    return;
  }
  if (spec->queryable && command_.size() >= 2 && command_[1] == 'Q') {
    if (command_.size() > 2) {
      send_illegal_command(command_[2]);
    } else {
      answer_query(letter);
    }
    return;
  }
  if (!spec->settable) {
    if (command_.size() > 1) send_illegal_command(command_[1]);
    return;
  }
  const std::size_t expected = 1 + spec->argument_count;
  if (command_.size() < expected) return;
  if (command_.size() > expected) {
    send_illegal_command(command_[expected]);
    return;
  }
  std::uint8_t nibbles[3] = {};
  for (std::size_t i = 1; i < expected; ++i) {
    const auto character = static_cast<std::uint8_t>(command_[i]);
    if (!magellan_is_nibble_char(character)) {
      send_illegal_command(command_[i]);
      return;
    }
    nibbles[i - 1] = magellan_nibble_value(character);
  }
  apply_setting(letter, nibbles);
}

void MagellanDevice::apply_setting(char letter, const std::uint8_t* nibbles) {
  switch (letter) {
    case 'm':
      settings_.mode = nibbles[0];
      break;
    case 'c':
      settings_.mode = nibbles[0];
      settings_.options = nibbles[1];
      break;
    case 'p':
      settings_.max_period_code = nibbles[0];
      settings_.min_period_code = nibbles[1];
      break;
    case 'q':
      settings_.sensitivity_translation = nibbles[0];
      settings_.sensitivity_rotation = nibbles[1];
      break;
    case 'n':
      settings_.null_radius = nibbles[0];
      break;
    case 'l':
      settings_.leds = nibbles[0];
      break;
    case 'z':
      // docs/protocols.md §2.3: rezero; no data is then sent until the cap moves.
      rest_position_ = state_.raw;
      last_sent_ = {};
      break;
    default:
      break;
  }
  // docs/protocols.md §2.3: b and f are echoed by their letter alone; the others with the
  // values now in force, as their queries answer.
  if (letter == 'b' || letter == 'f' || letter == 'z') {
    send_packet([letter](std::uint8_t* out, std::size_t capacity) {
      return magellan_encode_nibble_packet(static_cast<std::uint8_t>(letter), nullptr, 0, out,
                                           capacity);
    });
  } else {
    answer_query(letter);
  }
}

void MagellanDevice::answer_query(char letter) {
  const auto header = static_cast<std::uint8_t>(letter);
  const auto reply = [this, header](std::initializer_list<std::uint8_t> nibbles) {
    send_packet([header, nibbles](std::uint8_t* out, std::size_t capacity) {
      return magellan_encode_nibble_packet(header, nibbles.begin(), nibbles.size(), out, capacity);
    });
  };
  switch (letter) {
    case 'm':
      reply({settings_.mode});
      break;
    case 'c':
      reply({settings_.mode, settings_.options});
      break;
    case 'p':
      reply({settings_.max_period_code, settings_.min_period_code});
      break;
    case 'q':
      reply({settings_.sensitivity_translation, settings_.sensitivity_rotation});
      break;
    case 'n':
      reply({settings_.null_radius});
      break;
    case 'l':
      reply({settings_.leds, 0, 0});
      break;
    case 'k': {
      const std::uint16_t keys = reported_keys(state_.buttons);
      send_packet([keys](std::uint8_t* out, std::size_t capacity) {
        return magellan_encode_keys(keys, out, capacity);
      });
      break;
    }
    case 'v':
      send_packet([this](std::uint8_t* out, std::size_t capacity) {
        return magellan_encode_text_packet('v', model_.version_text.data(),
                                           model_.version_text.size(), out, capacity);
      });
      break;
    case 'd':
      // docs/protocols.md §2.3: answered once the min period has expired; extra requests are
      // ignored.
      if (!data_query_at_) data_query_at_ = last_input_at_;
      break;
    default:
      break;
  }
}

void MagellanDevice::send_illegal_command(char byte) {
  send_packet([byte](std::uint8_t* out, std::size_t capacity) {
    return magellan_encode_illegal_command(static_cast<std::uint8_t>(byte), out, capacity);
  });
}

MagellanDevice::Values MagellanDevice::reported_values() const {
  const bool compressed = (settings_.options & kMagellanOptionCompress) != 0;
  const int low = compressed ? kMagellanCompressedMin : -32768;
  const int high = compressed ? kMagellanCompressedMax : 32767;
  Values values{};
  for (int axis = 0; axis < kAxisCount; ++axis) {
    const bool enabled = axis < 3 ? (settings_.mode & kMagellanModeTranslation) != 0
                                  : (settings_.mode & kMagellanModeRotation) != 0;
    if (!enabled) continue;
    const int value = state_.raw[axis] - rest_position_[axis];
    values[axis] = static_cast<std::int16_t>(std::clamp(value, low, high));
  }
  if ((settings_.mode & kMagellanModeDominantAxis) != 0) {
    const auto dominant = std::max_element(values.begin(), values.end(),
                                           [](int a, int b) { return std::abs(a) < std::abs(b); });
    for (auto it = values.begin(); it != values.end(); ++it) {
      if (it != dominant) *it = 0;
    }
  }
  return values;
}

std::uint16_t MagellanDevice::reported_keys(std::uint16_t buttons) const {
  std::uint16_t keys = buttons & model_.buttons;
  if ((settings_.options & kMagellanOptionExtkey) == 0) {
    if ((keys & kPlusKey) != 0) keys |= kKey6;
    if ((keys & kMinusKey) != 0) keys |= kKey7;
    keys &= static_cast<std::uint16_t>(~(kPlusKey | kMinusKey));
  }
  return keys;
}

Micros MagellanDevice::min_period() const {
  return std::max<Micros>(magellan_period_ms(settings_.min_period_code) * kMillisecond,
                          kShortestPeriod);
}

Micros MagellanDevice::max_period() const {
  return std::max<Micros>(magellan_period_ms(settings_.max_period_code) * kMillisecond,
                          min_period());
}

std::optional<Micros> MagellanDevice::next_motion_due() const {
  if (!powered_) return std::nullopt;
  const Micros earliest =
      std::max(last_input_at_, last_motion_at_ ? *last_motion_at_ + min_period() : ready_at_);
  std::optional<Micros> due;
  if (data_query_at_) due = std::max(*data_query_at_, earliest);
  const bool three_d = (settings_.mode & (kMagellanModeTranslation | kMagellanModeRotation)) != 0;
  if (three_d) {
    const Values values = reported_values();
    std::optional<Micros> automatic;
    if (values != last_sent_) {
      automatic = earliest;
    } else if (values != Values{} && last_motion_at_) {
      automatic = *last_motion_at_ + max_period();
    }
    if (automatic && (!due || *automatic < *due)) due = automatic;
  }
  return due;
}

void MagellanDevice::send_motion(Micros at) {
  const Values values = reported_values();
  const bool compressed = (settings_.options & kMagellanOptionCompress) != 0;
  send_packet([&values, compressed](std::uint8_t* out, std::size_t capacity) {
    return compressed ? magellan_encode_compressed_motion(values.data(), out, capacity)
                      : magellan_encode_standard_motion(values.data(), out, capacity);
  });
  last_sent_ = values;
  last_motion_at_ = at;
  data_query_at_.reset();
}

std::unique_ptr<Device> make_magellan_device(std::string_view short_name) {
  for (const MagellanModelSpec& model : kModels) {
    if (model.short_name == short_name) return std::make_unique<MagellanDevice>(model);
  }
  return nullptr;
}

}  // namespace ballmouse::emulator
