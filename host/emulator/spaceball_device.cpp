#include "spaceball_device.h"

#include <algorithm>
#include <array>
#include <optional>
#include <string>

#include "protocol/spaceball_wire.h"

namespace ballmouse::emulator {

namespace {

// What tells the emulated models apart. The `flx` firmware is the 4000's; the others speak
// alpha-3 (docs/protocols.md §1.4, §1.6).
struct Profile {
  std::string_view short_name;
  bool flx;
  Micros start_up_delay;  // 1.5
  std::string_view firmware_banner;
  std::string_view model_reply;    // answer to `hm`
  std::string_view version_reply;  // answer to `hv` (and `h`)
  bool right_sets_pick;            // 1.7: the 3003 Right button also sets the pick bit
};

// 1.8: the 4000's own banner shows 2.42, which is also a 2003 firmware; only its replies tell.
constexpr Profile k4000Flx = {
    "4000flx",
    true,
    2 * kSecond,
    "@2 Firmware version 2.42 created on 24-Oct-1997",
    "HvFirmware version 2.42 created on 24-Oct-1997",
    "HvFirmware version 2.42 created on 24-Oct-1997",
    false,
};
constexpr Profile k3003C = {
    "3003",    false,
    kSecond,   "@2 Firmware version 2.63 created on 19-Mar-96",
    "Hm3003C", "HvV2.63 19-Mar-96",
    true,
};
constexpr Profile k2003C = {
    "2003",    false,
    kSecond,   "@2 Firmware version 2.15 created on 02-Jun-93",
    "Hm2003C", "HvV2.15 02-Jun-93",
    false,
};

// 1.1: XOFF from the host is obeyed for at most this long unless `C` sets another time-out.
constexpr Micros kDefaultXoffTimeout = 1500 * kMillisecond;
// 1.1: input beyond 15 characters gets an XOFF each; 4 more fit, then the buffer overflows.
constexpr std::size_t kInputCapacity = kSpaceballMaxCommandLength + 4;
// 1.5: the defaults `PW\@h` and `dDdE`.
constexpr Micros kDefaultMaxPulse = 1500 * kMillisecond;
constexpr Micros kDefaultMinPulse = 40 * kMillisecond;
constexpr std::string_view kPowerUpBeeps = "dDdE";
// 1.6: the beep queue holds what one `B` command can carry.
constexpr std::size_t kBeepQueueCapacity = 15;
// Not documented: the factory null region, as its `N` character.
constexpr char kFactoryNullRegion = 'H';

// 1.7, 6: mask bits in the decoder's `K` numbering.
constexpr std::uint16_t kPickBit = 1u << 7;
constexpr std::uint16_t k3003RightBit = 1u << 10;
constexpr std::uint16_t kFlxKButtons = 0x00FF;  // the 4000's `K` carries buttons 1–8

// 1.4 (b): the 4000's error bits, En at bit n-1 of the upper/lower pair.
constexpr std::uint16_t kFlxReceiveOverflow = 1u << 4;      // E5
constexpr std::uint16_t kFlxCommandUnrecognised = 1u << 9;  // E10
// 1.4 (a): alpha-3 code letters.
constexpr char kAlpha3ReceiveOverflow = 'E';
constexpr char kAlpha3BeeperOverflow = 'G';

enum class ResetCause { power_on, software, watchdog };

std::string_view cause_text(ResetCause cause) {
  switch (cause) {
    case ResetCause::power_on:
      return "poweron";
    case ResetCause::software:
      return "software";
    case ResetCause::watchdog:
      return "watchdog";
  }
  return "hardware";
}

std::string hex(unsigned value, int digits) {
  static constexpr char kDigits[] = "0123456789ABCDEF";
  std::string text(static_cast<std::size_t>(digits), '0');
  for (int i = digits - 1; i >= 0; --i, value >>= 4)
    text[static_cast<std::size_t>(i)] = kDigits[value & 0xF];
  return text;
}

std::optional<unsigned> parse_hex(std::string_view text) {
  unsigned value = 0;
  for (const char c : text) {
    const int digit = c >= '0' && c <= '9'   ? c - '0'
                      : c >= 'A' && c <= 'F' ? c - 'A' + 10
                      : c >= 'a' && c <= 'f' ? c - 'a' + 10
                                             : -1;
    if (digit < 0) return std::nullopt;
    value = value * 16 + static_cast<unsigned>(digit);
  }
  return value;
}

char mode_letter(SpaceballCommMode mode) {
  switch (mode) {
    case SpaceballCommMode::binary:
      return 'B';
    case SpaceballCommMode::binary_crlf:
      return 'b';
    case SpaceballCommMode::printable:
      return 'P';
    case SpaceballCommMode::printable_crlf:
      return 'p';
  }
  return 'B';
}

std::optional<SpaceballCommMode> mode_from_letter(char letter) {
  switch (letter) {
    case 'B':
      return SpaceballCommMode::binary;
    case 'b':
      return SpaceballCommMode::binary_crlf;
    case 'P':
      return SpaceballCommMode::printable;
    case 'p':
      return SpaceballCommMode::printable_crlf;
    default:
      return std::nullopt;
  }
}

// 1.6: a 12-bit millisecond value as two 6-bit characters, high first.
Micros pulse_from(char high, char low) {
  const auto value = spaceball_six_bit_value(static_cast<std::uint8_t>(high)) * 64 +
                     spaceball_six_bit_value(static_cast<std::uint8_t>(low));
  return value * kMillisecond;
}

std::string pulse_text(Micros pulse) {
  const auto ms = static_cast<unsigned>(pulse / kMillisecond);
  return {static_cast<char>(spaceball_six_bit_char(static_cast<std::uint8_t>(ms >> 6))),
          static_cast<char>(spaceball_six_bit_char(static_cast<std::uint8_t>(ms)))};
}

// What every reset restores (1.5).
struct Settings {
  SpaceballCommMode comm_mode = SpaceballCommMode::binary;
  Micros xoff_timeout = kDefaultXoffTimeout;
  bool motion_enabled = false;
  Micros max_pulse = kDefaultMaxPulse;
  Micros min_pulse = kDefaultMinPulse;
  char null_region = kFactoryNullRegion;
  bool cubic = false;
  bool auto_zero = false;
  std::string beep_queue{kPowerUpBeeps};
};

// The 4000's auto-zero parameters live in EEPROM: `Aooooww` takes effect at the next reset.
struct AutoZeroParameters {
  unsigned period_ms = 0x2710;
  unsigned window = 0x06;
};

using Raw = std::array<std::int16_t, kAxisCount>;

class SpaceballDevice final : public Device {
 public:
  SpaceballDevice(const Profile& profile, bool left_handed)
      : profile_(profile), right_handed_(!left_handed) {}

