// The bridge's settings record: the payload of feature report 0x42 (hid_reports.h) and, byte for
// byte, what the firmware keeps in EEPROM. Fixed length per version, protected by a CRC, so the
// firmware can check what it reads back at power-up (a blank EEPROM reads 0xFF: bad version).
//
// Layout of version 1, 18 bytes, multi-byte fields little-endian like the HID reports:
//
// | offset | size | field          | values                                                    |
// |--------|------|----------------|-----------------------------------------------------------|
// | 0      | 1    | version        | 1                                                         |
// | 1      | 1    | personality    | 0 spacemouse-pro, 1 generic (docs/bridge.md §1) | | 2      | 1
// | Pro USB ID     | 0 256F:C631, 1 046D:C62B; used only by spacemouse-pro, but | |        |      |
// | kept under generic so switching back restores it          | | 3-8    | 6    | axis source    |
// for HID axis X, Y, Z, Rx, Ry, Rz in turn: the HID-frame   | |        |      |                |
// axis 0-5 (same order) it takes its value from             | | 9      | 1    | axis signs     |
// bit i set: HID axis i is negated; bits 6-7 are 0          | | 10-11  | 2    | sensitivity    |
// unsigned 8.8 fixed point, 0x0010 (1/16) to 0x1000 (16.0)  | | 12     | 1    | dead zone      |
// 0-100, in HID units of the +-350 range                    | | 13     | 1    | dominant axis  | 0
// off, 1 on                                               | | 14     | 1    | report period  | 4-64
// ms                                                   | | 15     | 1    | keep-alive     | 0 off,
// 1 on (docs/bridge.md §5)                                  | | 16-17  | 2    | CRC            |
// CRC-16/CCITT-FALSE of bytes 0-15                          |
//
// CRC-16/CCITT-FALSE: polynomial 0x1021, initial value 0xFFFF, no reflection, no final XOR
// ("123456789" gives 0x29B1). Computed bit by bit: no table in the MCU's RAM.
//
// Every byte has exactly one valid meaning, so a decoded record re-encodes to the same bytes.
// What the fields do is in bridge_mapping.h.
//
// Freestanding C++14: shared by the bridge firmware and the host (`ballmouse bridge get/set`).
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "axis_map.h"
#include "hid_reports.h"

namespace ballmouse {

constexpr uint8_t kBridgeSettingsVersion = 1;
constexpr size_t kBridgeSettingsLength = 18;
// A feature report payload is at most 63 bytes behind its ID (docs/bridge.md §2).
static_assert(kBridgeSettingsLength <= 63, "settings record too long for its feature report");

// The USB ID spacemouse-pro enumerates with (docs/bridge.md §1).
enum class ProUsbId : uint8_t {
  pro_wireless_256f_c631,  // SpaceMouse Pro Wireless, cabled: the default
  pro_wired_046d_c62b,     // SpaceMouse Pro, wired: the ID the jfedor2 adapters use
};
constexpr uint8_t kProUsbIdCount = 2;

struct UsbId {
  uint16_t vendor;
  uint16_t product;
};

constexpr uint16_t kSensitivityOne = 0x0100;  // 8.8 fixed point
constexpr uint16_t kSensitivityMin = 0x0010;
constexpr uint16_t kSensitivityMax = 0x1000;
constexpr uint8_t kDeadZoneMax = 100;
constexpr uint8_t kReportPeriodMinMs = 4;
constexpr uint8_t kReportPeriodMaxMs = 64;

struct BridgeSettings {
  Personality personality;
  ProUsbId pro_usb_id;
  // HID axis i = sign[i] * (HID-frame axis source[i]), applied after the frame of
  // docs/bridge.md §4.1. Sources need not be a permutation: one source may feed several axes.
  AxisMap axis_map;
  uint16_t sensitivity;  // 8.8 fixed point; kSensitivityOne is 1.0
  uint8_t dead_zone;     // HID units: |value| <= dead_zone reads as 0
  bool dominant_axis;    // only the largest of the six axes is sent
  uint8_t report_period_ms;
  bool keep_alive;
};

enum class SettingsError : uint8_t {
  none,
  bad_length,
  bad_version,
  bad_crc,
  bad_personality,
  bad_usb_id,
  bad_axis_source,
  bad_axis_sign,
  bad_sensitivity,
  bad_dead_zone,
  bad_dominant_axis,
  bad_report_period,
  bad_keep_alive,
};

// spacemouse-pro as 256F:C631, identity signs and sources, sensitivity 1.0, dead zone 4 (1.1 %
// of the range), dominant axis off, one report every 8 ms (docs/bridge.md §5), keep-alive on.
constexpr BridgeSettings default_bridge_settings() {
  return BridgeSettings{Personality::spacemouse_pro,
                        ProUsbId::pro_wireless_256f_c631,
                        AxisMap{{0, 1, 2, 3, 4, 5}, {1, 1, 1, 1, 1, 1}},
                        kSensitivityOne,
                        4,
                        false,
                        8,
                        true};
}

// The first field out of range, or none. Signs must be exactly +1 or -1.
SettingsError validate_bridge_settings(const BridgeSettings& settings);

// Writes the record when the settings are valid; writes nothing and returns the error otherwise.
SettingsError encode_bridge_settings(const BridgeSettings& settings,
                                     uint8_t record[kBridgeSettingsLength]);

// Reads a record (bytes past kBridgeSettingsLength are ignored). Checks, in this order: a version
// byte is there and is kBridgeSettingsVersion, the length, the CRC, then each field. On any error
// *settings is left unchanged.
SettingsError decode_bridge_settings(const uint8_t* record, size_t length,
                                     BridgeSettings* settings);

// The VID:PID the personality and Pro USB ID select (personality_profile.h).
UsbId bridge_usb_id(const BridgeSettings& settings);

const char* settings_error_name(SettingsError error);

uint16_t crc16_ccitt_false(const uint8_t* bytes, size_t length);

}  // namespace ballmouse
