#include "bridge_mapping.h"

#include "axis_map.h"
#include "personality_profile.h"

namespace ballmouse {
namespace {

constexpr int kFirstRotationAxis = 3;

constexpr uint16_t kPickButtonBit = 1 << 7;    // serial button 8 (docs/protocols.md §6)
constexpr uint16_t kRightButtonBit = 1 << 10;  // serial button 11, 3003 Right

uint16_t magnitude(int16_t value) {
  return value < 0 ? static_cast<uint16_t>(-static_cast<int32_t>(value))
                   : static_cast<uint16_t>(value);
}

// Steps 1-3 of the header for one canonical axis.
int16_t scale_axis(AxisScale scale, uint8_t dead_zone, uint16_t sensitivity, int16_t value) {
  const uint32_t half_unit = scale.shift == 0 ? 0 : uint32_t{1} << (scale.shift - 1);
  const uint32_t scaled =
      (static_cast<uint32_t>(magnitude(value)) * scale.multiplier + half_unit) >> scale.shift;
  if (scaled <= dead_zone) return 0;
  // scaled <= 32768 and sensitivity <= 0x1000: the product stays below 2^28.
  const uint32_t sensitised = (scaled * sensitivity + (kSensitivityOne / 2)) >> 8;
  const int16_t clamped = sensitised > static_cast<uint32_t>(kHidAxisMax)
                              ? kHidAxisMax
                              : static_cast<int16_t>(sensitised);
  return value < 0 ? static_cast<int16_t>(-clamped) : clamped;
}

// docs/bridge.md §4.1, written out rather than as an AxisMap table, which the AVR would copy into
// RAM. Clamping to +-350 came first, so the negations cannot overflow.
void canonical_to_hid_frame(const int16_t canonical[kAxisCount], int16_t hid_axes[kAxisCount]) {
  hid_axes[kHidX] = canonical[0];
  hid_axes[kHidY] = static_cast<int16_t>(-canonical[2]);
  hid_axes[kHidZ] = static_cast<int16_t>(-canonical[1]);
  hid_axes[kHidRx] = canonical[3];
  hid_axes[kHidRy] = static_cast<int16_t>(-canonical[5]);
  hid_axes[kHidRz] = static_cast<int16_t>(-canonical[4]);
}

void keep_dominant_axis(int16_t hid_axes[kAxisCount]) {
  int dominant = 0;
  for (int i = 1; i < kAxisCount; ++i) {
    if (magnitude(hid_axes[i]) > magnitude(hid_axes[dominant])) dominant = i;
  }
  for (int i = 0; i < kAxisCount; ++i) {
    if (i != dominant) hid_axes[i] = 0;
  }
}

}  // namespace

AxisScale native_axis_scale(Family family, int canonical_axis) {
  const FamilyRow* row = family_row(family);
  if (row == nullptr) return AxisScale{1, 0};
  return flash_read(canonical_axis >= kFirstRotationAxis ? &row->rotation_scale
                                                         : &row->translation_scale);
}

void map_motion(const BridgeSettings& settings, Family family, const int16_t canonical[kAxisCount],
                int16_t hid_axes[kAxisCount]) {
  int16_t scaled[kAxisCount];
  for (int i = 0; i < kAxisCount; ++i) {
    scaled[i] = scale_axis(native_axis_scale(family, i), settings.dead_zone, settings.sensitivity,
                           canonical[i]);
  }
  int16_t hid_frame[kAxisCount];
  canonical_to_hid_frame(scaled, hid_frame);
  apply_axis_map(settings.axis_map, hid_frame, hid_axes);
  if (settings.dominant_axis) keep_dominant_axis(hid_axes);
}

uint32_t map_buttons(const PersonalityProfile& profile, Model model, uint16_t serial_mask) {
  const bool right_sets_pick = model == Model::sb3003 || model == Model::sb3003c;
  if (right_sets_pick && (serial_mask & kRightButtonBit) != 0) {
    serial_mask = static_cast<uint16_t>(serial_mask & ~kPickButtonBit);
  }
  if (profile.usage_of_serial_button == nullptr) return serial_mask;

  uint32_t usages = 0;
  for (uint8_t k = 0; k < profile.mapped_serial_buttons; ++k) {
    if ((serial_mask >> k & 1) != 0) {
      usages |= uint32_t{1} << (flash_byte(&profile.usage_of_serial_button[k]) - 1);
    }
  }
  return usages;
}

uint32_t map_buttons(Personality personality, Model model, uint16_t serial_mask) {
  return map_buttons(personality_profile(personality), model, serial_mask);
}

size_t map_button_report(const PersonalityProfile& profile, Model model, uint16_t serial_mask,
                         uint8_t report[kMaxInputReportLength]) {
  return encode_button_report(profile, map_buttons(profile, model, serial_mask), report);
}

size_t map_button_report(Personality personality, Model model, uint16_t serial_mask,
                         uint8_t report[kMaxInputReportLength]) {
  return map_button_report(personality_profile(personality), model, serial_mask, report);
}

void apply_keep_alive(int16_t hid_axes[kAxisCount]) {
  for (int i = 0; i < kAxisCount; ++i) {
    const int16_t value = hid_axes[i];
    if (value == 0) continue;
    const bool add = value < kHidAxisMax && value != -1;
    hid_axes[i] = static_cast<int16_t>(add ? value + 1 : value - 1);
  }
}

}  // namespace ballmouse
