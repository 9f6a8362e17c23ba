// The serial line settings the families need (docs/protocols.md §1.1, §2.1, §3.1), all at 9600
// baud; the bridge's UART and the host's serial port each keep the table of what they mean.
#pragma once

#include <stdint.h>

namespace ballmouse {

enum class LineSetting : uint8_t {
  spaceball_8n1_xonxoff,  // Spaceball: 8N1 with XON/XOFF
  magellan_8n2_rtscts,    // Magellan: 8N2 with RTS/CTS
  spaceorb_8n1_powered,   // SpaceOrb: 8N1, no flow control, DTR and RTS asserted (they power it)
};

}  // namespace ballmouse
