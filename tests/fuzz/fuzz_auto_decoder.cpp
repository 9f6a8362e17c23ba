// libFuzzer target: the auto-detecting decoder over arbitrary bytes, and the prober and the
// initializer fed with the same bytes and a clock that the input drives. The auto decoder says
// nothing until it settles on a family, and from that byte on its events and counts are those
// of that family's own decoder fed the same bytes from the start.
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "protocol/auto_decoder.h"
#include "protocol/initializer.h"
#include "protocol/prober.h"

using namespace ballmouse;

namespace {

void check(bool condition) {
  if (!condition) __builtin_trap();
}

// Equal in every field; text compared by content, since each points into its own decoder.
bool same_event(const Event& a, const Event& b) {
  return a.type == b.type && memcmp(a.axes, b.axes, sizeof a.axes) == 0 &&
         memcmp(a.raw, b.raw, sizeof a.raw) == 0 && a.period == b.period &&
         a.has_period == b.has_period && a.mask == b.mask && a.device.family == b.device.family &&
         a.device.model == b.device.model && a.device.lefty == b.device.lefty &&
         memcmp(a.device.firmware, b.device.firmware, sizeof a.device.firmware) == 0 &&
         a.error == b.error && a.error_bits == b.error_bits && a.header == b.header &&
         a.text_length == b.text_length &&
         (a.text_length == 0 || memcmp(a.text, b.text, a.text_length) == 0);
}

bool same_events(const EventBuffer& a, const EventBuffer& b) {
  if (a.count != b.count) return false;
  for (uint8_t i = 0; i < a.count; ++i)
    if (!same_event(a.events[i], b.events[i])) return false;
  return true;
}

bool same_stats(const DecoderStats& a, const DecoderStats& b) {
  return a.packets == b.packets && a.errors == b.errors && a.discarded_bytes == b.discarded_bytes;
}

// Each family's decoder on its own, fed what the auto decoder is fed.
struct Reference {
  SpaceballDecoder spaceball;
  MagellanDecoder magellan;
  SpaceOrbDecoder spaceorb;

  template <typename Step>
  void run(Step step, EventBuffer (&events)[4]) {
    step(spaceball, events[static_cast<int>(Family::spaceball)]);
    step(magellan, events[static_cast<int>(Family::magellan)]);
    step(spaceorb, events[static_cast<int>(Family::spaceorb)]);
  }
  const DecoderStats& stats(Family family) const {
    return family == Family::spaceball  ? spaceball.stats()
           : family == Family::magellan ? magellan.stats()
                                        : spaceorb.stats();
  }
};

// After one step of both: silence while undecided, the chosen family's events once decided.
void compare(const AutoDecoder& decoder, const EventBuffer& events, const Reference& reference,
             const EventBuffer (&alone)[4]) {
  if (decoder.family() == Family::unknown) {
    check(events.count == 0);
    return;
  }
  check(same_events(events, alone[static_cast<int>(decoder.family())]));
  check(same_stats(decoder.stats(), reference.stats(decoder.family())));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  AutoDecoder decoder;
  Reference reference;
  Prober prober;
  Initializer initializer;
  uint32_t now_ms = 0;
  prober.start(now_ms);
  initializer.start(Family::spaceball, false, true, now_ms);
  for (size_t i = 0; i < size; ++i) {
    EventBuffer events;
    decoder.feed(data[i], events);
    EventBuffer alone[4];
    reference.run([&](auto& family, EventBuffer& out) { family.feed(data[i], out); }, alone);
    compare(decoder, events, reference, alone);
    check(events.count <= kMaxEventsPerByte);
    for (uint8_t e = 0; e < events.count; ++e) {
      check(events.events[e].text_length <= 64);
      check(!events.events[e].text_length || events.events[e].text);
      initializer.on_event(events.events[e], now_ms);
    }
    prober.on_byte(data[i], now_ms);
    now_ms += data[i] & 0x3F;
    for (int steps = 0; steps < 16; ++steps) {
      const ProbeStep step = prober.next(now_ms);
      check(step.kind != ProbeStep::Kind::send || (step.bytes && step.length != 0));
      if (step.kind == ProbeStep::Kind::wait) break;
    }
    uint8_t command[32];
    check(initializer.next(now_ms, command, sizeof command) <= sizeof command);
  }
  EventBuffer events;
  decoder.finish(events);
  EventBuffer alone[4];
  reference.run([](auto& family, EventBuffer& out) { family.finish(out); }, alone);
  compare(decoder, events, reference, alone);
  check(events.count <= kMaxEventsPerByte);
  check(decoder.family() != Family::unknown || decoder.stats().packets == 0);
  return 0;
}
