// The protocol side of the serial source, without I/O: protocol/serial_link.h (probing, init,
// decoding, the presence rule of docs/protocols.md §8.5) turned into PortActions and InputEvents.
//
// Motion and buttons are reported from the connected event on, once the init is done; malformed
// packets at most once a second, with the count of those not shown. A device that goes silent
// while moving is reported at rest after three of its data periods; one counted gone is reported
// disconnected, with whatever it held released, and probed for again.
//
// The caller (serial_source.cpp, or a test in simulated time) feeds received bytes to receive(),
// calls update() at least every tick(), and carries out the PortActions in order.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "host/input/source.h"
#include "protocol/serial_link.h"

namespace ballmouse::input {

struct PortAction {
  enum class Kind { set_line, send };
  Kind kind = Kind::send;
  LineSetting line = LineSetting::spaceball_8n1_xonxoff;  // set_line
  std::string bytes;                                      // send
};

class SerialSession {
 public:
  // `port` names the port in event texts. `compressed` asks a Magellan for the compressed data
  // format (docs/protocols.md §2.4), as a Turbo unit or a serial Spaceball 5000 prefers.
  SerialSession(std::string port, bool compressed);

  // The port has just been opened: forget any device and start probing.
  void start(Clock::time_point now);
  void receive(std::string_view bytes, Clock::time_point now, std::vector<InputEvent>& events);
  void update(Clock::time_point now, std::vector<PortAction>& actions,
              std::vector<InputEvent>& events);
  // The port failed under the session (`reason` from the OS): releases what was held and
  // reports the device disconnected.
  void port_lost(const std::string& reason, Clock::time_point now, std::vector<InputEvent>& events);

  // The host's LED (docs/bridge.md §4.4): Magellan LEDs or a Spaceball beep, as on the bridge.
  void set_host_led(bool on) { link_.set_host_led(on); }

  bool connected() const { return connected_; }
  // What the decoders know, for the bridge's mapping (protocol/bridge_mapping.h).
  Family family() const { return link_.family(); }
  Model model() const { return link_.model(); }
  // "Spaceball 4000FLX on /dev/ttyS0"; empty until a family is found.
  const std::string& device() const { return device_; }
  // The longest the caller may wait before the next update().
  std::chrono::milliseconds tick() const;

 private:
  void identify(const DeviceInfo& info);
  void handle(const Event& event, Clock::time_point now, std::vector<InputEvent>& events);
  void lose_device(const std::string& reason, Clock::time_point now,
                   std::vector<InputEvent>& events);
  InputEvent make_event(InputEvent::Kind kind, Clock::time_point now) const;

  std::string port_;
  bool compressed_;
  SerialLink link_;
  bool reported_not_found_ = false;
  DeviceInfo info_{};
  std::string device_;
  bool connected_ = false;
  std::array<std::int16_t, kAxisCount> axes_{};
  std::uint32_t buttons_ = 0;
  // Malformed packets are reported at most once a second (serial_session.cpp).
  bool malformed_reported_ = false;
  Clock::time_point last_malformed_report_{};
  std::uint32_t unreported_malformed_ = 0;
};

// "Spaceball 4000FLX", "Magellan/SpaceMouse", "SpaceOrb 360", ... for what the decoder knows.
std::string serial_device_label(const DeviceInfo& info);

}  // namespace ballmouse::input
