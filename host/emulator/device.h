// A virtual serial 6-DOF device, as seen from its serial port: bytes in from the host, bytes out
// to the host, and the physical state of the ball or cap that a script or generator sets.
//
// Time is passed in explicitly (microseconds since an arbitrary start), so the same device runs
// in real time behind a pty and in simulated time inside tests.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "protocol/event.h"

namespace ballmouse::emulator {

using Micros = std::int64_t;

constexpr Micros kMillisecond = 1000;
constexpr Micros kSecond = 1000 * kMillisecond;

// What the user does with the device. raw is in wire order and in the device's own units (the
// values the decoder reports as "raw"); buttons use the decoder's mask numbering
// (docs/protocols.md §6) for this family.
struct PhysicalState {
  std::array<std::int16_t, kAxisCount> raw{};
  std::uint16_t buttons = 0;

  bool operator==(const PhysicalState&) const = default;
};

enum class LineSettings { spaceball_8n1_xonxoff, magellan_8n2_rtscts, spaceorb_8n1_dtr_rts };

class Device {
 public:
  virtual ~Device() = default;

  virtual std::string_view short_name() const = 0;  // "4000flx", "magellan-turbo", ...
  virtual Family family() const = 0;
  virtual LineSettings line_settings() const = 0;

  // Power applied at `now`: the device starts its power-up sequence (banner after its delay).
  virtual void power_on(Micros now) = 0;
  // Power removed: the device forgets its state and sends nothing until power_on.
  virtual void power_off(Micros now) = 0;
  // The device resets by itself (watchdog, brown-out): banner, then silent until re-initialised.
  virtual void self_reset(Micros now) = 0;

  virtual void receive(std::uint8_t byte, Micros now) = 0;
  virtual void set_state(const PhysicalState& state, Micros now) = 0;
  // Time has reached `now`: queue every packet that is due by then.
  virtual void advance(Micros now) = 0;

  // Removes and returns the bytes the device has sent since the last call, in order. A device
  // that is flow-controlled (XOFF) keeps its bytes until it may send again.
  std::string take_output() { return std::exchange(output_, {}); }

 protected:
  void send(std::string_view bytes) { output_.append(bytes); }

 private:
  std::string output_;
};

// Short names: 4000flx, 3003, 2003, magellan, magellan-turbo, spaceball5000, spaceorb (the
// table of device_factory.cpp). Returns null for an unknown name.
std::unique_ptr<Device> make_device(std::string_view short_name);
std::vector<std::string> device_short_names();
// A host that knows the unit asks it for the compressed data format (docs/protocols.md §2.4).
bool prefers_compressed(std::string_view short_name);

// Each family file provides its own factory; they return null for a name not theirs.
std::unique_ptr<Device> make_spaceball_device(std::string_view short_name);
std::unique_ptr<Device> make_magellan_device(std::string_view short_name);
std::unique_ptr<Device> make_spaceorb_device(std::string_view short_name);

}  // namespace ballmouse::emulator
