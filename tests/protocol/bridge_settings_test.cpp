// The settings record of feature report 0x42, checked against the layout table in
// protocol/bridge_settings.h. Expected CRCs come from CRC-16/CCITT-FALSE computed outside this
// code (Python's binascii.crc_hqx with initial value 0xFFFF).
#include "protocol/bridge_settings.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <iterator>
#include <vector>

namespace ballmouse {
namespace {

using Bytes = std::vector<uint8_t>;

// The defaults: version 1, spacemouse-pro, 256F:C631, sources 0-5, no signs, sensitivity
// 0x0100, dead zone 4, dominant off, 8 ms, keep-alive on, CRC 0xFD5E.
const Bytes kDefaultRecord = {0x01, 0x00, 0x00, 0x00, 0x01, 0x02, 0x03, 0x04, 0x05,
                              0x00, 0x00, 0x01, 0x04, 0x00, 0x08, 0x01, 0x5E, 0xFD};

// Every field away from its default: generic, 046D:C62B kept, sources Y and Z swapped and Ry and
// Rz swapped, Y, Z, Ry and Rz negated, sensitivity 2.5, dead zone 10, dominant on, 16 ms,
// keep-alive off, CRC 0x349D.
const Bytes kCustomRecord = {0x01, 0x01, 0x01, 0x00, 0x02, 0x01, 0x03, 0x05, 0x04,
                             0x36, 0x80, 0x02, 0x0A, 0x01, 0x10, 0x00, 0x9D, 0x34};

BridgeSettings custom_settings() {
  BridgeSettings settings = default_bridge_settings();
  settings.personality = Personality::generic;
  settings.pro_usb_id = ProUsbId::pro_wired_046d_c62b;
  settings.axis_map = AxisMap{{0, 2, 1, 3, 5, 4}, {1, -1, -1, 1, -1, -1}};
  settings.sensitivity = 0x0280;
  settings.dead_zone = 10;
  settings.dominant_axis = true;
  settings.report_period_ms = 16;
  settings.keep_alive = false;
  return settings;
}

Bytes encode(const BridgeSettings& settings) {
  Bytes record(kBridgeSettingsLength, 0xEE);
  EXPECT_EQ(encode_bridge_settings(settings, record.data()), SettingsError::none);
  return record;
}

SettingsError decode(const Bytes& record, BridgeSettings* settings) {
  return decode_bridge_settings(record.data(), record.size(), settings);
}

// The record with one byte replaced and the CRC recomputed, so that only the field check can
// reject it.
Bytes with_byte(Bytes record, size_t offset, uint8_t value) {
  record[offset] = value;
  const uint16_t crc = crc16_ccitt_false(record.data(), 16);
  record[16] = static_cast<uint8_t>(crc & 0xFF);
  record[17] = static_cast<uint8_t>(crc >> 8);
  return record;
}

void expect_same(const BridgeSettings& a, const BridgeSettings& b) {
  EXPECT_EQ(a.personality, b.personality);
  EXPECT_EQ(a.pro_usb_id, b.pro_usb_id);
  for (int i = 0; i < kAxisCount; ++i) {
    EXPECT_EQ(a.axis_map.source[i], b.axis_map.source[i]) << "axis " << i;
    EXPECT_EQ(a.axis_map.sign[i], b.axis_map.sign[i]) << "axis " << i;
  }
  EXPECT_EQ(a.sensitivity, b.sensitivity);
  EXPECT_EQ(a.dead_zone, b.dead_zone);
  EXPECT_EQ(a.dominant_axis, b.dominant_axis);
  EXPECT_EQ(a.report_period_ms, b.report_period_ms);
  EXPECT_EQ(a.keep_alive, b.keep_alive);
}

TEST(BridgeSettings, CrcIsCcittFalse) {
  const uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc16_ccitt_false(check, sizeof check), 0x29B1);
  EXPECT_EQ(crc16_ccitt_false(check, 0), 0xFFFF);
}

TEST(BridgeSettings, RecordFitsItsFeatureReport) {
  EXPECT_EQ(kBridgeSettingsLength, 18u);
  EXPECT_LE(kBridgeSettingsLength, 63u);
}

TEST(BridgeSettings, DefaultsAreTheDocumentedOnes) {
  const BridgeSettings settings = default_bridge_settings();
  EXPECT_EQ(settings.personality, Personality::spacemouse_pro);
  EXPECT_EQ(settings.pro_usb_id, ProUsbId::pro_wireless_256f_c631);
  for (int i = 0; i < kAxisCount; ++i) {
    EXPECT_EQ(settings.axis_map.source[i], i);
    EXPECT_EQ(settings.axis_map.sign[i], 1);
  }
  EXPECT_EQ(settings.sensitivity, 0x0100);
  // At most 2 % of the +-350 range.
  EXPECT_LE(settings.dead_zone * 100, 2 * 350);
  EXPECT_FALSE(settings.dominant_axis);
  EXPECT_EQ(settings.report_period_ms, 8);
  EXPECT_TRUE(settings.keep_alive);
  EXPECT_EQ(validate_bridge_settings(settings), SettingsError::none);
}

TEST(BridgeSettings, DefaultsEncodeByteForByte) {
  EXPECT_EQ(encode(default_bridge_settings()), kDefaultRecord);
}

TEST(BridgeSettings, EveryFieldEncodesAtItsOffset) {
  EXPECT_EQ(encode(custom_settings()), kCustomRecord);
}

TEST(BridgeSettings, DecodeGivesBackEveryField) {
  BridgeSettings decoded = default_bridge_settings();
  ASSERT_EQ(decode(kCustomRecord, &decoded), SettingsError::none);
  expect_same(decoded, custom_settings());

  ASSERT_EQ(decode(kDefaultRecord, &decoded), SettingsError::none);
  expect_same(decoded, default_bridge_settings());
}

TEST(BridgeSettings, RoundTripsAtTheRangeEnds) {
  BridgeSettings settings = default_bridge_settings();
  settings.sensitivity = kSensitivityMin;
  settings.dead_zone = kDeadZoneMax;
  settings.report_period_ms = kReportPeriodMinMs;
  settings.axis_map = AxisMap{{5, 5, 5, 0, 0, 0}, {-1, -1, -1, -1, -1, -1}};
  BridgeSettings decoded = default_bridge_settings();
  ASSERT_EQ(decode(encode(settings), &decoded), SettingsError::none);
  expect_same(decoded, settings);

  settings.sensitivity = kSensitivityMax;
  settings.report_period_ms = kReportPeriodMaxMs;
  ASSERT_EQ(decode(encode(settings), &decoded), SettingsError::none);
  expect_same(decoded, settings);
}

TEST(BridgeSettings, DocumentedRangesAreTheValidatedOnes) {
  EXPECT_EQ(kSensitivityMin, 0x0010);
  EXPECT_EQ(kSensitivityMax, 0x1000);
  EXPECT_EQ(kDeadZoneMax, 100);
  EXPECT_EQ(kReportPeriodMinMs, 4);
  EXPECT_EQ(kReportPeriodMaxMs, 64);
}

TEST(BridgeSettings, PaddedFeatureBufferDecodes) {
  Bytes padded = kCustomRecord;
  padded.resize(63, 0xAA);
  BridgeSettings decoded = default_bridge_settings();
  ASSERT_EQ(decode(padded, &decoded), SettingsError::none);
  expect_same(decoded, custom_settings());
}

TEST(BridgeSettings, BlankEepromIsABadVersion) {
  BridgeSettings settings = custom_settings();
  EXPECT_EQ(decode(Bytes(kBridgeSettingsLength, 0xFF), &settings), SettingsError::bad_version);
  EXPECT_EQ(decode(Bytes(kBridgeSettingsLength, 0x00), &settings), SettingsError::bad_version);
  expect_same(settings, custom_settings());
}

TEST(BridgeSettings, ShortOrEmptyRecordIsABadLength) {
  BridgeSettings settings = custom_settings();
  EXPECT_EQ(decode_bridge_settings(kDefaultRecord.data(), 0, &settings), SettingsError::bad_length);
  EXPECT_EQ(decode_bridge_settings(kDefaultRecord.data(), kBridgeSettingsLength - 1, &settings),
            SettingsError::bad_length);
  expect_same(settings, custom_settings());
}

TEST(BridgeSettings, AnySingleBitFlipIsCaught) {
  for (size_t offset = 0; offset < kBridgeSettingsLength; ++offset) {
    for (int bit = 0; bit < 8; ++bit) {
      Bytes corrupted = kDefaultRecord;
      corrupted[offset] = static_cast<uint8_t>(corrupted[offset] ^ (1 << bit));
      BridgeSettings settings = custom_settings();
      const SettingsError error = decode(corrupted, &settings);
      EXPECT_EQ(error, offset == 0 ? SettingsError::bad_version : SettingsError::bad_crc)
          << "byte " << offset << " bit " << bit;
      expect_same(settings, custom_settings());
    }
  }
}

struct FieldCase {
  size_t offset;
  uint8_t value;
  SettingsError error;
};

TEST(BridgeSettings, OutOfRangeFieldsAreRejectedWithTheirOwnError) {
  const FieldCase cases[] = {
      {1, 2, SettingsError::bad_personality},     {1, 0xFF, SettingsError::bad_personality},
      {2, 2, SettingsError::bad_usb_id},          {3, 6, SettingsError::bad_axis_source},
      {8, 0xFF, SettingsError::bad_axis_source},  {9, 0x40, SettingsError::bad_axis_sign},
      {9, 0x80, SettingsError::bad_axis_sign},    {10, 0x0F, SettingsError::bad_sensitivity},
      {11, 0x10, SettingsError::bad_sensitivity}, {12, 101, SettingsError::bad_dead_zone},
      {13, 2, SettingsError::bad_dominant_axis},  {14, 3, SettingsError::bad_report_period},
      {14, 65, SettingsError::bad_report_period}, {15, 2, SettingsError::bad_keep_alive},
  };
  for (const FieldCase& field : cases) {
    Bytes record = kDefaultRecord;
    if (field.offset == 10) record[11] = 0x00;  // sensitivity 0x000F, just below 1/16
    if (field.offset == 11) record[10] = 0x01;  // sensitivity 0x1001, just above 16
    record = with_byte(record, field.offset, field.value);
    BridgeSettings settings = custom_settings();
    EXPECT_EQ(decode(record, &settings), field.error)
        << "byte " << field.offset << " = " << int{field.value};
    expect_same(settings, custom_settings());
  }
}

TEST(BridgeSettings, SensitivityZeroWouldSilenceTheBridgeAndIsRejected) {
  Bytes record = with_byte(with_byte(kDefaultRecord, 10, 0), 11, 0);
  BridgeSettings settings = default_bridge_settings();
  EXPECT_EQ(decode(record, &settings), SettingsError::bad_sensitivity);
}

TEST(BridgeSettings, EncodeRefusesInvalidSettingsAndWritesNothing) {
  BridgeSettings settings = default_bridge_settings();
  settings.axis_map.sign[2] = 0;
  Bytes record(kBridgeSettingsLength, 0xEE);
  EXPECT_EQ(encode_bridge_settings(settings, record.data()), SettingsError::bad_axis_sign);
  EXPECT_EQ(record, Bytes(kBridgeSettingsLength, 0xEE));

  settings = default_bridge_settings();
  settings.personality = static_cast<Personality>(7);
  EXPECT_EQ(validate_bridge_settings(settings), SettingsError::bad_personality);
  settings = default_bridge_settings();
  settings.pro_usb_id = static_cast<ProUsbId>(2);
  EXPECT_EQ(validate_bridge_settings(settings), SettingsError::bad_usb_id);
  settings = default_bridge_settings();
  settings.axis_map.source[4] = 6;
  EXPECT_EQ(validate_bridge_settings(settings), SettingsError::bad_axis_source);
  settings = default_bridge_settings();
  settings.report_period_ms = 0;
  EXPECT_EQ(validate_bridge_settings(settings), SettingsError::bad_report_period);
}

TEST(BridgeSettings, UsbIdFollowsPersonalityAndProChoice) {
  BridgeSettings settings = default_bridge_settings();
  EXPECT_EQ(bridge_usb_id(settings).vendor, 0x256F);
  EXPECT_EQ(bridge_usb_id(settings).product, 0xC631);
  settings.pro_usb_id = ProUsbId::pro_wired_046d_c62b;
  EXPECT_EQ(bridge_usb_id(settings).vendor, 0x046D);
  EXPECT_EQ(bridge_usb_id(settings).product, 0xC62B);
  settings.personality = Personality::generic;
  EXPECT_EQ(bridge_usb_id(settings).vendor, 0x1209);
  EXPECT_EQ(bridge_usb_id(settings).product, 0x0001);
}

TEST(BridgeSettings, EveryErrorHasItsOwnName) {
  const SettingsError errors[] = {
      SettingsError::bad_length,        SettingsError::bad_version,
      SettingsError::bad_crc,           SettingsError::bad_personality,
      SettingsError::bad_usb_id,        SettingsError::bad_axis_source,
      SettingsError::bad_axis_sign,     SettingsError::bad_sensitivity,
      SettingsError::bad_dead_zone,     SettingsError::bad_dominant_axis,
      SettingsError::bad_report_period, SettingsError::bad_keep_alive,
  };
  for (size_t i = 0; i < std::size(errors); ++i) {
    for (size_t j = i + 1; j < std::size(errors); ++j) {
      EXPECT_STRNE(settings_error_name(errors[i]), settings_error_name(errors[j]));
    }
  }
}

}  // namespace
}  // namespace ballmouse
