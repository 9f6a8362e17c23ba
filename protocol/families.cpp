#include "families.h"

#include "magellan_commands.h"
#include "magellan_wire.h"
#include "spaceball_commands.h"
#include "spaceball_wire.h"
#include "spaceorb_commands.h"

namespace ballmouse {
namespace {

template <typename Decoder, Decoder FamilyDecoders::*kMember>
struct Decoders {
  static void reset(FamilyDecoders& decoders) { (decoders.*kMember).reset(); }
  static bool feed(FamilyDecoders& decoders, uint8_t byte, EventBuffer& out) {
    Decoder& decoder = decoders.*kMember;
    decoder.feed(byte, out);
    return decoder.completed_signature();
  }
  static bool finish(FamilyDecoders& decoders, EventBuffer& out) {
    Decoder& decoder = decoders.*kMember;
    decoder.finish(out);
    return decoder.completed_signature();
  }
  static void feed_copy(const FamilyDecoders& from, FamilyDecoders& to, uint8_t byte,
                        EventBuffer& out) {
    to.*kMember = from.*kMember;
    (to.*kMember).feed(byte, out);
  }
  static const DeviceInfo& device(const FamilyDecoders& decoders) {
    return (decoders.*kMember).device();
  }
  static const DecoderStats& stats(const FamilyDecoders& decoders) {
    return (decoders.*kMember).stats();
  }
};

template <typename Decoder, Decoder FamilyDecoders::*kMember>
constexpr DecoderSlot decoder_slot() {
  using Slot = Decoders<Decoder, kMember>;
  return DecoderSlot{&Slot::reset,     &Slot::feed,   &Slot::finish,
                     &Slot::feed_copy, &Slot::device, &Slot::stats};
}

template <typename Scan, Scan ProbeScans::*kMember>
struct Scans {
  static void feed(ProbeScans& scans, uint8_t byte) { (scans.*kMember).feed(byte); }
  static void listen(ProbeScans& scans) { (scans.*kMember).listen(); }
  static bool banner(const ProbeScans& scans) { return (scans.*kMember).banner(); }
  static bool answered(const ProbeScans& scans) { return (scans.*kMember).answered(); }
};

template <typename Scan, Scan ProbeScans::*kMember>
constexpr ScanSlot scan_slot() {
  using Slot = Scans<Scan, kMember>;
  return ScanSlot{&Slot::feed, &Slot::listen, &Slot::banner, &Slot::answered};
}

size_t spaceball_init(Model model, bool, uint8_t index, uint8_t* out, size_t capacity) {
  return spaceball_init_command(model, index, out, capacity);
}

size_t magellan_init(Model, bool compressed, uint8_t index, uint8_t* out, size_t capacity) {
  return magellan_init_command(compressed, index, out, capacity);
}

size_t spaceorb_init(Model, bool, uint8_t index, uint8_t* out, size_t capacity) {
  return spaceorb_init_command(index, out, capacity);
}

// docs/protocols.md §1.4: the echoes and acknowledgements a ball sends for host commands. Any
// other header is what line noise ending in a CR looks like to the Spaceball splitter.
bool is_spaceball_echo(uint8_t header) {
  for (const char echo : "CFMNPSYZaB%-") {
    if (echo != 0 && header == static_cast<uint8_t>(echo)) return true;
  }
  return false;
}

// The answer to `mQ` (or the echo of `m3`) naming a mode other than the init's (2.2, 2.3): the
// Magellan reset itself.
bool magellan_left_3d_mode(const Event& event) {
  constexpr uint8_t kMode3d = kMagellanModeTranslation | kMagellanModeRotation;
  if (event.type != EventType::echo || event.header != 'm' || event.text_length < 1 ||
      !magellan_is_nibble_char(event.text[0])) {
    return false;
  }
  return magellan_nibble_value(event.text[0]) != kMode3d;
}

uint8_t carriage_return(uint8_t) {
  return kSpaceballCr;
}

// 3.2: the check byte is the XOR of the packet's other bytes, bit 7 set as on every data byte.
uint8_t spaceorb_check_byte(uint8_t packet_xor) {
  return static_cast<uint8_t>(packet_xor | kSpaceOrbDataBit);
}

// A ball has no LED: it beeps once when the host turns the LED on.
size_t spaceball_led(Model model, bool on, uint8_t* out, size_t capacity) {
  if (!on) return 0;
  if (model == Model::sb4000flx || model == Model::sb5000flxa) {
    return spaceball_encode_single_beep(out, capacity);
  }
  return spaceball_encode_beep("cC", out, capacity);
}

size_t magellan_led(Model, bool on, uint8_t* out, size_t capacity) {
  constexpr uint8_t kAllLeds = kMagellanLedLeftYellow | kMagellanLedRightYellow | kMagellanLedRed;
  return magellan_encode_leds(on ? kAllLeds : 0, out, capacity);
}

// 1.6: `P@r@r` sets MaxPulse to 50 ms; the 4000's init sends no `P`, so it keeps the 1500 ms
// it resets to (1.5).
uint16_t spaceball_data_period(Model model) {
  return model == Model::sb4000flx || model == Model::sb5000flxa ? 1500 : 50;
}

// 2.3: the init's `pAA` sets the maximum period to 40 ms.
uint16_t magellan_data_period(Model) {
  return 40;
}

// 3.6: `P` for 33 ms.
uint16_t spaceorb_data_period(Model) {
  return 33;
}

}  // namespace

// The fields in FamilyRow's order, each named where a bare value would not say what it is.
const FamilyRow kFamilies[kFamilyCount] BALLMOUSE_FLASH = {
    {
        Family::spaceball,
        "spaceball",
        "Spaceball",
        LineSetting::spaceball_8n1_xonxoff,
        {kSpaceballSettleMs, spaceball_encode_probe_reset, kSpaceballReplyMs, kSpaceballSilenceMs,
         scan_slot<SpaceballBannerScan, &ProbeScans::spaceball>()},
        true,  // probe_ends_in_banner
        decoder_slot<SpaceballDecoder, &FamilyDecoders::spaceball>(),
        spaceball_init,
        // 1.4: a ball answers `k` with `K` (and `.` on a 4000), even one that only speaks when
        // moved.
        spaceball_encode_request_buttons,
        false,  // accepted_packet_shows_presence
        is_spaceball_echo,
        nullptr,  // lost_setup
        false,    // reset_restarts_init: the initializer restarts by itself on `@1`
        carriage_return,
        spaceball_led,
        {2867, 16},  // translation: +-8000 (1.9) to 349.98
        {7, 5},      // rotation: +-1600 (1.9) to 350
        kIdentityAxisMap,
        spaceball_data_period,
    },
    {
        Family::magellan,
        "magellan",
        "Magellan-protocol device",
        LineSetting::magellan_8n2_rtscts,
        {0, magellan_encode_probe, kMagellanReplyMs, 0,
         scan_slot<MagellanVersionScan, &ProbeScans::magellan>()},
        false,  // probe_ends_in_banner
        decoder_slot<MagellanDecoder, &FamilyDecoders::magellan>(),
        magellan_init,
        // 2.3: `mQ` is answered with the mode, which also shows a device that reset itself.
        magellan_encode_mode_query,
        false,    // accepted_packet_shows_presence
        nullptr,  // is_device_echo: any
        magellan_left_3d_mode,
        false,  // reset_restarts_init
        carriage_return,
        magellan_led,
        {7, 3},  // +-400 (2.3) to 350, both formats
        {7, 3},
        kMagellanAxisMap,
        magellan_data_period,
    },
    {
        Family::spaceorb,
        "spaceorb",
        "SpaceOrb",
        LineSetting::spaceorb_8n1_powered,
        {0, nullptr, kSpaceOrbListenMs, 0, scan_slot<SpaceOrbPacketScan, &ProbeScans::spaceorb>()},
        false,  // probe_ends_in_banner
        decoder_slot<SpaceOrbDecoder, &FamilyDecoders::spaceorb>(),
        spaceorb_init,
        // 3.3: `K` once a second by itself; nothing it answers would say more.
        nullptr,
        true,     // accepted_packet_shows_presence
        nullptr,  // is_device_echo: any
        nullptr,  // lost_setup
        true,     // reset_restarts_init
        spaceorb_check_byte,
        nullptr,   // no beeper, no LED (3.6)
        {353, 9},  // +-508 (3.4) to 350.24
        {353, 9},
        kIdentityAxisMap,
        spaceorb_data_period,
    },
};

const ModelRow kModels[kModelCount] BALLMOUSE_FLASH = {
    {Model::sb1003, Family::spaceball, "1003", "Spaceball 1003"},
    {Model::sb2003, Family::spaceball, "2003", "Spaceball 2003"},
    {Model::sb2003b, Family::spaceball, "2003B", "Spaceball 2003B"},
    {Model::sb2003c, Family::spaceball, "2003C", "Spaceball 2003C"},
    {Model::sb3003, Family::spaceball, "3003", "Spaceball 3003"},
    {Model::sb3003c, Family::spaceball, "3003C", "Spaceball 3003C"},
    {Model::sb4000flx, Family::spaceball, "4000FLX", "Spaceball 4000FLX"},
    {Model::sb5000flxa, Family::spaceball, "5000FLX-A", "Spaceball 5000FLX-A"},
    {Model::magellan, Family::magellan, "magellan", "Magellan/SpaceMouse"},
    {Model::spaceball5000, Family::magellan, "spaceball5000", "Spaceball 5000"},
    {Model::cadman, Family::magellan, "cadman", "CadMan"},
    {Model::spaceorb360, Family::spaceorb, "spaceorb360", "SpaceOrb 360"},
    {Model::avenger, Family::spaceorb, "avenger", "SpaceBall Avenger"},
};

const FamilyRow* family_row(Family family) {
  for (const FamilyRow& row : kFamilies) {
    if (flash_read(&row.family) == family) return &row;
  }
  return nullptr;
}

const ModelRow* model_row(Model model) {
  for (const ModelRow& row : kModels) {
    if (flash_read(&row.model) == model) return &row;
  }
  return nullptr;
}

}  // namespace ballmouse
