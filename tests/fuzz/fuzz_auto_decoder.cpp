// libFuzzer target: the auto-detecting decoder over arbitrary bytes, and the prober and the
// initializer fed with the same bytes and a clock that the input drives.
#include <stddef.h>
#include <stdint.h>

#include "protocol/auto_decoder.h"
#include "protocol/initializer.h"
#include "protocol/prober.h"

using namespace ballmouse;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  AutoDecoder decoder;
  Prober prober;
  Initializer initializer;
  uint32_t now_ms = 0;
  prober.start(now_ms);
  initializer.start(Family::spaceball, false, true, now_ms);
  for (size_t i = 0; i < size; ++i) {
    EventBuffer events;
    decoder.feed(data[i], events);
    if (events.count > kMaxEventsPerByte) __builtin_trap();
    for (uint8_t e = 0; e < events.count; ++e) {
      if (events.events[e].text_length > 64) __builtin_trap();
      if (events.events[e].text_length && !events.events[e].text) __builtin_trap();
      initializer.on_event(events.events[e], now_ms);
    }
    prober.on_byte(data[i], now_ms);
    now_ms += data[i] & 0x3F;
    for (int steps = 0; steps < 16; ++steps) {
      const ProbeStep step = prober.next(now_ms);
      if (step.kind == ProbeStep::Kind::send && (!step.bytes || step.length == 0)) {
        __builtin_trap();
      }
      if (step.kind == ProbeStep::Kind::wait) break;
    }
    uint8_t command[32];
    if (initializer.next(now_ms, command, sizeof command) > sizeof command) __builtin_trap();
  }
  EventBuffer events;
  decoder.finish(events);
  if (events.count > kMaxEventsPerByte) __builtin_trap();
  if (decoder.family() == Family::unknown && decoder.stats().packets != 0) __builtin_trap();
  return 0;
}
