// The HID report descriptors of the bridge's two personalities (docs/bridge.md §2) and the feature
// reports they declare.
//
// Both: one application collection, Generic Desktop / Multi-axis Controller (0x01 / 0x08),
// holding
//  - input reports 1 (X, Y, Z) and 2 (Rx, Ry, Rz): 16 bits each, logical -350..350, physical
//    -1400..1400 with unit exponent -4 and unit centimetre as real devices declare
//    (docs/hid-devices.md §2.1), but Data, Variable, Absolute (docs/hid-devices.md §5);
//  - input report 3, the buttons: spacemouse-pro declares the SpaceMouse Pro's 48-bit layout
//    (docs/hid-devices.md §2.4), generic usages 1..16 with the physical range and unit reset to 0
//    first;
//  - output report 4: bit 0 LED Generic Indicator, 7 bits padding;
//  - for spacemouse-pro only, the 3Dconnexion vendor block of docs/hid-devices.md §2.5 (page
//  0xFF00) with the
//    SpaceMouse Pro's feature reports; the bridge answers them with zeros;
//  - feature report 0x42, the settings record (bridge_settings.h), in a Logical collection of its
//    own on vendor page 0xFF42, inside the application collection so that Windows gives it the
//    same device path as the axes.
// The report layouts are in hid_reports.h.
//
// Freestanding C++14: shared by the bridge firmware and the host.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "flash.h"
#include "hid_reports.h"

// The descriptors live in flash (flash.h).

namespace ballmouse {

// Our vendor usage page for the settings collection: not 3Dconnexion's 0xFF00 (docs/bridge.md §2).
constexpr uint16_t kBridgeVendorUsagePage = 0xFF42;

// Checked against the arrays' own initialisers in hid_descriptor.cpp (the declarations below
// leave the bound open so that a miscounted length cannot zero-pad a descriptor).
constexpr size_t kSpaceMouseProReportDescriptorLength = 302;
constexpr size_t kGenericReportDescriptorLength = 136;

extern const uint8_t kSpaceMouseProReportDescriptor[] BALLMOUSE_FLASH;
extern const uint8_t kGenericReportDescriptor[] BALLMOUSE_FLASH;

// Payload lengths of the 3Dconnexion vendor feature reports (docs/hid-devices.md §2.5).
constexpr uint8_t kOneByteFeature = 1;
constexpr uint8_t kFourByteFeature = 4;
constexpr uint8_t kSevenByteFeature = 7;

// The descriptor of a personality (its profile's, personality_profile.h); *length receives its
// length in bytes.
const uint8_t* hid_report_descriptor(Personality personality, size_t* length);

// Payload length (report ID not counted) of a feature report the personality's descriptor
// declares: the settings record, and the profile's vendor features (for spacemouse-pro the
// 3Dconnexion ones). 0 for an ID the descriptor does not declare as a feature.
size_t feature_report_length(Personality personality, uint8_t report_id);
size_t feature_report_length(const PersonalityProfile& profile, uint8_t report_id);

}  // namespace ballmouse
