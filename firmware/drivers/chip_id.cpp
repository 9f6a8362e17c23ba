#include "firmware/drivers/chip_id.h"

#include <avr/boot.h>

namespace ballmouse {
namespace {

constexpr uint8_t kChipIdAddress = 0x0E;

}  // namespace

void chip_id_read(uint8_t id[kChipIdLength]) {
  for (uint8_t i = 0; i < kChipIdLength; ++i) {
    id[i] = boot_signature_byte_get(static_cast<uint8_t>(kChipIdAddress + i));
  }
}

}  // namespace ballmouse