  std::string_view short_name() const override { return profile_.short_name; }
  Family family() const override { return Family::spaceball; }
  LineSettings line_settings() const override { return LineSettings::spaceball_8n1_xonxoff; }

  void power_on(Micros now) override;
  void power_off(Micros now) override;
  void self_reset(Micros now) override;
  void receive(std::uint8_t byte, Micros now) override;
  void set_state(const PhysicalState& state, Micros now) override;
  void advance(Micros now) override;

 private:
  enum class Power { off, starting, on };

  void start_up(ResetCause cause, Micros now);
  void take_character(std::uint8_t byte, Micros now);
  void execute(const std::string& command, Micros now);
  void execute_flx_only(const std::string& command);
  void execute_help(const std::string& command);
  void set_ball_mode(const std::string& command, Micros now);
  void set_communications_mode(const std::string& command);
  void set_pulse(const std::string& command);
  void queue_beeps(std::string_view sequence, Micros now);
  void set_auto_zero(const std::string& command);
  void reject(const std::string& command);
  void send_device_error(std::uint16_t flx_bits, char alpha3_code);

  void emit(std::string_view bytes);
  void emit_packet(std::string_view packet);
  void emit_packet(std::uint8_t header, const std::uint8_t* payload, std::size_t length);
  void release_output();
  void send_buttons();
  void send_descriptor();
  void send_zero_data();
  void send_motion(Micros at);
  std::optional<Micros> next_motion_at() const;
  void play_beeps(Micros now);

  const Profile& profile_;
  const bool right_handed_;
  AutoZeroParameters eeprom_;
  AutoZeroParameters pending_eeprom_;

  Power power_ = Power::off;
  Micros banner_at_ = 0;
  Settings settings_;

  // Host flow control (1.1).
  bool held_ = false;
  Micros held_since_ = 0;
  std::string held_output_;

