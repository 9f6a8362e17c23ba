// The seam between the HID code and hidapi: enumeration, opening, reading and feature reports,
// and the report descriptor. hid_hidapi_backend.h is the real one; tests put fakes in its place,
// since no HID device can be created on the machines that run them (docs/testing.md §8).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hid_enumeration.h"

namespace ballmouse::input {

// An open device. Reports and feature reports follow hidapi's conventions: byte 0 is the report
// ID (0 for a device without IDs), the payload follows.
class HidDevice {
 public:
  virtual ~HidDevice() = default;

  // Waits up to timeout_ms (0: not at all) for one input report and copies it into `buffer`.
  // Returns its length, 0 when none came, -1 when the device is gone (unplugged).
  virtual int read(std::span<std::uint8_t> buffer, int timeout_ms) = 0;

  // report[0] is the report ID. Returns the bytes read including the ID, or -1.
  virtual int get_feature_report(std::span<std::uint8_t> report) = 0;
  // Returns the bytes written, or -1.
  virtual int send_feature_report(std::span<const std::uint8_t> report) = 0;
};

enum class HidOpenError : std::uint8_t {
  none,
  permission_denied,  // the node exists but this user may not open it (docs/hid-devices.md §9)
  not_found,          // gone, or its node not there yet (docs/hid-devices.md §8)
  failed,
};

struct HidOpenResult {
  std::unique_ptr<HidDevice> device;  // set exactly when error is none
  HidOpenError error = HidOpenError::none;
  std::string message;  // for the user, naming the path
};

class HidBackend {
 public:
  virtual ~HidBackend() = default;

  // Every HID device, 6-DOF or not; select_6dof_devices() picks.
  virtual std::vector<HidDeviceEntry> enumerate() = 0;
  virtual HidOpenResult open(const std::string& path) = 0;
  // The device's report descriptor, or nothing when it cannot be had (docs/hid-devices.md §6.2).
  virtual std::optional<std::vector<std::uint8_t>> report_descriptor(
      const HidDeviceEntry& entry) = 0;
};

}  // namespace ballmouse::input
