// One serial device from first byte to last, without I/O: the bridge firmware
// (firmware/app/device_link.h) and the host's serial session (host/input/serial_session.h) are
// thin adapters around it. It finds the device (protocol/prober.h, and any signature packet a
// device sends by itself: docs/protocols.md §8.3), initialises it and keeps it initialised
// (protocol/initializer.h), decodes its packets with the family's decoder, keeps asking a quiet
// device whether it is there and counts it gone after 3 s without a valid packet (the presence
// rule: docs/protocols.md §8.5). A device that goes silent while moving is zeroed sooner, after
// three of its data periods (8.5). The family's particulars come from protocol/families.h.
//
// A valid packet is one the device sent on purpose: one that yields an event other than a
// malformed-packet error (for a Spaceball, whose splitter takes any CR-terminated bytes as a
// packet, only with the headers the ball sends), or any packet a SpaceOrb's XOR check accepts.
//
// Upkeep beyond the initializer's:
// - after 1 s without a valid packet, the device is polled once a second with its family's
//   presence poll (none for a SpaceOrb, which sends `K` every second by itself: 3.3);
// - a Magellan whose mode reads back other than translation + rotation, or a SpaceOrb that sent
//   its `R` banner, lost its set-up and is initialised again;
// - the host's LED report becomes Magellan LEDs or a Spaceball beep.
//
// The caller hands every received byte to on_byte(), then note_events() with its events, and
// carries out what next() returns until it returns LinkStep::Kind::wait.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "event.h"
#include "families.h"
#include "initializer.h"
#include "prober.h"

namespace ballmouse {

struct LinkStep {
  enum class Kind : uint8_t {
    wait,           // nothing more now
    set_line,       // change the line settings to `line`
    send,           // send `bytes`
    found,          // the family is known; the init starts
    not_found,      // a probe round found nothing; the next starts after the back-off
    reinitialised,  // the device lost its set-up without a reset banner; the init starts again
    gone,           // the device is counted gone: drop what is queued for it; probing restarts
    stopped,        // the device went silent while moving: report zero motion; not gone yet
  };
  Kind kind;
  LineSetting line;  // set_line only
  // send only: the rest keep whatever an earlier step left, as the bridge's main loop cannot
  // afford to clear them on every pass.
  uint8_t length;
  uint8_t bytes[Initializer::kMaxCommandLength];
};

class SerialLink {
 public:
  enum class State : uint8_t { searching, initialising, ready };

  // `compressed` asks a Magellan for the compressed data format (docs/protocols.md §2.4).
  // Forgets any device and starts probing at once.
  void start(bool compressed, uint32_t now_ms);
  // One byte from the device. `out` is cleared, then receives the events the byte completes
  // (none while the family is still open). Then note_events() with them: the caller may first
  // act on them, the link's bookkeeping can wait that long.
  void on_byte(uint8_t byte, uint32_t now_ms, EventBuffer& out);
  void note_events(const EventBuffer& events, uint32_t now_ms);
  // What to do now, written into `step` (its bytes only for a send) and returned.
  // `output_idle`: nothing is queued for the device, so an upkeep command will not land inside
  // another. Bytes may carry a time up to 1 ms ahead of now_ms (the bridge stamps them with the
  // next whole millisecond); the link then counts from the later of the two.
  LinkStep::Kind next(uint32_t now_ms, bool output_idle, LinkStep& step);
  // The host's LED report (docs/bridge.md §4.4).
  void set_host_led(bool on) { led_wanted_ = on; }

  // The one byte that would complete a valid packet now (a CR; for a SpaceOrb, the check byte
  // that makes the XOR come out right: docs/protocols.md §3.2), and the canonical motion that
  // packet would carry: worked out on a copy of the decoder, so the real one is untouched. False
  // when that byte would complete no motion packet.
  bool predict_motion(uint8_t* completing_byte, int16_t canonical[kAxisCount]);

  State state() const;
  // A probe round is under way (searching and not waiting out the back-off).
  bool probing() const { return family_ == Family::unknown && probing_; }
  Family family() const { return family_; }
  // What the family's decoder knows of the device so far.
  DeviceInfo device() const;
  Model model() const { return device().model; }
  // The last motion was non-zero and no stopped or gone step has zeroed it since.
  bool moving() const { return moving_; }

  // The presence rule (docs/protocols.md §8.5).
  static constexpr uint32_t kGoneAfterMs = 3000;
  static constexpr uint32_t kPollAfterMs = 1000;
  static constexpr uint32_t kPollIntervalMs = 1000;
  // Silence, in the device's data periods, after which a moving device is zeroed.
  static constexpr uint16_t kStoppedAfterPeriods = 3;
  // How long a moving device may stay silent before it is zeroed.
  uint16_t stopped_after_ms() const;

 private:
  void start_round(uint32_t now_ms);
  void run_prober(uint32_t now_ms, LinkStep& step);
  void adopt(Family family, bool after_reset_banner, uint32_t now_ms);
  // The family's own line settings, as adopt() chose them.
  void line_step(LinkStep& step);
  void lose(uint32_t now_ms);
  void reinitialise(uint32_t now_ms);
  bool is_valid_packet(const Event& event) const;
  uint8_t upkeep_command(uint32_t now_ms, uint8_t* out, uint8_t capacity);

  Prober prober_;
  Initializer initializer_;
  FamilyDecoders decoders_;
  FamilyDecoders ahead_;  // copies of the decoders for predict_motion
  // The XOR of the bytes of the packet under way, as a SpaceOrb counts it (3.2): a byte with bit
  // 7 clear starts a packet.
  uint8_t packet_xor_ = 0;
  uint32_t accepted_packets_ = 0;   // the decoder's count of accepted packets, last seen
  const FamilyRow* row_ = nullptr;  // of family_, in flash on the AVR
  Family family_ = Family::unknown;
  bool compressed_ = false;
  bool probing_ = false;
  bool line_due_ = false;    // adopt() chose the family's line; next() has not yet said so
  bool found_due_ = false;   // the same for the found step
  bool reinit_due_ = false;  // the same for the reinitialised step
  uint8_t failed_rounds_ = 0;
  uint32_t retry_at_ms_ = 0;
  uint32_t last_packet_ms_ = 0;
  uint32_t latest_stamp_ms_ = 0;  // the latest time a byte carried
  uint32_t last_poll_ms_ = 0;
  bool led_wanted_ = false;
  bool led_sent_ = false;
  bool moving_ = false;
  uint16_t stopped_after_ms_ = 0;  // stopped_after_ms() when the push began
};

}  // namespace ballmouse
