// The HID source: one HID 6-DOF device through a HidBackend, its reports decoded into canonical
// motion and buttons (hid_report_decoder.h), surviving unplug and replug.
//
//  - With no device open it re-enumerates on every rescan signal (libusb hot-plug) and on a
//    timer; after a signal or an unplug it retries quickly for a while, because the hidraw node
//    and its permissions appear after the USB device does (docs/hid-devices.md §8).
//  - The layout comes from the device's report descriptor, or from the VID:PID table when there
//    is none (docs/hid-devices.md §6.2); an interface that declares no axes is passed over
//    (docs/hid-devices.md §6.1).
//  - A read error means the device is gone: it reports the disconnection, releases motion and
//    buttons, and looks for the device again.
//  - When reports stop while the axes are off-centre, motion decays to zero after
//    motion_timeout (docs/hid-devices.md §5).
//  - "permission denied: install the udev rule" is reported once per device, as an error.
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hid_backend.h"
#include "hid_hotplug.h"
#include "hid_report_decoder.h"
#include "protocol/bridge_settings.h"
#include "source.h"

namespace ballmouse::input {

struct HidSourceOptions {
  std::string path;              // only this device; empty: the first 6-DOF device found
  std::vector<UsbId> extra_ids;  // user-added IDs for the allow-list (docs/hid-devices.md §6.1)
  std::chrono::milliseconds rescan_period{1000};  // docs/hid-devices.md §8: 0.5-1 s is cheap
  std::chrono::milliseconds retry_period{100};
  std::chrono::milliseconds retry_window{2000};  // spacenavd waits 1 s after a uevent
  std::chrono::milliseconds motion_timeout{150};
};

class HidSource : public Source {
 public:
  // `signal` may be null: then only the timer triggers re-enumeration.
  HidSource(std::unique_ptr<HidBackend> backend, std::unique_ptr<HidRescanSignal> signal,
            HidSourceOptions options);

  std::string describe() const override;
  bool poll(std::vector<InputEvent>& out) override;
  bool wait(std::vector<InputEvent>& out, std::chrono::milliseconds timeout) override;

  // The device open now, if any.
  const HidDeviceEntry* device() const { return device_ ? &entry_ : nullptr; }

 private:
  void scan(Clock::time_point now, std::vector<InputEvent>& out);
  bool try_open(const HidDeviceEntry& entry, std::vector<InputEvent>& out);
  void disconnect(std::vector<InputEvent>& out);
  void start_retrying(Clock::time_point now);
  void handle_report(std::span<const std::uint8_t> report, std::vector<InputEvent>& out);
  void decay_motion(Clock::time_point now, std::vector<InputEvent>& out);
  void report_problem(const std::string& key, const std::string& device, const std::string& message,
                      std::vector<InputEvent>& out);

  std::unique_ptr<HidBackend> backend_;
  std::unique_ptr<HidRescanSignal> signal_;
  HidSourceOptions options_;

  std::unique_ptr<HidDevice> device_;
  HidDeviceEntry entry_;
  std::optional<HidReportDecoder> decoder_;
  std::vector<std::uint8_t> buffer_;
  ButtonSet buttons_;
  bool moving_ = false;
  Clock::time_point last_axis_report_;

  Clock::time_point next_scan_;
  Clock::time_point retry_until_;
  // Problems already reported, by path (or "" for "no device"), so that none repeats every scan.
  std::map<std::string, std::string> reported_;
};

}  // namespace ballmouse::input
