// One emulated device served on a pty in real time, on its own thread, for tests and benchmarks
// that need a serial port to open: the pty's slave is reachable at `link` until destruction.
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "device.h"
#include "pty_link.h"
#include "runner.h"
#include "script.h"

namespace ballmouse::emulator {

class EmulatedPort {
 public:
  // `model` as make_device() takes it, `script` as parse_script() reads it (empty: the
  // generated tour). Throws what those throw, and std::system_error for the pty or the link.
  EmulatedPort(const std::string& model, const std::string& script,
               const std::filesystem::path& link);
  ~EmulatedPort();
  EmulatedPort(const EmulatedPort&) = delete;
  EmulatedPort& operator=(const EmulatedPort&) = delete;

 private:
  std::unique_ptr<Device> device_;
  std::unique_ptr<Player> player_;
  PtyLink pty_;
  std::atomic<bool> stop_{false};
  PtyRunOptions options_;
  std::thread thread_;
};

}  // namespace ballmouse::emulator
