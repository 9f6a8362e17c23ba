#include "serial_link.h"

#include "spaceorb_wire.h"

namespace ballmouse {
namespace {

bool is_device_error(ErrorCode error) {
  return error == ErrorCode::device_error || error == ErrorCode::bad_command ||
         error == ErrorCode::illegal_command || error == ErrorCode::framing_error;
}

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
  if (row_ == nullptr) return DeviceInfo{};
  return flash_read(&row_->decoder.device)(decoders_);
}

// What shows that a device is there: anything it sends on purpose, its own error reports
// included, but not malformed packets (line noise).
bool SerialLink::is_valid_packet(const Event& event) const {
  switch (event.type) {
    case EventType::motion:
    case EventType::buttons:
    case EventType::device:
    case EventType::reset:
      return true;
    case EventType::echo: {
      const auto is_device_echo = row_ ? flash_read(&row_->is_device_echo) : nullptr;
      return is_device_echo == nullptr || is_device_echo(event.header);
    }
    case EventType::error:
      return is_device_error(event.error);
  }
  return false;
}

void SerialLink::on_byte(uint8_t byte, uint32_t now_ms, EventBuffer& out) {
  out.clear();
  latest_stamp_ms_ = now_ms;
  const uint8_t payload = byte & kSpaceOrbPayloadMask;
  packet_xor_ =
      (byte & kSpaceOrbDataBit) == 0 ? payload : static_cast<uint8_t>(packet_xor_ ^ payload);
  if (row_ != nullptr) {
    flash_read (&row_->decoder.feed)(decoders_, byte, out);
    // 3.3: the SpaceOrb's `K` every second says it is there, but a button state that did not
    // change gives no event; its XOR check makes the decoder's count of accepted packets safe
    // against line noise.
    if (flash_read(&row_->accepted_packet_shows_presence)) {
      const uint32_t packets = flash_read(&row_->decoder.stats)(decoders_).packets;
      if (packets != accepted_packets_) {
        accepted_packets_ = packets;
        last_packet_ms_ = now_ms;
      }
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
    if (flash_read(&row.decoder.feed)(decoders_, byte, out)) {
      adopt(flash_read(&row.family), false, now_ms);
      return;
    }
  }
  out.clear();
}

void SerialLink::note_events(const EventBuffer& events, uint32_t now_ms) {
  const auto lost_setup = row_ ? flash_read(&row_->lost_setup) : nullptr;
  const bool reset_restarts_init = row_ && flash_read(&row_->reset_restarts_init);
  for (uint8_t i = 0; i < events.count; ++i) {
    const Event& event = events.events[i];
    if (is_valid_packet(event)) last_packet_ms_ = now_ms;
    if (event.type == EventType::motion) {
      const bool was_moving = moving_;
      moving_ = any_motion(event);
      // Worked out once a push starts, off the path of every byte.
      if (moving_ && !was_moving) stopped_after_ms_ = stopped_after_ms();
    }
    initializer_.on_event(event, now_ms);
    const bool restart = reset_restarts_init && event.type == EventType::reset;
    const bool silent_loss =
        lost_setup != nullptr && initializer_.initialised() && lost_setup(event);
    if (restart || silent_loss) reinitialise(now_ms);
    // A reset banner is news by itself; a lost set-up is not.
    if (silent_loss) reinit_due_ = true;
  }
}

bool SerialLink::predict_motion(uint8_t* completing_byte, int16_t canonical[kAxisCount]) {
  if (row_ == nullptr) return false;
  EventBuffer events;
  *completing_byte = flash_read(&row_->completing_byte)(packet_xor_);
  flash_read (&row_->decoder.feed_copy)(decoders_, ahead_, *completing_byte, events);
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
  const uint16_t period = flash_read(&row_->data_period_ms)(model());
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
      adopt(probe.family, flash_read(&family_row(probe.family)->probe_ends_in_banner), now_ms);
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
  step.line = flash_read(&row_->line);
}

void SerialLink::adopt(Family family, bool after_reset_banner, uint32_t now_ms) {
  family_ = family;
  row_ = family_row(family);
  probing_ = false;
  failed_rounds_ = 0;
  line_due_ = true;
  found_due_ = true;
  reinit_due_ = false;
  initializer_.start(family, compressed_, after_reset_banner, now_ms);
  last_packet_ms_ = now_ms;
  last_poll_ms_ = now_ms;
  accepted_packets_ = flash_read(&row_->decoder.stats)(decoders_).packets;
  led_sent_ = false;  // a device just found has its LEDs off
  moving_ = false;
}

void SerialLink::lose(uint32_t now_ms) {
  family_ = Family::unknown;
  row_ = nullptr;
  line_due_ = found_due_ = reinit_due_ = moving_ = false;
  for (const FamilyRow& row : kFamilies)
    flash_read (&row.decoder.reset)(decoders_);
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
    const auto encode_led = flash_read(&row_->encode_host_led);
    return encode_led ? static_cast<uint8_t>(encode_led(model(), led_wanted_, out, capacity)) : 0;
  }
  const auto poll = flash_read(&row_->encode_presence_poll);
  if (poll == nullptr || now_ms - last_packet_ms_ < kPollAfterMs ||
      now_ms - last_poll_ms_ < kPollIntervalMs) {
    return 0;
  }
  last_poll_ms_ = now_ms;
  return static_cast<uint8_t>(poll(out, capacity));
}

}  // namespace ballmouse
