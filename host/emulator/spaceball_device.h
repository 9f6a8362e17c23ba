// Emulated Spaceballs (docs/protocols.md §1 and §10): a 2003C and a 3003C with alpha-3 firmware,
// and a 4000 FLX, each with its power-up banner, its answers to every documented command, its
// button packets and its motion pacing. Every packet is built with protocol/spaceball_wire.h.
//
// Short names: "2003", "3003", "4000flx" (right-handed; the left-handed setting is an option).
#pragma once

#include <memory>

#include "device.h"

namespace ballmouse::emulator {

enum class SpaceballModel { sb2003c, sb3003c, sb4000flx };

struct SpaceballOptions {
  SpaceballModel model = SpaceballModel::sb4000flx;
  // 4000 FLX only: reported in the `"2` descriptor line and the `.` orientation bit.
  bool left_handed = false;
};

std::unique_ptr<Device> make_spaceball_device(const SpaceballOptions& options);

}  // namespace ballmouse::emulator
