// The bridge's report descriptors (docs/bridge.md §2), read back by a small item walker written for
// this test alone (HID 1.11 6.2.2), so that the structure is checked by code that shares nothing
// with the macros that wrote it.
#include "protocol/hid_descriptor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "protocol/bridge_settings.h"

namespace ballmouse {
namespace {

enum class Main { input, output, feature };

struct Collection {
  uint8_t kind;    // 0 physical, 1 application, 2 logical
  uint32_t usage;  // page << 16 | id; 0 when the collection has none
};

struct Globals {
  uint32_t usage_page = 0;
  int32_t logical_min = 0;
  int32_t logical_max = 0;
  int32_t physical_min = 0;
  int32_t physical_max = 0;
  int32_t unit_exponent = 0;
  uint32_t unit = 0;
  uint32_t report_size = 0;
  uint32_t report_count = 0;
  uint32_t report_id = 0;
};

// One Input, Output or Feature item.
struct Field {
  Main main;
  uint32_t flags;
  Globals globals;
  uint32_t bit_offset;           // within the report payload, after the ID
  std::vector<uint32_t> usages;  // one per value (page << 16 | id); empty for constants
  std::vector<Collection> enclosing;
};

struct Walk {
  std::string error;  // empty when the descriptor is well formed
  std::vector<Field> fields;
  std::vector<std::pair<Collection, int>> collections;  // with their nesting depth
  int top_level_collections = 0;
};

int32_t sign_extend(uint32_t value, int bytes) {
  if (bytes == 1) return static_cast<int8_t>(value);
  if (bytes == 2) return static_cast<int16_t>(value);
  return static_cast<int32_t>(value);
}

Walk walk(const uint8_t* data, size_t length) {
  Walk result;
  Globals globals;
  std::vector<uint32_t> usages;
  // A plain pair, not std::optional: g++ -O2 warns maybe-uninitialized through optional here.
  bool has_usage_minimum = false;
  uint32_t usage_minimum = 0;
  std::vector<Collection> open;
  std::map<std::pair<Main, uint32_t>, uint32_t> bits_so_far;

  size_t at = 0;
  while (at < length) {
    const uint8_t prefix = data[at];
    if (prefix == 0xFE) {
      result.error = "long item at " + std::to_string(at);
      return result;
    }
    const int size = (prefix & 3) == 3 ? 4 : prefix & 3;
    if (at + 1 + size > length) {
      result.error = "item runs past the end at " + std::to_string(at);
      return result;
    }
    uint32_t value = 0;
    for (int i = 0; i < size; ++i)
      value |= static_cast<uint32_t>(data[at + 1 + i]) << (8 * i);
    const int32_t signed_value = sign_extend(value, size);
    const int type = prefix >> 2 & 3;
    const int tag = prefix >> 4;
    at += 1 + size;

    auto full_usage = [&](uint32_t usage) {
      return size == 4 ? usage : globals.usage_page << 16 | usage;
    };

    if (type == 1) {  // global
      switch (tag) {
        case 0x0:
          globals.usage_page = value;
          break;
        case 0x1:
          globals.logical_min = signed_value;
          break;
        case 0x2:
          globals.logical_max = signed_value;
          break;
        case 0x3:
          globals.physical_min = signed_value;
          break;
        case 0x4:
          globals.physical_max = signed_value;
          break;
        case 0x5:
          globals.unit_exponent = sign_extend(value << 28, 4) >> 28;
          break;
        case 0x6:
          globals.unit = value;
          break;
        case 0x7:
          globals.report_size = value;
          break;
        case 0x8:
          globals.report_id = value;
          break;
        case 0x9:
          globals.report_count = value;
          break;
        default:
          result.error = "unexpected global tag";
          return result;
      }
    } else if (type == 2) {  // local
      switch (tag) {
        case 0x0:
          usages.push_back(full_usage(value));
          break;
        case 0x1:
          usage_minimum = full_usage(value);
          has_usage_minimum = true;
          break;
        case 0x2:
          if (!has_usage_minimum) {
            result.error = "usage maximum without minimum";
            return result;
          }
          for (uint32_t u = usage_minimum; u <= full_usage(value); ++u)
            usages.push_back(u);
          has_usage_minimum = false;
          break;
        default:
          result.error = "unexpected local tag";
          return result;
      }
    } else if (type == 0) {  // main
      if (tag == 0xA) {
        const Collection collection{static_cast<uint8_t>(value), usages.empty() ? 0 : usages[0]};
        if (open.empty()) ++result.top_level_collections;
        open.push_back(collection);
        result.collections.emplace_back(collection, static_cast<int>(open.size()));
      } else if (tag == 0xC) {
        if (open.empty()) {
          result.error = "end collection without collection at " + std::to_string(at - 1);
          return result;
        }
        open.pop_back();
      } else if (tag == 0x8 || tag == 0x9 || tag == 0xB) {
        Field field;
        field.main = tag == 0x8 ? Main::input : tag == 0x9 ? Main::output : Main::feature;
        field.flags = value;
        field.globals = globals;
        uint32_t& bits = bits_so_far[{field.main, globals.report_id}];
        field.bit_offset = bits;
        bits += globals.report_size * globals.report_count;
        const bool constant = (value & 1) != 0;
        if (!constant) {
          if (usages.empty()) {
            result.error = "data field without usage at " + std::to_string(at - 2);
            return result;
          }
          for (uint32_t i = 0; i < globals.report_count; ++i) {
            field.usages.push_back(usages[std::min<size_t>(i, usages.size() - 1)]);
          }
        }
        field.enclosing = open;
        result.fields.push_back(field);
      } else {
        result.error = "unexpected main tag";
        return result;
      }
      usages.clear();
      has_usage_minimum = false;
    } else {
      result.error = "reserved item type";
      return result;
    }
  }
  if (!open.empty()) result.error = "collections left open";
  return result;
}

Walk walk(Personality personality) {
  size_t length = 0;
  const uint8_t* descriptor = hid_report_descriptor(personality, &length);
  return walk(descriptor, length);
}

// Payload bits per (main item, report ID).
std::map<std::pair<Main, uint32_t>, uint32_t> report_bits(const Walk& w) {
  std::map<std::pair<Main, uint32_t>, uint32_t> bits;
  for (const Field& field : w.fields) {
    bits[{field.main, field.globals.report_id}] +=
        field.globals.report_size * field.globals.report_count;
  }
  return bits;
}

std::vector<const Field*> fields_of(const Walk& w, Main main, uint32_t report_id) {
  std::vector<const Field*> found;
  for (const Field& field : w.fields) {
    if (field.main == main && field.globals.report_id == report_id) found.push_back(&field);
  }
  return found;
}

constexpr uint32_t usage(uint32_t page, uint32_t id) {
  return page << 16 | id;
}
constexpr uint32_t kGenericDesktop = 0x01;
constexpr uint32_t kButton = 0x09;

// The SpaceMouse Pro feature reports of docs/hid-devices.md §2.5 and their payload lengths.
const std::map<uint32_t, uint32_t> kProVendorFeatureBytes = {
    {0x05, 1}, {0x06, 1}, {0x07, 1}, {0x08, 7}, {0x09, 7},
    {0x0A, 7}, {0x0B, 1}, {0x13, 1}, {0x14, 4}, {0x15, 1}};

const Personality kPersonalities[] = {Personality::spacemouse_pro, Personality::generic};

TEST(HidDescriptor, WalksCleanlyWithBalancedCollections) {
  for (const Personality personality : kPersonalities) {
    const Walk w = walk(personality);
    EXPECT_EQ(w.error, "") << static_cast<int>(personality);
    EXPECT_FALSE(w.fields.empty());
  }
}

TEST(HidDescriptor, WalkerRejectsTruncationAndUnbalancedCollections) {
  size_t length = 0;
  const uint8_t* descriptor = hid_report_descriptor(Personality::generic, &length);
  // Cutting off the final End Collection leaves the application open; cutting inside the
  // 3-byte Logical Minimum of report 1 leaves an item running past the end.
  EXPECT_EQ(walk(descriptor, length - 1).error, "collections left open");
  EXPECT_NE(walk(descriptor, 12).error.find("past the end"), std::string::npos);
  const uint8_t stray_end[] = {0xC0};
  EXPECT_NE(walk(stray_end, 1).error, "");
}

TEST(HidDescriptor, LengthsAreTheDeclaredOnes) {
  size_t length = 0;
  EXPECT_EQ(hid_report_descriptor(Personality::spacemouse_pro, &length),
            kSpaceMouseProReportDescriptor);
  EXPECT_EQ(length, kSpaceMouseProReportDescriptorLength);
  EXPECT_EQ(hid_report_descriptor(Personality::generic, &length), kGenericReportDescriptor);
  EXPECT_EQ(length, kGenericReportDescriptorLength);
}

TEST(HidDescriptor, OneApplicationCollectionMultiAxisControllerHoldsEverything) {
  for (const Personality personality : kPersonalities) {
    const Walk w = walk(personality);
    ASSERT_EQ(w.error, "");
    EXPECT_EQ(w.top_level_collections, 1);
    ASSERT_FALSE(w.collections.empty());
    EXPECT_EQ(w.collections[0].first.kind, 1);  // application
    EXPECT_EQ(w.collections[0].first.usage, usage(kGenericDesktop, 0x08));
    for (const Field& field : w.fields) {
      ASSERT_GE(field.enclosing.size(), 2u) << "every field sits in a nested collection";
      EXPECT_EQ(field.enclosing[0].usage, usage(kGenericDesktop, 0x08));
    }
  }
}

TEST(HidDescriptor, EveryReportIsWholeBytesOfTheDocumentedSize) {
  for (const Personality personality : kPersonalities) {
    const Walk w = walk(personality);
    ASSERT_EQ(w.error, "");
    std::map<std::pair<Main, uint32_t>, uint32_t> expected = {
        {{Main::input, 1}, 6 * 8},
        {{Main::input, 2}, 6 * 8},
        {{Main::input, 3}, personality == Personality::generic ? 2u * 8 : 6u * 8},
        {{Main::output, 4}, 1 * 8},
        {{Main::feature, 0x42}, 8 * static_cast<uint32_t>(kBridgeSettingsLength)},
        {{Main::feature, 0x43}, 8 * static_cast<uint32_t>(kBootloaderRequestLength)},
    };
    if (personality == Personality::spacemouse_pro) {
      for (const auto& [id, bytes] : kProVendorFeatureBytes)
        expected[{Main::feature, id}] = bytes * 8;
    }
    const auto bits = report_bits(w);
    for (const auto& [key, size] : bits) {
      EXPECT_EQ(size % 8, 0u) << "report " << key.second << " is not whole bytes";
    }
    EXPECT_EQ(bits, expected);
  }
}

TEST(HidDescriptor, ReportSizesAgreeWithTheReportCodec) {
  for (const Personality personality : kPersonalities) {
    const auto bits = report_bits(walk(personality));
    EXPECT_EQ(1 + bits.at({Main::input, kTranslationReportId}) / 8, kAxisReportLength);
    EXPECT_EQ(1 + bits.at({Main::input, kRotationReportId}) / 8, kAxisReportLength);
    EXPECT_EQ(1 + bits.at({Main::input, kButtonReportId}) / 8, button_report_length(personality));
    EXPECT_EQ(1 + bits.at({Main::output, kLedReportId}) / 8, kLedReportLength);
    size_t largest_input = 0;
    for (const auto& [key, size] : bits) {
      if (key.first == Main::input) largest_input = std::max<size_t>(largest_input, 1 + size / 8);
    }
    EXPECT_EQ(largest_input, kMaxInputReportLength);
  }
}

TEST(HidDescriptor, FeatureLengthsAgreeWithTheDescriptor) {
  for (const Personality personality : kPersonalities) {
    const auto bits = report_bits(walk(personality));
    for (uint32_t id = 1; id < 256; ++id) {
      const auto found = bits.find({Main::feature, id});
      const size_t declared = found == bits.end() ? 0 : found->second / 8;
      EXPECT_EQ(feature_report_length(personality, static_cast<uint8_t>(id)), declared)
          << "feature " << id;
    }
  }
}

void expect_axis_field(const Walk& w, uint32_t report_id, std::vector<uint32_t> axis_usages) {
  const auto fields = fields_of(w, Main::input, report_id);
  ASSERT_EQ(fields.size(), 1u);
  const Field& field = *fields[0];
  EXPECT_EQ(field.usages, axis_usages);
  EXPECT_EQ(field.globals.report_size, 16u);
  EXPECT_EQ(field.globals.logical_min, -350);
  EXPECT_EQ(field.globals.logical_max, 350);
  EXPECT_EQ(field.globals.physical_min, -1400);
  EXPECT_EQ(field.globals.physical_max, 1400);
  EXPECT_EQ(field.globals.unit_exponent, -4);
  EXPECT_EQ(field.globals.unit, 0x11u);  // SI linear, centimetre
  EXPECT_EQ(field.flags, 0x02u);         // Data, Variable, Absolute
}

TEST(HidDescriptor, AxisReportsAreAbsoluteSixteenBitPlusMinus350) {
  for (const Personality personality : kPersonalities) {
    const Walk w = walk(personality);
    ASSERT_EQ(w.error, "");
    expect_axis_field(w, 1, {usage(1, 0x30), usage(1, 0x31), usage(1, 0x32)});
    expect_axis_field(w, 2, {usage(1, 0x33), usage(1, 0x34), usage(1, 0x35)});
  }
}

// Button usage per payload bit of report 3 (0 for padding), and checks that every bit is a
// one-bit 0..1 field.
std::vector<uint32_t> button_usage_per_bit(const Walk& w) {
  std::vector<uint32_t> per_bit;
  for (const Field* field : fields_of(w, Main::input, kButtonReportId)) {
    EXPECT_EQ(field->globals.report_size, 1u);
    EXPECT_EQ(field->bit_offset, per_bit.size());
    for (uint32_t i = 0; i < field->globals.report_count; ++i) {
      if (field->usages.empty()) {
        per_bit.push_back(0);
      } else {
        EXPECT_EQ(field->globals.logical_min, 0);
        EXPECT_EQ(field->globals.logical_max, 1);
        EXPECT_EQ(field->flags, 0x02u);
        per_bit.push_back(field->usages[i]);
      }
    }
  }
  return per_bit;
}

TEST(HidDescriptor, SpaceMouseProButtonsAreExactlyThePopulatedKeys) {
  const Walk w = walk(Personality::spacemouse_pro);
  ASSERT_EQ(w.error, "");
  const std::vector<uint32_t> per_bit = button_usage_per_bit(w);
  ASSERT_EQ(per_bit.size(), 48u);
  // docs/hid-devices.md §2.4: bits 0-2, 4-5, 8, 12-15, 22-26 hold usage bit + 1; the rest is
  // padding.
  const std::set<int> populated = {0, 1, 2, 4, 5, 8, 12, 13, 14, 15, 22, 23, 24, 25, 26};
  for (int bit = 0; bit < 48; ++bit) {
    const uint32_t expected = populated.count(bit) ? usage(kButton, bit + 1) : 0;
    EXPECT_EQ(per_bit[bit], expected) << "bit " << bit;
  }
  uint32_t mask = 0;
  for (int bit = 0; bit < 32; ++bit) {
    if (per_bit[bit] != 0) mask |= 1u << bit;
  }
  EXPECT_EQ(mask, 0x07C0F137u);
  EXPECT_EQ(declared_button_usages(Personality::spacemouse_pro), mask);
}

TEST(HidDescriptor, GenericButtonsAreUsagesOneToSixteenWithoutPhysicalUnits) {
  const Walk w = walk(Personality::generic);
  ASSERT_EQ(w.error, "");
  const std::vector<uint32_t> per_bit = button_usage_per_bit(w);
  ASSERT_EQ(per_bit.size(), 16u);
  for (int bit = 0; bit < 16; ++bit)
    EXPECT_EQ(per_bit[bit], usage(kButton, bit + 1));
  EXPECT_EQ(declared_button_usages(Personality::generic), 0xFFFFu);
  for (const Field* field : fields_of(w, Main::input, kButtonReportId)) {
    EXPECT_EQ(field->globals.physical_min, 0);
    EXPECT_EQ(field->globals.physical_max, 0);
    EXPECT_EQ(field->globals.unit_exponent, 0);
    EXPECT_EQ(field->globals.unit, 0u);
  }
  // Usages 17 and up would be mouse buttons on Linux (docs/hid-devices.md §1.1).
  for (const Field& field : w.fields) {
    for (const uint32_t u : field.usages) {
      if (u >> 16 == kButton) {
        EXPECT_LE(u & 0xFFFF, 16u);
      }
    }
  }
}

TEST(HidDescriptor, LedOutputIsBitZeroThenSevenBitsOfPadding) {
  for (const Personality personality : kPersonalities) {
    const Walk w = walk(personality);
    const auto fields = fields_of(w, Main::output, kLedReportId);
    ASSERT_EQ(fields.size(), 2u);
    EXPECT_EQ(fields[0]->usages, (std::vector<uint32_t>{usage(0x08, 0x4B)}));
    EXPECT_EQ(fields[0]->globals.report_size, 1u);
    EXPECT_EQ(fields[0]->flags & 1, 0u);
    EXPECT_EQ(fields[1]->bit_offset, 1u);
    EXPECT_EQ(fields[1]->globals.report_size * fields[1]->globals.report_count, 7u);
    EXPECT_EQ(fields[1]->flags & 1, 1u);  // constant
  }
}

TEST(HidDescriptor, SettingsReportIsInItsOwnVendorCollectionNotOnThe3DconnexionPage) {
  for (const Personality personality : kPersonalities) {
    const Walk w = walk(personality);
    const auto fields = fields_of(w, Main::feature, kSettingsReportId);
    ASSERT_EQ(fields.size(), 1u);
    const Field& field = *fields[0];
    EXPECT_EQ(field.globals.report_size, 8u);
    EXPECT_EQ(field.globals.logical_min, 0);
    EXPECT_EQ(field.globals.logical_max, 255);
    ASSERT_EQ(field.enclosing.size(), 2u);
    const Collection& own = field.enclosing[1];
    EXPECT_EQ(own.kind, 2);  // logical
    const uint32_t page = own.usage >> 16;
    EXPECT_GE(page, 0xFF00u);
    EXPECT_NE(page, 0xFF00u);
    EXPECT_EQ(page, kBridgeVendorUsagePage);
    EXPECT_EQ(field.usages[0] >> 16, page);
  }
}

TEST(HidDescriptor, BootloaderRequestSharesTheSettingsVendorCollection) {
  for (const Personality personality : kPersonalities) {
    const Walk w = walk(personality);
    const auto request = fields_of(w, Main::feature, kBootloaderReportId);
    const auto settings = fields_of(w, Main::feature, kSettingsReportId);
    ASSERT_EQ(request.size(), 1u);
    ASSERT_EQ(settings.size(), 1u);
    EXPECT_EQ(request[0]->globals.report_size, 8u);
    ASSERT_EQ(request[0]->enclosing.size(), 2u);
    EXPECT_EQ(request[0]->enclosing[1].usage, settings[0]->enclosing[1].usage);
    EXPECT_EQ(request[0]->usages[0] >> 16, kBridgeVendorUsagePage);
  }
}

TEST(HidDescriptor, SpaceMouseProKeepsThe3DconnexionVendorBlock) {
  const Walk w = walk(Personality::spacemouse_pro);
  for (const auto& [id, bytes] : kProVendorFeatureBytes) {
    const auto fields = fields_of(w, Main::feature, id);
    ASSERT_EQ(fields.size(), 1u) << "feature " << id;
    const Field& field = *fields[0];
    EXPECT_EQ(field.globals.report_size, 8u);
    EXPECT_EQ(field.globals.logical_min, -128);
    EXPECT_EQ(field.globals.logical_max, 127);
    ASSERT_GE(field.enclosing.size(), 3u);
    EXPECT_EQ(field.enclosing[1].kind, 2);
    EXPECT_EQ(field.enclosing[1].usage, usage(0xFF00, 0x01));
    EXPECT_EQ(field.enclosing.back().kind, 2);
    EXPECT_EQ(field.usages[0] >> 16, 0xFF00u);
  }
}

TEST(HidDescriptor, GenericHasNo3DconnexionVendorBlock) {
  const Walk w = walk(Personality::generic);
  for (const Field& field : w.fields) {
    for (const uint32_t u : field.usages)
      EXPECT_NE(u >> 16, 0xFF00u);
  }
  for (const auto& [collection, depth] : w.collections)
    EXPECT_NE(collection.usage >> 16, 0xFF00u);
}

TEST(HidDescriptor, ReportIdsAreNeverZero) {
  for (const Personality personality : kPersonalities) {
    for (const Field& field : walk(personality).fields)
      EXPECT_NE(field.globals.report_id, 0u);
  }
}

}  // namespace
}  // namespace ballmouse
