#include "families.h"

#include "magellan_commands.h"
#include "spaceball_commands.h"

namespace ballmouse {

const FamilyRow kFamilies[3] = {
    // 1.4: a ball answers `k` with `K` (and `.` on a 4000), even one that only speaks when moved.
    // 1.6: `P@r@r` sets MaxPulse to 50 ms (a 4000 keeps its 1500 ms: serial_link.cpp).
    {Family::spaceball, LineSetting::spaceball_8n1_xonxoff, true, spaceball_encode_request_buttons,
     50},
    // 2.3: `mQ` is answered with the mode, which also shows a device that reset itself; `pAA`
    // sets the maximum period to 40 ms.
    {Family::magellan, LineSetting::magellan_8n2_rtscts, false, magellan_encode_mode_query, 40},
    // 3.3: `K` once a second by itself; nothing it answers would say more. 3.6: `P` for 33 ms.
    {Family::spaceorb, LineSetting::spaceorb_8n1_powered, false, nullptr, 33},
};

const FamilyRow* family_row(Family family) {
  for (const FamilyRow& row : kFamilies) {
    if (row.family == family) return &row;
  }
  return nullptr;
}

}  // namespace ballmouse
