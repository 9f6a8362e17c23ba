// The bridge's HID personalities (docs/bridge.md §1 and §2), one row each: the USB IDs and
// strings it enumerates with, its report descriptor, its button report and button map, and the
// vendor feature reports it declares. The firmware's descriptors, the HID codec (hid_reports.h,
// hid_descriptor.h), the mapping (bridge_mapping.h), the settings (bridge_settings.h) and the
// host's device table read a personality only through its row, so a new personality is a new
// enumerator and a new row of kPersonalityTable.
//
// The rows, and every string and array they point to, live in flash (flash.h): read a row with
// find_personality or personality_profile, which copy it out.
//
// Freestanding C++14: shared by the bridge firmware and the host.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "bridge_settings.h"
#include "flash.h"
#include "hid_reports.h"

namespace ballmouse {

// Vendor feature reports first_id..last_id, each with `length` payload bytes.
struct FeatureReportRange {
  uint8_t first_id;
  uint8_t last_id;
  uint8_t length;
};

// What the personality enumerates as under one Pro USB ID setting.
struct PersonalityIdentity {
  UsbId usb_id;
  const char* product;  // in flash
};

struct PersonalityProfile {
  Personality personality;
  const char* name;          // in flash; the `personality` value of `ballmouse bridge set`
  const char* manufacturer;  // in flash
  // By ProUsbId; a personality that does not offer the choice repeats its identity.
  PersonalityIdentity identities[kProUsbIdCount];
  const uint8_t* report_descriptor;  // in flash
  uint16_t report_descriptor_length;
  uint8_t button_report_length;  // report 3 with its ID
  uint32_t button_usages;        // the Button usages report 3 declares, bit n - 1 = usage n
  // Usage of serial button k + 1, in flash; nullptr when serial button k + 1 is usage k + 1.
  const uint8_t* usage_of_serial_button;
  uint8_t mapped_serial_buttons;
  const FeatureReportRange* vendor_features;  // in flash
  uint8_t vendor_feature_count;
};

struct PersonalityTable {
  const PersonalityProfile* rows;  // in flash; the first is the fallback
  uint8_t count;
};

// The bridge's personalities (personality_profiles.cpp).
extern const PersonalityTable kPersonalityTable;

// Copies the row of the personality into *profile (unless profile is null, to only ask whether
// the table has one); false, leaving it untouched, when the table has none.
bool find_personality(const PersonalityTable& table, Personality personality,
                      PersonalityProfile* profile);
// Row `index` of the table (index < table.count).
PersonalityProfile personality_row(const PersonalityTable& table, uint8_t index);

// The row of kPersonalityTable; its first row for a value no row has, which validated settings
// never hold (validate_bridge_settings).
PersonalityProfile personality_profile(Personality personality);

// The row's USB identity for a Pro USB ID setting.
const PersonalityIdentity& personality_identity(const PersonalityProfile& profile,
                                                ProUsbId pro_usb_id);

}  // namespace ballmouse
