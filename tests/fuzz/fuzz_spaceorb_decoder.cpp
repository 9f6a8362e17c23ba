// libFuzzer target: any byte stream into the SpaceOrb decoder, then finish(). Traps when an
// invariant of docs/protocols.md §8.1 and §8.2 breaks: too many events for one byte, a malformed
// packet that yields more than its error event, events out of order, text outside the decoder's
// buffer or over 64 bytes, errors not counted, values outside the 10-bit range.
#include <stddef.h>
#include <stdint.h>

#include "protocol/spaceorb_decoder.h"

namespace {

using ballmouse::ErrorCode;
using ballmouse::Event;
using ballmouse::EventBuffer;
using ballmouse::EventType;
using ballmouse::SpaceOrbDecoder;

void check(bool condition) {
  if (!condition) __builtin_trap();
}

bool is_malformed_input_error(const Event& event) {
  return event.type == EventType::error && event.error != ErrorCode::device_error;
}

// 8.1: device, motion, buttons, in that order; a reset comes first, followed by its device event.
int order_rank(EventType type) {
  switch (type) {
    case EventType::reset:
      return 0;
    case EventType::device:
      return 1;
    case EventType::motion:
      return 2;
    case EventType::buttons:
      return 3;
    case EventType::error:
    case EventType::echo:
      break;
  }
  return 4;
}

void check_events(const SpaceOrbDecoder& decoder, const EventBuffer& out, uint32_t errors_before) {
  check(out.count <= ballmouse::kMaxEventsPerByte);
  const auto* object_begin = reinterpret_cast<const uint8_t*>(&decoder);
  const auto* object_end = object_begin + sizeof decoder;

  uint32_t error_events = 0;
  for (uint8_t i = 0; i < out.count; ++i) {
    const Event& event = out.events[i];
    if (event.type == EventType::error) ++error_events;
    // 8.2: a malformed packet gives exactly one error event and nothing else.
    if (is_malformed_input_error(event)) check(out.count == 1);
    if (i > 0) check(order_rank(out.events[i - 1].type) <= order_rank(event.type));
    if (event.text != nullptr) {
      check(event.text_length <= ballmouse::kSpaceOrbMaxPacketLength);
      check(event.text >= object_begin && event.text + event.text_length <= object_end);
    } else {
      check(event.text_length == 0);
    }
    if (event.type == EventType::motion) {
      for (int axis = 0; axis < ballmouse::kAxisCount; ++axis) {
        check(event.raw[axis] >= ballmouse::kSpaceOrbMinValue);
        check(event.raw[axis] <= ballmouse::kSpaceOrbMaxValue);
        check(event.axes[axis] == event.raw[axis]);  // the default map is the identity
      }
    }
    if (event.type == EventType::buttons) check(event.mask <= 0x7F);
    if (event.type == EventType::device) check(event.device.family == ballmouse::Family::spaceorb);
  }
  check(decoder.stats().errors - errors_before == error_events);
  check(decoder.device().family == ballmouse::Family::spaceorb);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  SpaceOrbDecoder decoder;
  for (size_t i = 0; i < size; ++i) {
    EventBuffer out;
    const uint32_t errors_before = decoder.stats().errors;
    decoder.feed(data[i], out);
    check_events(decoder, out, errors_before);
  }
  EventBuffer out;
  const uint32_t errors_before = decoder.stats().errors;
  decoder.finish(out);
  check_events(decoder, out, errors_before);
  return 0;
}
