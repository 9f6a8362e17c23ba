// Normative spellings of families, models (docs/protocols.md §7: the rows of
// protocol/families.h) and short error texts. Host only: on the AVR the rows are in flash.
#pragma once

#include "event.h"

namespace ballmouse {

const char* family_name(Family family);   // "spaceball", "magellan", "spaceorb", "unknown"
const char* model_name(Model model);      // "4000FLX", "3003C", "magellan", "spaceball5000", ...
const char* error_name(ErrorCode error);  // "bad escape", "checksum mismatch", ...
Family model_family(Model model);

}  // namespace ballmouse
