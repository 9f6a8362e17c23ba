#include "spaceball_decoder.h"

#include "spaceball_wire.h"

namespace ballmouse {

namespace {

// docs/protocols.md §7: the `@2` firmware versions that suggest a model (provisional only).
struct FirmwareGuess {
  uint16_t version;  // X.YY as X * 100 + YY
  Model model;
};
const FirmwareGuess kFirmwareGuesses[] = {
    {202, Model::sb2003}, {213, Model::sb2003},    {215, Model::sb2003},
    {242, Model::sb2003}, {235, Model::sb3003},    {262, Model::sb3003},
    {263, Model::sb3003}, {243, Model::sb4000flx}, {245, Model::sb4000flx},
};

// docs/protocols.md §7: the `Hm` replies, as the number and an optional letter.
struct ModelReply {
  uint16_t number;
  uint8_t suffix;  // 0: none
  Model model;
};
const ModelReply kModelReplies[] = {
    {1003, 0, Model::sb1003},    {2003, 0, Model::sb2003}, {2003, 'B', Model::sb2003b},
    {2003, 'C', Model::sb2003c}, {3003, 0, Model::sb3003}, {3003, 'C', Model::sb3003c},
};

constexpr uint8_t kFirmwareSize = sizeof(DeviceInfo::firmware);

bool is_digit(uint8_t c) {
  return c >= '0' && c <= '9';
}
bool is_letter(uint8_t c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}
uint8_t to_lower(uint8_t c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<uint8_t>(c + 32) : c;
}

bool is_4000_class(Model model) {
  return model == Model::sb4000flx || model == Model::sb5000flxa;
}

bool contains(const uint8_t* text, uint8_t length, const char* needle) {
  for (uint8_t start = 0; start < length; ++start) {
    uint8_t i = 0;
    while (needle[i] && start + i < length && text[start + i] == needle[i])
      ++i;
    if (!needle[i]) return true;
  }
  return false;
}

// `prefix` in lower case.
bool starts_with_ignoring_case(const uint8_t* text, uint8_t length, const char* prefix) {
  uint8_t i = 0;
  for (; prefix[i]; ++i) {
    if (i >= length || to_lower(text[i]) != static_cast<uint8_t>(prefix[i])) return false;
  }
  return true;
}

// The first "X.YY" in the text (7: firmware is the text, not a number). False if there is none
// or it does not fit DeviceInfo::firmware.
bool find_version(const uint8_t* text, uint8_t length, char (&version)[kFirmwareSize]) {
  uint8_t start = 0;
  while (start < length && !is_digit(text[start]))
    ++start;
  uint8_t end = start;
  while (end < length && is_digit(text[end]))
    ++end;
  if (end == start || end >= length || text[end] != '.') return false;
  ++end;
  const uint8_t minor_start = end;
  while (end < length && is_digit(text[end]))
    ++end;
  if (end == minor_start || end - start >= kFirmwareSize) return false;
  uint8_t i = 0;
  for (; start + i < end; ++i)
    version[i] = static_cast<char>(text[start + i]);
  version[i] = '\0';
  return true;
}

Model guess_from_firmware(const char* firmware) {
  uint16_t major = 0;
  uint8_t i = 0;
  for (; is_digit(static_cast<uint8_t>(firmware[i])); ++i) {
    major = static_cast<uint16_t>(major * 10 + (firmware[i] - '0'));
  }
  ++i;  // the dot
  if (!is_digit(static_cast<uint8_t>(firmware[i])) ||
      !is_digit(static_cast<uint8_t>(firmware[i + 1])) || firmware[i + 2] != '\0') {
    return Model::unknown;
  }
  const uint16_t version =
      static_cast<uint16_t>(major * 100 + (firmware[i] - '0') * 10 + (firmware[i + 1] - '0'));
  for (const FirmwareGuess& guess : kFirmwareGuesses) {
    if (guess.version == version) return guess.model;
  }
  return Model::unknown;
}

// The model named after `Hm`: four digits and an optional letter, then nothing alphanumeric.
Model model_from_reply(const uint8_t* text, uint8_t length) {
  if (length < 4) return Model::unknown;
  uint16_t number = 0;
  for (uint8_t i = 0; i < 4; ++i) {
    if (!is_digit(text[i])) return Model::unknown;
    number = static_cast<uint16_t>(number * 10 + (text[i] - '0'));
  }
  uint8_t suffix = 0;
  uint8_t end = 4;
  if (end < length && is_letter(text[end])) suffix = text[end++];
  if (end < length && (is_letter(text[end]) || is_digit(text[end]))) return Model::unknown;
  for (const ModelReply& reply : kModelReplies) {
    if (reply.number == number && reply.suffix == suffix) return reply.model;
  }
  return Model::unknown;
}

bool same_firmware(const char* a, const char* b) {
  for (uint8_t i = 0; i < kFirmwareSize; ++i) {
    if (a[i] != b[i]) return false;
    if (!a[i]) return true;
  }
  return true;
}

bool same_device(const DeviceInfo& a, const DeviceInfo& b) {
  return a.model == b.model && a.lefty == b.lefty && same_firmware(a.firmware, b.firmware);
}

// docs/protocols.md §1.4 (b): upper byte 0 1 0 0 0 E10 E9 E8, lower 0 1 E6 … E1.
// Reported with En at bit n-1 (E7 does not exist, so bit 6 stays clear).
uint16_t flx_error_bits(uint8_t upper, uint8_t lower) {
  return static_cast<uint16_t>((lower & 0x3F) | ((upper & 0x07) << 7));
}

// docs/protocols.md §1.4 (a): code letters `@` to `H`, reported as bit (letter - `@`).
uint16_t alpha3_error_bits(const uint8_t* codes, uint8_t length) {
  uint16_t bits = 0;
  for (uint8_t i = 0; i < length; ++i) {
    if (codes[i] >= '@' && codes[i] <= 'H')
      bits = static_cast<uint16_t>(bits | (1u << (codes[i] - '@')));
  }
  return bits;
}

// docs/protocols.md §8.2: the packets with a fixed decoded length (header included).
bool has_valid_length(uint8_t header, uint8_t length) {
  switch (header) {
    case 'D':
      return length == kSpaceballMotionLength;
    case 'K':
    case '.':
      return length == kSpaceballButtonLength;
    case 'E':
      return length >= 2;  // 1.4: at least one code
    default:
      return true;
  }
}

}  // namespace

SpaceballDecoder::SpaceballDecoder() : axis_map_(kIdentityAxisMap) {
  reset();
}

void SpaceballDecoder::reset() {
  splitter_.reset();
  device_ = DeviceInfo{Family::spaceball, Model::unknown, Lefty::unknown, {}};
  reported_ = device_;
  stats_ = DecoderStats{};
  model_confirmed_ = false;
  dot_seen_ = false;
  completed_signature_ = false;
}

void SpaceballDecoder::feed(uint8_t byte, EventBuffer& out) {
  completed_signature_ = false;
  const SpaceballSplitter::Result result = splitter_.feed(byte);
  if (result == SpaceballSplitter::Result::packet) {
    process_packet(out);
  } else if (result == SpaceballSplitter::Result::error) {
    add_malformed(splitter_.error(), out);
  }
  stats_.discarded_bytes = splitter_.discarded_bytes();
}

void SpaceballDecoder::finish(EventBuffer&) {
  completed_signature_ = false;
}

// docs/protocols.md §7, the whole rule: strong evidence replaces a provisional guess from `@2`
// and is never replaced by one; 4000 FLX evidence does not undo a 5000FLX-A descriptor.
void SpaceballDecoder::learn_model(Model model, bool strong) {
  if (model_confirmed_ && !strong) return;
  if (model == Model::sb4000flx && device_.model == Model::sb5000flxa) return;
  device_.model = model;
  model_confirmed_ = model_confirmed_ || strong;
}

void SpaceballDecoder::learn_firmware(const uint8_t* text, uint8_t length) {
  find_version(text, length, device_.firmware);
}

bool SpaceballDecoder::report_device(bool always, EventBuffer& out) {
  if (!always && same_device(device_, reported_)) return false;
  add_packet_event(EventType::device, out).device = device_;
  reported_ = device_;
  return true;
}

Event& SpaceballDecoder::add_packet_event(EventType type, EventBuffer& out) {
  Event& event = out.add(type);
  event.header = splitter_.packet()[0];
  event.text = payload();
  event.text_length = payload_length();
  return event;
}

// 8.2: a malformed packet is counted and reported by its header alone; its bytes mean nothing.
void SpaceballDecoder::add_malformed(ErrorCode error, EventBuffer& out) {
  ++stats_.errors;
  Event& event = out.add(EventType::error);
  event.error = error;
  event.header = splitter_.packet()[0];
}

// An error the ball itself reports (1.4), with its text.
void SpaceballDecoder::add_reported_error(ErrorCode error, uint16_t bits, EventBuffer& out) {
  ++stats_.errors;
  Event& event = add_packet_event(EventType::error, out);
  event.error = error;
  event.error_bits = bits;
}

void SpaceballDecoder::process_packet(EventBuffer& out) {
  const uint8_t header = splitter_.packet()[0];
  if (!has_valid_length(header, splitter_.length())) {
    add_malformed(ErrorCode::bad_length, out);
    return;
  }
  ++stats_.packets;
  switch (header) {
    case 'D':
      decode_motion(out);
      return;
    case 'K':
      decode_k_buttons(out);
      return;
    case '.':
      decode_dot_buttons(out);
      return;
    case '@':
      decode_banner(out);
      return;
    case 'E':
      decode_device_error(out);
      return;
    case '?':
      add_reported_error(ErrorCode::bad_command, 0, out);
      return;  // 1.4: "Bad command"
    case 'H':
      decode_help_reply(out);
      return;
    case '"':
      decode_descriptor(out);
      return;
    case 'C':
      decode_comm_mode(out);
      return;
    default:
      add_packet_event(EventType::echo, out);
      return;
  }
}

// docs/protocols.md §1.4: D, period (1/16 ms), then Tx Ty Tz Rx Ry Rz, all 16-bit big-endian.
void SpaceballDecoder::decode_motion(EventBuffer& out) {
  completed_signature_ = true;
  Event& event = add_packet_event(EventType::motion, out);
  event.period = spaceball_read_uint16(payload());
  event.has_period = true;
  for (int i = 0; i < kAxisCount; ++i) {
    event.raw[i] = static_cast<int16_t>(spaceball_read_uint16(payload() + 2 + 2 * i));
  }
  apply_axis_map(axis_map_, event.raw, event.axes);
}

void SpaceballDecoder::decode_k_buttons(EventBuffer& out) {
  const uint8_t b1 = payload()[0];
  const uint8_t b2 = payload()[1];
  // 8.3: bit 6 of both bytes is what makes a `K` a Spaceball signature.
  completed_signature_ = (b1 & 0x40) && (b2 & 0x40);
  if (dot_seen_) return;  // 8.1: the 4000 reports every change twice
  add_packet_event(EventType::buttons, out).mask = spaceball_k_mask(b1, b2);
}

void SpaceballDecoder::decode_dot_buttons(EventBuffer& out) {
  completed_signature_ = true;
  dot_seen_ = true;
  const uint8_t b1 = payload()[0];
  const uint8_t b2 = payload()[1];
  learn_model(Model::sb4000flx, true);
  device_.lefty = spaceball_dot_right_handed(b1) ? Lefty::right_handed : Lefty::left_handed;
  report_device(false, out);
  add_packet_event(EventType::buttons, out).mask = spaceball_dot_mask(b1, b2);
}

// docs/protocols.md §1.4: `@1 Spaceball alive and well …`, `@2 Firmware version X.YY …`.
void SpaceballDecoder::decode_banner(EventBuffer& out) {
  const uint8_t line = payload_length() > 0 ? payload()[0] : 0;
  if (line == '1') {
    completed_signature_ = true;
    splitter_.set_printable(false);  // 1.5: a reset restores binary mode
    add_packet_event(EventType::reset, out).device = device_;
  } else if (line == '2') {
    completed_signature_ = true;
    if (find_version(payload() + 1, static_cast<uint8_t>(payload_length() - 1), device_.firmware)) {
      learn_model(guess_from_firmware(device_.firmware), false);
    }
    report_device(true, out);  // 8.1: on every `@2`
  } else {
    add_packet_event(EventType::echo, out);
  }
}

// docs/protocols.md §1.4, §7: `Hm<model>`, `HvFirmware version X.YY …` (4000), `HvVX.YY …`.
void SpaceballDecoder::decode_help_reply(EventBuffer& out) {
  const uint8_t* text = payload();
  const uint8_t length = payload_length();
  const uint8_t topic = length > 0 ? text[0] : 0;
  if (topic == 'm') {
    const Model model = model_from_reply(text + 1, static_cast<uint8_t>(length - 1));
    if (model != Model::unknown) {
      completed_signature_ = true;
      learn_model(model, true);
    }
  } else if (starts_with_ignoring_case(text, length, "vfirmware")) {
    completed_signature_ = true;
    learn_model(Model::sb4000flx, true);
    learn_firmware(text + 1, static_cast<uint8_t>(length - 1));
  } else if (topic == 'v') {
    learn_firmware(text + 1, static_cast<uint8_t>(length - 1));
  }
  if (!report_device(false, out)) add_packet_event(EventType::echo, out);
}

// docs/protocols.md §1.4: the 4000's four `"` lines; 7 for what each tells.
void SpaceballDecoder::decode_descriptor(EventBuffer& out) {
  const uint8_t* text = payload();
  const uint8_t length = payload_length();
  const uint8_t line = length > 0 ? text[0] : 0;
  if (line == '1') {
    completed_signature_ = true;
    if (contains(text, length, "5000")) {
      learn_model(Model::sb5000flxa, true);
    } else if (contains(text, length, "4000")) {
      learn_model(Model::sb4000flx, true);
    }
  } else if (line == '2') {
    learn_model(Model::sb4000flx, true);
    if (contains(text, length, " L ")) device_.lefty = Lefty::left_handed;
    if (contains(text, length, " R ")) device_.lefty = Lefty::right_handed;
  } else if (line == '3') {
    learn_firmware(text + 1, static_cast<uint8_t>(length - 1));
  }
  if (!report_device(false, out)) add_packet_event(EventType::echo, out);
}

// docs/protocols.md §8.2: the bit field of a 4000 when the model says so and the packet has
// exactly two codes, otherwise alpha-3 letters.
void SpaceballDecoder::decode_device_error(EventBuffer& out) {
  const uint8_t* codes = payload();
  const uint16_t bits = is_4000_class(device_.model) && payload_length() == 2
                            ? flx_error_bits(codes[0], codes[1])
                            : alpha3_error_bits(codes, payload_length());
  add_reported_error(ErrorCode::device_error, bits, out);
}

// docs/protocols.md §8.2: the acknowledged communications mode decides how the following
// packets are coded.
void SpaceballDecoder::decode_comm_mode(EventBuffer& out) {
  add_packet_event(EventType::echo, out);
  if (payload_length() == 0) return;
  const uint8_t mode = payload()[0];
  if (mode == 'P' || mode == 'p') splitter_.set_printable(true);
  if (mode == 'B' || mode == 'b') splitter_.set_printable(false);
}

}  // namespace ballmouse
