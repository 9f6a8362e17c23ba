// One interface for every input: a HID 6-DOF device through hidapi, a serial device through
// libserialport, spacenavd through libspnav, or a recorded event log. A source yields motion,
// button and device events with timestamps; poll() never blocks and wait() blocks at most its
// timeout, so a program's loop never busy-waits.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "button_set.h"
#include "protocol/event.h"

namespace ballmouse::input {

using Clock = std::chrono::steady_clock;

struct InputEvent {
  enum class Kind {
    motion,     // axes: canonical frame (docs/protocols.md §5), device units
    buttons,    // buttons: the whole set held now
    connected,  // a device appeared (or reappeared); device and message describe it
    disconnected,
    error,  // something the user should see; message says what, naming the source and path
  };

  Kind kind = Kind::motion;
  Clock::time_point time;  // when it arrived
  std::array<std::int16_t, kAxisCount> axes{};
  // motion: the device's own time since its previous motion packet, where it measures one (the
  // Spaceball's `D` period field); else the time between arrivals is all there is.
  std::optional<std::chrono::nanoseconds> period;
  ButtonSet buttons;    // 1..256: a serial device's mask (ButtonSet::from_mask), a HID's keys
  std::string device;   // e.g. "Spaceball 4000FLX on /dev/ttyUSB0", "256f:c631 /dev/hidraw3"
  std::string message;  // connected/disconnected/error text
};

class Source {
 public:
  virtual ~Source() = default;

  // Human-readable, naming the kind of source and its path or port.
  virtual std::string describe() const = 0;

  // Appends what is pending without blocking. Returns false once the source has ended for
  // good (a replay that reached its end); a device that went away is not an end: the source
  // reports it and reconnects by itself.
  virtual bool poll(std::vector<InputEvent>& out) = 0;

  // As poll(), but waits up to `timeout` for at least one event.
  virtual bool wait(std::vector<InputEvent>& out, std::chrono::milliseconds timeout) = 0;
};

}  // namespace ballmouse::input
