// The pin map and the bootloader of every supported ATmega32U4 board, chosen at build time:
// CMake's BALLMOUSE_BOARD option defines one of BALLMOUSE_BOARD_PRO_MICRO (the default),
// BALLMOUSE_BOARD_LEONARDO, BALLMOUSE_BOARD_TEENSY2 or BALLMOUSE_BOARD_DFU (a bare chip with the
// factory DFU bootloader, wired as the Pro Micro). hw/README.md wires these same pins.
//
// Only port letters and bit numbers live here; drivers/gpio.h does the register access. The
// serial lines pass through a MAX3232, which inverts: a handshake line is asserted (positive
// RS-232 voltage) while its pin is low.
#pragma once

#include <stdint.h>

namespace ballmouse {

enum class GpioPort : uint8_t { b, c, d };

struct GpioPin {
  GpioPort port;
  uint8_t bit;
  bool active_low;
};

// USART1 is PD2 (RXD1) and PD3 (TXD1) on every 32U4 board. The handshake lines use pins that
// all three boards bring out, under the same Arduino numbers 4, 5 and 6 (Teensy: D4, C6, D7).
constexpr GpioPin kRtsPin = {GpioPort::d, 4, true};  // out: the bridge can receive
constexpr GpioPin kDtrPin = {GpioPort::c, 6, true};  // out: the bridge is there; powers a SpaceOrb
constexpr GpioPin kCtsPin = {GpioPort::d, 7, true};  // in: the device can receive

// LEDs the bootloader drives that the firmware holds off, so that only the status LED speaks.
struct UnusedLeds {
  GpioPin pins[2];
  uint8_t count;
};

// How the firmware hands over to the board's bootloader (drivers/bootloader.h).
enum class BootloaderEntry : uint8_t {
  boot_key_then_watchdog,  // Caterina: a key in RAM, then a watchdog reset
  jump,                    // HalfKay, factory DFU: straight to its first instruction
};

struct Bootloader {
  BootloaderEntry entry;
  uint16_t address;  // the key's RAM address, or the bootloader's byte address in flash
};

// Caterina stays in the bootloader after a watchdog reset when it finds this key at its address.
constexpr uint16_t kCaterinaBootKey = 0x7777;
constexpr Bootloader kCaterina = {BootloaderEntry::boot_key_then_watchdog, 0x0800};

#if defined(BALLMOUSE_BOARD_LEONARDO)
constexpr GpioPin kStatusLedPin = {GpioPort::c, 7, false};  // "L", Arduino pin 13
constexpr UnusedLeds kUnusedLeds = {{{GpioPort::b, 0, true}, {GpioPort::d, 5, true}}, 2};
constexpr Bootloader kBootloader = kCaterina;
#elif defined(BALLMOUSE_BOARD_TEENSY2)
constexpr GpioPin kStatusLedPin = {GpioPort::d, 6, false};
constexpr UnusedLeds kUnusedLeds = {{}, 0};
constexpr Bootloader kBootloader = {BootloaderEntry::jump, 0x7E00};  // HalfKay's 512 bytes
#elif defined(BALLMOUSE_BOARD_DFU)
constexpr GpioPin kStatusLedPin = {GpioPort::b, 0, true};
constexpr UnusedLeds kUnusedLeds = {{}, 0};
// The factory fuses give the DFU bootloader the top 4 KiB.
constexpr Bootloader kBootloader = {BootloaderEntry::jump, 0x7000};
#elif defined(BALLMOUSE_BOARD_PRO_MICRO)
// The Pro Micro has no user LED: its RX LED serves, and the TX LED is held off.
constexpr GpioPin kStatusLedPin = {GpioPort::b, 0, true};
constexpr UnusedLeds kUnusedLeds = {{{GpioPort::d, 5, true}}, 1};
constexpr Bootloader kBootloader = kCaterina;
#else
#error "define BALLMOUSE_BOARD_PRO_MICRO, _LEONARDO, _TEENSY2 or _DFU"
#endif

}  // namespace ballmouse
