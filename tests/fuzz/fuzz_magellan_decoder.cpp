// libFuzzer target: any byte stream into the Magellan decoder, then finish(). Traps when an
// invariant of docs/protocols.md §5, §8.1, §8.2 or §8.3 breaks: more events than one packet can
// give, text outside the decoder or longer than a packet, errors not counted, axes that are not
// the default mapping of raw, a signature without the event of its packet, a device event of
// another family or with an unterminated firmware string.
#include <stddef.h>
#include <stdint.h>

#include "protocol/axis_map.h"
#include "protocol/magellan_decoder.h"

namespace {

using ballmouse::DeviceInfo;
using ballmouse::Event;
using ballmouse::EventBuffer;
using ballmouse::EventType;
using ballmouse::MagellanDecoder;

void check(bool condition) {
  if (!condition) __builtin_trap();
}

bool firmware_is_terminated(const DeviceInfo& device) {
  for (const char c : device.firmware) {
    if (c == '\0') return true;
  }
  return false;
}

void check_events(const MagellanDecoder& decoder, const EventBuffer& out, uint32_t errors_before) {
  check(out.count <= ballmouse::kMaxEventsPerByte);
  // Every Magellan packet gives at most one event, and one byte ends at most one packet.
  check(out.count <= 1);
  const auto* object_begin = reinterpret_cast<const uint8_t*>(&decoder);
  const auto* object_end = object_begin + sizeof decoder;

  uint32_t error_events = 0;
  bool signature_event = false;
  for (uint8_t i = 0; i < out.count; ++i) {
    const Event& event = out.events[i];
    if (event.text != nullptr) {
      // 8.2: the payload of a packet of at most 64 bytes, header excluded.
      check(event.text_length < MagellanDecoder::kMaxPacketLength);
      check(event.text >= object_begin && event.text + event.text_length <= object_end);
    } else {
      check(event.text_length == 0);
    }
    switch (event.type) {
      case EventType::error:
        ++error_events;
        break;
      case EventType::motion: {
        int16_t expected[ballmouse::kAxisCount];
        ballmouse::apply_axis_map(ballmouse::kMagellanAxisMap, event.raw, expected);
        for (int axis = 0; axis < ballmouse::kAxisCount; ++axis) {
          check(event.axes[axis] == expected[axis]);
        }
        check(!event.has_period);
        signature_event = true;
        break;
      }
      case EventType::buttons:
        check(event.mask <= 0x0FFF);
        signature_event = true;
        break;
      case EventType::device:
        check(event.device.family == ballmouse::Family::magellan);
        check(firmware_is_terminated(event.device));
        signature_event = true;
        break;
      case EventType::reset:
        check(false);
        break;
      case EventType::echo:
        break;
    }
  }
  check(decoder.stats().errors - errors_before == error_events);
  check(!decoder.completed_signature() || signature_event);
  check(decoder.device().family == ballmouse::Family::magellan);
  check(firmware_is_terminated(decoder.device()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  MagellanDecoder decoder;
  for (size_t i = 0; i < size; ++i) {
    EventBuffer out;
    const uint32_t errors_before = decoder.stats().errors;
    decoder.feed(data[i], out);
    check_events(decoder, out, errors_before);
  }
  EventBuffer out;
  const uint32_t errors_before = decoder.stats().errors;
  decoder.finish(out);
  check(out.count == 0);
  check_events(decoder, out, errors_before);
  return 0;
}
