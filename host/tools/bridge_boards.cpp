#include "bridge_boards.h"

#include <array>

namespace ballmouse {
namespace {

// Caterina's IDs: Arduino's (Leonardo, Micro), the Arduino.org ones, SparkFun's Pro Micro 5 V
// and 3.3 V; Pro Micro clones carry either Arduino's or SparkFun's.
constexpr std::array<UsbIds, 5> kCaterinaIds = {{
    {0x2341, 0x0036},
    {0x2341, 0x0037},
    {0x2A03, 0x0036},
    {0x1B4F, 0x9205},
    {0x1B4F, 0x9203},
}};
constexpr std::array<UsbIds, 1> kHalfKayIds = {{{0x16C0, 0x0478}}};
constexpr std::array<UsbIds, 1> kAtmelDfuIds = {{{0x03EB, 0x2FF4}}};

constexpr std::array<BridgeBoard, 4> kBoards = {{
    {"pro_micro", Bootloader::caterina, kCaterinaIds, 0x7000, "avrdude", "avrdude", true},
    {"leonardo", Bootloader::caterina, kCaterinaIds, 0x7000, "avrdude", "avrdude", true},
    {"teensy2", Bootloader::halfkay, kHalfKayIds, 0x7E00, "teensy_loader_cli", "teensy-loader-cli",
     false},
    {"dfu", Bootloader::dfu, kAtmelDfuIds, 0x7000, "dfu-programmer", "dfu-programmer", true},
}};

}  // namespace

std::span<const BridgeBoard> bridge_boards() {
  return kBoards;
}

const BridgeBoard* find_bridge_board(std::string_view name) {
  for (const BridgeBoard& board : kBoards) {
    if (board.name == name) return &board;
  }
  return nullptr;
}

std::string bridge_board_names() {
  std::string names;
  for (const BridgeBoard& board : kBoards) {
    if (!names.empty()) names += '|';
    names += board.name;
  }
  return names;
}

std::string_view bootloader_name(Bootloader bootloader) {
  switch (bootloader) {
    case Bootloader::caterina:
      return "Caterina";
    case Bootloader::halfkay:
      return "HalfKay";
    case Bootloader::dfu:
      return "the factory DFU bootloader";
  }
  return "?";
}

}  // namespace ballmouse
