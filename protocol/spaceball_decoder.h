// Decodes the byte stream of a Spaceball 1003, 2003, 3003, 4000 FLX or 5000FLX-A
// (docs/protocols.md §1) into the events of section 8.1, one byte at a time.
//
// Two stages, as in Linux spaceball.c: SpaceballSplitter cuts packets and undoes the coding;
// this class checks each packet's length and turns it into events. It also keeps what the stream
// has told about the device (model, firmware, handedness) under the rules of section 7.
#pragma once

#include <stdint.h>

#include "axis_map.h"
#include "event.h"
#include "spaceball_splitter.h"

namespace ballmouse {

class SpaceballDecoder {
 public:
  SpaceballDecoder();

  // Back to the power-on state: no partial packet, nothing known of the device, binary mode,
  // zero stats. The axis map is configuration and is kept.
  void reset();
  // Appends the events of the packet this byte completes, if any (at most kMaxEventsPerByte).
  // Every event made from a packet carries its header and payload (Event::text), valid until
  // the next call into the decoder; the error for a malformed packet carries only the header.
  void feed(uint8_t byte, EventBuffer& out);
  // End of input. A Spaceball packet only ever ends at its CR, so this adds nothing.
  void finish(EventBuffer& out);

  // True when the last feed() completed a Spaceball signature packet (8.3).
  bool completed_signature() const { return completed_signature_; }
  // What the stream has told so far; family is always Family::spaceball.
  const DeviceInfo& device() const { return device_; }
  const DecoderStats& stats() const { return stats_; }
  // Wire order to canonical frame (5); kIdentityAxisMap by default.
  void set_axis_map(const AxisMap& map) { axis_map_ = map; }

 private:
  void process_packet(EventBuffer& out);
  void decode_motion(EventBuffer& out);
  void decode_k_buttons(EventBuffer& out);
  void decode_dot_buttons(EventBuffer& out);
  void decode_banner(EventBuffer& out);
  void decode_help_reply(EventBuffer& out);
  void decode_descriptor(EventBuffer& out);
  void decode_device_error(EventBuffer& out);
  void decode_comm_mode(EventBuffer& out);

  void learn_model(Model model, bool strong);
  void learn_firmware(const uint8_t* text, uint8_t length);
  // A device event when something differs from the last one reported, or when `always`.
  bool report_device(bool always, EventBuffer& out);
  Event& add_packet_event(EventType type, EventBuffer& out);
  void add_malformed(ErrorCode error, EventBuffer& out);
  void add_reported_error(ErrorCode error, uint16_t bits, EventBuffer& out);

  const uint8_t* payload() const { return splitter_.packet() + 1; }
  uint8_t payload_length() const { return static_cast<uint8_t>(splitter_.length() - 1); }

  SpaceballSplitter splitter_;
  AxisMap axis_map_;
  DeviceInfo device_;
  DeviceInfo reported_;  // as in the last device event
  DecoderStats stats_;
  bool model_confirmed_;  // the model came from strong evidence (7), not from `@2`
  bool dot_seen_;         // 1.7: `K` is ignored once the 4000's `.` packets are seen
  bool completed_signature_;
};

}  // namespace ballmouse
