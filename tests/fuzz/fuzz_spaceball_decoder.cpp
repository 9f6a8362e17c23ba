// Any byte string through the Spaceball decoder, checking what docs/protocols.md §8.1 and §8.2
// promise whatever the input: bounded events per byte, text inside the decoder's packet buffer,
// one counted error per malformed packet, and a device that stays a Spaceball.
#include <stddef.h>
#include <stdint.h>

#include "protocol/spaceball_decoder.h"

namespace {

using ballmouse::Event;
using ballmouse::EventBuffer;
using ballmouse::EventType;
using ballmouse::kMaxEventsPerByte;
using ballmouse::SpaceballDecoder;

void check(bool condition) {
  if (!condition) __builtin_trap();
}

// Returns the number of error events, after checking each event's invariants.
uint32_t check_events(const SpaceballDecoder& decoder, const EventBuffer& events) {
  check(events.count <= kMaxEventsPerByte);
  // Text points into the decoder object (its packet buffer), after the header.
  const auto* begin = reinterpret_cast<const uint8_t*>(&decoder);
  const auto* end = begin + sizeof decoder;
  uint32_t errors = 0;
  bool motion_or_buttons_seen = false;
  for (uint8_t i = 0; i < events.count; ++i) {
    const Event& event = events.events[i];
    check(event.text_length <= 64);
    if (event.text_length > 0) {
      check(event.text >= begin && event.text + event.text_length <= end);
    }
    // 8.1: device, then motion, then buttons.
    if (event.type == EventType::device) check(!motion_or_buttons_seen);
    if (event.type == EventType::motion || event.type == EventType::buttons) {
      motion_or_buttons_seen = true;
    }
    if (event.type == EventType::error) {
      ++errors;
      // 8.2: a malformed packet gives exactly one event, the error.
      check(events.count == 1);
    }
  }
  check(decoder.device().family == ballmouse::Family::spaceball);
  return errors;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  SpaceballDecoder decoder;
  uint32_t errors = 0;
  for (size_t i = 0; i < size; ++i) {
    EventBuffer events;
    decoder.feed(data[i], events);
    errors += check_events(decoder, events);
    check(decoder.stats().errors == errors);
  }
  EventBuffer events;
  decoder.finish(events);
  errors += check_events(decoder, events);
  check(decoder.stats().errors == errors);
  check(decoder.stats().packets + decoder.stats().errors <= size);
  return 0;
}
