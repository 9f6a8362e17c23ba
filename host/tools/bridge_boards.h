// What `ballmouse bridge flash` needs to know of each board the firmware supports
// (firmware/board.h): its bootloader, how that bootloader shows up on USB, where it starts in
// flash, and the Debian program that writes firmware through it. One row per board.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace ballmouse {

enum class Bootloader { caterina, halfkay, dfu };

struct UsbIds {
  std::uint16_t vendor;
  std::uint16_t product;
};

struct BridgeBoard {
  std::string_view name;
  Bootloader bootloader;
  std::string_view bootloader_name;
  std::string_view by_hand;  // how a user starts the bootloader without the bridge's help
  std::span<const UsbIds> bootloader_ids;
  std::uint32_t bootloader_start;  // byte address: the firmware must end below it
  std::string_view program;        // on PATH
  std::string_view package;        // the Debian package that has it
  bool reads_back;                 // the program verifies what it wrote (HalfKay cannot)
};

std::span<const BridgeBoard> bridge_boards();
const BridgeBoard* find_bridge_board(std::string_view name);

}  // namespace ballmouse
