// The 6-DOF device on its own thread: it waits on the source and hands each batch of events to
// the main loop through a queue, then calls the loop's wake-up so that motion is drawn at once
// while an idle loop sleeps.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "host/input/source.h"

namespace ballmouse::app {

class DeviceThread {
 public:
  /// Starts reading; wake is called on this thread after each batch (it must be safe to call
  /// from any thread, as glfwPostEmptyEvent is).
  DeviceThread(std::unique_ptr<input::Source> source, std::function<void()> wake);
  ~DeviceThread();
  DeviceThread(const DeviceThread&) = delete;
  DeviceThread& operator=(const DeviceThread&) = delete;

  /// Moves what arrived since the last call to the end of events.
  void take(std::vector<input::InputEvent>& events);

  std::string describe() const { return source_->describe(); }

 private:
  void read();

  std::unique_ptr<input::Source> source_;
  std::function<void()> wake_;
  std::mutex mutex_;
  std::vector<input::InputEvent> arrived_;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

}  // namespace ballmouse::app
