// Decoder for the SpaceOrb 360 and SpaceBall Avenger (docs/protocols.md §3, §8.1, §8.2): bytes in,
// events out.
//
// Two levels, as in Linux spaceball.c: feed() only splits the stream into packets (a byte with
// bit 7 clear ends one and starts the next); process_packet() checks each packet's exact length
// and XOR check before reading it, so a garbled packet gives one error event and nothing else.
//
// Packets and their events:
//   D  motion (raw in wire order, axes through the axis map), then buttons if the status changed
//   K  buttons, if the status changed (initially 0)
//   R  reset, then device (model and firmware from the banner)
//   !  the `!1` line: device if it tells something new, else echo; other lines: echo
//   E  error device_error, error_bits = the flags
//   N  echo, text = the null region value
// Other headers are ignored. A fixed-length packet (D, K, E, N) is processed as soon as its last
// byte arrives; data bytes after it, up to the next header, are discarded and counted.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "axis_map.h"
#include "event.h"
#include "spaceorb_wire.h"

namespace ballmouse {

class SpaceOrbDecoder {
 public:
  SpaceOrbDecoder();

  // Back to the power-on state: no packet pending, nothing known about the device, buttons
  // released, statistics zero. The axis map is configuration and is kept.
  void reset();

  // Appends 0..3 events to `out` (never clears it).
  void feed(uint8_t byte, EventBuffer& out);

  // End of input: a pending packet is processed as if a header followed (8.2).
  void finish(EventBuffer& out);

  // True when the last feed() or finish() completed a signature packet (8.3): an R banner, or a
  // D or K packet with a correct length and XOR check.
  bool completed_signature() const { return signature_; }

  // Family::spaceorb, and the model and firmware once a banner or `!1` line told them.
  const DeviceInfo& device() const { return device_; }
  const DecoderStats& stats() const { return stats_; }

  // Wire order to canonical frame; kIdentityAxisMap (docs/protocols.md §5) until set.
  void set_axis_map(const AxisMap& map) { axis_map_ = map; }

 private:
  void process_packet(EventBuffer& out);
  // Checks length and XOR; on failure reports the error and returns false.
  bool accept_packet(EventBuffer& out);
  void reject_packet(ErrorCode error, EventBuffer& out);

  void decode_ball(EventBuffer& out);
  void decode_keys(EventBuffer& out);
  void decode_error(EventBuffer& out);
  void decode_null_region(EventBuffer& out);
  void decode_banner(EventBuffer& out);
  void decode_info(EventBuffer& out);

  void report_buttons(uint8_t status, EventBuffer& out);
  Event& add_packet_event(EventType type, EventBuffer& out);
  // The payload as text (8.2): leading spaces dropped, check byte excluded.
  void set_text(Event& event) const;

  uint8_t buffer_[kSpaceOrbMaxPacketLength];  // bit 7 of every byte cleared
  uint8_t length_;
  bool collecting_;  // a header has been seen and its packet is still open
  bool signature_;
  uint8_t buttons_;  // the status last reported
  DeviceInfo device_;
  DecoderStats stats_;
  AxisMap axis_map_;
};

}  // namespace ballmouse
