// First stage of the Spaceball decoder: cuts the byte stream into packets at raw CRs and undoes
// the payload coding (docs/protocols.md §1.2, §1.3, §8.2). It knows nothing of what packets mean.
#pragma once

#include <stdint.h>

#include "event.h"
#include "spaceball_wire.h"

namespace ballmouse {

class SpaceballSplitter {
 public:
  enum class Result : uint8_t {
    none,    // the byte was consumed; no packet ended
    packet,  // a non-empty packet ended: packet() and length() hold it, decoded
    error,   // the current packet is malformed (error()); bytes up to the next CR are dropped
  };

  SpaceballSplitter() { reset(); }
  void reset();
  Result feed(uint8_t byte);

  // The coding of packets that start after this call; the decoder follows the mode the device
  // acknowledges (8.2).
  void set_printable(bool printable) { printable_ = printable; }
  bool printable() const { return printable_; }

  // The decoded packet, header first. Valid until the next feed().
  const uint8_t* packet() const { return buffer_; }
  uint8_t length() const { return length_; }
  ErrorCode error() const { return error_; }
  // Bytes dropped after a malformed packet's error, up to its CR.
  uint32_t discarded_bytes() const { return discarded_bytes_; }

 private:
  enum class State : uint8_t {
    before_header,  // after a CR or at the start: LF and NUL are skipped here (8.2)
    payload,        // binary or the unchanged part of a printable packet
    escape,         // binary: right after a `^`
    packed,         // printable: after the `^`, 6 bits per character
    discarding,     // after an error, until the next CR
  };

  Result append(uint8_t byte);
  Result fail(ErrorCode error);

  uint8_t buffer_[kSpaceballMaxPacketLength];
  uint8_t length_;
  State state_;
  bool printable_;
  uint16_t bits_;  // printable: bits not yet forming a whole byte
  uint8_t bit_count_;
  ErrorCode error_;
  uint32_t discarded_bytes_;
};

}  // namespace ballmouse
