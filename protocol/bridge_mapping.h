// What the bridge sends for a decoded event: pure functions that the firmware runs for every
// motion and buttons event, and that host tests use to predict the bridge's reports.
//
// Motion, per axis, in this order (map_motion):
//  1. scale the canonical value from the family's native range to HID units (docs/bridge.md §4.2);
//  2. dead zone: a scaled magnitude <= settings.dead_zone reads as 0 (before sensitivity, so the
//     dead zone is a fixed deflection of the cap whatever the sensitivity);
//  3. sensitivity (8.8 fixed point), then clamp to +-350, the declared logical range;
//  4. canonical to HID frame (docs/bridge.md §4.1): X = tx, Y = -tz, Z = -ty, Rx = rx, Ry = -rz, Rz
//  = -ry;
//  5. the user's source and sign per HID axis (settings.axis_map);
//  6. dominant axis, when on: only the axis of largest magnitude keeps its value (the lowest
//     index wins a tie).
// Rounding is half away from zero throughout, so a value and its negation map symmetrically.
//
// The per-event path uses only multiplies and shifts: a 32-bit division costs tens of us on the
// AVR.
//
// Freestanding C++14: shared by the bridge firmware and the host.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "bridge_settings.h"
#include "event.h"
#include "families.h"
#include "hid_reports.h"

namespace ballmouse {

// The scale for canonical axis 0-5 (tx..rz) of a family, from its row in protocol/families.h,
// chosen so the end of the family's native range (docs/protocols.md) lands on 350:
//
// | family               | axes        | native end            | scale       | native end gives |
// |----------------------|-------------|-----------------------|-------------|------------------|
// | spaceball            | translation | +-8000 (1.9)          | 2867 / 2^16 | 350 (349.98)     |
// | spaceball            | rotation    | +-1600 (1.9)          | 7 / 2^5     | 350 exactly      |
// | magellan (all)       | all         | +-400 linear (2.3)    | 7 / 2^3     | 350 exactly      |
// | spaceorb             | all         | +-508 (3.4)           | 353 / 2^9   | 350 (350.24)     |
// | unknown              | all         | -                     | 1           | passed through   |
//
// The Magellan compressed format carries the same quantities in 12 bits (+-2047 is only the
// wire's limit), so both formats share one scale. Values past the end saturate at +-350.
AxisScale native_axis_scale(Family family, int canonical_axis);

// The six HID-frame report values for a motion event's canonical axes (steps above).
void map_motion(const BridgeSettings& settings, Family family, const int16_t canonical[kAxisCount],
                int16_t hid_axes[kAxisCount]);

// The Button usages (bit n - 1 = usage n) for a decoder's button mask (bit k - 1 = serial
// button k, docs/protocols.md §6), through the personality's button map (personality_profile.h):
//  - spacemouse-pro: serial button k becomes the k-th of the SpaceMouse Pro usages 13, 14, 15,
//    16, 23, 26, 24, 25, 1, 2, 3, 5, 6, 9, 27 (docs/bridge.md §4.3); serial button 16 has none;
//  - generic: serial button k becomes usage k.
// On the 3003 and 3003C the Right button (11) also sets pick (8), so pick is dropped while
// Right is pressed and one press gives one HID button (docs/bridge.md §4.3). The decoders report
// both bits; this map is where the bridge merges them.
uint32_t map_buttons(Personality personality, Model model, uint16_t serial_mask);
uint32_t map_buttons(const PersonalityProfile& profile, Model model, uint16_t serial_mask);

// Report 3 for a decoder's button mask: encode_button_report of map_buttons. Returns the length.
size_t map_button_report(Personality personality, Model model, uint16_t serial_mask,
                         uint8_t report[kMaxInputReportLength]);
size_t map_button_report(const PersonalityProfile& profile, Model model, uint16_t serial_mask,
                         uint8_t report[kMaxInputReportLength]);

// The keep-alive change of docs/bridge.md §5, for every other report while the cap is off-centre:
// one LSB added to every non-zero axis, subtracted instead at +350 and at -1, so that an axis never
// leaves the range nor reads 0 (the host takes all-zero axes for the end of a movement).
void apply_keep_alive(int16_t hid_axes[kAxisCount]);

}  // namespace ballmouse
