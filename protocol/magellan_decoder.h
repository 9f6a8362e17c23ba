// Decoder for the Magellan family (docs/protocols.md §2): Magellan / SpaceMouse, the serial
// Spaceball 5000 and the CadMan, in the standard and the compressed ("Turbo") data format.
//
// Two levels, as in Linux spaceball.c: feed() splits the byte stream into CR-terminated packets
// in a fixed buffer; each complete packet is then checked for its exact length and decoded.
// Events follow docs/protocols.md §8.1 and §8.2: every packet gives at most one event (motion for
// `d`, buttons for `k`, device for `v`, error for `e` and for malformed packets, echo for the
// command echoes `m c z p q n b f l`); other packets are ignored.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "axis_map.h"
#include "event.h"

namespace ballmouse {

class MagellanDecoder {
 public:
  // docs/protocols.md §8.2, for all families (decoded, header included, CR excluded).
  static constexpr uint8_t kMaxPacketLength = 64;

  MagellanDecoder();

  // Back to the power-on state: no partial packet, nothing known of the device, zero stats. The
  // axis map is configuration and is kept.
  void reset();
  // Appends 0..kMaxEventsPerByte events to out (never clears it).
  void feed(uint8_t byte, EventBuffer& out);
  // End of input: a Magellan packet without its CR is never complete, so this adds nothing.
  void finish(EventBuffer& out);

  // True when the last feed()/finish() completed a signature packet (8.3): a valid `d` in either
  // format, a valid `k`, or a `v` text naming MAGELLAN, SPACEBALL or CADMAN.
  bool completed_signature() const { return completed_signature_; }
  // Family::magellan always; model and firmware once a `v` text has named them.
  const DeviceInfo& device() const { return device_; }
  const DecoderStats& stats() const { return stats_; }
  // Wire order to canonical frame; default kMagellanAxisMap (docs/protocols.md §5).
  void set_axis_map(const AxisMap& map) { axis_map_ = map; }

 private:
  void process_packet(EventBuffer& out);
  void decode_standard_motion(EventBuffer& out);
  void decode_compressed_motion(EventBuffer& out);
  void decode_keys(EventBuffer& out);
  void decode_version(EventBuffer& out);
  void decode_device_error(EventBuffer& out);
  void emit_motion(const int16_t raw[kAxisCount], EventBuffer& out);
  void emit_malformed(ErrorCode error, EventBuffer& out);
  Event& add_packet_event(EventType type, EventBuffer& out);
  bool payload_is_nibbles() const;

  uint8_t buffer_[kMaxPacketLength];
  uint8_t length_;
  bool discarding_;  // an over-long packet was reported; drop bytes up to the next CR
  bool completed_signature_;
  DeviceInfo device_;
  DecoderStats stats_;
  AxisMap axis_map_;
};

}  // namespace ballmouse
