// The bridge's HID reports as hidapi sees them: byte 0 is the report ID, the payload follows,
// multi-byte values little-endian (docs/hid-devices.md conventions). The layouts are the ones the
// bridge's report descriptor declares (docs/bridge.md §2, hid_descriptor.h):
//
// | report | dir     | bytes with ID | payload                                              |
// |--------|---------|---------------|------------------------------------------------------|
// | 1      | in      | 7             | X, Y, Z: int16 each, -350..350                       |
// | 2      | in      | 7             | Rx, Ry, Rz: int16 each, -350..350                    |
// | 3      | in      | 7 or 3        | button bitmap, bit n - 1 = Button usage n            |
// | 4      | out     | 2             | bit 0 LED, bits 1-7 padding                          |
// | 0x42   | feature | 1 + 18        | the settings record (bridge_settings.h)              |
//
// Decoders take the report with its ID and accept longer buffers than the report (Windows pads
// reads to the longest report of the collection: docs/hid-devices.md §6.4); they reject other IDs
// and short buffers by returning false and leave their outputs untouched then.
//
// Freestanding C++14: shared by the bridge firmware and the host.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "event.h"

namespace ballmouse {

// The bridge's USB identities (docs/bridge.md §1), one row each in personality_profile.h. All
// keep the same report IDs, axis fields and settings report; they differ in report 3 and in the
// vendor feature reports.
enum class Personality : uint8_t { spacemouse_pro, generic };
struct PersonalityProfile;

// Order of the six HID axes, in the reports and in every hid_axes[kAxisCount] array.
enum HidAxis : uint8_t { kHidX, kHidY, kHidZ, kHidRx, kHidRy, kHidRz };

constexpr uint8_t kTranslationReportId = 1;
constexpr uint8_t kRotationReportId = 2;
constexpr uint8_t kButtonReportId = 3;
constexpr uint8_t kLedReportId = 4;
// No 3Dconnexion device uses 0x42 (docs/bridge.md §2: none of docs/hid-devices.md §2.2 to §2.5, nor
// 0x1C/0x1D).
constexpr uint8_t kSettingsReportId = 0x42;
// Feature report 0x43: written with exactly this payload, the bridge enters its bootloader
// (docs/bridge.md §6.1); any other payload is refused, so nothing enters it by accident. It
// reads as zeros.
constexpr uint8_t kBootloaderReportId = 0x43;
constexpr size_t kBootloaderRequestLength = 4;
constexpr uint32_t kBootloaderRequestMagic = 0x746F6F62;  // little-endian: "boot"

// Logical range of every axis field, as real devices declare it (docs/hid-devices.md §2.1).
constexpr int16_t kHidAxisMax = 350;

constexpr size_t kAxisReportLength = 1 + 3 * 2;
constexpr size_t kSpaceMouseProButtonReportLength = 1 + 6;  // 48 bits (docs/hid-devices.md §2.4)
constexpr size_t kGenericButtonReportLength = 1 + 2;        // usages 1..16
constexpr size_t kLedReportLength = 1 + 1;
// An 8-byte interrupt IN endpoint is enough for every input report (docs/bridge.md §2).
constexpr size_t kMaxInputReportLength = 7;
static_assert(kAxisReportLength <= kMaxInputReportLength &&
                  kSpaceMouseProButtonReportLength <= kMaxInputReportLength,
              "an input report outgrew the interrupt endpoint");

// The Button usages report 3 declares (bit n - 1 = usage n), the rows' button_usages.
constexpr uint32_t kSpaceMouseProButtonUsages = 0x07C0F137;
constexpr uint32_t kGenericButtonUsages = 0x0000FFFF;

// Each function taking a Personality reads its row of kPersonalityTable; the one taking a
// profile reads the row given.
size_t button_report_length(Personality personality);
uint32_t declared_button_usages(Personality personality);

// Report 1 from hid_axes[kHidX..kHidZ], report 2 from hid_axes[kHidRx..kHidRz]. Values are
// sent as given; the bridge keeps them within +-kHidAxisMax (bridge_mapping.h).
void encode_translation_report(const int16_t hid_axes[kAxisCount],
                               uint8_t report[kAxisReportLength]);
void encode_rotation_report(const int16_t hid_axes[kAxisCount], uint8_t report[kAxisReportLength]);

// Report 1 or 2 into the three hid_axes it carries; the other three keep their values, as a host
// keeps the state of a split layout (docs/hid-devices.md §6.4).
bool decode_axis_report(const uint8_t* report, size_t length, int16_t hid_axes[kAxisCount]);

// Report 3 for the personality from a usage mask (bit n - 1 = Button usage n). Usages the
// personality does not declare are left out, so the padding fields stay 0. Returns the length
// written: button_report_length(personality).
size_t encode_button_report(Personality personality, uint32_t usages,
                            uint8_t report[kMaxInputReportLength]);
size_t encode_button_report(const PersonalityProfile& profile, uint32_t usages,
                            uint8_t report[kMaxInputReportLength]);

// Report 3 of the personality into a usage mask; padding bits are ignored, as a descriptor-driven
// host ignores constant fields.
bool decode_button_report(Personality personality, const uint8_t* report, size_t length,
                          uint32_t* usages);
bool decode_button_report(const PersonalityProfile& profile, const uint8_t* report, size_t length,
                          uint32_t* usages);

void encode_led_report(bool led_on, uint8_t report[kLedReportLength]);
// Bit 0 is the LED; the padding bits are ignored.
bool decode_led_report(const uint8_t* report, size_t length, bool* led_on);

}  // namespace ballmouse
