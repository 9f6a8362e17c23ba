#include "spaceball_splitter.h"

namespace ballmouse {

void SpaceballSplitter::reset() {
  length_ = 0;
  state_ = State::before_header;
  printable_ = false;
  bits_ = 0;
  bit_count_ = 0;
  error_ = ErrorCode::none;
  discarded_bytes_ = 0;
}

SpaceballSplitter::Result SpaceballSplitter::append(uint8_t byte) {
  if (length_ == kSpaceballMaxPacketLength) return fail(ErrorCode::packet_too_long);
  buffer_[length_++] = byte;
  return Result::none;
}

SpaceballSplitter::Result SpaceballSplitter::fail(ErrorCode error) {
  error_ = error;
  state_ = State::discarding;
  ++discarded_bytes_;
  return Result::error;
}

SpaceballSplitter::Result SpaceballSplitter::feed(uint8_t byte) {
  // 8.2: raw XON and XOFF are flow control wherever they appear; data 11 and 13 are escaped.
  if (byte == kSpaceballXon || byte == kSpaceballXoff) return Result::none;

  if (byte == kSpaceballCr) {
    // 1.2: a raw CR always ends the packet, even right after a `^`.
    const State ended = state_;
    state_ = State::before_header;
    switch (ended) {
      case State::before_header:  // 8.2: an empty packet is ignored
      case State::discarding:
        return Result::none;
      case State::escape:
        error_ = ErrorCode::bad_escape;
        return Result::error;
      case State::payload:
      case State::packed:
        return Result::packet;
    }
    return Result::none;
  }

  switch (state_) {
    case State::before_header:
      if (byte == kSpaceballLf || byte == 0x00) return Result::none;
      // 1.2: the header byte is never escaped.
      length_ = 0;
      error_ = ErrorCode::none;
      state_ = State::payload;
      return append(byte);
    case State::payload:
      if (byte != kSpaceballEscape) return append(byte);
      if (printable_) {
        bits_ = 0;
        bit_count_ = 0;
        state_ = State::packed;
      } else {
        state_ = State::escape;
      }
      return Result::none;
    case State::escape: {
      uint8_t data = 0;
      if (!spaceball_unescape(byte, data)) return fail(ErrorCode::bad_escape);
      state_ = State::payload;
      return append(data);
    }
    case State::packed: {
      // 1.3: whole bytes come out as soon as 8 bits are in; the padding never makes a byte.
      bits_ = static_cast<uint16_t>((bits_ << 6) | spaceball_six_bit_value(byte));
      bit_count_ = static_cast<uint8_t>(bit_count_ + 6);
      if (bit_count_ < 8) return Result::none;
      bit_count_ = static_cast<uint8_t>(bit_count_ - 8);
      const uint8_t data = static_cast<uint8_t>(bits_ >> bit_count_);
      bits_ = static_cast<uint16_t>(bits_ & ((1u << bit_count_) - 1));
      return append(data);
    }
    case State::discarding:
      ++discarded_bytes_;
      return Result::none;
  }
  return Result::none;
}

}  // namespace ballmouse
