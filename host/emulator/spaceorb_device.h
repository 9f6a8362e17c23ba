// The emulated SpaceOrb 360 (docs/protocols.md §3, §10), short name "spaceorb".
//
// Implemented:
// - an `R` banner a short delay after power-up, and at once after a self-reset;
// - `K` once a second and on every button change, its period field the time since the
//   previous `K` in 10 ms units;
// - `D` every pulse (33 ms after power-up) while the ball is pushed, with the button status, and
//   exactly one all-zero `D` when it comes to rest; no `D` at rest before it is first pushed;
// - `?` answered with `!1` and `!2`, `d` with a `D` now (at rest, one more zero packet), `n` and
//   `N` with an `N` packet, `P` sets the pulse (0 stops sensing);
// - the lone CR terminator once nothing else is queued (3.2), that is after every burst of
//   packets, so a banner or text line is complete without waiting for the next packet.
//
// Not emulated: applying the null region to the data (its scale is not documented, so it is only
// stored and reported), error packets, the time bytes take on the line. There is no flow
// control, no beeper and no reset command on this device. It needs no set-up, so after a
// self-reset it goes on sending as before.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "device.h"

namespace ballmouse::emulator {

class SpaceOrbDevice final : public Device {
 public:
  // Not documented for the SpaceOrb; well inside the prober's 1.5 s listen (8.4).
  static constexpr Micros kBannerDelay = 250 * kMillisecond;
  // 3.3: K packets at 1 Hz.
  static constexpr Micros kKeyInterval = kSecond;
  // The null region after power-up is not documented; this one is the emulator's choice.
  static constexpr std::uint8_t kPowerUpNullRegion = 0x10;

  // 3.3: the banner and information lines, without their headers.
  static constexpr std::string_view kBannerText =
      " Spaceball (R) V4.34 19-Oct-96 Copyright (C) 1996";
  static constexpr std::string_view kIdentityLine =
      "1 Spaceball (R) V4.34 19-Oct-96 Copyright (C) 1996";
  static constexpr std::string_view kRangeLine = "2 20.48N 0.5632Nm 8bit";

  std::string_view short_name() const override { return "spaceorb"; }
  Family family() const override { return Family::spaceorb; }
  LineSettings line_settings() const override { return LineSettings::spaceorb_8n1_dtr_rts; }

  void power_on(Micros now) override;
  void power_off(Micros now) override;
  void self_reset(Micros now) override;
  void receive(std::uint8_t byte, Micros now) override;
  void set_state(const PhysicalState& state, Micros now) override;
  void advance(Micros now) override;

 private:
  // Power-up defaults; the banner goes out at `banner_time`.
  void start(Micros banner_time);
  void send_banner(Micros now);
  void pulse(Micros now);
  void execute_command(Micros now);

  void send_ball();
  void send_keys(Micros now);
  void send_null_region();
  void send_text(std::uint8_t header, std::string_view text);
  void send_packet(const std::uint8_t* bytes, std::size_t length);
  // 3.2: the CR terminator goes out when the packets sent at one moment are done.
  void end_burst();

  bool moving() const;
  bool sensing() const { return period_ms_ != 0; }
  std::uint8_t status() const;

  bool powered_ = false;
  bool awake_ = false;  // the banner has gone out: commands are heard, packets flow
  Micros banner_due_ = 0;
  Micros last_key_ = 0;
  Micros next_key_ = 0;
  Micros next_pulse_ = 0;
  std::uint16_t period_ms_ = 0;
  std::uint8_t null_region_ = 0;
  bool burst_open_ = false;        // packets have gone out since the last CR terminator
  bool last_ball_moving_ = false;  // the last D was not all zero, so a zero D is owed at rest
  PhysicalState state_;
  std::string command_;  // header and data bytes of the command being received
};

}  // namespace ballmouse::emulator
