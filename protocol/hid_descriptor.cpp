#include "hid_descriptor.h"

#include "bridge_settings.h"
#include "personality_profile.h"

namespace ballmouse {
namespace {

// Short items (HID 1.11, 6.2.2.2): one prefix byte (tag in bits 7-4, type in bits 3-2, data size
// 0, 1, 2 or 4 bytes coded as 0-3 in bits 1-0), then the data, little-endian.
enum ItemType : uint8_t { kMainItem = 0, kGlobalItem = 1, kLocalItem = 2 };

constexpr uint8_t item_prefix(uint8_t tag, ItemType type, uint8_t data_size) {
  return static_cast<uint8_t>(tag << 4 | type << 2 | (data_size == 4 ? 3 : data_size));
}

// Main item tags (HID 1.11, 6.2.2.4).
constexpr uint8_t kInputTag = 0x8;
constexpr uint8_t kOutputTag = 0x9;
constexpr uint8_t kCollectionTag = 0xA;
constexpr uint8_t kFeatureTag = 0xB;
constexpr uint8_t kEndCollectionTag = 0xC;
// Global item tags (6.2.2.7).
constexpr uint8_t kUsagePageTag = 0x0;
constexpr uint8_t kLogicalMinimumTag = 0x1;
constexpr uint8_t kLogicalMaximumTag = 0x2;
constexpr uint8_t kPhysicalMinimumTag = 0x3;
constexpr uint8_t kPhysicalMaximumTag = 0x4;
constexpr uint8_t kUnitExponentTag = 0x5;
constexpr uint8_t kUnitTag = 0x6;
constexpr uint8_t kReportSizeTag = 0x7;
constexpr uint8_t kReportIdTag = 0x8;
constexpr uint8_t kReportCountTag = 0x9;
// Local item tags (6.2.2.8).
constexpr uint8_t kUsageTag = 0x0;
constexpr uint8_t kUsageMinimumTag = 0x1;
constexpr uint8_t kUsageMaximumTag = 0x2;

// Collection kinds (6.2.2.6).
constexpr uint8_t kPhysical = 0x00;
constexpr uint8_t kApplication = 0x01;
constexpr uint8_t kLogical = 0x02;

// Input, Output and Feature flags (6.2.2.5): bit 0 Data/Constant, bit 1 Array/Variable,
// bit 2 Absolute/Relative.
constexpr uint8_t kData = 0x00;
constexpr uint8_t kConstant = 0x01;
constexpr uint8_t kVariable = 0x02;
constexpr uint8_t kAbsolute = 0x00;
// Padding as real devices write it: Constant, Variable, Absolute.
constexpr uint8_t kPadding = kConstant | kVariable | kAbsolute;

// Usage pages and usages (HID Usage Tables; docs/hid-devices.md §1).
constexpr uint8_t kGenericDesktopPage = 0x01;
constexpr uint8_t kLedPage = 0x08;
constexpr uint8_t kButtonPage = 0x09;
constexpr uint16_t kThreeDconnexionVendorPage = 0xFF00;
constexpr uint8_t kMultiAxisControllerUsage = 0x08;
constexpr uint8_t kXUsage = 0x30;
constexpr uint8_t kYUsage = 0x31;
constexpr uint8_t kZUsage = 0x32;
constexpr uint8_t kRxUsage = 0x33;
constexpr uint8_t kRyUsage = 0x34;
constexpr uint8_t kRzUsage = 0x35;
constexpr uint8_t kGenericIndicatorUsage = 0x4B;
constexpr uint8_t kVendorCollectionUsage = 0x01;
constexpr uint8_t kSettingsRecordUsage = 0x02;
constexpr uint8_t kBootloaderRequestUsage = 0x03;

// Unit 0x11: system SI linear (nibble 0 = 1), length to the power 1 (nibble 1 = 1): centimetre.
constexpr uint8_t kUnitCentimetre = 0x11;
constexpr uint8_t kNoUnit = 0x00;

// Item data with its range checked at compile time, so that, say, a logical maximum of 255 in
// one byte (which reads as -1) cannot slip into a descriptor.
template <int32_t value>
struct Unsigned8 {
  static_assert(value >= 0 && value <= 0xFF, "value does not fit one unsigned byte");
  static constexpr uint8_t byte = static_cast<uint8_t>(value);
};
template <int32_t value>
struct Signed8 {
  static_assert(value >= -128 && value <= 127, "value does not fit one signed byte");
  static constexpr uint8_t byte = static_cast<uint8_t>(value & 0xFF);
};
template <int32_t value>
struct Unsigned16 {
  static_assert(value >= 0 && value <= 0xFFFF, "value does not fit two unsigned bytes");
  static constexpr uint8_t low = static_cast<uint8_t>(value & 0xFF);
  static constexpr uint8_t high = static_cast<uint8_t>(value >> 8 & 0xFF);
};
template <int32_t value>
struct Signed16 {
  static_assert(value >= -32768 && value <= 32767, "value does not fit two signed bytes");
  static constexpr uint8_t low = static_cast<uint8_t>(value & 0xFF);
  static constexpr uint8_t high = static_cast<uint8_t>(value >> 8 & 0xFF);
};
// The unit exponent as the 4-bit two's complement nibble of HID 1.11 6.2.2.7 that real devices
// write (-4 is 0x0C) and that Linux decodes.
template <int32_t exponent>
struct ExponentNibble {
  static_assert(exponent >= -8 && exponent <= 7, "unit exponent outside -8..7");
  static constexpr uint8_t byte = static_cast<uint8_t>(exponent & 0x0F);
};

// One macro per item, so that every descriptor line reads as the item it is. Kept out of
// clang-format so that the block macros below stay one item per line.
// clang-format off
#define HID_USAGE_PAGE(page) item_prefix(kUsagePageTag, kGlobalItem, 1), Unsigned8<(page)>::byte
#define HID_USAGE_PAGE_16(page) \
  item_prefix(kUsagePageTag, kGlobalItem, 2), Unsigned16<(page)>::low, Unsigned16<(page)>::high
#define HID_USAGE(usage) item_prefix(kUsageTag, kLocalItem, 1), Unsigned8<(usage)>::byte
#define HID_USAGE_MINIMUM(usage) \
  item_prefix(kUsageMinimumTag, kLocalItem, 1), Unsigned8<(usage)>::byte
#define HID_USAGE_MAXIMUM(usage) \
  item_prefix(kUsageMaximumTag, kLocalItem, 1), Unsigned8<(usage)>::byte
#define HID_LOGICAL_MINIMUM(value) \
  item_prefix(kLogicalMinimumTag, kGlobalItem, 1), Signed8<(value)>::byte
#define HID_LOGICAL_MAXIMUM(value) \
  item_prefix(kLogicalMaximumTag, kGlobalItem, 1), Signed8<(value)>::byte
#define HID_LOGICAL_MINIMUM_16(value) \
  item_prefix(kLogicalMinimumTag, kGlobalItem, 2), Signed16<(value)>::low, Signed16<(value)>::high
#define HID_LOGICAL_MAXIMUM_16(value) \
  item_prefix(kLogicalMaximumTag, kGlobalItem, 2), Signed16<(value)>::low, Signed16<(value)>::high
#define HID_PHYSICAL_MINIMUM(value) \
  item_prefix(kPhysicalMinimumTag, kGlobalItem, 1), Signed8<(value)>::byte
#define HID_PHYSICAL_MAXIMUM(value) \
  item_prefix(kPhysicalMaximumTag, kGlobalItem, 1), Signed8<(value)>::byte
#define HID_PHYSICAL_MINIMUM_16(value) \
  item_prefix(kPhysicalMinimumTag, kGlobalItem, 2), Signed16<(value)>::low, Signed16<(value)>::high
#define HID_PHYSICAL_MAXIMUM_16(value) \
  item_prefix(kPhysicalMaximumTag, kGlobalItem, 2), Signed16<(value)>::low, Signed16<(value)>::high
#define HID_UNIT_EXPONENT(exponent) \
  item_prefix(kUnitExponentTag, kGlobalItem, 1), ExponentNibble<(exponent)>::byte
#define HID_UNIT(unit) item_prefix(kUnitTag, kGlobalItem, 1), Unsigned8<(unit)>::byte
#define HID_REPORT_SIZE(bits) item_prefix(kReportSizeTag, kGlobalItem, 1), Unsigned8<(bits)>::byte
#define HID_REPORT_ID(id) item_prefix(kReportIdTag, kGlobalItem, 1), Unsigned8<(id)>::byte
#define HID_REPORT_COUNT(count) \
  item_prefix(kReportCountTag, kGlobalItem, 1), Unsigned8<(count)>::byte
#define HID_COLLECTION(kind) item_prefix(kCollectionTag, kMainItem, 1), Unsigned8<(kind)>::byte
#define HID_END_COLLECTION item_prefix(kEndCollectionTag, kMainItem, 0)
#define HID_INPUT(flags) item_prefix(kInputTag, kMainItem, 1), Unsigned8<(flags)>::byte
#define HID_OUTPUT(flags) item_prefix(kOutputTag, kMainItem, 1), Unsigned8<(flags)>::byte
#define HID_FEATURE(flags) item_prefix(kFeatureTag, kMainItem, 1), Unsigned8<(flags)>::byte

// The blocks both personalities share.

// Start of the one application collection (docs/hid-devices.md §2.1).
#define BRIDGE_APPLICATION_COLLECTION \
  HID_USAGE_PAGE(kGenericDesktopPage), \
  HID_USAGE(kMultiAxisControllerUsage), \
  HID_COLLECTION(kApplication)

// Reports 1 and 2 with the ranges and unit of real devices (docs/hid-devices.md §2.1), but Absolute
// (docs/hid-devices.md §5). Report 2 reuses report 1's global items: ranges, unit, size and count.
#define BRIDGE_AXIS_REPORTS \
  HID_COLLECTION(kPhysical), \
    HID_REPORT_ID(kTranslationReportId), \
    HID_LOGICAL_MINIMUM_16(-kHidAxisMax), \
    HID_LOGICAL_MAXIMUM_16(kHidAxisMax), \
    HID_PHYSICAL_MINIMUM_16(-1400), \
    HID_PHYSICAL_MAXIMUM_16(1400), \
    HID_UNIT_EXPONENT(-4), \
    HID_UNIT(kUnitCentimetre), \
    HID_USAGE(kXUsage), \
    HID_USAGE(kYUsage), \
    HID_USAGE(kZUsage), \
    HID_REPORT_SIZE(16), \
    HID_REPORT_COUNT(3), \
    HID_INPUT(kData | kVariable | kAbsolute), \
  HID_END_COLLECTION, \
  HID_COLLECTION(kPhysical), \
    HID_REPORT_ID(kRotationReportId), \
    HID_USAGE(kRxUsage), \
    HID_USAGE(kRyUsage), \
    HID_USAGE(kRzUsage), \
    HID_INPUT(kData | kVariable | kAbsolute), \
  HID_END_COLLECTION

// Report 4: the LED the host drives (docs/bridge.md §4.4), one bit and seven of padding.
#define BRIDGE_LED_REPORT \
  HID_COLLECTION(kLogical), \
    HID_REPORT_ID(kLedReportId), \
    HID_USAGE_PAGE(kLedPage), \
    HID_USAGE(kGenericIndicatorUsage), \
    HID_LOGICAL_MINIMUM(0), \
    HID_LOGICAL_MAXIMUM(1), \
    HID_REPORT_SIZE(1), \
    HID_REPORT_COUNT(1), \
    HID_OUTPUT(kData | kVariable | kAbsolute), \
    HID_REPORT_SIZE(7), \
    HID_OUTPUT(kPadding), \
  HID_END_COLLECTION

// Feature reports 0x42, the settings record, and 0x43, the bootloader request, as opaque bytes,
// in a Logical collection of their own on our vendor page (docs/bridge.md §2).
#define BRIDGE_VENDOR_REPORTS \
  HID_USAGE_PAGE_16(kBridgeVendorUsagePage), \
  HID_USAGE(kVendorCollectionUsage), \
  HID_COLLECTION(kLogical), \
    HID_REPORT_ID(kSettingsReportId), \
    HID_USAGE(kSettingsRecordUsage), \
    HID_LOGICAL_MINIMUM(0), \
    HID_LOGICAL_MAXIMUM_16(0xFF), \
    HID_REPORT_SIZE(8), \
    HID_REPORT_COUNT(kBridgeSettingsLength), \
    HID_FEATURE(kData | kVariable | kAbsolute), \
    HID_REPORT_ID(kBootloaderReportId), \
    HID_USAGE(kBootloaderRequestUsage), \
    HID_REPORT_COUNT(kBootloaderRequestLength), \
    HID_FEATURE(kData | kVariable | kAbsolute), \
  HID_END_COLLECTION

// One 3Dconnexion vendor feature (docs/hid-devices.md §2.5) in a Logical collection of its own. What the
// reports mean is undocumented, so each one's usage is simply its report ID.
#define THREEDCONNEXION_FEATURE(id, bytes) \
  HID_COLLECTION(kLogical), \
    HID_REPORT_ID(id), \
    HID_USAGE(id), \
    HID_REPORT_COUNT(bytes), \
    HID_FEATURE(kData | kVariable | kAbsolute), \
  HID_END_COLLECTION
// clang-format on

}  // namespace

constexpr uint8_t kSpaceMouseProReportDescriptor[] BALLMOUSE_FLASH = {
    BRIDGE_APPLICATION_COLLECTION,
    BRIDGE_AXIS_REPORTS,

    // Report 3: the SpaceMouse Pro's 48 bits, only its populated keys declared, constant padding
    // between the groups, so bit k is Button usage k + 1 (docs/hid-devices.md §2.4). The physical
    // range and unit of the axes stay in force, as on the real device.
    HID_COLLECTION(kLogical),
    HID_REPORT_ID(kButtonReportId),
    HID_USAGE_PAGE(kButtonPage),
    HID_LOGICAL_MINIMUM(0),
    HID_LOGICAL_MAXIMUM(1),
    HID_REPORT_SIZE(1),
    HID_USAGE_MINIMUM(1),  // bits 0-2
    HID_USAGE_MAXIMUM(3),
    HID_REPORT_COUNT(3),
    HID_INPUT(kData | kVariable | kAbsolute),
    HID_REPORT_COUNT(1),  // bit 3
    HID_INPUT(kPadding),
    HID_USAGE_MINIMUM(5),  // bits 4-5
    HID_USAGE_MAXIMUM(6),
    HID_REPORT_COUNT(2),
    HID_INPUT(kData | kVariable | kAbsolute),
    HID_REPORT_COUNT(2),  // bits 6-7
    HID_INPUT(kPadding),
    HID_USAGE(9),  // bit 8
    HID_REPORT_COUNT(1),
    HID_INPUT(kData | kVariable | kAbsolute),
    HID_REPORT_COUNT(3),  // bits 9-11
    HID_INPUT(kPadding),
    HID_USAGE_MINIMUM(13),  // bits 12-15
    HID_USAGE_MAXIMUM(16),
    HID_REPORT_COUNT(4),
    HID_INPUT(kData | kVariable | kAbsolute),
    HID_REPORT_COUNT(6),  // bits 16-21
    HID_INPUT(kPadding),
    HID_USAGE_MINIMUM(23),  // bits 22-26
    HID_USAGE_MAXIMUM(27),
    HID_REPORT_COUNT(5),
    HID_INPUT(kData | kVariable | kAbsolute),
    HID_REPORT_COUNT(21),  // bits 27-47
    HID_INPUT(kPadding),
    HID_END_COLLECTION,

    BRIDGE_LED_REPORT,

    // The 3Dconnexion vendor block with the SpaceMouse Pro's features (docs/hid-devices.md §2.5):
    // all fields 8 bits, logical -128..127.
    HID_USAGE_PAGE_16(kThreeDconnexionVendorPage),
    HID_USAGE(kVendorCollectionUsage),
    HID_COLLECTION(kLogical),
    HID_LOGICAL_MINIMUM(-128),
    HID_LOGICAL_MAXIMUM(127),
    HID_REPORT_SIZE(8),
    THREEDCONNEXION_FEATURE(0x05, kOneByteFeature),
    THREEDCONNEXION_FEATURE(0x06, kOneByteFeature),
    THREEDCONNEXION_FEATURE(0x07, kOneByteFeature),
    THREEDCONNEXION_FEATURE(0x08, kSevenByteFeature),
    THREEDCONNEXION_FEATURE(0x09, kSevenByteFeature),
    THREEDCONNEXION_FEATURE(0x0A, kSevenByteFeature),
    THREEDCONNEXION_FEATURE(0x0B, kOneByteFeature),
    THREEDCONNEXION_FEATURE(0x13, kOneByteFeature),
    THREEDCONNEXION_FEATURE(0x14, kFourByteFeature),
    THREEDCONNEXION_FEATURE(0x15, kOneByteFeature),
    HID_END_COLLECTION,

    BRIDGE_VENDOR_REPORTS,
    HID_END_COLLECTION,
};
static_assert(sizeof(kSpaceMouseProReportDescriptor) == kSpaceMouseProReportDescriptorLength,
              "update kSpaceMouseProReportDescriptorLength");

constexpr uint8_t kGenericReportDescriptor[] BALLMOUSE_FLASH = {
    BRIDGE_APPLICATION_COLLECTION,
    BRIDGE_AXIS_REPORTS,

    // Report 3: usages 1..16 in 2 bytes. The physical range and unit go back to 0 first, and no
    // usage passes 16, so Linux never sees mouse buttons here (docs/hid-devices.md §1.1,
    // docs/bridge.md §2).
    HID_COLLECTION(kLogical),
    HID_REPORT_ID(kButtonReportId),
    HID_PHYSICAL_MINIMUM(0),
    HID_PHYSICAL_MAXIMUM(0),
    HID_UNIT_EXPONENT(0),
    HID_UNIT(kNoUnit),
    HID_USAGE_PAGE(kButtonPage),
    HID_USAGE_MINIMUM(1),
    HID_USAGE_MAXIMUM(16),
    HID_LOGICAL_MINIMUM(0),
    HID_LOGICAL_MAXIMUM(1),
    HID_REPORT_SIZE(1),
    HID_REPORT_COUNT(16),
    HID_INPUT(kData | kVariable | kAbsolute),
    HID_END_COLLECTION,

    BRIDGE_LED_REPORT,
    BRIDGE_VENDOR_REPORTS,
    HID_END_COLLECTION,
};
static_assert(sizeof(kGenericReportDescriptor) == kGenericReportDescriptorLength,
              "update kGenericReportDescriptorLength");

const uint8_t* hid_report_descriptor(Personality personality, size_t* length) {
  const PersonalityProfile profile = personality_profile(personality);
  *length = profile.report_descriptor_length;
  return profile.report_descriptor;
}

size_t feature_report_length(const PersonalityProfile& profile, uint8_t report_id) {
  if (report_id == kSettingsReportId) return kBridgeSettingsLength;
  if (report_id == kBootloaderReportId) return kBootloaderRequestLength;
  for (uint8_t i = 0; i < profile.vendor_feature_count; ++i) {
    FeatureReportRange range;
    flash_copy(&range, &profile.vendor_features[i], sizeof range);
    if (report_id >= range.first_id && report_id <= range.last_id) return range.length;
  }
  return 0;
}

size_t feature_report_length(Personality personality, uint8_t report_id) {
  return feature_report_length(personality_profile(personality), report_id);
}

}  // namespace ballmouse
