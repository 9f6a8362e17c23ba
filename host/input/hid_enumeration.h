// Which of the HID devices that enumeration reports are 6-DOF devices, each once
// (docs/hid-devices.md §6.1).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "protocol/bridge_settings.h"

namespace ballmouse::input {

// One entry of hid_enumerate(), in our own type so that code above the backend needs no hidapi.
struct HidDeviceEntry {
  std::string path;  // "/dev/hidraw3" with the hidraw backend
  std::uint16_t vendor_id = 0;
  std::uint16_t product_id = 0;
  std::uint16_t release = 0;
  // Of the top-level collection; 0 and 0 when the backend could not tell (hidapi's libusb
  // backend without INVASIVE_GET_USAGE).
  std::uint16_t usage_page = 0;
  std::uint16_t usage = 0;
  int interface_number = -1;
  std::string manufacturer;
  std::string product;
  std::string serial_number;
};

// The entries for 6-DOF devices, in enumeration order, one per path:
//  - usage page 0x01, usage 0x08 (Multi-axis Controller);
//  - or, with usage page and usage both 0, a VID:PID of the allow-list (hid_device_table.h) or of
//    `extra_ids` (the user's configuration);
//  - never a known non-6-DOF PID;
//  - hidapi 0.13 repeats a path once per collection that follows a Usage: the first entry stays.
// The same device on a cable and on a receiver has two paths and is listed twice.
std::vector<HidDeviceEntry> select_6dof_devices(std::span<const HidDeviceEntry> entries,
                                                std::span<const UsbId> extra_ids = {});

// The bridge, in either personality, has a serial number starting with "ballmouse"
// (docs/hid-devices.md §2.8).
bool is_ballmouse_bridge(const HidDeviceEntry& entry);

// "256f:c631" and "256f:c631 /dev/hidraw3".
std::string vendor_product_text(std::uint16_t vendor_id, std::uint16_t product_id);
std::string device_label(const HidDeviceEntry& entry);

// Manufacturer and product strings when the device gave them, else the table's name, else
// "unknown device".
std::string device_name(const HidDeviceEntry& entry);

}  // namespace ballmouse::input
