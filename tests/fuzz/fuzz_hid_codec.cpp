// libFuzzer target for the bridge's HID codec: the settings record decoder and the report
// decoders take bytes from the host, so no input may crash them, and whatever they accept must
// re-encode to the same bytes. The mapping then runs on the accepted settings and must stay
// within the declared report ranges.
#include <stddef.h>
#include <stdint.h>

#include "protocol/bridge_mapping.h"
#include "protocol/bridge_settings.h"
#include "protocol/hid_reports.h"

namespace ballmouse {
namespace {

void check(bool condition) {
  if (!condition) __builtin_trap();
}

bool same_settings(const BridgeSettings& a, const BridgeSettings& b) {
  for (int i = 0; i < kAxisCount; ++i) {
    if (a.axis_map.source[i] != b.axis_map.source[i] || a.axis_map.sign[i] != b.axis_map.sign[i]) {
      return false;
    }
  }
  return a.personality == b.personality && a.pro_usb_id == b.pro_usb_id &&
         a.sensitivity == b.sensitivity && a.dead_zone == b.dead_zone &&
         a.dominant_axis == b.dominant_axis && a.report_period_ms == b.report_period_ms &&
         a.keep_alive == b.keep_alive;
}

int16_t int16_at(const uint8_t* data, size_t size, size_t offset) {
  if (offset + 1 >= size) return 0;
  return static_cast<int16_t>(data[offset] | data[offset + 1] << 8);
}

void check_mapping(const BridgeSettings& settings, const uint8_t* data, size_t size) {
  const Family families[] = {Family::unknown, Family::spaceball, Family::magellan,
                             Family::spaceorb};
  int16_t canonical[kAxisCount];
  for (int i = 0; i < kAxisCount; ++i) {
    canonical[i] = int16_at(data, size, kBridgeSettingsLength + 2 * static_cast<size_t>(i));
  }
  for (const Family family : families) {
    int16_t hid_axes[kAxisCount];
    map_motion(settings, family, canonical, hid_axes);
    int non_zero = 0;
    for (const int16_t value : hid_axes) {
      check(value >= -kHidAxisMax && value <= kHidAxisMax);
      if (value != 0) ++non_zero;
    }
    if (settings.dominant_axis) check(non_zero <= 1);
    apply_keep_alive(hid_axes);
    for (const int16_t value : hid_axes)
      check(value >= -kHidAxisMax && value <= kHidAxisMax);
  }
}

void fuzz_settings_record(const uint8_t* data, size_t size) {
  const BridgeSettings sentinel = default_bridge_settings();
  BridgeSettings settings = sentinel;
  const SettingsError error = decode_bridge_settings(data, size, &settings);
  if (error != SettingsError::none) {
    check(same_settings(settings, sentinel));
    return;
  }
  check(validate_bridge_settings(settings) == SettingsError::none);
  uint8_t record[kBridgeSettingsLength];
  check(encode_bridge_settings(settings, record) == SettingsError::none);
  for (size_t i = 0; i < kBridgeSettingsLength; ++i)
    check(record[i] == data[i]);
  check_mapping(settings, data, size);
}

// As sent, and again with the version and CRC made right, so that random field bytes get past
// the CRC and reach the field checks and the mapping.
void fuzz_settings(const uint8_t* data, size_t size) {
  fuzz_settings_record(data, size);
  if (size < kBridgeSettingsLength) return;
  uint8_t repaired[kBridgeSettingsLength + 2 * kAxisCount] = {};
  const size_t length = size < sizeof repaired ? size : sizeof repaired;
  for (size_t i = 0; i < length; ++i)
    repaired[i] = data[i];
  repaired[0] = kBridgeSettingsVersion;
  const uint16_t crc = crc16_ccitt_false(repaired, kBridgeSettingsLength - 2);
  repaired[kBridgeSettingsLength - 2] = static_cast<uint8_t>(crc & 0xFF);
  repaired[kBridgeSettingsLength - 1] = static_cast<uint8_t>(crc >> 8);
  fuzz_settings_record(repaired, length);
}

void fuzz_reports(const uint8_t* data, size_t size) {
  int16_t axes[kAxisCount] = {};
  if (decode_axis_report(data, size, axes)) {
    uint8_t report[kAxisReportLength];
    if (data[0] == kTranslationReportId) {
      encode_translation_report(axes, report);
    } else {
      encode_rotation_report(axes, report);
    }
    for (size_t i = 0; i < kAxisReportLength; ++i)
      check(report[i] == data[i]);
  }

  const Personality personalities[] = {Personality::spacemouse_pro, Personality::generic};
  for (const Personality personality : personalities) {
    uint32_t usages = 0;
    if (decode_button_report(personality, data, size, &usages)) {
      check((usages & ~declared_button_usages(personality)) == 0);
      uint8_t report[kMaxInputReportLength];
      const size_t length = encode_button_report(personality, usages, report);
      uint32_t again = 0;
      check(decode_button_report(personality, report, length, &again) && again == usages);
    }
    if (size >= 3) {
      const uint16_t serial_mask = static_cast<uint16_t>(data[1] | data[2] << 8);
      const Model model = static_cast<Model>(data[0] % (static_cast<int>(Model::avenger) + 1));
      const uint32_t mapped = map_buttons(personality, model, serial_mask);
      check((mapped & ~declared_button_usages(personality)) == 0);
    }
  }

  bool led = false;
  if (decode_led_report(data, size, &led)) {
    uint8_t report[kLedReportLength];
    encode_led_report(led, report);
    check(report[0] == data[0] && report[1] == (data[1] & 1));
  }
}

}  // namespace
}  // namespace ballmouse

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ballmouse::fuzz_settings(data, size);
  ballmouse::fuzz_reports(data, size);
  return 0;
}
