// A firmware .hex (Intel HEX, as avr-objcopy writes it) read and checked for a board before
// anything on the chip is erased: every record parses and its checksum holds, nothing lies at
// or past the start of the board's bootloader, and a device signature, when the file carries
// avr-libc's (.signature at 0x840000), is the ATmega32U4's.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace ballmouse {

struct FlashImage {
  std::uint32_t end = 0;       // one past the highest flash byte
  std::size_t byte_count = 0;  // flash bytes the records carry
};

// Fills `image` and returns true, or returns false with the reason (file and line) in `error`.
bool read_flash_image(const std::filesystem::path& file, std::uint32_t bootloader_start,
                      FlashImage& image, std::string& error);

}  // namespace ballmouse
