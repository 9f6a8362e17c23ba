// The settings record (protocol/bridge_settings.h) kept byte for byte at EEPROM address 0.
#pragma once

#include "protocol/bridge_settings.h"

namespace ballmouse {

// The stored settings, or the defaults when the record does not decode (a blank EEPROM reads
// 0xFF: a bad version). Nothing is written back then.
BridgeSettings settings_load();
// Queues the record for the background writer (drivers/eeprom_store.h).
void settings_save(const BridgeSettings& settings);

}  // namespace ballmouse
