// The protocol side of the serial source, without I/O: finds the family on a freshly opened
// port (protocol/prober.h, docs/protocols.md §8.4), brings the device up and keeps it there
// (protocol/initializer.h: re-init after a reset banner, the 4000's mode refresh), decodes with
// the family's decoder, and turns the decoder's events into InputEvents.
//
// Motion and buttons are reported from the connected event on, once the init is done.
//
// Keep-alive: a Spaceball or Magellan at rest is silent, so after 3 s without a byte the session
// asks the device something harmless (Spaceball `k`, Magellan `mQ`, SpaceOrb `?`). A device that
// does not answer within 1 s is gone: the session reports it disconnected and probes again,
// backing off as the prober says. A Magellan whose answer shows it has left 3D mode reset itself
// silently and is initialised again.
//
// The caller (serial_source.cpp, or a test in simulated time) feeds received bytes to receive(),
// calls update() at least every tick(), and carries out the PortActions in order.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "host/input/source.h"
#include "protocol/initializer.h"
#include "protocol/magellan_decoder.h"
#include "protocol/prober.h"
#include "protocol/spaceball_decoder.h"
#include "protocol/spaceorb_decoder.h"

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

  bool connected() const { return connected_; }
  // "Spaceball 4000FLX on /dev/ttyS0"; empty until a family is found.
  const std::string& device() const { return device_; }
  // The longest the caller may wait before the next update().
  std::chrono::milliseconds tick() const;

  static constexpr std::uint32_t kSilenceMs = 3000;
  static constexpr std::uint32_t kAnswerMs = 1000;

 private:
  enum class State { probing, waiting_to_retry, streaming };
  using Decoder = std::variant<SpaceballDecoder, MagellanDecoder, SpaceOrbDecoder>;

  void start_round(std::uint32_t now_ms);
  void run_prober(std::uint32_t now_ms, std::vector<PortAction>& actions,
                  std::vector<InputEvent>& events, Clock::time_point now);
  void found(Family family, std::uint32_t now_ms, std::vector<PortAction>& actions,
             std::vector<InputEvent>& events, Clock::time_point now);
  void decode(std::uint8_t byte, std::uint32_t now_ms, Clock::time_point now,
              std::vector<InputEvent>& events);
  void handle(const Event& event, std::uint32_t now_ms, Clock::time_point now,
              std::vector<InputEvent>& events);
  void keep_alive(std::uint32_t now_ms, std::vector<PortAction>& actions,
                  std::vector<InputEvent>& events, Clock::time_point now);
  void lose_device(const std::string& reason, Clock::time_point now,
                   std::vector<InputEvent>& events);
  InputEvent make_event(InputEvent::Kind kind, Clock::time_point now) const;

  std::string port_;
  bool compressed_;
  State state_ = State::probing;
  Prober prober_;
  std::uint8_t failed_rounds_ = 0;
  std::uint32_t retry_at_ms_ = 0;
  bool reported_not_found_ = false;
  std::string phase_bytes_;  // received since the last line change, for the family's decoder

  Family family_ = Family::unknown;
  Decoder decoder_;
  Initializer initializer_;
  DeviceInfo info_{};
  std::string device_;
  bool connected_ = false;
  std::uint32_t last_byte_ms_ = 0;
  std::optional<std::uint32_t> query_sent_ms_;

  std::array<std::int16_t, kAxisCount> axes_{};
  std::uint32_t buttons_ = 0;
};

// "Spaceball 4000FLX", "Magellan/SpaceMouse", "SpaceOrb 360", ... for what the decoder knows.
std::string serial_device_label(const DeviceInfo& info);

}  // namespace ballmouse::input
