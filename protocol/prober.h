// Decides which family sits on a serial port from what it answers to the documented probes
// (docs/protocols.md §8.4): one phase per row of protocol/families.h, in the table's order
// (Spaceball `@RESET` at 8N1, then Magellan `vQ` at 8N2, then SpaceOrb by listening, all at
// 9600 baud). Used by the bridge firmware and the host serial source.
//
// The prober does no I/O. The caller opens the port, then loops: hand every received byte to
// on_byte(), and carry out what next() asks (change the line settings, send bytes, or wait).
// Times are milliseconds from any free-running clock; wrap-around is handled.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "event.h"
#include "families.h"
#include "line_setting.h"
#include "probe_scans.h"

namespace ballmouse {

struct ProbeStep {
  enum class Kind : uint8_t { wait, set_line, send, found, not_found };
  Kind kind;
  LineSetting line;      // set_line
  const uint8_t* bytes;  // send: valid until the next call into the prober
  uint8_t length;
  Family family;  // found
};

class Prober {
 public:
  void start(uint32_t now_ms);
  void on_byte(uint8_t byte, uint32_t now_ms);
  // What to do now. Returns wait while a phase is listening; found or not_found end the round.
  ProbeStep next(uint32_t now_ms);

  // How long to wait before the next round after `failed_rounds` rounds found nothing:
  // 1 s doubling to at most 16 s, so a device plugged in later is found without hammering it.
  static uint32_t retry_delay_ms(uint8_t failed_rounds);

 private:
  // Each family's phase: set its line, settle, send its probe, listen.
  enum class Stage : uint8_t { idle, line, settle, listen, done };

  void enter_family(uint8_t index, uint32_t now_ms);
  ProbeStep start_listening(const ProbePhase& phase, uint32_t now_ms);
  ProbeStep found(Family family);
  uint32_t elapsed(uint32_t now_ms) const { return now_ms - phase_start_ms_; }

  Stage stage_ = Stage::idle;
  uint8_t family_index_ = 0;  // into kFamilies
  uint32_t phase_start_ms_ = 0;
  uint32_t last_byte_ms_ = 0;
  bool byte_seen_in_phase_ = false;
  ProbeScans scans_;
  uint8_t send_buffer_[8] = {};
};

}  // namespace ballmouse
