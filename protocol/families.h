// The serial device families, one row each: everything the rest of the program needs to know of
// a family (its names, line settings, prober step, decoder, init, upkeep, presence rule and
// native axis scale), and one row per model (its names and family). The link
// (protocol/serial_link.h), the prober (protocol/prober.h), the auto decoder, the initializer,
// the bridge mapping and the host's `decode`, labels and option lists all read these rows; none
// of them names a family.
//
// On the AVR the rows live in flash (flash.h): read their fields with flash_read().
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "axis_map.h"
#include "event.h"
#include "flash.h"
#include "line_setting.h"
#include "magellan_decoder.h"
#include "probe_scans.h"
#include "spaceball_decoder.h"
#include "spaceorb_decoder.h"

namespace ballmouse {

// One decoder of each family side by side: while the family is open every one of them listens.
struct FamilyDecoders {
  SpaceballDecoder spaceball;
  MagellanDecoder magellan;
  SpaceOrbDecoder spaceorb;
};

// A family's decoder within FamilyDecoders (made by decoder_slot below).
struct DecoderSlot {
  void (*reset)(FamilyDecoders& decoders);
  // Feeds the byte; true when it completed one of the family's signature packets.
  bool (*feed)(FamilyDecoders& decoders, uint8_t byte, EventBuffer& out);
  // The end of the stream; true as for feed().
  bool (*finish)(FamilyDecoders& decoders, EventBuffer& out);
  // Copies the decoder of `from` into `to`, then feeds the copy the byte.
  void (*feed_copy)(const FamilyDecoders& from, FamilyDecoders& to, uint8_t byte, EventBuffer& out);
  const DeviceInfo& (*device)(const FamilyDecoders& decoders);
  const DecoderStats& (*stats)(const FamilyDecoders& decoders);
};

// The family's own listener of the prober within ProbeScans (made by scan_slot below).
struct ScanSlot {
  void (*feed)(ProbeScans& scans, uint8_t byte);
  // The phase that waits for this family's answer begins: an answer seen before it is forgotten.
  void (*listen)(ProbeScans& scans);
  // The family's reset banner: it wins in any phase (docs/protocols.md §8.4).
  bool (*banner)(const ProbeScans& scans);
  // The answer to the family's probe, in its own phase.
  bool (*answered)(const ProbeScans& scans);
};

// The family's step of a probe round (docs/protocols.md §8.4): set the line, wait `settle_ms`,
// send the probe (if any), then listen up to `reply_ms`, or until the line has been quiet for
// `quiet_ms` after a byte (0: never).
struct ProbePhase {
  uint16_t settle_ms;
  size_t (*encode_probe)(uint8_t* out, size_t capacity);  // null: only listen
  uint16_t reply_ms;
  uint16_t quiet_ms;
  ScanSlot scan;
};

// HID value = native value * multiplier / 2^shift, rounded, before clamping.
struct AxisScale {
  uint16_t multiplier;
  uint8_t shift;
};

struct FamilyRow {
  Family family;
  char name[12];     // the normative spelling (docs/protocols.md §7): `decode --protocol`, JSON
  char label[28];    // for a device whose model is not known yet
  LineSetting line;  // once found (docs/protocols.md §1.1, §2.1, §3.1)
  ProbePhase probe;
  // The prober finds this family by its reset banner, so the init waits for the banner's end.
  bool probe_ends_in_banner;
  DecoderSlot decoder;
  // Step `index` of the family's init; 0 past the last (protocol/initializer.h).
  size_t (*encode_init_command)(Model model, bool compressed, uint8_t index, uint8_t* out,
                                size_t capacity);
  // The question a quiet device answers at once without changing anything (docs/protocols.md
  // §8.5); null for a family that says it is there by itself.
  size_t (*encode_presence_poll)(uint8_t* out, size_t capacity);
  // Every packet the decoder accepts shows the device is there, even one that yields no event
  // (a SpaceOrb's `K` with unchanged buttons: 3.3).
  bool accepted_packet_shows_presence;
  // An echo with this header is one the device sends (others are line noise); null: any echo.
  bool (*is_device_echo)(uint8_t header);
  // The event shows that an initialised device lost its set-up without a reset banner; null: no
  // such event.
  bool (*lost_setup)(const Event& event);
  // A reset banner needs the init started again (the Spaceball initializer restarts by itself).
  bool reset_restarts_init;
  // The byte that would complete the packet under way, given the XOR of its bytes so far (3.2).
  uint8_t (*completing_byte)(uint8_t packet_xor);
  // The host's LED report (docs/bridge.md §4.4) as a command; null: the family shows nothing.
  size_t (*encode_host_led)(Model model, bool on, uint8_t* out, size_t capacity);
  // The scale that brings the end of the native range to 350 (protocol/bridge_mapping.h).
  AxisScale translation_scale;
  AxisScale rotation_scale;
  // The decoder's default map from wire order to the canonical frame (docs/protocols.md §5).
  AxisMap wire_axis_map;
  // The longest a moving device of this model leaves between motion packets under the
  // project's init (its maximum period): the link zeroes one that goes silent while moving after
  // three (docs/protocols.md §8.5).
  uint16_t (*data_period_ms)(Model model);
};

struct ModelRow {
  Model model;
  Family family;
  char name[14];   // the normative spelling (docs/protocols.md §7)
  char label[20];  // as a user knows it: "Spaceball 4000FLX", "Magellan/SpaceMouse"
};

// In detection and probe order: on a tie the first wins (docs/protocols.md §8.3, §8.4).
constexpr size_t kFamilyCount = 3;
extern const FamilyRow kFamilies[kFamilyCount] BALLMOUSE_FLASH;
constexpr size_t kModelCount = 13;
extern const ModelRow kModels[kModelCount] BALLMOUSE_FLASH;

// The row of `family`; null for Family::unknown.
const FamilyRow* family_row(Family family);
// The row of `model`; null for Model::unknown.
const ModelRow* model_row(Model model);

// The probe phase timings of docs/protocols.md §8.4.
constexpr uint16_t kSpaceballSettleMs = 1000;
constexpr uint16_t kSpaceballReplyMs = 2000;
constexpr uint16_t kSpaceballSilenceMs = 128;
constexpr uint16_t kMagellanReplyMs = 1000;
constexpr uint16_t kSpaceOrbListenMs = 1500;

}  // namespace ballmouse
