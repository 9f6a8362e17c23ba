#include "prober.h"

namespace ballmouse {

namespace {

ProbeStep wait_step() {
  return ProbeStep{ProbeStep::Kind::wait, {}, nullptr, 0, Family::unknown};
}

}  // namespace

void Prober::start(uint32_t now_ms) {
  scans_.reset();
  enter_family(0, now_ms);
}

void Prober::on_byte(uint8_t byte, uint32_t now_ms) {
  last_byte_ms_ = now_ms;
  byte_seen_in_phase_ = true;
  for (const FamilyRow& row : kFamilies)
    flash_read (&row.probe.scan.feed)(scans_, byte);
}

void Prober::enter_family(uint8_t index, uint32_t now_ms) {
  family_index_ = index;
  stage_ = Stage::line;
  phase_start_ms_ = now_ms;
  byte_seen_in_phase_ = false;
}

ProbeStep Prober::start_listening(const ProbePhase& phase, uint32_t now_ms) {
  stage_ = Stage::listen;
  phase_start_ms_ = now_ms;
  byte_seen_in_phase_ = false;
  flash_read (&phase.scan.listen)(scans_);
  const auto encode_probe = flash_read(&phase.encode_probe);
  if (encode_probe == nullptr) return wait_step();
  const size_t length = encode_probe(send_buffer_, sizeof send_buffer_);
  return ProbeStep{
      ProbeStep::Kind::send, {}, send_buffer_, static_cast<uint8_t>(length), Family::unknown};
}

ProbeStep Prober::found(Family family) {
  stage_ = Stage::done;
  return ProbeStep{ProbeStep::Kind::found, {}, nullptr, 0, family};
}

ProbeStep Prober::next(uint32_t now_ms) {
  if (stage_ == Stage::idle || stage_ == Stage::done) return wait_step();

  // Unsolicited banners win in every phase (8.4): a ball that was still starting up answers
  // late, and a SpaceOrb announces itself at power-up.
  for (const FamilyRow& row : kFamilies) {
    if (flash_read(&row.probe.scan.banner)(scans_)) return found(flash_read(&row.family));
  }

  const FamilyRow& row = kFamilies[family_index_];
  const ProbePhase& phase = row.probe;
  switch (stage_) {
    case Stage::line: {
      const LineSetting line = flash_read(&row.line);
      stage_ = Stage::settle;
      phase_start_ms_ = now_ms;
      // A family that only listens starts listening with its line settings.
      if (flash_read(&phase.settle_ms) == 0 && flash_read(&phase.encode_probe) == nullptr) {
        start_listening(phase, now_ms);
      }
      return ProbeStep{ProbeStep::Kind::set_line, line, nullptr, 0, Family::unknown};
    }
    case Stage::settle:
      if (elapsed(now_ms) < flash_read(&phase.settle_ms)) return wait_step();
      return start_listening(phase, now_ms);
    case Stage::listen: {
      if (flash_read(&phase.scan.answered)(scans_)) return found(flash_read(&row.family));
      const uint16_t quiet_ms = flash_read(&phase.quiet_ms);
      const bool quiet = quiet_ms > 0 && byte_seen_in_phase_ && now_ms - last_byte_ms_ >= quiet_ms;
      if (elapsed(now_ms) < flash_read(&phase.reply_ms) && !quiet) return wait_step();
      if (family_index_ + 1u < kFamilyCount) {
        enter_family(static_cast<uint8_t>(family_index_ + 1), now_ms);
        return next(now_ms);
      }
      stage_ = Stage::done;
      return ProbeStep{ProbeStep::Kind::not_found, {}, nullptr, 0, Family::unknown};
    }
    case Stage::idle:
    case Stage::done:
      break;
  }
  return wait_step();
}

uint32_t Prober::retry_delay_ms(uint8_t failed_rounds) {
  const uint8_t doublings = failed_rounds > 4 ? 4 : failed_rounds;
  return 1000u << doublings;
}

}  // namespace ballmouse
