// Wire order to canonical frame (docs/protocols.md §5): for each canonical axis, the wire
// index it comes from and a sign. Configurable at run time, since some defaults are inferred.
#pragma once

#include <stdint.h>

#include "event.h"

namespace ballmouse {

struct AxisMap {
  uint8_t source[kAxisCount];  // wire index feeding canonical axis i
  int8_t sign[kAxisCount];     // +1 or -1
};

// Spaceball and SpaceOrb: as they are.
constexpr AxisMap kIdentityAxisMap = {{0, 1, 2, 3, 4, 5}, {1, 1, 1, 1, 1, 1}};
// Magellan, serial Spaceball 5000, CadMan: [X, Y, -Z, A, B, -C].
constexpr AxisMap kMagellanAxisMap = {{0, 1, 2, 3, 4, 5}, {1, 1, -1, 1, 1, -1}};
// USB 3Dconnexion HID devices: [x, -z, -y, rx, -rz, -ry].
constexpr AxisMap kUsbAxisMap = {{0, 2, 1, 3, 5, 4}, {1, -1, -1, 1, -1, -1}};

// -(-32768) saturates to 32767.
inline int16_t saturating_negate(int16_t value) {
  return value == -32768 ? int16_t{32767} : static_cast<int16_t>(-value);
}

// canonical[i] = sign[i] * raw[source[i]]; a source index out of range reads as 0.
void apply_axis_map(const AxisMap& map, const int16_t raw[kAxisCount],
                    int16_t canonical[kAxisCount]);

}  // namespace ballmouse
