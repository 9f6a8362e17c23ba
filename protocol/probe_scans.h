// What the prober (protocol/prober.h) listens for, one scan per family, each fed every byte of a
// probe round (docs/protocols.md §8.4).
#pragma once

#include <stdint.h>

#include "spaceorb_decoder.h"

namespace ballmouse {

// "@1" anywhere in the raw bytes, binary-safe: NULs may precede it and a CR may be missing.
struct SpaceballBannerScan {
  void reset() { *this = SpaceballBannerScan{}; }
  void feed(uint8_t byte);
  void listen() {}
  bool banner() const { return banner_seen; }
  bool answered() const { return banner_seen; }

  uint8_t previous_byte = 0;
  bool banner_seen = false;
};

// A complete Magellan packet (CR-terminated, 2.3) whose first byte is `v`: the answer to `vQ`.
// NUL, LF, XON and XOFF are line noise there (8.2).
struct MagellanVersionScan {
  void reset() { *this = MagellanVersionScan{}; }
  void feed(uint8_t byte);
  void listen() { *this = MagellanVersionScan{}; }
  bool banner() const { return false; }
  bool answered() const { return version_seen; }

  enum class Scan : uint8_t { packet_start, in_version, in_other };
  Scan scan = Scan::packet_start;
  bool version_seen = false;
};

// A SpaceOrb's `R` banner, or any SpaceOrb signature packet (a correct XOR check).
struct SpaceOrbPacketScan {
  void reset();
  void feed(uint8_t byte);
  void listen() { packet_seen = false; }
  bool banner() const { return banner_seen; }
  bool answered() const { return packet_seen; }

  SpaceOrbDecoder decoder;
  bool banner_seen = false;
  bool packet_seen = false;
};

// One scan of each family, side by side (protocol/families.h picks each row's).
struct ProbeScans {
  void reset() {
    spaceball.reset();
    magellan.reset();
    spaceorb.reset();
  }

  SpaceballBannerScan spaceball;
  MagellanVersionScan magellan;
  SpaceOrbPacketScan spaceorb;
};

}  // namespace ballmouse
