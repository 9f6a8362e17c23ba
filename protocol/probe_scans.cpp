#include "probe_scans.h"

namespace ballmouse {

void SpaceballBannerScan::feed(uint8_t byte) {
  if (previous_byte == '@' && byte == '1') banner_seen = true;
  previous_byte = byte;
}

void MagellanVersionScan::feed(uint8_t byte) {
  const bool noise = byte == 0x00 || byte == '\n' || byte == 0x11 || byte == 0x13;
  if (byte == '\r') {
    if (scan == Scan::in_version) version_seen = true;
    scan = Scan::packet_start;
  } else if (!noise && scan == Scan::packet_start) {
    scan = byte == 'v' ? Scan::in_version : Scan::in_other;
  }
}

void SpaceOrbPacketScan::reset() {
  decoder.reset();
  banner_seen = false;
  packet_seen = false;
}

void SpaceOrbPacketScan::feed(uint8_t byte) {
  EventBuffer events;
  decoder.feed(byte, events);
  if (decoder.completed_signature()) packet_seen = true;
  for (uint8_t i = 0; i < events.count; ++i) {
    if (events.events[i].type == EventType::reset) banner_seen = true;
  }
}

}  // namespace ballmouse
