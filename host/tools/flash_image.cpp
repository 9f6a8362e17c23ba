#include "flash_image.h"

#include <array>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

namespace ballmouse {
namespace {

enum RecordType : std::uint8_t {
  kData = 0,
  kEndOfFile = 1,
  kExtendedSegmentAddress = 2,
  kStartSegmentAddress = 3,
  kExtendedLinearAddress = 4,
  kStartLinearAddress = 5,
};

// avr-libc's <avr/signature.h> puts the device signature at this address of the ELF, which
// avr-objcopy carries into the .hex; the ATmega32U4's is 1E 95 87 (datasheet 28.8.1).
constexpr std::uint32_t kSignatureAddress = 0x840000;
constexpr std::array<std::uint8_t, 3> kAtmega32u4Signature = {0x1E, 0x95, 0x87};
// The other regions of avr-gcc's ELF layout (fuses, lock bits), which a flash image must not hold.
constexpr std::uint32_t kEepromAddress = 0x810000;

std::optional<std::vector<std::uint8_t>> hex_bytes(const std::string& text) {
  if (text.size() % 2 != 0) return std::nullopt;
  std::vector<std::uint8_t> bytes;
  for (std::size_t i = 0; i < text.size(); i += 2) {
    unsigned value = 0;
    for (std::size_t j = i; j < i + 2; ++j) {
      const char c = text[j];
      int digit = -1;
      if (c >= '0' && c <= '9') digit = c - '0';
      if (c >= 'A' && c <= 'F') digit = c - 'A' + 10;
      if (c >= 'a' && c <= 'f') digit = c - 'a' + 10;
      if (digit < 0) return std::nullopt;
      value = value * 16 + static_cast<unsigned>(digit);
    }
    bytes.push_back(static_cast<std::uint8_t>(value));
  }
  return bytes;
}

std::string hex_address(std::uint32_t address) {
  std::ostringstream out;
  out << "0x" << std::hex << std::uppercase << address;
  return out.str();
}

}  // namespace

bool read_flash_image(const std::filesystem::path& file, std::uint32_t bootloader_start,
                      FlashImage& image, std::string& error) {
  std::ifstream in(file);
  if (!in) {
    error = file.string() + ": cannot be read";
    return false;
  }
  FlashImage result;
  std::uint32_t base = 0;
  bool ended = false;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string where = file.string() + ":" + std::to_string(number) + ": ";
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (ended) {
      error = where + "a record after the end-of-file record";
      return false;
    }
    const auto bytes = line[0] == ':' ? hex_bytes(line.substr(1)) : std::nullopt;
    if (!bytes || bytes->size() < 5 || bytes->size() != 5u + (*bytes)[0]) {
      error = where + "not an Intel HEX record";
      return false;
    }
    std::uint8_t sum = 0;
    for (const std::uint8_t byte : *bytes)
      sum = static_cast<std::uint8_t>(sum + byte);
    if (sum != 0) {
      error = where + "checksum mismatch";
      return false;
    }
    const std::uint8_t length = (*bytes)[0];
    const std::uint32_t offset = static_cast<std::uint32_t>((*bytes)[1] << 8 | (*bytes)[2]);
    const auto* data = bytes->data() + 4;
    switch ((*bytes)[3]) {
      case kData: {
        const std::uint32_t address = base + offset;
        if (address >= kSignatureAddress && address < kSignatureAddress + 0x10000) {
          for (std::uint8_t i = 0; i < length; ++i) {
            const std::uint32_t at = address + i - kSignatureAddress;
            if (at < kAtmega32u4Signature.size() && data[i] != kAtmega32u4Signature[at]) {
              error = where +
                      "the file is built for another chip (its signature is not the "
                      "ATmega32U4's 1E 95 87)";
              return false;
            }
          }
          break;
        }
        if (address >= kEepromAddress) {
          error = where + "data at " + hex_address(address) + ", outside the flash";
          return false;
        }
        if (address + length > bootloader_start) {
          error = where + "data up to " + hex_address(address + length) +
                  ", past the bootloader's start at " + hex_address(bootloader_start) +
                  ": the file is too large for this board, or built for another";
          return false;
        }
        result.end = std::max(result.end, address + length);
        result.byte_count += length;
        break;
      }
      case kEndOfFile:
        ended = true;
        break;
      case kExtendedSegmentAddress:
      case kExtendedLinearAddress:
        if (length != 2) {
          error = where + "an address record of " + std::to_string(length) + " bytes";
          return false;
        }
        base = static_cast<std::uint32_t>(data[0] << 8 | data[1])
               << ((*bytes)[3] == kExtendedLinearAddress ? 16 : 4);
        break;
      case kStartSegmentAddress:
      case kStartLinearAddress:
        break;
      default:
        error = where + "unknown record type " + std::to_string((*bytes)[3]);
        return false;
    }
  }
  if (!ended) {
    error = file.string() + ": no end-of-file record (the file is cut short)";
    return false;
  }
  if (result.byte_count == 0) {
    error = file.string() + ": holds no flash data";
    return false;
  }
  image = result;
  return true;
}

}  // namespace ballmouse
