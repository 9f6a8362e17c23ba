#include "prober.h"

#include "magellan_commands.h"
#include "spaceball_commands.h"

namespace ballmouse {

namespace {

ProbeStep wait_step() {
  return ProbeStep{ProbeStep::Kind::wait, {}, nullptr, 0, Family::unknown};
}

ProbeStep line_step(LineSetting line) {
  return ProbeStep{ProbeStep::Kind::set_line, line, nullptr, 0, Family::unknown};
}

}  // namespace

void Prober::start(uint32_t now_ms) {
  spaceball_banner_ = false;
  spaceorb_banner_ = false;
  spaceorb_packet_ = false;
  magellan_version_ = false;
  previous_byte_ = 0;
  spaceorb_.reset();
  phase_ = Phase::spaceball_line;
  phase_start_ms_ = now_ms;
}

void Prober::on_byte(uint8_t byte, uint32_t now_ms) {
  last_byte_ms_ = now_ms;
  byte_seen_in_phase_ = true;

  // 8.4: binary-safe search for "@1" anywhere; NULs may precede it and a CR may be missing.
  if (previous_byte_ == '@' && byte == '1') spaceball_banner_ = true;
  previous_byte_ = byte;

  // Magellan: a packet (CR-terminated, 2.3) whose first byte is `v`. NUL, LF, XON and XOFF are
  // line noise there (8.2).
  const bool magellan_noise = byte == 0x00 || byte == '\n' || byte == 0x11 || byte == 0x13;
  if (byte == '\r') {
    if (magellan_scan_ == MagellanScan::in_version) magellan_version_ = true;
    magellan_scan_ = MagellanScan::packet_start;
  } else if (!magellan_noise && magellan_scan_ == MagellanScan::packet_start) {
    magellan_scan_ = byte == 'v' ? MagellanScan::in_version : MagellanScan::in_other;
  }

  EventBuffer events;
  spaceorb_.feed(byte, events);
  if (spaceorb_.completed_signature()) spaceorb_packet_ = true;
  for (uint8_t i = 0; i < events.count; ++i) {
    if (events.events[i].type == EventType::reset) spaceorb_banner_ = true;
  }
}

ProbeStep Prober::enter(Phase phase, uint32_t now_ms) {
  phase_ = phase;
  phase_start_ms_ = now_ms;
  byte_seen_in_phase_ = false;
  magellan_scan_ = MagellanScan::packet_start;
  return next(now_ms);
}

ProbeStep Prober::found(Family family) {
  phase_ = Phase::done;
  return ProbeStep{ProbeStep::Kind::found, {}, nullptr, 0, family};
}

ProbeStep Prober::next(uint32_t now_ms) {
  if (phase_ == Phase::idle || phase_ == Phase::done) return wait_step();

  // Unsolicited banners win in every phase (8.4): a ball that was still starting up answers
  // late, and a SpaceOrb announces itself at power-up.
  if (spaceball_banner_) return found(Family::spaceball);
  if (spaceorb_banner_) return found(Family::spaceorb);

  switch (phase_) {
    case Phase::spaceball_line:
      phase_ = Phase::spaceball_settle;
      phase_start_ms_ = now_ms;
      return line_step(LineSetting::spaceball_8n1_xonxoff);
    case Phase::spaceball_settle:
      if (elapsed(now_ms) < kSpaceballSettleMs) return wait_step();
      phase_ = Phase::spaceball_send;
      return next(now_ms);
    case Phase::spaceball_send: {
      const size_t length = spaceball_encode_probe_reset(send_buffer_, sizeof send_buffer_);
      phase_ = Phase::spaceball_listen;
      phase_start_ms_ = now_ms;
      byte_seen_in_phase_ = false;
      return ProbeStep{
          ProbeStep::Kind::send, {}, send_buffer_, static_cast<uint8_t>(length), Family::unknown};
    }
    case Phase::spaceball_listen: {
      const bool quiet = byte_seen_in_phase_ && now_ms - last_byte_ms_ >= kSpaceballSilenceMs;
      if (elapsed(now_ms) < kSpaceballReplyMs && !quiet) return wait_step();
      return enter(Phase::magellan_line, now_ms);
    }
    case Phase::magellan_line:
      phase_ = Phase::magellan_send;
      return line_step(LineSetting::magellan_8n2_rtscts);
    case Phase::magellan_send: {
      const size_t length = magellan_encode_probe(send_buffer_, sizeof send_buffer_);
      phase_ = Phase::magellan_listen;
      phase_start_ms_ = now_ms;
      magellan_scan_ = MagellanScan::packet_start;
      magellan_version_ = false;
      return ProbeStep{
          ProbeStep::Kind::send, {}, send_buffer_, static_cast<uint8_t>(length), Family::unknown};
    }
    case Phase::magellan_listen:
      if (magellan_version_) return found(Family::magellan);
      if (elapsed(now_ms) < kMagellanReplyMs) return wait_step();
      return enter(Phase::spaceorb_line, now_ms);
    case Phase::spaceorb_line:
      phase_ = Phase::spaceorb_listen;
      phase_start_ms_ = now_ms;
      spaceorb_packet_ = false;
      return line_step(LineSetting::spaceorb_8n1_powered);
    case Phase::spaceorb_listen:
      if (spaceorb_packet_) return found(Family::spaceorb);
      if (elapsed(now_ms) < kSpaceOrbListenMs) return wait_step();
      phase_ = Phase::done;
      return ProbeStep{ProbeStep::Kind::not_found, {}, nullptr, 0, Family::unknown};
    case Phase::idle:
    case Phase::done:
      break;
  }
  return wait_step();
}

uint32_t Prober::retry_delay_ms(uint8_t failed_rounds) {
  const uint8_t doublings = failed_rounds > 4 ? 4 : failed_rounds;
  return 1000u << doublings;
}

}  // namespace ballmouse
