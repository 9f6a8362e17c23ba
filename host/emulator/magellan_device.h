// Emulated devices of the Magellan family (docs/protocols.md §2, §10): every packet is built with
// protocol/magellan_wire.h.
//
// Models (make_magellan_device):
//   magellan        SpaceMouse Plus XT, `v  MAGELLAN  Version 5.79 ...`, 11 keys, standard format.
//   magellan-turbo  A Magellan that sends the compressed format by default at 9600 (8.4),
//                   `v MAGELLAN Version 5.49 ...`, 11 keys; `c` still switches the format.
//   spaceball5000   The serial Spaceball 5000, `v SPACEBALL Version 8.20 3Dconnexion`, 12 keys,
//                   compressed format by default.
//
// Implemented (2.3, 10):
//   [x] Fixed command lengths: characters collect until a CR; a command that is complete is
//       executed and echoed, one cut short by the CR gets no reply (the device was still waiting
//       for characters, and the CR ends it: why the init starts with a CR, 2.7); a command without
//       its CR does nothing yet.
//   [x] e1 for an unknown command letter, for an argument that is not a nibble character (2.2)
//       and for a character past the command's fixed length, naming that byte.
//   [x] Echoes of m c p q n l (with the values as set), b and f (the letter only), z; queries mQ
//       cQ pQ qQ nQ lQ; kQ gives `k`; vQ gives the model's version text.
//   [x] `d` only in 3D mode (m with translation or rotation set, also via c); switched-off
//       translation or rotation reads zero; the dominant-axis bit keeps only the largest value.
//   [x] Standard or compressed `d` per the compress bit of `c`; compressed values saturate to
//       -2048..2047 and standard ones are sent in full.
//   [x] A `d` as soon as the values change (no sooner than the min period after the last one),
//       again when the max period expires while they are non-zero, and exactly one all-zero `d`
//       when they return to zero. Periods per `p`, never below 40 ms; max is at least min.
//   [x] dQ answered once the min period has expired, in any mode; a second dQ while one is
//       pending is ignored.
//   [x] z: the current position becomes the rest position and nothing is sent until it moves.
//   [x] `k` on every key change. PhysicalState.buttons uses the mask numbering of section 6 as
//       the device sends it with extkey on (`+` = bit 9, `-` = bit 10); with extkey off (the
//       power-up default) the device reports `+` as key 6 (bit 5) and `-` as key 7 (bit 6),
//       ORed with those keys. Buttons the model lacks are never reported.
//
// Decisions where the document is silent:
//   - Power-up and self-reset: the device listens after kStartupDelay and sends nothing unasked;
//     bytes received before are lost. Settings return to the defaults: mode 0 (no `d` until m),
//     compress per model, extkey off, period codes ?B (320 / 60 ms, the manual's example),
//     sensitivity 00, null radius 8, LEDs off, rest position = zero.
//   - q and n are stored, echoed and queried, but do not reshape the values: PhysicalState.raw
//     is already the device's output.
//
// Not implemented: RTS/CTS (the Device interface carries no modem lines) and the optional
// corruption when more than five bytes arrive with CTS de-asserted.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "device.h"

namespace ballmouse::emulator {

struct MagellanModelSpec {
  std::string_view short_name;
  std::string_view version_text;  // the `v` packet's payload, after the header
  bool compressed_by_default;
  std::uint16_t buttons;  // the keys the model has, mask numbering with extkey on
};

class MagellanDevice final : public Device {
 public:
  static constexpr Micros kStartupDelay = 500 * kMillisecond;

  explicit MagellanDevice(const MagellanModelSpec& model);

  std::string_view short_name() const override { return model_.short_name; }
  Family family() const override { return Family::magellan; }
  LineSettings line_settings() const override { return LineSettings::magellan_8n2_rtscts; }

  void power_on(Micros now) override;
  void power_off(Micros now) override;
  void self_reset(Micros now) override;

  void receive(std::uint8_t byte, Micros now) override;
  void set_state(const PhysicalState& state, Micros now) override;
  void advance(Micros now) override;

 private:
  using Values = std::array<std::int16_t, kAxisCount>;

  struct Settings {
    std::uint8_t mode = 0;
    std::uint8_t options = 0;
    std::uint8_t max_period_code = 15;
    std::uint8_t min_period_code = 2;
    std::uint8_t sensitivity_translation = 0;
    std::uint8_t sensitivity_rotation = 0;
    std::uint8_t null_radius = 8;
    std::uint8_t leds = 0;
  };

  void restart(Micros now);
  bool listening(Micros now) const { return powered_ && now >= ready_at_; }

  void execute_command();
  void apply_setting(char letter, const std::uint8_t* nibbles);
  void answer_query(char letter);
  void send_illegal_command(char byte);

  Values reported_values() const;
  std::uint16_t reported_keys(std::uint16_t buttons) const;
  Micros min_period() const;
  Micros max_period() const;
  std::optional<Micros> next_motion_due() const;
  void send_motion(Micros at);

  template <typename Encoder>
  void send_packet(Encoder encode);

  MagellanModelSpec model_;
  bool powered_ = false;
  Micros ready_at_ = 0;
  Settings settings_;
  std::string command_;
  PhysicalState state_;
  Values rest_position_{};
  Values last_sent_{};
  std::optional<Micros> last_motion_at_;
  std::optional<Micros> data_query_at_;
  Micros last_input_at_ = 0;
};

}  // namespace ballmouse::emulator
