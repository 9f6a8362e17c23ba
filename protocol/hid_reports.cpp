#include "hid_reports.h"

#include "personality_profile.h"

namespace ballmouse {
namespace {

void put_int16(int16_t value, uint8_t* out) {
  const uint16_t bits = static_cast<uint16_t>(value);
  out[0] = static_cast<uint8_t>(bits & 0xFF);
  out[1] = static_cast<uint8_t>(bits >> 8);
}

// int is 16 bits on the AVR: assemble in uint16_t and map the upper half onto the negatives
// explicitly rather than rely on an out-of-range conversion.
int16_t get_int16(const uint8_t* in) {
  const uint16_t bits = static_cast<uint16_t>(in[0] | static_cast<uint16_t>(in[1]) << 8);
  return bits >= 0x8000 ? static_cast<int16_t>(static_cast<int32_t>(bits) - 0x10000)
                        : static_cast<int16_t>(bits);
}

void encode_axis_report(uint8_t report_id, const int16_t* three_axes, uint8_t* report) {
  report[0] = report_id;
  for (int i = 0; i < 3; ++i)
    put_int16(three_axes[i], report + 1 + 2 * i);
}

}  // namespace

size_t button_report_length(Personality personality) {
  return personality_profile(personality).button_report_length;
}

uint32_t declared_button_usages(Personality personality) {
  return personality_profile(personality).button_usages;
}

void encode_translation_report(const int16_t hid_axes[kAxisCount],
                               uint8_t report[kAxisReportLength]) {
  encode_axis_report(kTranslationReportId, hid_axes + kHidX, report);
}

void encode_rotation_report(const int16_t hid_axes[kAxisCount], uint8_t report[kAxisReportLength]) {
  encode_axis_report(kRotationReportId, hid_axes + kHidRx, report);
}

bool decode_axis_report(const uint8_t* report, size_t length, int16_t hid_axes[kAxisCount]) {
  if (length < kAxisReportLength) return false;
  int first;
  if (report[0] == kTranslationReportId) {
    first = kHidX;
  } else if (report[0] == kRotationReportId) {
    first = kHidRx;
  } else {
    return false;
  }
  for (int i = 0; i < 3; ++i)
    hid_axes[first + i] = get_int16(report + 1 + 2 * i);
  return true;
}

size_t encode_button_report(Personality personality, uint32_t usages,
                            uint8_t report[kMaxInputReportLength]) {
  return encode_button_report(personality_profile(personality), usages, report);
}

size_t encode_button_report(const PersonalityProfile& profile, uint32_t usages,
                            uint8_t report[kMaxInputReportLength]) {
  const size_t length = profile.button_report_length;
  const uint32_t declared = usages & profile.button_usages;
  report[0] = kButtonReportId;
  for (size_t i = 1; i < length; ++i) {
    const size_t shift = 8 * (i - 1);
    report[i] = shift < 32 ? static_cast<uint8_t>((declared >> shift) & 0xFF) : uint8_t{0};
  }
  return length;
}

bool decode_button_report(Personality personality, const uint8_t* report, size_t length,
                          uint32_t* usages) {
  return decode_button_report(personality_profile(personality), report, length, usages);
}

bool decode_button_report(const PersonalityProfile& profile, const uint8_t* report, size_t length,
                          uint32_t* usages) {
  const size_t expected = profile.button_report_length;
  if (length < expected || report[0] != kButtonReportId) return false;
  uint32_t bits = 0;
  // Payload bytes past the fourth hold only padding in both layouts.
  for (size_t i = 1; i < expected && i <= 4; ++i) {
    bits |= static_cast<uint32_t>(report[i]) << (8 * (i - 1));
  }
  *usages = bits & profile.button_usages;
  return true;
}

void encode_led_report(bool led_on, uint8_t report[kLedReportLength]) {
  report[0] = kLedReportId;
  report[1] = led_on ? 1 : 0;
}

bool decode_led_report(const uint8_t* report, size_t length, bool* led_on) {
  if (length < kLedReportLength || report[0] != kLedReportId) return false;
  *led_on = (report[1] & 1) != 0;
  return true;
}

}  // namespace ballmouse
