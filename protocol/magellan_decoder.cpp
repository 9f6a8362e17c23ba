#include "magellan_decoder.h"

#include "magellan_wire.h"

namespace ballmouse {

namespace {

struct ModelWord {
  const char* word;  // upper case; matched in any case
  Model model;
};

// docs/protocols.md §7: a `v` text naming none of these is a magellan too.
const ModelWord kModelWords[] = {
    {"MAGELLAN", Model::magellan},
    {"SPACEBALL", Model::spaceball5000},
    {"CADMAN", Model::cadman},
};

uint8_t to_upper(uint8_t c) {
  return c >= 'a' && c <= 'z' ? static_cast<uint8_t>(c - 32) : c;
}

// The index just past the first occurrence of word in text, in any case; 0 when absent.
uint8_t find_ignoring_case(const uint8_t* text, uint8_t length, const char* word) {
  for (uint8_t start = 0; start < length; ++start) {
    uint8_t i = 0;
    while (word[i] != '\0' && start + i < length &&
           to_upper(text[start + i]) == static_cast<uint8_t>(word[i])) {
      ++i;
    }
    if (word[i] == '\0') return static_cast<uint8_t>(start + i);
  }
  return 0;
}

constexpr size_t kFirmwareSize = sizeof(DeviceInfo::firmware);

bool is_firmware_char(uint8_t c) {
  return (c >= '0' && c <= '9') || c == '.';
}

// docs/protocols.md §7: the firmware is the number after `Version` ("5.79"). False when the
// text has none, so that a later text without one keeps what an earlier one said.
bool find_firmware(const uint8_t* text, uint8_t length, char (&firmware)[kFirmwareSize]) {
  uint8_t i = find_ignoring_case(text, length, "VERSION");
  if (i == 0) return false;
  while (i < length && text[i] == ' ')
    ++i;
  uint8_t copied = 0;
  while (i < length && copied < kFirmwareSize - 1 && is_firmware_char(text[i])) {
    firmware[copied++] = static_cast<char>(text[i++]);
  }
  firmware[copied] = '\0';
  return copied > 0;
}

// docs/protocols.md §2.4, standard format: four nibbles, high first, minus 32768.
int16_t standard_value(const uint8_t* chars) {
  uint16_t word = 0;
  for (uint8_t i = 0; i < 4; ++i) {
    word = static_cast<uint16_t>((word << 4) | magellan_nibble_value(chars[i]));
  }
  return static_cast<int16_t>(static_cast<int32_t>(word) - 32768);
}

// docs/protocols.md §2.4, compressed format: the low 6 bits of each byte carry data.
uint16_t twelve_bits(uint8_t high, uint8_t low) {
  return static_cast<uint16_t>(((high & 0x3F) << 6) | (low & 0x3F));
}

}  // namespace

MagellanDecoder::MagellanDecoder() : axis_map_(kMagellanAxisMap) {
  reset();
}

void MagellanDecoder::reset() {
  length_ = 0;
  discarding_ = false;
  completed_signature_ = false;
  device_ = DeviceInfo{Family::magellan, Model::unknown, Lefty::unknown, {}};
  stats_ = DecoderStats{};
}

void MagellanDecoder::feed(uint8_t byte, EventBuffer& out) {
  completed_signature_ = false;
  // docs/protocols.md §8.2: NUL, LF, XON and XOFF are never payload characters.
  if (byte == 0x00 || byte == '\n' || byte == 0x11 || byte == 0x13) return;
  if (byte == '\r') {
    if (!discarding_ && length_ > 0) process_packet(out);
    length_ = 0;
    discarding_ = false;
    return;
  }
  if (discarding_) {
    ++stats_.discarded_bytes;
    return;
  }
  if (length_ == kMaxPacketLength) {
    emit_malformed(ErrorCode::packet_too_long, out);
    discarding_ = true;
    ++stats_.discarded_bytes;
    return;
  }
  buffer_[length_++] = byte;
}

void MagellanDecoder::finish(EventBuffer&) {
  completed_signature_ = false;
}

void MagellanDecoder::process_packet(EventBuffer& out) {
  switch (buffer_[0]) {
    case 'd':
      if (length_ == kMagellanStandardMotionLength) {
        decode_standard_motion(out);
      } else if (length_ == kMagellanCompressedMotionLength) {
        decode_compressed_motion(out);
      } else {
        emit_malformed(ErrorCode::bad_length, out);
      }
      break;
    case 'k':
      decode_keys(out);
      break;
    case 'v':
      decode_version(out);
      break;
    case 'e':
      decode_device_error(out);
      break;
    // docs/protocols.md §2.3: echoes of the host's commands.
    case 'm':
    case 'c':
    case 'z':
    case 'p':
    case 'q':
    case 'n':
    case 'b':
    case 'f':
    case 'l':
      ++stats_.packets;
      add_packet_event(EventType::echo, out);
      break;
    default:
      break;  // 8.1: other packets are ignored
  }
}

void MagellanDecoder::decode_standard_motion(EventBuffer& out) {
  if (!payload_is_nibbles()) {
    emit_malformed(ErrorCode::bad_nibble, out);
    return;
  }
  int16_t raw[kAxisCount];
  for (uint8_t axis = 0; axis < kAxisCount; ++axis)
    raw[axis] = standard_value(&buffer_[1 + 4 * axis]);
  emit_motion(raw, out);
}

void MagellanDecoder::decode_compressed_motion(EventBuffer& out) {
  // docs/protocols.md §2.4: the checksum is the plain sum of the 12 data bytes, all 8 bits; it
  // is the only validation (the redundancy bits are not checked).
  uint16_t sum = 0;
  for (uint8_t i = 1; i <= 12; ++i)
    sum = static_cast<uint16_t>(sum + buffer_[i]);
  if (sum != twelve_bits(buffer_[13], buffer_[14])) {
    emit_malformed(ErrorCode::bad_checksum, out);
    return;
  }
  int16_t raw[kAxisCount];
  for (uint8_t axis = 0; axis < kAxisCount; ++axis) {
    raw[axis] =
        static_cast<int16_t>(twelve_bits(buffer_[1 + 2 * axis], buffer_[2 + 2 * axis]) - 2048);
  }
  emit_motion(raw, out);
}

void MagellanDecoder::decode_keys(EventBuffer& out) {
  if (length_ != kMagellanKeyPacketLength) {
    emit_malformed(ErrorCode::bad_length, out);
    return;
  }
  if (!payload_is_nibbles()) {
    emit_malformed(ErrorCode::bad_nibble, out);
    return;
  }
  // docs/protocols.md §6: mask = n1 | n2 << 4 | n3 << 8, n1 first on the wire.
  ++stats_.packets;
  Event& event = out.add(EventType::buttons);
  event.header = buffer_[0];
  event.mask = static_cast<uint16_t>(magellan_nibble_value(buffer_[1]) |
                                     (magellan_nibble_value(buffer_[2]) << 4) |
                                     (magellan_nibble_value(buffer_[3]) << 8));
  completed_signature_ = true;
}

void MagellanDecoder::decode_version(EventBuffer& out) {
  const uint8_t* text = &buffer_[1];
  const uint8_t text_length = static_cast<uint8_t>(length_ - 1);
  Model model = Model::magellan;
  bool named = false;
  for (const ModelWord& entry : kModelWords) {
    if (find_ignoring_case(text, text_length, entry.word) != 0) {
      model = entry.model;
      named = true;
      break;
    }
  }
  device_.model = model;
  // Zeroed: all of it is copied, the bytes after the NUL too.
  char firmware[kFirmwareSize] = {};
  if (find_firmware(text, text_length, firmware)) {
    for (uint8_t i = 0; i < sizeof firmware; ++i)
      device_.firmware[i] = firmware[i];
  }
  // docs/protocols.md §8.1: a device event on every `v` packet, with every known field.
  ++stats_.packets;
  add_packet_event(EventType::device, out).device = device_;
  completed_signature_ = named;
}

void MagellanDecoder::decode_device_error(EventBuffer& out) {
  if (length_ != kMagellanErrorPacketLength) {
    emit_malformed(ErrorCode::bad_length, out);
    return;
  }
  // docs/protocols.md §2.3: e1 names the illegal byte in n2 (high) and n3 (low); for e2 (a
  // framing error) n2 and n3 are meaningless and left unchecked.
  const uint8_t code = buffer_[1];
  const bool byte_is_valid =
      magellan_is_nibble_char(buffer_[2]) && magellan_is_nibble_char(buffer_[3]);
  if (!magellan_is_nibble_char(code) || (magellan_nibble_value(code) == 1 && !byte_is_valid)) {
    emit_malformed(ErrorCode::bad_nibble, out);
    return;
  }
  ErrorCode error = ErrorCode::device_error;
  uint16_t error_bits = magellan_nibble_value(code);
  if (magellan_nibble_value(code) == 1) {
    error = ErrorCode::illegal_command;
    error_bits = static_cast<uint16_t>((magellan_nibble_value(buffer_[2]) << 4) |
                                       magellan_nibble_value(buffer_[3]));
  } else if (magellan_nibble_value(code) == 2) {
    error = ErrorCode::framing_error;
    error_bits = 0;
  }
  ++stats_.packets;
  ++stats_.errors;
  Event& event = add_packet_event(EventType::error, out);
  event.error = error;
  event.error_bits = error_bits;
}

void MagellanDecoder::emit_motion(const int16_t raw[kAxisCount], EventBuffer& out) {
  ++stats_.packets;
  Event& event = out.add(EventType::motion);
  event.header = buffer_[0];
  for (uint8_t axis = 0; axis < kAxisCount; ++axis)
    event.raw[axis] = raw[axis];
  apply_axis_map(axis_map_, event.raw, event.axes);
  completed_signature_ = true;
}

void MagellanDecoder::emit_malformed(ErrorCode error, EventBuffer& out) {
  ++stats_.errors;
  add_packet_event(EventType::error, out).error = error;
}

Event& MagellanDecoder::add_packet_event(EventType type, EventBuffer& out) {
  Event& event = out.add(type);
  event.header = buffer_[0];
  event.text = &buffer_[1];
  event.text_length = static_cast<uint8_t>(length_ - 1);
  return event;
}

bool MagellanDecoder::payload_is_nibbles() const {
  for (uint8_t i = 1; i < length_; ++i) {
    if (!magellan_is_nibble_char(buffer_[i])) return false;
  }
  return true;
}

}  // namespace ballmouse