  std::string command_;
  bool overflowed_ = false;

  PhysicalState state_;
  Micros raw_changed_at_ = 0;
  std::uint16_t buttons_sent_ = 0;

  Raw last_sent_raw_{};
  Micros last_motion_at_ = 0;
  Micros motion_enabled_at_ = 0;
  bool motion_requested_ = false;
  Micros motion_requested_at_ = 0;
  bool null_motion_owed_ = false;  // 1.6: the 4000's one null `D` after `M` after power-up

  Micros beep_started_at_ = 0;
};

void SpaceballDevice::power_on(Micros now) {
  if (power_ != Power::off) return;
  power_ = Power::starting;
  banner_at_ = now + profile_.start_up_delay;
}

void SpaceballDevice::power_off(Micros) {
  power_ = Power::off;
  held_ = false;
  held_output_.clear();
  command_.clear();
}

void SpaceballDevice::self_reset(Micros now) {
  advance(now);
  if (power_ == Power::on) start_up(ResetCause::watchdog, now);
}

// 1.5: defaults, then XON and CR (alpha-3 adds LF) and the two banner lines. No `D` follows
// until a mode command.
void SpaceballDevice::start_up(ResetCause cause, Micros now) {
  power_ = Power::on;
  eeprom_ = pending_eeprom_;
  settings_ = Settings{};
  held_ = false;
  held_output_.clear();
  command_.clear();
  overflowed_ = false;
  last_sent_raw_ = {};
  last_motion_at_ = now;
  motion_requested_ = false;
  null_motion_owed_ = profile_.flx;
  buttons_sent_ = state_.buttons;
  beep_started_at_ = now;

  emit(profile_.flx ? "\x11\r" : "\x11\r\n");
  emit_packet("@1 Spaceball alive and well after a " + std::string(cause_text(cause)) + " reset.");
  emit_packet(profile_.firmware_banner);
}

void SpaceballDevice::receive(std::uint8_t byte, Micros now) {
  advance(now);
  // 8.4: a ball that is still starting up ignores what it is sent.
  if (power_ != Power::on) return;
  if (byte == kSpaceballXoff) {
    held_ = true;
    held_since_ = now;
  } else if (byte == kSpaceballXon) {
    release_output();
  } else {
    take_character(byte, now);
  }
  advance(now);  // what the command made due goes out now
}

void SpaceballDevice::take_character(std::uint8_t byte, Micros now) {
  if (byte == kSpaceballCr) {
    const std::string command = std::exchange(command_, {});
    if (!std::exchange(overflowed_, false)) execute(command, now);
    return;
  }
  if (overflowed_) return;
  if (command_.size() == kInputCapacity) {
    overflowed_ = true;
    send_device_error(kFlxReceiveOverflow, kAlpha3ReceiveOverflow);
    return;
  }
  command_ += static_cast<char>(byte);
  // 1.1: flow control bytes go out at once, past anything the host is holding back.
  if (command_.size() > kSpaceballMaxCommandLength) send("\x13");
}

void SpaceballDevice::execute(const std::string& command, Micros now) {
  if (command.empty()) return;
  switch (command[0]) {
    case '@':
      // 1.6: the 4000 reads only the header byte.
      if (!profile_.flx && command != "@RESET") return reject(command);
      send("\x13");
      start_up(ResetCause::software, now);
      return;
    case 'C':
      return set_communications_mode(command);
    case 'c':
      return emit_packet(std::string("C") + mode_letter(settings_.comm_mode));
    case 'M':
      return set_ball_mode(command, now);
    case 'd':
      motion_requested_ = true;
      motion_requested_at_ = now;
      return;
    case 'P':
      return set_pulse(command);
    case 'p':
      return emit_packet("P" + pulse_text(settings_.max_pulse) + pulse_text(settings_.min_pulse));
    case 'F':
      if (command.size() != 3 || std::string_view("TRB").find(command[1]) == std::string::npos) {
        return reject(command);
      }
      return emit_packet(command);
    case 'N':
      // 1.6: only the three-character form is applied; the old `NT` is just echoed.
      if (command.size() == 3) settings_.null_region = command[1];
      if (command.size() != 2 && command.size() != 3) return reject(command);
      return emit_packet(command);
    case 'n':
      return emit_packet(std::string("N") + settings_.null_region + "!");
    case 'Z':
      if (profile_.flx) send_zero_data();
      return;
    case 'z':
      return send_zero_data();
    case 'B':
      if (command.size() == 1) return emit_packet("B" + settings_.beep_queue);
      return queue_beeps(std::string_view(command).substr(1), now);
    case 'k':
      return send_buttons();
    case 'h':
      return execute_help(command);
    case '%':
      // 1.4: alpha-3 echoes with the `%` replaced by a space; the 4000 unchanged.
      return emit_packet(profile_.flx ? command : " " + command.substr(1));
    case ' ':
    case '\t':
      return;  // 1.6: ignored
    default:
      return execute_flx_only(command);
  }
}

void SpaceballDevice::execute_flx_only(const std::string& command) {
  if (!profile_.flx) return reject(command);
  switch (command[0]) {
    case '-':
      settings_.motion_enabled = false;
      return emit_packet("-");
    case 'S':
      return emit_packet("S");
    case 'Y':
      if (command != "YS" && command != "YC") return reject(command);
      settings_.cubic = command == "YC";
      return emit_packet(command);
    case '"':
      return send_descriptor();
    case 'A':
      return set_auto_zero(command);
    default:
      return reject(command);
  }
}

void SpaceballDevice::execute_help(const std::string& command) {
  if (profile_.flx) return emit_packet(profile_.version_reply);  // 1.4: `h` or `hm`
  if (command == "hm") return emit_packet(profile_.model_reply);
  if (command == "h" || command == "hv") return emit_packet(profile_.version_reply);
  reject(command);
}

// 1.6: the 4000 needs only `M` and, as with `@`, ignores what follows the header (so the
// `MSSV` that spacenavd sends every Spaceball works too); alpha-3 needs `M<t>[r]…`, t and r in
// N, S, X, and turns motion off with `MNN`.
void SpaceballDevice::set_ball_mode(const std::string& command, Micros now) {
  bool enable = true;
  if (!profile_.flx) {
    const std::string_view modes = std::string_view(command).substr(1, 2);
    if (modes.empty() || modes.find_first_not_of("NSX") != std::string_view::npos) {
      return reject(command);
    }
    enable = modes.find_first_not_of('N') != std::string_view::npos;
  }
  if (enable && !settings_.motion_enabled) motion_enabled_at_ = now;
  settings_.motion_enabled = enable;
  emit_packet(profile_.flx ? std::string("M") : command);
}

// 1.6: `C` + B, b, P or p, and an optional XOFF time-out in 0.1 s (top 2 bits ignored).
void SpaceballDevice::set_communications_mode(const std::string& command) {
  const auto mode = command.size() >= 2 ? mode_from_letter(command[1]) : std::nullopt;
  if (!mode || command.size() > 3) return reject(command);
  emit_packet(command);  // acknowledged in the old mode; the new one starts after it
  settings_.comm_mode = *mode;
  if (command.size() == 3) settings_.xoff_timeout = (command[2] & 0x3F) * 100 * kMillisecond;
}

void SpaceballDevice::set_pulse(const std::string& command) {
  if (command.size() != 5) return reject(command);
  // A zero interval would ask for endless packets; the ball's timer ticks in milliseconds.
  settings_.max_pulse = std::max(pulse_from(command[1], command[2]), kMillisecond);
  settings_.min_pulse = std::max(pulse_from(command[3], command[4]), kMillisecond);
  emit_packet(command);
}

// 1.6: `@` clears the queue; the alpha-3 reports a full queue as error G.
void SpaceballDevice::queue_beeps(std::string_view sequence, Micros now) {
  if (settings_.beep_queue.empty()) beep_started_at_ = now;
  bool overflow = false;
  for (const char beep : sequence) {
    if (beep == '@') {
      settings_.beep_queue.clear();
    } else if (settings_.beep_queue.size() < kBeepQueueCapacity) {
      settings_.beep_queue += beep;
    } else {
      overflow = true;
    }
  }
  if (overflow && !profile_.flx) emit_packet(std::string("E") + kAlpha3BeeperOverflow);
}

// 1.6: `A E` / `A D` switch auto-rezero and answer `a<period><window><E|D>`; `Aooooww` stores
// new parameters for the next reset.
void SpaceballDevice::set_auto_zero(const std::string& command) {
  const std::string_view arguments = std::string_view(command).substr(1);
  if (arguments == "E" || arguments == " E" || arguments == "D" || arguments == " D") {
    settings_.auto_zero = arguments.back() == 'E';
    return emit_packet("a" + hex(eeprom_.period_ms, 4) + hex(eeprom_.window, 2) +
                       (settings_.auto_zero ? "E" : "D"));
  }
  const auto period = arguments.size() == 6 ? parse_hex(arguments.substr(0, 4)) : std::nullopt;
  const auto window = arguments.size() == 6 ? parse_hex(arguments.substr(4)) : std::nullopt;
  if (!period || !window) return reject(command);
  pending_eeprom_ = AutoZeroParameters{*period, *window};
  emit_packet(command);
}

// The 4000 reports E10 "command unrecognised"; alpha-3 balls answer `?` (1.4).
void SpaceballDevice::reject(const std::string& command) {
  if (profile_.flx) return send_device_error(kFlxCommandUnrecognised, 0);
  emit_packet("?" + command);
}

void SpaceballDevice::send_device_error(std::uint16_t flx_bits, char alpha3_code) {
  if (!profile_.flx) return emit_packet(std::string("E") + alpha3_code);
  // 1.4 (b): upper 0 1 0 0 0 E10 E9 E8, lower 0 1 E6 E5 E4 E3 E2 E1.
  const std::uint8_t payload[] = {static_cast<std::uint8_t>(0x40 | ((flx_bits >> 7) & 0x07)),
                                  static_cast<std::uint8_t>(0x40 | (flx_bits & 0x3F))};
  emit_packet('E', payload, sizeof payload);
}

void SpaceballDevice::emit(std::string_view bytes) {
  if (held_) {
    held_output_.append(bytes);
  } else {
    send(bytes);
  }
}

void SpaceballDevice::emit_packet(std::string_view packet) {
  emit_packet(static_cast<std::uint8_t>(packet[0]),
              reinterpret_cast<const std::uint8_t*>(packet.data() + 1), packet.size() - 1);
}

void SpaceballDevice::emit_packet(std::uint8_t header, const std::uint8_t* payload,
                                  std::size_t length) {
  std::array<std::uint8_t, 4 * kSpaceballMaxPacketLength> packet;
  const std::size_t size = spaceball_encode_packet(header, payload, length, settings_.comm_mode,
                                                   packet.data(), packet.size());
  emit(std::string_view(reinterpret_cast<const char*>(packet.data()), size));
}

void SpaceballDevice::release_output() {
  held_ = false;
  send(std::exchange(held_output_, {}));
}

// 1.4: `K` on every change and for `k`; the 4000 sends its `.` packet as well.
void SpaceballDevice::send_buttons() {
  std::uint8_t b1 = 0;
  std::uint8_t b2 = 0;
  std::uint16_t k_mask = state_.buttons;
  if (profile_.flx) {
    k_mask &= kFlxKButtons;
  } else if (profile_.right_sets_pick && (k_mask & k3003RightBit)) {
    k_mask |= kPickBit;
  }
  spaceball_k_bytes(k_mask, b1, b2);
  const std::uint8_t k_payload[] = {b1, b2};
  emit_packet('K', k_payload, sizeof k_payload);
  if (profile_.flx) {
    spaceball_dot_bytes(state_.buttons, right_handed_, b1, b2);
    const std::uint8_t dot_payload[] = {b1, b2};
    emit_packet('.', dot_payload, sizeof dot_payload);
  }
  buttons_sent_ = state_.buttons;
}

// 1.4: the four `"` lines; `"2` is `B:BB H PnP:p Az:a Sns:s OOOO WW`.
void SpaceballDevice::send_descriptor() {
  emit_packet("\"1 Spaceball 4000 FLX");
  emit_packet(std::string("\"2 B:12 ") + (right_handed_ ? 'R' : 'L') + " PnP:0 Az:" +
              (settings_.auto_zero ? '1' : '0') + " Sns:" + (settings_.cubic ? 'C' : 'S') + " " +
              hex(eeprom_.period_ms, 4) + " " + hex(eeprom_.window, 2));
  emit_packet("\"3 V2.42 created on Oct-24-1997");
  emit_packet("\"4 Copyright(C) 1997 Spacetec IMC Corporation");
}

// 1.4: the format of the zero data is not documented; the 4000 answers with twelve zeros.
void SpaceballDevice::send_zero_data() {
  const std::array<std::uint8_t, 12> zeros{};
  emit_packet('Z', zeros.data(), zeros.size());
}

// 1.4, 10: `D` only with the mode on (or for `d`), never sooner than MinPulse after the last;
// while the ball is held, at least every MaxPulse; exactly one all-zero `D` at release.
std::optional<Micros> SpaceballDevice::next_motion_at() const {
  const Micros earliest = last_motion_at_ + settings_.min_pulse;
  if (motion_requested_) return std::max(earliest, motion_requested_at_);
  if (!settings_.motion_enabled) return std::nullopt;
  const Micros enabled = std::max(earliest, motion_enabled_at_);
  if (null_motion_owed_) return enabled;
  if (state_.raw != last_sent_raw_) return std::max(enabled, raw_changed_at_);
  if (state_.raw == Raw{}) return std::nullopt;
  return std::max(enabled, last_motion_at_ + std::max(settings_.max_pulse, settings_.min_pulse));
}

void SpaceballDevice::send_motion(Micros at) {
  // 1.4: the period since the previous `D`, in 1/16 ms, as an unsigned 16-bit value.
  const Micros sixteenths = (at - last_motion_at_) * 16 / kMillisecond;
  std::array<std::uint8_t, kSpaceballMotionLength - 1> payload;
  spaceball_write_uint16(static_cast<std::uint16_t>(std::min<Micros>(sixteenths, 0xFFFF)),
                         payload.data());
  for (int i = 0; i < kAxisCount; ++i) {
    spaceball_write_uint16(static_cast<std::uint16_t>(state_.raw[static_cast<std::size_t>(i)]),
                           payload.data() + 2 + 2 * i);
  }
  emit_packet('D', payload.data(), payload.size());
  last_sent_raw_ = state_.raw;
  last_motion_at_ = at;
  motion_requested_ = false;
  null_motion_owed_ = false;
}

// 1.6: each character sounds or pauses for (c & 1F)/30 s; a `` ` `` reaching the head of the
// queue makes the ball send `B`.
void SpaceballDevice::play_beeps(Micros now) {
  std::string& queue = settings_.beep_queue;
  while (!queue.empty()) {
    if (queue.front() == '`') {
      queue.erase(0, 1);
      emit_packet("B");
      continue;
    }
    const Micros duration = (queue.front() & 0x1F) * kSecond / 30;
    if (now < beep_started_at_ + duration) return;
    beep_started_at_ += duration;
    queue.erase(0, 1);
  }
}

void SpaceballDevice::advance(Micros now) {
  if (power_ == Power::off) return;
  if (power_ == Power::starting) {
    if (now < banner_at_) return;
    start_up(ResetCause::power_on, banner_at_);
  }
  if (held_ && settings_.xoff_timeout > 0 && now >= held_since_ + settings_.xoff_timeout) {
    release_output();
  }
  play_beeps(now);
  for (auto due = next_motion_at(); due && *due <= now; due = next_motion_at()) {
    send_motion(*due);
  }
}

void SpaceballDevice::set_state(const PhysicalState& state, Micros now) {
  advance(now);
  if (state.raw != state_.raw) raw_changed_at_ = now;
  state_ = state;
  if (power_ == Power::on && state_.buttons != buttons_sent_) send_buttons();
  advance(now);  // a change after MinPulse goes out at once
}

}  // namespace

std::unique_ptr<Device> make_spaceball_device(const SpaceballOptions& options) {
  switch (options.model) {
    case SpaceballModel::sb2003c:
      return std::make_unique<SpaceballDevice>(k2003C, false);
    case SpaceballModel::sb3003c:
      return std::make_unique<SpaceballDevice>(k3003C, false);
    case SpaceballModel::sb4000flx:
      return std::make_unique<SpaceballDevice>(k4000Flx, options.left_handed);
  }
  return nullptr;
}

std::unique_ptr<Device> make_spaceball_device(std::string_view short_name) {
  for (const Profile* profile : {&k2003C, &k3003C, &k4000Flx}) {
    if (profile->short_name == short_name)
      return std::make_unique<SpaceballDevice>(*profile, false);
  }
  return nullptr;
}

}  // namespace ballmouse::emulator
