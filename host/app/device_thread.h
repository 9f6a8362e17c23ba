// The 6-DOF device on its own thread: it waits on the source and hands each batch of events to
// the main loop through a queue, waking the loop (glfwPostEmptyEvent) so motion is drawn at
// once while an idle loop sleeps.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "host/input/source.h"

namespace ballmouse::app {

class DeviceThread {
 public:
  /// Starts reading. GLFW must be initialised, as the thread wakes its event loop.
  explicit DeviceThread(std::unique_ptr<input::Source> source);
  ~DeviceThread();
  DeviceThread(const DeviceThread&) = delete;
  DeviceThread& operator=(const DeviceThread&) = delete;

  /// Moves what arrived since the last call to the end of events.
  void take(std::vector<input::InputEvent>& events);

  std::string describe() const { return source_->describe(); }

 private:
  void read();

  std::unique_ptr<input::Source> source_;
  std::mutex mutex_;
  std::vector<input::InputEvent> arrived_;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

}  // namespace ballmouse::app
