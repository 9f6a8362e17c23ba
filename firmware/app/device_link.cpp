#include "firmware/app/device_link.h"

#include "firmware/drivers/uart.h"
#include "protocol/magellan_commands.h"
#include "protocol/spaceball_commands.h"
#include "protocol/spaceball_wire.h"
#include "protocol/spaceorb_wire.h"

namespace ballmouse {
namespace {

// Longer than any init, upkeep or LED command.
constexpr uint8_t kMaxCommandLength = 16;

// docs/protocols.md §2.3: mode bits 1 (translation) and 0 (rotation), what the init sets.
constexpr uint8_t kMagellanModeTranslationRotation = 3;
constexpr uint8_t kMagellanAllLeds =
    kMagellanLedLeftYellow | kMagellanLedRightYellow | kMagellanLedRed;

// 8.3: on a tie the first of these wins.
constexpr Family kDetectionOrder[] = {Family::spaceball, Family::magellan, Family::spaceorb};

LineSetting line_setting(Family family) {
  switch (family) {
    case Family::magellan:
      return LineSetting::magellan_8n2_rtscts;
    case Family::spaceorb:
      return LineSetting::spaceorb_8n1_powered;
    case Family::spaceball:
    case Family::unknown:
      break;
  }
  return LineSetting::spaceball_8n1_xonxoff;
}

// docs/protocols.md §1.4: the echoes and acknowledgements a ball sends for host commands. Any
// other header is what line noise ending in a CR looks like to the Spaceball splitter.
bool is_spaceball_echo(uint8_t header) {
  for (const char echo : "CFMNPSYZaB%-") {
    if (echo != 0 && header == static_cast<uint8_t>(echo)) return true;
  }
  return false;
}

// What shows that a device is there: anything it sends on purpose, its own error reports
// included, but not malformed packets (line noise).
bool is_valid_packet(Family family, const Event& event) {
  switch (event.type) {
    case EventType::motion:
    case EventType::buttons:
    case EventType::device:
    case EventType::reset:
      return true;
    case EventType::echo:
      return family != Family::spaceball || is_spaceball_echo(event.header);
    case EventType::error:
      return event.error == ErrorCode::device_error || event.error == ErrorCode::bad_command ||
             event.error == ErrorCode::illegal_command || event.error == ErrorCode::framing_error;
  }
  return false;
}

bool is_4000_class(Model model) {
  return model == Model::sb4000flx || model == Model::sb5000flxa;
}

}  // namespace

void DeviceLink::start(uint32_t now_ms) {
  latest_stamp_ms_ = now_ms;
  lose(now_ms);
}

DeviceLink::State DeviceLink::state() const {
  if (family_ == Family::unknown) return State::searching;
  return initializer_.initialised() ? State::ready : State::initialising;
}

Model DeviceLink::model() const {
  switch (family_) {
    case Family::spaceball:
      return spaceball_.device().model;
    case Family::magellan:
      return magellan_.device().model;
    case Family::spaceorb:
      return spaceorb_.device().model;
    case Family::unknown:
      break;
  }
  return Model::unknown;
}

bool DeviceLink::feed(Family family, uint8_t byte, EventBuffer& out) {
  switch (family) {
    case Family::spaceball:
      spaceball_.feed(byte, out);
      return spaceball_.completed_signature();
    case Family::magellan:
      magellan_.feed(byte, out);
      return magellan_.completed_signature();
    case Family::spaceorb:
      spaceorb_.feed(byte, out);
      return spaceorb_.completed_signature();
    case Family::unknown:
      break;
  }
  return false;
}

void DeviceLink::on_byte(uint8_t byte, uint32_t now_ms, EventBuffer& out) {
  out.clear();
  latest_stamp_ms_ = now_ms;
  const uint8_t payload = byte & kSpaceOrbPayloadMask;
  spaceorb_xor_ =
      (byte & kSpaceOrbDataBit) == 0 ? payload : static_cast<uint8_t>(spaceorb_xor_ ^ payload);
  if (family_ != Family::unknown) {
    feed(family_, byte, out);
    // 3.3: the SpaceOrb's `K` every second says it is there, but a button state that did not
    // change gives no event; its XOR check makes the decoder's count of accepted packets safe
    // against line noise.
    if (family_ == Family::spaceorb && spaceorb_.stats().packets != spaceorb_packets_) {
      spaceorb_packets_ = spaceorb_.stats().packets;
      last_packet_ms_ = now_ms;
    }
    return;
  }
  // Something is on the line: a device may have just powered up, so the next round starts now
  // rather than after the back-off.
  if (!probing_) start_round(now_ms);
  prober_.on_byte(byte, now_ms);
  // While the family is open every decoder listens, so that a device that is already streaming
  // is taken as it is, without the prober's reset (8.3).
  for (const Family family : kDetectionOrder) {
    out.clear();
    if (feed(family, byte, out)) {
      adopt(family, false, now_ms);
      return;
    }
  }
  out.clear();
}

bool DeviceLink::predict_motion(uint8_t* completing_byte, int16_t canonical[kAxisCount]) {
  EventBuffer events;
  switch (family_) {
    case Family::spaceball:
      *completing_byte = kSpaceballCr;
      spaceball_ahead_ = spaceball_;
      spaceball_ahead_.feed(*completing_byte, events);
      break;
    case Family::magellan:
      *completing_byte = '\r';
      magellan_ahead_ = magellan_;
      magellan_ahead_.feed(*completing_byte, events);
      break;
    case Family::spaceorb:
      *completing_byte = static_cast<uint8_t>(spaceorb_xor_ | kSpaceOrbDataBit);
      spaceorb_ahead_ = spaceorb_;
      spaceorb_ahead_.feed(*completing_byte, events);
      break;
    case Family::unknown:
      return false;
  }
  for (uint8_t i = 0; i < events.count; ++i) {
    if (events.events[i].type != EventType::motion) continue;
    for (int axis = 0; axis < kAxisCount; ++axis)
      canonical[axis] = events.events[i].axes[axis];
    return true;
  }
  return false;
}

bool DeviceLink::task(uint32_t now_ms) {
  // Every wait below compares unsigned differences, which must not see a stamp from the future.
  if (static_cast<int32_t>(now_ms - latest_stamp_ms_) < 0) now_ms = latest_stamp_ms_;
  if (family_ == Family::unknown) {
    run_prober(now_ms);
    return false;
  }
  if (now_ms - last_packet_ms_ >= kGoneAfterMs) {
    lose(now_ms);
    return true;
  }
  send_upkeep(now_ms);
  return false;
}

void DeviceLink::start_round(uint32_t now_ms) {
  prober_.start(now_ms);
  probing_ = true;
}

void DeviceLink::run_prober(uint32_t now_ms) {
  if (!probing_) {
    if (static_cast<int32_t>(now_ms - retry_at_ms_) < 0) return;
    start_round(now_ms);
  }
  for (;;) {
    const ProbeStep step = prober_.next(now_ms);
    switch (step.kind) {
      case ProbeStep::Kind::wait:
        return;
      case ProbeStep::Kind::set_line:
        uart_set_line(step.line);
        break;
      case ProbeStep::Kind::send:
        uart_write(step.bytes, step.length);
        break;
      case ProbeStep::Kind::found:
        // The prober finds a Spaceball only by its `@1` banner, so its init waits for `@2`.
        adopt(step.family, step.family == Family::spaceball, now_ms);
        return;
      case ProbeStep::Kind::not_found:
        probing_ = false;
        retry_at_ms_ = now_ms + Prober::retry_delay_ms(failed_rounds_);
        if (failed_rounds_ < UINT8_MAX) ++failed_rounds_;
        return;
    }
  }
}

void DeviceLink::adopt(Family family, bool after_reset_banner, uint32_t now_ms) {
  family_ = family;
  probing_ = false;
  failed_rounds_ = 0;
  uart_set_line(line_setting(family));
  initializer_.start(family, false, after_reset_banner, now_ms);
  last_packet_ms_ = now_ms;
  last_poll_ms_ = now_ms;
  spaceorb_packets_ = spaceorb_.stats().packets;
  led_sent_ = false;  // a device just found has its LEDs off
}

void DeviceLink::lose(uint32_t now_ms) {
  family_ = Family::unknown;
  uart_flush_tx();
  spaceball_.reset();
  magellan_.reset();
  spaceorb_.reset();
  failed_rounds_ = 0;
  start_round(now_ms);
}

void DeviceLink::note_events(const EventBuffer& events, uint32_t now_ms) {
  for (uint8_t i = 0; i < events.count; ++i) {
    const Event& event = events.events[i];
    if (is_valid_packet(family_, event)) last_packet_ms_ = now_ms;
    initializer_.on_event(event, now_ms);
    // The answer to `mQ` (or the echo of `m3`): text[0] is the mode as a nibble character (2.2).
    const bool magellan_mode = family_ == Family::magellan && event.type == EventType::echo &&
                               event.header == 'm' && event.text_length >= 1;
    if (magellan_mode && initializer_.initialised() &&
        (event.text[0] & 0x0F) != kMagellanModeTranslationRotation) {
      initializer_.start(Family::magellan, false, false, now_ms);
      led_sent_ = false;
    }
  }
}

uint8_t DeviceLink::led_command(uint8_t* out, uint8_t capacity) const {
  switch (family_) {
    case Family::magellan:
      return static_cast<uint8_t>(
          magellan_encode_leds(led_wanted_ ? kMagellanAllLeds : 0, out, capacity));
    case Family::spaceball:
      // A ball has no LED: it beeps once when the host turns the LED on.
      if (!led_wanted_) return 0;
      if (is_4000_class(model())) {
        return static_cast<uint8_t>(spaceball_encode_single_beep(out, capacity));
      }
      return static_cast<uint8_t>(spaceball_encode_beep("cC", out, capacity));
    case Family::spaceorb:  // no beeper, no LED (3.6)
    case Family::unknown:
      break;
  }
  return 0;
}

uint8_t DeviceLink::poll_command(uint8_t* out, uint8_t capacity) const {
  if (family_ == Family::spaceball) {
    return static_cast<uint8_t>(spaceball_encode_request_buttons(out, capacity));
  }
  if (family_ == Family::magellan) {
    return static_cast<uint8_t>(magellan_encode_mode_query(out, capacity));
  }
  return 0;
}

void DeviceLink::send_upkeep(uint32_t now_ms) {
  // One command at a time, and only onto an idle line, so a command never lands inside another.
  if (uart_tx_free() < kUartTxCapacity - 1) return;
  uint8_t command[kMaxCommandLength];
  uint8_t length = static_cast<uint8_t>(initializer_.next(now_ms, command, sizeof command));
  if (length == 0 && initializer_.initialised()) {
    if (led_wanted_ != led_sent_) {
      length = led_command(command, sizeof command);
      led_sent_ = led_wanted_;
    } else if (family_ != Family::spaceorb && now_ms - last_packet_ms_ >= kPollAfterMs &&
               now_ms - last_poll_ms_ >= kPollIntervalMs) {
      length = poll_command(command, sizeof command);
      last_poll_ms_ = now_ms;
    }
  }
  if (length > 0) uart_write(command, length);
}

}  // namespace ballmouse
