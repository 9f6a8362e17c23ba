// What the bridge must report for what its device sent: the same bytes, with the time each
// reached the bridge, through the protocol library's decoder for the device's family and the
// bridge mapping of protocol/bridge_mapping.h with the settings in use. The firmware runs the
// same library, so a difference points at the firmware's own part: the serial path, the report
// pacing, the USB side.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "board.h"
#include "protocol/bridge_settings.h"
#include "protocol/event.h"

namespace ballmouse::sim {

struct ExpectedMotion {
  Cycles at;  // the stop bit of the packet's last byte
  std::array<std::int16_t, kAxisCount> hid;
};

struct ExpectedButtons {
  Cycles at;
  std::uint32_t usages;  // Button usages, bit n - 1 = usage n
};

struct ExpectedReports {
  std::vector<ExpectedMotion> motion;
  std::vector<ExpectedButtons> buttons;
  Model model = Model::unknown;  // what the stream told, as the bridge learns it
};

// `bytes[i]` reached the bridge at `stop_bits[i]` (SerialPeer::device_output and its times).
ExpectedReports expected_reports(Family family, const std::string& bytes,
                                 const std::vector<Cycles>& stop_bits,
                                 const BridgeSettings& settings);

}  // namespace ballmouse::sim
