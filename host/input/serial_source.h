// A serial 6-DOF device (Spaceball, Magellan/SpaceMouse, SpaceOrb) on a port opened by name
// through libserialport. A thread owns the port: it opens it, finds and initialises the device
// (serial_session.h), decodes, and queues the events; poll() and wait() hand them over, so
// wait() sleeps on a condition variable and the thread sleeps in poll(2), never spinning.
//
// The source never ends by itself. A port that cannot be opened, or that goes away (a USB
// adapter unplugged: the tty hangs up), is reported as an error or disconnected event naming
// the port and the OS reason, and opened again every second until it is back.
#pragma once

#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "host/input/source.h"

namespace ballmouse::input {

struct SerialOptions {
  // Ask a Magellan for the compressed data format (docs/protocols.md §2.4).
  bool compressed = false;
};

class SerialSource : public Source {
 public:
  // Starts the port's thread at once; the device shows up as a connected event.
  explicit SerialSource(std::string port, SerialOptions options = {});
  ~SerialSource() override;
  SerialSource(const SerialSource&) = delete;
  SerialSource& operator=(const SerialSource&) = delete;

  std::string describe() const override;
  bool poll(std::vector<InputEvent>& out) override;
  bool wait(std::vector<InputEvent>& out, std::chrono::milliseconds timeout) override;

 private:
  void run();
  void publish(std::vector<InputEvent>& events, const std::string& device);

  const std::string port_;
  const SerialOptions options_;
  int wake_fd_ = -1;  // eventfd: tells the thread to stop

  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::vector<InputEvent> queue_;
  std::string device_;  // as the session last named it

  std::thread thread_;
};

}  // namespace ballmouse::input
