// spacenavd's events through libspnav, for users who already run spacenavd. spacenavd passes
// axes through in the Spaceball frame, which is the canonical one (docs/protocols.md §4, §5), so
// they come out as they arrive; buttons are rebuilt into a mask from its press and release
// events.
//
// spacenavd not running, or going away, is reported as an error or disconnected event, and the
// source connects again every second. libspnav holds one connection per process, so at most
// one SpacenavSource may exist at a time.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "host/input/source.h"

namespace ballmouse::input {

class SpacenavSource : public Source {
 public:
  // Connects at once when spacenavd answers. Throws std::logic_error if another
  // SpacenavSource exists.
  SpacenavSource();
  ~SpacenavSource() override;
  SpacenavSource(const SpacenavSource&) = delete;
  SpacenavSource& operator=(const SpacenavSource&) = delete;

  std::string describe() const override;
  bool poll(std::vector<InputEvent>& out) override;
  bool wait(std::vector<InputEvent>& out, std::chrono::milliseconds timeout) override;

  // Where libspnav connects: $SPNAV_SOCKET, else /var/run/spnav.sock.
  static std::string socket_path();

 private:
  void connect_if_due();
  void read_pending();
  void disconnect(const std::string& reason);
  InputEvent make_event(InputEvent::Kind kind) const;
  void take(std::vector<InputEvent>& out);

  bool connected_ = false;
  std::string device_name_;  // as spacenavd names its device; empty when it does not say
  std::string device_ = "spacenavd";
  std::string connect_error_;  // the last failure reported, so a retry loop reports once
  Clock::time_point next_connect_{};
  std::array<std::int16_t, kAxisCount> axes_{};
  ButtonSet buttons_;
  std::vector<InputEvent> pending_;
};

}  // namespace ballmouse::input
