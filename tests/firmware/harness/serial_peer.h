// The vintage controller on the bridge's USART1 (docs/testing.md §5.3): one of the project's
// emulated devices (host/emulator), run in simulated time taken from the cycle counter. It hears
// every byte the firmware transmits, and its own output goes onto the RX line one byte per
// frame time, the way a controller sends at its full rate, under the UART model's flow control.
//
// Line timing follows the model, not the wire: a frame is 11 bit times (§5.3.3), and a byte the
// firmware writes to UDR1 reaches the device one frame after the write (§5.3.2).
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "board.h"
#include "host/emulator/device.h"
#include "host/emulator/script.h"

struct avr_uart_t;

namespace ballmouse::sim {

// A port pin of the ATmega32U4, e.g. {'D', 5}.
struct Pin {
  char port;
  int bit;
};

// The RS-232 control lines as the bridge's pin map wires them through the level shifter. The
// shifter inverts, so an asserted line is a low pin when active_low.
struct ControlLines {
  std::optional<Pin> dtr;  // bridge output
  std::optional<Pin> rts;  // bridge output; the Magellan's CTS
  std::optional<Pin> cts;  // bridge input; the device's RTS, asserted unless a test drops it
  bool active_low = true;
};

class SerialPeer {
 public:
  struct TimedByte {
    std::uint8_t byte;
    Cycles at;
  };

  SerialPeer(Board& board, ControlLines lines);

  // Puts a device on the cable, replacing the one there (which is dropped, powered or not). The
  // new device is unpowered until power_on().
  void plug(std::unique_ptr<emulator::Device> device);
  // The cable is pulled: nothing more passes either way, and the device loses power.
  void unplug();
  emulator::Device* device() { return device_.get(); }
  bool device_powered() const { return powered_; }

  // The device's own supply. A SpaceOrb draws its power from DTR and RTS
  // (docs/protocols.md §3.1): when the pin map gives both, it runs only while power_on() holds and
  // the bridge asserts both lines.
  void power_on();
  void power_off();
  // The device's RTS, the bridge's CTS: asserted from the start. A test drops it to model a
  // device that cannot take more, or a cable without the line; the level holds across resets.
  void set_device_rts(bool asserted);
  // Plays the script from now on (its times count from this moment).
  void play(std::vector<emulator::ScriptStep> script);
  // Sets the device's physical state now (for tests that steer it step by step).
  void set_state(const emulator::PhysicalState& state);

  // Bytes on the RX line that the device did not send (garbage, line noise), after what is
  // already waiting.
  void send_noise(std::string_view bytes);
  // A break on the line: once the byte on the wire is done, one 0x00 frame reaches the firmware
  // (the framing error that comes with it on silicon is not modelled), then nothing for
  // `duration`; what the device sends meanwhile is lost.
  void send_break(Cycles duration);

  // The UART model's frame at the firmware's current baud rate.
  Cycles frame_cycles() const;
  // The baud rate the firmware set (UBRR1, U2X1), 0 while the receiver is off.
  unsigned baud() const;
  // Two stop bits set in UCSR1C (the Magellan's 8N2).
  bool two_stop_bits() const;

  // Every byte the firmware transmitted, `at` its write to UDR1.
  const std::vector<TimedByte>& sent_by_bridge() const { return sent_by_bridge_; }
  // The bytes of the device itself that reached the firmware, in order (noise excluded), for
  // the reference decoder.
  const std::string& device_output() const { return device_output_; }
  // The bytes the firmware transmitted at or after `since`.
  std::string sent_text(Cycles since = 0) const;
  // The stop-bit time (RXC) of each byte of device_output().
  const std::vector<Cycles>& device_output_times() const { return device_output_times_; }

  // The emulator's clock: microseconds of simulated time.
  emulator::Micros device_time() const;
  // Whether the bridge drives DTR / RTS asserted (false when the pin map gives no such pin).
  bool dtr_asserted() const;
  bool rts_asserted() const;

 private:
  struct LineByte {
    std::uint8_t byte;
    bool from_device;
  };

  void drop_device_bytes();
  void service();
  void play_due_steps();
  void schedule_service(Cycles at);
  void take_device_output();
  void inject_next();
  void inject(const LineByte& byte);
  void on_bridge_byte(std::uint8_t byte);
  void follow_power_lines();
  void drive_device_rts();
  bool receiver_enabled() const;
  bool line_asserted(const std::optional<Pin>& pin) const;
  const struct avr_uart_t* uart() const;

  Board& board_;
  ControlLines lines_;
  std::unique_ptr<emulator::Device> device_;
  std::vector<emulator::ScriptStep> script_;
  std::size_t next_step_ = 0;
  emulator::PhysicalState state_;
  bool plugged_ = false;
  bool switched_on_ = false;
  bool powered_ = false;
  bool model_fifo_full_ = false;  // the UART model said XOFF
  bool device_rts_ = true;        // set_device_rts()
  Cycles line_free_at_ = 0;       // the earliest start bit of the next byte
  Cycles break_until_ = 0;
  Cycles service_at_ = 0;  // the service already scheduled, 0 for none
  std::deque<LineByte> waiting_;
  std::vector<TimedByte> sent_by_bridge_;
  std::string device_output_;
  std::vector<Cycles> device_output_times_;
};

}  // namespace ballmouse::sim
