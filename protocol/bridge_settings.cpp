#include "bridge_settings.h"

#include "personality_profile.h"

namespace ballmouse {
namespace {

// Byte offsets of the version 1 layout (table in the header).
constexpr size_t kVersionOffset = 0;
constexpr size_t kPersonalityOffset = 1;
constexpr size_t kProUsbIdOffset = 2;
constexpr size_t kAxisSourceOffset = 3;
constexpr size_t kAxisSignOffset = 9;
constexpr size_t kSensitivityOffset = 10;
constexpr size_t kDeadZoneOffset = 12;
constexpr size_t kDominantAxisOffset = 13;
constexpr size_t kReportPeriodOffset = 14;
constexpr size_t kKeepAliveOffset = 15;
constexpr size_t kCrcOffset = 16;
static_assert(kCrcOffset + 2 == kBridgeSettingsLength, "layout and length disagree");

constexpr uint8_t kAllAxisSignBits = (1 << kAxisCount) - 1;

uint16_t get_uint16(const uint8_t* in) {
  return static_cast<uint16_t>(in[0] | static_cast<uint16_t>(in[1]) << 8);
}

void put_uint16(uint16_t value, uint8_t* out) {
  out[0] = static_cast<uint8_t>(value & 0xFF);
  out[1] = static_cast<uint8_t>(value >> 8);
}

// Booleans travel as 0 or 1 only, so that every record has a single valid spelling.
bool decode_flag(uint8_t byte, bool* flag) {
  if (byte > 1) return false;
  *flag = byte == 1;
  return true;
}

bool known_personality(Personality personality) {
  return find_personality(kPersonalityTable, personality, nullptr);
}

}  // namespace

uint16_t crc16_ccitt_false(const uint8_t* bytes, size_t length) {
  uint16_t crc = 0xFFFF;
  for (size_t i = 0; i < length; ++i) {
    crc = static_cast<uint16_t>(crc ^ static_cast<uint16_t>(bytes[i]) << 8);
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x8000) != 0 ? static_cast<uint16_t>(crc << 1 ^ 0x1021)
                                : static_cast<uint16_t>(crc << 1);
    }
  }
  return crc;
}

SettingsError validate_bridge_settings(const BridgeSettings& settings) {
  if (!known_personality(settings.personality)) return SettingsError::bad_personality;
  if (settings.pro_usb_id != ProUsbId::pro_wireless_256f_c631 &&
      settings.pro_usb_id != ProUsbId::pro_wired_046d_c62b) {
    return SettingsError::bad_usb_id;
  }
  for (int i = 0; i < kAxisCount; ++i) {
    if (settings.axis_map.source[i] >= kAxisCount) return SettingsError::bad_axis_source;
  }
  for (int i = 0; i < kAxisCount; ++i) {
    if (settings.axis_map.sign[i] != 1 && settings.axis_map.sign[i] != -1) {
      return SettingsError::bad_axis_sign;
    }
  }
  if (settings.sensitivity < kSensitivityMin || settings.sensitivity > kSensitivityMax) {
    return SettingsError::bad_sensitivity;
  }
  if (settings.dead_zone > kDeadZoneMax) return SettingsError::bad_dead_zone;
  if (settings.report_period_ms < kReportPeriodMinMs ||
      settings.report_period_ms > kReportPeriodMaxMs) {
    return SettingsError::bad_report_period;
  }
  return SettingsError::none;
}

