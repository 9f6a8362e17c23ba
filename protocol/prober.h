// Decides which family sits on a serial port from what it answers to the documented probes
// (docs/protocols.md §8.4): Spaceball `@RESET` at 8N1, then Magellan `vQ` at 8N2, then SpaceOrb
// by listening, all at 9600 baud. Used by the bridge firmware and the host serial source.
//
// The prober does no I/O. The caller opens the port, then loops: hand every received byte to
// on_byte(), and carry out what next() asks (change the line settings, send bytes, or wait).
// Times are milliseconds from any free-running clock; wrap-around is handled.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "event.h"
#include "spaceorb_decoder.h"

namespace ballmouse {

enum class LineSetting : uint8_t {
  spaceball_8n1_xonxoff,  // Spaceball: 8N1 with XON/XOFF
  magellan_8n2_rtscts,    // Magellan: 8N2 with RTS/CTS
  spaceorb_8n1_powered,   // SpaceOrb: 8N1, no flow control, DTR and RTS asserted (they power it)
};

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

  // Phase timings of 8.4.
  static constexpr uint32_t kSpaceballSettleMs = 1000;
  static constexpr uint32_t kSpaceballReplyMs = 2000;
  static constexpr uint32_t kSpaceballSilenceMs = 128;
  static constexpr uint32_t kMagellanReplyMs = 1000;
  static constexpr uint32_t kSpaceOrbListenMs = 1500;

 private:
  enum class Phase : uint8_t {
    idle,
    spaceball_line,
    spaceball_settle,
    spaceball_send,
    spaceball_listen,
    magellan_line,
    magellan_send,
    magellan_listen,
    spaceorb_line,
    spaceorb_listen,
    done,
  };

  ProbeStep enter(Phase phase, uint32_t now_ms);
  ProbeStep found(Family family);
  uint32_t elapsed(uint32_t now_ms) const { return now_ms - phase_start_ms_; }

  Phase phase_ = Phase::idle;
  uint32_t phase_start_ms_ = 0;
  uint32_t last_byte_ms_ = 0;
  bool byte_seen_in_phase_ = false;
  uint8_t previous_byte_ = 0;
  bool spaceball_banner_ = false;  // "@1" seen anywhere in the raw bytes
  bool spaceorb_banner_ = false;   // a SpaceOrb `R` banner
  bool spaceorb_packet_ = false;   // any SpaceOrb signature packet (correct XOR check)
  bool magellan_version_ = false;  // a complete Magellan packet starting with `v`
  enum class MagellanScan : uint8_t { packet_start, in_version, in_other };
  MagellanScan magellan_scan_ = MagellanScan::packet_start;
  SpaceOrbDecoder spaceorb_;
  uint8_t send_buffer_[8] = {};
};

}  // namespace ballmouse
