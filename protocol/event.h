// The one output type of every decoder in protocol/: motion, buttons, device, error, reset and
// echo events, as docs/protocols.md §8.1 defines them.
//
// Freestanding C++14: no heap, exceptions, RTTI or STL (this header is compiled by avr-g++ for
// the bridge and by g++ for the host).
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace ballmouse {

enum class Family : uint8_t { unknown, spaceball, magellan, spaceorb };

// Models of docs/protocols.md §7; model_name() gives the normative spelling.
enum class Model : uint8_t {
  unknown,
  sb1003,
  sb2003,
  sb2003b,
  sb2003c,
  sb3003,
  sb3003c,
  sb4000flx,
  sb5000flxa,
  magellan,
  spaceball5000,
  cadman,
  spaceorb360,
  avenger,
};

enum class Lefty : uint8_t { unknown, right_handed, left_handed };

enum class EventType : uint8_t { motion, buttons, device, error, reset, echo };

enum class ErrorCode : uint8_t {
  none,
  // Malformed input (docs/protocols.md §8.2): counted, one error event, resynchronise.
  packet_too_long,
  bad_length,
  bad_escape,
  bad_nibble,
  bad_checksum,
  bad_xor,
  // Errors the device itself reports; Event::error_bits carries the device's code.
  device_error,     // Spaceball E (alpha-3 letters or 4000 bit field), SpaceOrb E flags
  bad_command,      // Spaceball '?' reply
  illegal_command,  // Magellan e1: error_bits = the offending byte
  framing_error,    // Magellan e2
};

struct DeviceInfo {
  Family family;
  Model model;
  Lefty lefty;
  char firmware[8];  // "X.YY", NUL-terminated; empty while unknown
};

constexpr int kAxisCount = 6;

struct Event {
  EventType type;

  // motion: canonical frame (docs/protocols.md §5) and wire order after offset removal.
  int16_t axes[kAxisCount];
  int16_t raw[kAxisCount];
  uint16_t period;  // Spaceball D period field, 1/16 ms, when has_period
  bool has_period;

  // buttons: bit 0 = button 1 (docs/protocols.md §6).
  uint16_t mask;

  // device: every field known at this moment. reset: the family that reset.
  DeviceInfo device;

  // error
  ErrorCode error;
  uint16_t error_bits;  // the device's error code, for the device-reported errors

  // The packet's header byte (echo and error events) and its payload: points into the
  // decoder's buffer and is valid only until the next call into that decoder.
  uint8_t header;
  const uint8_t* text;
  uint8_t text_length;
};

// One byte completes at most one packet, and one packet yields at most three events
// (device, motion, buttons, in that order: 8.1).
constexpr uint8_t kMaxEventsPerByte = 3;

struct EventBuffer {
  Event events[kMaxEventsPerByte];
  uint8_t count = 0;

  void clear() { count = 0; }

  // Appends a zeroed event of the given type. A decoder never needs more than
  // kMaxEventsPerByte; should it ask, the last slot is reused rather than overrun.
  Event& add(EventType type);
};

struct DecoderStats {
  uint32_t packets;          // packets accepted
  uint32_t errors;           // malformed packets (8.2) and device-reported errors
  uint32_t discarded_bytes;  // bytes thrown away while resynchronising
};

}  // namespace ballmouse
