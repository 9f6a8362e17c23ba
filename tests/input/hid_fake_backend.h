// A fake HID system behind the HidBackend seam, since no HID device can be created on the test
// machines (docs/testing.md §8): devices that appear and vanish, nodes that open late or refuse
// this user, reports queued by the test, feature reports kept like the bridge keeps them; and a
// rescan signal the test raises in place of libusb hot-plug.
#pragma once

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "host/input/hid_backend.h"
#include "host/input/hid_hotplug.h"
#include "input/hid_test_descriptors.h"

namespace ballmouse::input::test {

struct FakeDeviceState {
  std::mutex mutex;
  std::deque<Bytes> reports;
  bool unplugged = false;
  std::map<std::uint8_t, Bytes> features;  // what GET_REPORT answers, report ID first
  std::vector<Bytes> sent_features;
  bool refuse_features = false;

  void queue(Bytes report) {
    std::lock_guard lock(mutex);
    reports.push_back(std::move(report));
  }
  void unplug() {
    std::lock_guard lock(mutex);
    unplugged = true;
  }
};

class FakeDevice : public HidDevice {
 public:
  explicit FakeDevice(std::shared_ptr<FakeDeviceState> state) : state_(std::move(state)) {}

  int read(std::span<std::uint8_t> buffer, int timeout_ms) override {
    if (const std::optional<int> length = take(buffer)) return *length;
    // Short naps keep the tests quick while still honouring the caller's wait.
    std::this_thread::sleep_for(std::chrono::milliseconds(std::min(timeout_ms, 5)));
    return take(buffer).value_or(0);
  }

  int get_feature_report(std::span<std::uint8_t> report) override {
    std::lock_guard lock(state_->mutex);
    const auto stored = state_->features.find(report[0]);
    if (state_->refuse_features || stored == state_->features.end()) return -1;
    const std::size_t length = std::min(report.size(), stored->second.size());
    std::copy_n(stored->second.begin(), length, report.begin());
    return static_cast<int>(length);
  }

  int send_feature_report(std::span<const std::uint8_t> report) override {
    std::lock_guard lock(state_->mutex);
    if (state_->refuse_features) return -1;
    state_->sent_features.emplace_back(report.begin(), report.end());
    state_->features[report[0]] = Bytes(report.begin(), report.end());
    return static_cast<int>(report.size());
  }

 private:
  std::optional<int> take(std::span<std::uint8_t> buffer) {
    std::lock_guard lock(state_->mutex);
    if (state_->unplugged) return -1;
    if (state_->reports.empty()) return std::nullopt;
    const Bytes report = std::move(state_->reports.front());
    state_->reports.pop_front();
    const std::size_t length = std::min(buffer.size(), report.size());
    std::copy_n(report.begin(), length, buffer.begin());
    return static_cast<int>(length);
  }

  std::shared_ptr<FakeDeviceState> state_;
};

struct FakePort {
  HidDeviceEntry entry;
  std::optional<Bytes> descriptor;
  HidOpenError open_error = HidOpenError::none;
  int failures_left = 0;  // opens that fail with open_error; -1 for all of them
  std::shared_ptr<FakeDeviceState> device = std::make_shared<FakeDeviceState>();
  int opens = 0;
};

struct FakeSystem {
  std::mutex mutex;
  std::vector<FakePort> ports;
  int enumerations = 0;

  // Adds a device and returns its state, for queueing reports.
  std::shared_ptr<FakeDeviceState> plug(const HidDeviceEntry& entry,
                                        std::optional<Bytes> descriptor,
                                        HidOpenError open_error = HidOpenError::none,
                                        int failures = 0) {
    std::lock_guard lock(mutex);
    FakePort port;
    port.entry = entry;
    port.descriptor = std::move(descriptor);
    port.open_error = open_error;
    port.failures_left = failures;
    ports.push_back(port);
    return port.device;
  }

  void remove(const std::string& path) {
    std::lock_guard lock(mutex);
    std::erase_if(ports, [&path](const FakePort& port) { return port.entry.path == path; });
  }

  int opens(const std::string& path) {
    std::lock_guard lock(mutex);
    for (const FakePort& port : ports) {
      if (port.entry.path == path) return port.opens;
    }
    return 0;
  }
};

inline std::string open_error_message(HidOpenError error) {
  switch (error) {
    case HidOpenError::permission_denied:
      return "permission denied: install the udev rule";
    case HidOpenError::not_found:
      return "not there";
    default:
      return "cannot open";
  }
}

class FakeBackend : public HidBackend {
 public:
  explicit FakeBackend(std::shared_ptr<FakeSystem> system) : system_(std::move(system)) {}

  std::vector<HidDeviceEntry> enumerate() override {
    std::lock_guard lock(system_->mutex);
    ++system_->enumerations;
    std::vector<HidDeviceEntry> entries;
    for (const FakePort& port : system_->ports)
      entries.push_back(port.entry);
    return entries;
  }

  HidOpenResult open(const std::string& path) override {
    std::lock_guard lock(system_->mutex);
    for (FakePort& port : system_->ports) {
      if (port.entry.path != path) continue;
      ++port.opens;
      if (port.open_error != HidOpenError::none && port.failures_left != 0) {
        if (port.failures_left > 0) --port.failures_left;
        return HidOpenResult{nullptr, port.open_error, open_error_message(port.open_error)};
      }
      return HidOpenResult{std::make_unique<FakeDevice>(port.device), HidOpenError::none, {}};
    }
    return HidOpenResult{nullptr, HidOpenError::not_found, path + " is not there"};
  }

  std::optional<Bytes> report_descriptor(const HidDeviceEntry& entry) override {
    std::lock_guard lock(system_->mutex);
    for (const FakePort& port : system_->ports) {
      if (port.entry.path == entry.path) return port.descriptor;
    }
    return std::nullopt;
  }

 private:
  std::shared_ptr<FakeSystem> system_;
};

class FakeRescanSignal : public HidRescanSignal {
 public:
  void trigger() {
    {
      std::lock_guard lock(mutex_);
      changed_ = true;
    }
    condition_.notify_all();
  }

  bool wait_until(Clock::time_point deadline) override {
    std::unique_lock lock(mutex_);
    condition_.wait_until(lock, deadline, [this] { return changed_; });
    const bool changed = changed_;
    changed_ = false;
    return changed;
  }

 private:
  std::mutex mutex_;
  std::condition_variable condition_;
  bool changed_ = false;
};

inline HidDeviceEntry hid_entry(std::string path, std::uint16_t vendor_id, std::uint16_t product_id,
                                std::string serial_number = {}) {
  HidDeviceEntry entry;
  entry.path = std::move(path);
  entry.vendor_id = vendor_id;
  entry.product_id = product_id;
  entry.usage_page = 0x01;
  entry.usage = 0x08;
  entry.serial_number = std::move(serial_number);
  return entry;
}

}  // namespace ballmouse::input::test
