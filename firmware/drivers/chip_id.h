// What tells one bridge from another: bytes 0x0E-0x17 of the ATmega32U4's signature row, which
// differ from chip to chip. The USB serial number is made from them.
#pragma once

#include <stdint.h>

namespace ballmouse {

constexpr uint8_t kChipIdLength = 10;

void chip_id_read(uint8_t id[kChipIdLength]);

}  // namespace ballmouse
