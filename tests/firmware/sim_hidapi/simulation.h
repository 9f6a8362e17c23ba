// The simulated machine behind the test-only hidapi: the bridge rig (harness/simulated_bridge.h)
// plus what Linux's USB core, usbhid and hidraw do with it: enumerate it when it attaches, drop
// it when it detaches, poll its interrupt endpoint while a handle is open, and queue reports per
// handle. hidsim.h says what the tests see of it.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "hidsim.h"
#include "tests/firmware/harness/simulated_bridge.h"
#include "usage_pairs.h"

namespace ballmouse::hidsim {

// One open handle: hidraw's per-reader queue.
struct Handle {
  int generation;  // the enumeration it was opened on
  bool nonblocking = false;
  std::deque<std::vector<std::uint8_t>> queue;
};

class Simulation {
 public:
  // hidraw's per-reader buffer (drivers/hid/hidraw.c, HIDRAW_BUFFER_SIZE).
  static constexpr std::size_t kQueueLimit = 64;

  // Powers the bridge up and enumerates it; throws std::runtime_error saying what failed.
  explicit Simulation(const Config& config);

  sim::SimulatedBridge& bridge() { return bridge_; }

  // Enumerated and attached: there is a device to list and open.
  bool present() const { return plugged_ && enumerated_; }
  std::string path() const { return "sim:" + std::to_string(generation_); }
  const sim::EnumeratedDevice& device() const { return device_; }
  std::vector<UsagePair> usages() const { return collection_usages(device_.report_descriptor); }

  void open(Handle& handle);
  void close(Handle& handle);
  bool alive(const Handle& handle) const { return present() && handle.generation == generation_; }

  void advance(sim::Cycles duration);
  // The oldest queued report; waits up to `timeout_ms` frames (at least one when none is
  // queued; -1: kBlockingReadLimitMs). Nothing on timeout; -1 in *error when the device is gone.
  std::optional<std::vector<std::uint8_t>> read(Handle& handle, int timeout_ms, bool* gone);

  void bus_reset();
  void unplug();
  void plug();
  void reset_bridge();

 private:
  void frame();
  void follow_attachment();
  void deliver_reports();
  void poll_if_open();

  sim::SimulatedBridge bridge_;
  bool plugged_ = true;
  bool enumerated_ = false;
  int generation_ = -1;
  int detaches_seen_ = 0;
  int attaches_seen_ = 0;
  sim::EnumeratedDevice device_;
  std::vector<Handle*> handles_;
};

}  // namespace ballmouse::hidsim
