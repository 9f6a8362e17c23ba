// The serial device families, one row each: what the link (protocol/serial_link.h) needs to
// know of a family besides its decoder and its init (protocol/initializer.h). A new family is a
// row here, a decoder, an init list, a prober phase (protocol/prober.h) and an emulator device.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "event.h"
#include "prober.h"

namespace ballmouse {

struct FamilyRow {
  Family family;
  LineSetting line;  // once found (docs/protocols.md §1.1, §2.1, §3.1)
  // The prober finds this family by its reset banner, so the init waits for the banner's end.
  bool probe_ends_in_banner;
  // The question a quiet device answers at once without changing anything (docs/protocols.md
  // §8.5); null for a family that says it is there by itself.
  size_t (*encode_presence_poll)(uint8_t* out, size_t capacity);
  // The longest a moving device leaves between motion packets under the project's init (its
  // maximum period): the link zeroes a device that goes silent while moving after three.
  uint16_t data_period_ms;
};

// In detection order: on a tie the first wins (docs/protocols.md §8.3).
extern const FamilyRow kFamilies[3];

// The row of `family`; null for Family::unknown.
const FamilyRow* family_row(Family family);

}  // namespace ballmouse
