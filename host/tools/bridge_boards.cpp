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

constexpr std::string_view kCaterinaByHand =
    "enter Caterina by hand: short RST to GND twice within a second (Leonardo: press reset "
    "twice), and run this command again within 8 s";

constexpr std::array<BridgeBoard, 4> kBoards = {{
    {"pro_micro", Bootloader::caterina, "Caterina", kCaterinaByHand, kCaterinaIds, 0x7000,
     "avrdude", "avrdude", true},
    {"leonardo", Bootloader::caterina, "Caterina", kCaterinaByHand, kCaterinaIds, 0x7000, "avrdude",
     "avrdude", true},
    {"teensy2", Bootloader::halfkay, "HalfKay",
     "enter HalfKay by hand: press the Teensy's button, then run this command again", kHalfKayIds,
     0x7E00, "teensy_loader_cli", "teensy-loader-cli", false},
    {"dfu", Bootloader::dfu, "the factory DFU bootloader",
     "enter the DFU bootloader by hand: hold HWB low while you reset the chip, then run this "
     "command again",
     kAtmelDfuIds, 0x7000, "dfu-programmer", "dfu-programmer", true},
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

}  // namespace ballmouse
