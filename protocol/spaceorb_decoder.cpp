#include "spaceorb_decoder.h"

namespace ballmouse {

namespace {

// 3.3: the `!1` information line names the device, like the R banner.
constexpr uint8_t kIdentityLine = '1';

// 7: a banner or `!1` line containing this (any case) is an Avenger, anything else a SpaceOrb 360.
const char kAvengerName[] = "avenger";
constexpr uint8_t kAvengerNameLength = sizeof kAvengerName - 1;

// 7: the firmware is the `x.xx` after a `V` in the banner or `!1` line.
constexpr uint8_t kVersionMarker = 'V';
constexpr uint8_t kFirmwareCapacity = sizeof(DeviceInfo{}.firmware);

uint8_t lower_case(uint8_t c) {
  return c >= 'A' && c <= 'Z' ? static_cast<uint8_t>(c - 'A' + 'a') : c;
}

bool is_digit(uint8_t c) {
  return c >= '0' && c <= '9';
}

bool names_avenger(const uint8_t* text, uint8_t length) {
  for (uint8_t start = 0; start + kAvengerNameLength <= length; ++start) {
    uint8_t matched = 0;
    while (matched < kAvengerNameLength &&
           lower_case(text[start + matched]) == static_cast<uint8_t>(kAvengerName[matched])) {
      ++matched;
    }
    if (matched == kAvengerNameLength) return true;
  }
  return false;
}

// Copies the version number that follows the first `V<digit>`; false when there is none.
bool read_firmware(const uint8_t* text, uint8_t length, char firmware[kFirmwareCapacity]) {
  for (uint8_t i = 0; i + 1 < length; ++i) {
    if (text[i] != kVersionMarker || !is_digit(text[i + 1])) continue;
    uint8_t copied = 0;
    for (uint8_t j = static_cast<uint8_t>(i + 1);
         j < length && copied + 1 < kFirmwareCapacity && (is_digit(text[j]) || text[j] == '.');
         ++j) {
      firmware[copied++] = static_cast<char>(text[j]);
    }
    firmware[copied] = '\0';
    return true;
  }
  return false;
}

bool same_device(const DeviceInfo& a, const DeviceInfo& b) {
  if (a.model != b.model) return false;
  for (uint8_t i = 0; i < kFirmwareCapacity; ++i) {
    if (a.firmware[i] != b.firmware[i]) return false;
    if (a.firmware[i] == '\0') return true;
  }
  return true;
}

}  // namespace

SpaceOrbDecoder::SpaceOrbDecoder() : axis_map_(kIdentityAxisMap) {
  reset();
}

void SpaceOrbDecoder::reset() {
  length_ = 0;
  collecting_ = false;
  signature_ = false;
  buttons_ = 0;
  device_ = DeviceInfo{Family::spaceorb, Model::unknown, Lefty::unknown, {}};
  stats_ = DecoderStats{};
}

void SpaceOrbDecoder::feed(uint8_t byte, EventBuffer& out) {
  signature_ = false;

  // 8.2: a byte with bit 7 clear ends the current packet and starts the next; a CR starts none.
  if ((byte & kSpaceOrbDataBit) == 0) {
    if (collecting_) process_packet(out);
    collecting_ = byte != kSpaceOrbTerminator;
    buffer_[0] = byte;
    length_ = 1;
    return;
  }

  // Data before any header, after a complete fixed-length packet or after an over-long one.
  if (!collecting_) {
    ++stats_.discarded_bytes;
    return;
  }
  if (length_ == kSpaceOrbMaxPacketLength) {
    collecting_ = false;
    ++stats_.discarded_bytes;
    reject_packet(ErrorCode::packet_too_long, out);
    return;
  }
  buffer_[length_++] = static_cast<uint8_t>(byte & kSpaceOrbPayloadMask);

  // 8.2: a fixed-length packet may be processed on its last byte, so motion is not held back
  // until the next header.
  if (length_ == spaceorb_packet_length(buffer_[0])) {
    collecting_ = false;
    process_packet(out);
  }
}

void SpaceOrbDecoder::finish(EventBuffer& out) {
  signature_ = false;
  if (!collecting_) return;
  collecting_ = false;
  process_packet(out);
}

void SpaceOrbDecoder::process_packet(EventBuffer& out) {
  switch (buffer_[0]) {
    case kSpaceOrbBallHeader:
      if (accept_packet(out)) decode_ball(out);
      return;
    case kSpaceOrbKeyHeader:
      if (accept_packet(out)) decode_keys(out);
      return;
    case kSpaceOrbErrorHeader:
      if (accept_packet(out)) decode_error(out);
      return;
    case kSpaceOrbNullRegionHeader:
      if (accept_packet(out)) decode_null_region(out);
      return;
    case kSpaceOrbResetHeader:
      if (accept_packet(out)) decode_banner(out);
      return;
    case kSpaceOrbInfoHeader:
      if (accept_packet(out)) decode_info(out);
      return;
    default:
      break;
  }
  // 8.1: unknown packets are ignored.
  stats_.discarded_bytes += length_;
}

bool SpaceOrbDecoder::accept_packet(EventBuffer& out) {
  const uint8_t fixed_length = spaceorb_packet_length(buffer_[0]);
  const bool length_ok =
      fixed_length != 0 ? length_ == fixed_length : length_ >= kSpaceOrbMinTextPacketLength;
  if (!length_ok) {
    reject_packet(ErrorCode::bad_length, out);
    return false;
  }
  if (!spaceorb_check_holds(buffer_, length_)) {
    reject_packet(ErrorCode::bad_xor, out);
    return false;
  }
  ++stats_.packets;
  return true;
}

void SpaceOrbDecoder::reject_packet(ErrorCode error, EventBuffer& out) {
  ++stats_.errors;
  Event& event = add_packet_event(EventType::error, out);
  event.error = error;
  event.text = buffer_ + 1;
  event.text_length = static_cast<uint8_t>(length_ - 1);
}

void SpaceOrbDecoder::decode_ball(EventBuffer& out) {
  Event& motion = add_packet_event(EventType::motion, out);
  spaceorb_unpack_ball(buffer_ + 2, motion.raw);
  apply_axis_map(axis_map_, motion.raw, motion.axes);
  // 3.4 step 5: every D repeats the button status.
  report_buttons(buffer_[1], out);
  signature_ = true;
}

void SpaceOrbDecoder::decode_keys(EventBuffer& out) {
  // 3.3: K, period, status, reserved, check; the period carries nothing an event reports.
  report_buttons(buffer_[2], out);
  signature_ = true;
}

void SpaceOrbDecoder::decode_error(EventBuffer& out) {
  ++stats_.errors;
  Event& event = add_packet_event(EventType::error, out);
  event.error = ErrorCode::device_error;
  event.error_bits = buffer_[1];
  event.text = buffer_ + 1;
  event.text_length = static_cast<uint8_t>(length_ - 2);
}

void SpaceOrbDecoder::decode_null_region(EventBuffer& out) {
  Event& event = add_packet_event(EventType::echo, out);
  event.text = buffer_ + 1;
  event.text_length = 1;
}

void SpaceOrbDecoder::decode_banner(EventBuffer& out) {
  Event& reset_event = add_packet_event(EventType::reset, out);
  reset_event.device.family = Family::spaceorb;
  set_text(reset_event);

  // A banner describes the device afresh: a firmware it does not name is no longer known.
  device_.model = names_avenger(reset_event.text, reset_event.text_length) ? Model::avenger
                                                                           : Model::spaceorb360;
  if (!read_firmware(reset_event.text, reset_event.text_length, device_.firmware)) {
    device_.firmware[0] = '\0';
  }
  Event& device_event = add_packet_event(EventType::device, out);
  device_event.device = device_;
  set_text(device_event);
  signature_ = true;
}

void SpaceOrbDecoder::decode_info(EventBuffer& out) {
  Event& event = add_packet_event(EventType::echo, out);
  set_text(event);
  if (event.text_length == 0 || event.text[0] != kIdentityLine) return;

  DeviceInfo learned = device_;
  learned.model =
      names_avenger(event.text, event.text_length) ? Model::avenger : Model::spaceorb360;
  read_firmware(event.text, event.text_length, learned.firmware);
  // 8.1: a device event only when the line tells something new; otherwise it stays an echo.
  if (same_device(learned, device_)) return;
  device_ = learned;
  event.type = EventType::device;
  event.device = device_;
}

void SpaceOrbDecoder::report_buttons(uint8_t status, EventBuffer& out) {
  // 6: mask = status & 7F (bits 0-5 buttons A-F, bit 6 rezero); bit 7 is already cleared.
  if (status == buttons_) return;
  buttons_ = status;
  Event& event = add_packet_event(EventType::buttons, out);
  event.mask = status;
}

Event& SpaceOrbDecoder::add_packet_event(EventType type, EventBuffer& out) {
  Event& event = out.add(type);
  event.header = buffer_[0];
  return event;
}

void SpaceOrbDecoder::set_text(Event& event) const {
  const uint8_t end = static_cast<uint8_t>(length_ - 1);
  uint8_t begin = 1;
  while (begin < end && buffer_[begin] == ' ')
    ++begin;
  event.text = buffer_ + begin;
  event.text_length = static_cast<uint8_t>(end - begin);
}

}  // namespace ballmouse
