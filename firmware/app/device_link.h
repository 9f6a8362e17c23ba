// The serial device as the bridge sees it. It finds the device (protocol/prober.h, and any
// signature packet a device sends by itself: docs/protocols.md §8.3), initialises it and keeps
// it initialised (protocol/initializer.h), decodes its packets with the family's decoder, and
// counts it gone after 3 s without a valid packet. Bytes go out through drivers/uart.h.
//
// A valid packet is one the device sent on purpose: one that yields an event other than a
// malformed-packet error (for a Spaceball, whose splitter takes any CR-terminated bytes as a
// packet, only with the headers the ball sends), or any packet a SpaceOrb's XOR check accepts.
//
// Upkeep beyond the initializer's (docs/bridge.md §7.2):
// - after 1 s without a valid packet, the device is asked for its state once a second
//   (Spaceball `k`, Magellan `mQ`; a SpaceOrb sends `K` every second by itself: 3.3), so a
//   device at rest keeps counting as present;
// - a Magellan whose mode reads back other than `m3` lost its set-up (it powered up again) and
//   is initialised again;
// - the host's LED report becomes Magellan LEDs or a Spaceball beep.
#pragma once

#include <stdint.h>

#include "protocol/event.h"
#include "protocol/initializer.h"
#include "protocol/magellan_decoder.h"
#include "protocol/prober.h"
#include "protocol/spaceball_decoder.h"
#include "protocol/spaceorb_decoder.h"

namespace ballmouse {

class DeviceLink {
 public:
  enum class State : uint8_t { searching, initialising, ready };

  // Starts probing at once.
  void start(uint32_t now_ms);
  // One byte from the device. `out` is cleared, then receives the events the byte completes
  // (none while the family is still open). Then note_events() with them: the caller may first
  // act on them (the report is due at once), the link's bookkeeping can wait that long.
  void on_byte(uint8_t byte, uint32_t now_ms, EventBuffer& out);
  void note_events(const EventBuffer& events, uint32_t now_ms);
  // Probing steps, init and upkeep commands, the presence time-out. True when the device has just
  // been counted gone. Bytes may carry a time up to 1 ms ahead of now_ms (the bridge stamps them
  // with the next whole millisecond); the link then counts from the later of the two.
  bool task(uint32_t now_ms);
  // The host's LED report (docs/bridge.md §4.4).
  void set_host_led(bool on) { led_wanted_ = on; }

  // The one byte that would complete a valid packet now (a CR; for a SpaceOrb, the check byte
  // that makes the XOR come out right: docs/protocols.md §3.2), and the canonical motion that
  // packet would carry: worked out on a copy of the decoder, so the real one is untouched. False
  // when that byte would complete no motion packet. The bridge prepares the packet's report with
  // it while the line is idle (docs/bridge.md §5 allows 100 us from the packet's last byte).
  bool predict_motion(uint8_t* completing_byte, int16_t canonical[kAxisCount]);

  State state() const;
  Family family() const { return family_; }
  Model model() const;

  // Silence after which the device counts as gone (issue 3), and the presence polls before it.
  static constexpr uint32_t kGoneAfterMs = 3000;
  static constexpr uint32_t kPollAfterMs = 1000;
  static constexpr uint32_t kPollIntervalMs = 1000;

 private:
  void start_round(uint32_t now_ms);
  void run_prober(uint32_t now_ms);
  void adopt(Family family, bool after_reset_banner, uint32_t now_ms);
  void lose(uint32_t now_ms);
  // Feeds one family's decoder; true when the byte completed one of its signature packets.
  bool feed(Family family, uint8_t byte, EventBuffer& out);
  void send_upkeep(uint32_t now_ms);
  uint8_t led_command(uint8_t* out, uint8_t capacity) const;
  uint8_t poll_command(uint8_t* out, uint8_t capacity) const;

  Prober prober_;
  Initializer initializer_;
  SpaceballDecoder spaceball_;
  MagellanDecoder magellan_;
  SpaceOrbDecoder spaceorb_;
  // Copies of the decoders for predict_motion.
  SpaceballDecoder spaceball_ahead_;
  MagellanDecoder magellan_ahead_;
  SpaceOrbDecoder spaceorb_ahead_;
  uint8_t spaceorb_xor_ = 0;       // of the SpaceOrb packet under way, header included (3.2)
  uint32_t spaceorb_packets_ = 0;  // the SpaceOrb decoder's count of accepted packets, last seen
  Family family_ = Family::unknown;
  bool probing_ = false;
  uint8_t failed_rounds_ = 0;
  uint32_t retry_at_ms_ = 0;
  uint32_t last_packet_ms_ = 0;
  uint32_t latest_stamp_ms_ = 0;  // the latest time a byte carried
  uint32_t last_poll_ms_ = 0;
  bool led_wanted_ = false;
  bool led_sent_ = false;
};

}  // namespace ballmouse
