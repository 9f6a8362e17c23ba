#include "families.h"

#include "magellan_commands.h"
#include "spaceball_commands.h"

namespace ballmouse {

const FamilyRow kFamilies[3] = {
    // 1.4: a ball answers `k` with `K` (and `.` on a 4000), even one that only speaks when moved.
    {Family::spaceball, LineSetting::spaceball_8n1_xonxoff, true, spaceball_encode_request_buttons},
    // 2.3: `mQ` is answered with the mode, which also shows a device that reset itself.
    {Family::magellan, LineSetting::magellan_8n2_rtscts, false, magellan_encode_mode_query},
    // 3.3: `K` once a second by itself; nothing it answers would say more.
    {Family::spaceorb, LineSetting::spaceorb_8n1_powered, false, nullptr},
};

const FamilyRow* family_row(Family family) {
  for (const FamilyRow& row : kFamilies) {
    if (row.family == family) return &row;
  }
  return nullptr;
}

}  // namespace ballmouse
