// The pin map of every supported ATmega32U4 board, chosen at build time: CMake's BALLMOUSE_BOARD
// option defines one of BALLMOUSE_BOARD_PRO_MICRO (the default), BALLMOUSE_BOARD_LEONARDO or
// BALLMOUSE_BOARD_TEENSY2. hw/README.md wires these same pins.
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

#if defined(BALLMOUSE_BOARD_LEONARDO)
constexpr GpioPin kStatusLedPin = {GpioPort::c, 7, false};  // "L", Arduino pin 13
constexpr UnusedLeds kUnusedLeds = {{{GpioPort::b, 0, true}, {GpioPort::d, 5, true}}, 2};
#elif defined(BALLMOUSE_BOARD_TEENSY2)
constexpr GpioPin kStatusLedPin = {GpioPort::d, 6, false};
constexpr UnusedLeds kUnusedLeds = {{}, 0};
#elif defined(BALLMOUSE_BOARD_PRO_MICRO)
// The Pro Micro has no user LED: its RX LED serves, and the TX LED is held off.
constexpr GpioPin kStatusLedPin = {GpioPort::b, 0, true};
constexpr UnusedLeds kUnusedLeds = {{{GpioPort::d, 5, true}}, 1};
#else
#error "define BALLMOUSE_BOARD_PRO_MICRO, BALLMOUSE_BOARD_LEONARDO or BALLMOUSE_BOARD_TEENSY2"
#endif

}  // namespace ballmouse