SettingsError encode_bridge_settings(const BridgeSettings& settings,
                                     uint8_t record[kBridgeSettingsLength]) {
  const SettingsError error = validate_bridge_settings(settings);
  if (error != SettingsError::none) return error;
  record[kVersionOffset] = kBridgeSettingsVersion;
  record[kPersonalityOffset] = static_cast<uint8_t>(settings.personality);
  record[kProUsbIdOffset] = static_cast<uint8_t>(settings.pro_usb_id);
  uint8_t sign_bits = 0;
  for (int i = 0; i < kAxisCount; ++i) {
    record[kAxisSourceOffset + i] = settings.axis_map.source[i];
    if (settings.axis_map.sign[i] < 0) sign_bits = static_cast<uint8_t>(sign_bits | 1 << i);
  }
  record[kAxisSignOffset] = sign_bits;
  put_uint16(settings.sensitivity, record + kSensitivityOffset);
  record[kDeadZoneOffset] = settings.dead_zone;
  record[kDominantAxisOffset] = settings.dominant_axis ? 1 : 0;
  record[kReportPeriodOffset] = settings.report_period_ms;
  record[kKeepAliveOffset] = settings.keep_alive ? 1 : 0;
  put_uint16(crc16_ccitt_false(record, kCrcOffset), record + kCrcOffset);
  return SettingsError::none;
}

SettingsError decode_bridge_settings(const uint8_t* record, size_t length,
                                     BridgeSettings* settings) {
  if (length == 0) return SettingsError::bad_length;
  if (record[kVersionOffset] != kBridgeSettingsVersion) return SettingsError::bad_version;
  if (length < kBridgeSettingsLength) return SettingsError::bad_length;
  if (get_uint16(record + kCrcOffset) != crc16_ccitt_false(record, kCrcOffset)) {
    return SettingsError::bad_crc;
  }

  BridgeSettings decoded{};
  decoded.personality = static_cast<Personality>(record[kPersonalityOffset]);
  if (!known_personality(decoded.personality)) return SettingsError::bad_personality;
  if (record[kProUsbIdOffset] > static_cast<uint8_t>(ProUsbId::pro_wired_046d_c62b)) {
    return SettingsError::bad_usb_id;
  }
  decoded.pro_usb_id = static_cast<ProUsbId>(record[kProUsbIdOffset]);
  const uint8_t sign_bits = record[kAxisSignOffset];
  if ((sign_bits & ~kAllAxisSignBits) != 0) return SettingsError::bad_axis_sign;
  for (int i = 0; i < kAxisCount; ++i) {
    decoded.axis_map.source[i] = record[kAxisSourceOffset + i];
    decoded.axis_map.sign[i] = (sign_bits >> i & 1) != 0 ? int8_t{-1} : int8_t{1};
  }
  decoded.sensitivity = get_uint16(record + kSensitivityOffset);
  decoded.dead_zone = record[kDeadZoneOffset];
  if (!decode_flag(record[kDominantAxisOffset], &decoded.dominant_axis)) {
    return SettingsError::bad_dominant_axis;
  }
  decoded.report_period_ms = record[kReportPeriodOffset];
  if (!decode_flag(record[kKeepAliveOffset], &decoded.keep_alive)) {
    return SettingsError::bad_keep_alive;
  }
  const SettingsError error = validate_bridge_settings(decoded);
  if (error != SettingsError::none) return error;
  *settings = decoded;
  return SettingsError::none;
}

UsbId bridge_usb_id(const BridgeSettings& settings) {
  return personality_identity(personality_profile(settings.personality), settings.pro_usb_id)
      .usb_id;
}

const char* settings_error_name(SettingsError error) {
  switch (error) {
    case SettingsError::none:
      return "none";
    case SettingsError::bad_length:
      return "settings record too short";
    case SettingsError::bad_version:
      return "unknown settings version";
    case SettingsError::bad_crc:
      return "settings CRC mismatch";
    case SettingsError::bad_personality:
      return "unknown personality";
    case SettingsError::bad_usb_id:
      return "unknown USB ID";
    case SettingsError::bad_axis_source:
      return "axis source out of range";
    case SettingsError::bad_axis_sign:
      return "bad axis sign";
    case SettingsError::bad_sensitivity:
      return "sensitivity out of range";
    case SettingsError::bad_dead_zone:
      return "dead zone out of range";
    case SettingsError::bad_dominant_axis:
      return "bad dominant-axis flag";
    case SettingsError::bad_report_period:
      return "report period out of range";
    case SettingsError::bad_keep_alive:
      return "bad keep-alive flag";
  }
  return "unknown settings error";
}

}  // namespace ballmouse
