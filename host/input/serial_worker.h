// One serial port and the session on it, driven from a caller's poll(2) loop: opens the port
// (again every second while it cannot be opened, reporting each new reason once), carries out the
// session's actions, and hands it what the port receives. A port that fails or hangs up (a USB
// adapter unplugged) is closed, the device reported disconnected, and the port opened again.
// The serial source's thread and `ballmouse serve` each run one.
#pragma once

#include <string>
#include <vector>

#include "host/input/serial_port.h"
#include "host/input/serial_session.h"

namespace ballmouse::input {

class SerialWorker {
 public:
  SerialWorker(const std::string& port, bool compressed);

  // One round: open the port if due, let the session act; returns how long the caller may sleep
  // before the next round (milliseconds).
  int step(std::vector<InputEvent>& events);
  // The port's descriptor polled readable, or hung up (`revents` from poll(2)).
  void service(short revents, std::vector<InputEvent>& events);

  // -1 while the port is closed.
  int descriptor() const { return port_.descriptor(); }
  const std::string& device() const { return session_.device(); }
  SerialSession& session() { return session_; }
  // Why the latest open failed; empty once the port is open.
  const std::string& open_error() const { return open_error_; }

 private:
  void open(Clock::time_point now, std::vector<InputEvent>& events);
  void lose(const std::string& reason, std::vector<InputEvent>& events);

  const std::string name_;
  SerialPort port_;
  SerialSession session_;
  std::vector<PortAction> actions_;
  std::string received_;
  std::string open_error_;
  Clock::time_point next_open_{};
};

}  // namespace ballmouse::input
