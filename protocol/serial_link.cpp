#include "serial_link.h"

#include "families.h"
#include "magellan_commands.h"
#include "magellan_wire.h"
#include "spaceball_commands.h"
#include "spaceball_wire.h"
#include "spaceorb_wire.h"

namespace ballmouse {
namespace {

// docs/protocols.md §2.3: what the init sets, translation and rotation.
constexpr uint8_t kMagellanMode3d = kMagellanModeTranslation | kMagellanModeRotation;
constexpr uint8_t kMagellanAllLeds =
    kMagellanLedLeftYellow | kMagellanLedRightYellow | kMagellanLedRed;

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

// The answer to `mQ` (or the echo of `m3`) naming a mode other than the init's (2.2, 2.3).
bool magellan_left_3d_mode(const Event& event) {
  if (event.type != EventType::echo || event.header != 'm' || event.text_length < 1 ||
      !magellan_is_nibble_char(event.text[0])) {
    return false;
  }
  return magellan_nibble_value(event.text[0]) != kMagellanMode3d;
}

bool is_4000_class(Model model) {
  return model == Model::sb4000flx || model == Model::sb5000flxa;
}

// 1.5, 1.6: the 4000's init sends no `P`, so it keeps its reset MaxPulse.
constexpr uint16_t kSpaceball4000MaxPulseMs = 1500;

bool any_motion(const Event& event) {
  for (const int16_t value : event.axes) {
    if (value != 0) return true;
  }
  return false;
}

}  // namespace

void SerialLink::start(bool compressed, uint32_t now_ms) {
  compressed_ = compressed;
  latest_stamp_ms_ = now_ms;
  lose(now_ms);
}

SerialLink::State SerialLink::state() const {
  if (family_ == Family::unknown) return State::searching;
  return initializer_.initialised() ? State::ready : State::initialising;
}

DeviceInfo SerialLink::device() const {
  switch (family_) {
    case Family::spaceball:
      return spaceball_.device();
    case Family::magellan:
      return magellan_.device();
    case Family::spaceorb:
      return spaceorb_.device();
    case Family::unknown:
      break;
  }
  return DeviceInfo{};
}

bool SerialLink::feed(Family family, uint8_t byte, EventBuffer& out) {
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

void SerialLink::on_byte(uint8_t byte, uint32_t now_ms, EventBuffer& out) {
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
  for (const FamilyRow& row : kFamilies) {
    out.clear();
    if (feed(row.family, byte, out)) {
      adopt(row.family, false, now_ms);
      return;
    }
  }
  out.clear();
}

void SerialLink::note_events(const EventBuffer& events, uint32_t now_ms) {
  for (uint8_t i = 0; i < events.count; ++i) {
    const Event& event = events.events[i];
    if (is_valid_packet(family_, event)) last_packet_ms_ = now_ms;
    if (event.type == EventType::motion) {
      const bool was_moving = moving_;
      moving_ = any_motion(event);
      // Worked out once a push starts, off the path of every byte.
      if (moving_ && !was_moving) stopped_after_ms_ = stopped_after_ms();
    }
    initializer_.on_event(event, now_ms);
    // The Spaceball initializer restarts by itself on `@1`; a SpaceOrb `R` needs a new start.
    const bool spaceorb_reset = family_ == Family::spaceorb && event.type == EventType::reset;
    const bool magellan_reset =
        family_ == Family::magellan && initializer_.initialised() && magellan_left_3d_mode(event);
    if (spaceorb_reset || magellan_reset) reinitialise(now_ms);
    // A reset banner is news by itself; a Magellan's mode is not.
    if (magellan_reset) reinit_due_ = true;
  }
}

bool SerialLink::predict_motion(uint8_t* completing_byte, int16_t canonical[kAxisCount]) {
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

LinkStep::Kind SerialLink::next(uint32_t now_ms, bool output_idle, LinkStep& step) {
  // Every wait below compares unsigned differences, which must not see a stamp from the future.
  if (static_cast<int32_t>(now_ms - latest_stamp_ms_) < 0) now_ms = latest_stamp_ms_;
  step.kind = LinkStep::Kind::wait;
  if (family_ == Family::unknown) {
    run_prober(now_ms, step);
  } else if (line_due_) {
    line_step(step);
  } else if (found_due_) {
    found_due_ = false;
    step.kind = LinkStep::Kind::found;
  } else if (reinit_due_) {
    reinit_due_ = false;
    step.kind = LinkStep::Kind::reinitialised;
  } else if (now_ms - last_packet_ms_ >= kGoneAfterMs) {
    lose(now_ms);
    step.kind = LinkStep::Kind::gone;
  } else if (moving_ && now_ms - last_packet_ms_ >= stopped_after_ms_) {
    moving_ = false;
    step.kind = LinkStep::Kind::stopped;
  } else if (output_idle) {
    // One command at a time, and only onto an idle line, so a command never lands inside
    // another.
    step.length = upkeep_command(now_ms, step.bytes, sizeof step.bytes);
    if (step.length > 0) step.kind = LinkStep::Kind::send;
  }
  return step.kind;
}

uint16_t SerialLink::stopped_after_ms() const {
  const uint16_t period = family_ == Family::spaceball && is_4000_class(model())
                              ? kSpaceball4000MaxPulseMs
                              : family_row(family_)->data_period_ms;
  return static_cast<uint16_t>(kStoppedAfterPeriods * period);
}

void SerialLink::start_round(uint32_t now_ms) {
  prober_.start(now_ms);
  probing_ = true;
}

void SerialLink::run_prober(uint32_t now_ms, LinkStep& step) {
  if (!probing_) {
    if (static_cast<int32_t>(now_ms - retry_at_ms_) < 0) return;
    start_round(now_ms);
  }
  const ProbeStep probe = prober_.next(now_ms);
  switch (probe.kind) {
    case ProbeStep::Kind::wait:
      return;
    case ProbeStep::Kind::set_line:
      step.kind = LinkStep::Kind::set_line;
      step.line = probe.line;
      return;
    case ProbeStep::Kind::send:
      step.kind = LinkStep::Kind::send;
      step.length = 0;
      for (uint8_t i = 0; i < probe.length && i < sizeof step.bytes; ++i)
        step.bytes[step.length++] = probe.bytes[i];
      return;
    case ProbeStep::Kind::found:
      adopt(probe.family, family_row(probe.family)->probe_ends_in_banner, now_ms);
      line_step(step);
      return;
    case ProbeStep::Kind::not_found:
      probing_ = false;
      retry_at_ms_ = now_ms + Prober::retry_delay_ms(failed_rounds_);
      if (failed_rounds_ < UINT8_MAX) ++failed_rounds_;
      step.kind = LinkStep::Kind::not_found;
      return;
  }
}

void SerialLink::line_step(LinkStep& step) {
  line_due_ = false;
  step.kind = LinkStep::Kind::set_line;
  step.line = family_row(family_)->line;
}

void SerialLink::adopt(Family family, bool after_reset_banner, uint32_t now_ms) {
  family_ = family;
  probing_ = false;
  failed_rounds_ = 0;
  line_due_ = true;
  found_due_ = true;
  reinit_due_ = false;
  initializer_.start(family, compressed_, after_reset_banner, now_ms);
  last_packet_ms_ = now_ms;
  last_poll_ms_ = now_ms;
  spaceorb_packets_ = spaceorb_.stats().packets;
  led_sent_ = false;  // a device just found has its LEDs off
  moving_ = false;
}

void SerialLink::lose(uint32_t now_ms) {
  family_ = Family::unknown;
  line_due_ = found_due_ = reinit_due_ = moving_ = false;
  spaceball_.reset();
  magellan_.reset();
  spaceorb_.reset();
  failed_rounds_ = 0;
  start_round(now_ms);
}

void SerialLink::reinitialise(uint32_t now_ms) {
  initializer_.start(family_, compressed_, false, now_ms);
  led_sent_ = false;
}

uint8_t SerialLink::upkeep_command(uint32_t now_ms, uint8_t* out, uint8_t capacity) {
  const uint8_t length = static_cast<uint8_t>(initializer_.next(now_ms, out, capacity));
  if (length > 0 || !initializer_.initialised()) return length;
  if (led_wanted_ != led_sent_) {
    led_sent_ = led_wanted_;
    return led_command(out, capacity);
  }
  const auto poll = family_row(family_)->encode_presence_poll;
  if (poll == nullptr || now_ms - last_packet_ms_ < kPollAfterMs ||
      now_ms - last_poll_ms_ < kPollIntervalMs) {
    return 0;
  }
  last_poll_ms_ = now_ms;
  return static_cast<uint8_t>(poll(out, capacity));
}

uint8_t SerialLink::led_command(uint8_t* out, uint8_t capacity) const {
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

}  // namespace ballmouse
