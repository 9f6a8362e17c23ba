#include "event.h"

namespace ballmouse {

Event& EventBuffer::add(EventType type) {
  if (count < kMaxEventsPerByte) ++count;
  Event& event = events[count - 1];
  event = Event{};
  event.type = type;
  return event;
}

}  // namespace ballmouse
