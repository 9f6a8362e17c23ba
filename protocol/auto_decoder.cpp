#include "auto_decoder.h"

namespace ballmouse {

namespace {

void append(const EventBuffer& from, EventBuffer& to) {
  for (uint8_t i = 0; i < from.count; ++i)
    to.add(from.events[i].type) = from.events[i];
}

}  // namespace

void AutoDecoder::reset() {
  spaceball_.reset();
  magellan_.reset();
  spaceorb_.reset();
  family_ = Family::unknown;
}

template <typename Step>
void AutoDecoder::run(Step step, EventBuffer& out) {
  switch (family_) {
    case Family::spaceball:
      step(spaceball_, out);
      return;
    case Family::magellan:
      step(magellan_, out);
      return;
    case Family::spaceorb:
      step(spaceorb_, out);
      return;
    case Family::unknown:
      break;
  }
  EventBuffer spaceball_events, magellan_events, spaceorb_events;
  step(spaceball_, spaceball_events);
  step(magellan_, magellan_events);
  step(spaceorb_, spaceorb_events);
  // On a tie the order of 8.3 decides: spaceball, then magellan, then spaceorb.
  if (spaceball_.completed_signature()) {
    family_ = Family::spaceball;
    append(spaceball_events, out);
  } else if (magellan_.completed_signature()) {
    family_ = Family::magellan;
    append(magellan_events, out);
  } else if (spaceorb_.completed_signature()) {
    family_ = Family::spaceorb;
    append(spaceorb_events, out);
  }
}

void AutoDecoder::feed(uint8_t byte, EventBuffer& out) {
  run([byte](auto& decoder, EventBuffer& events) { decoder.feed(byte, events); }, out);
}

void AutoDecoder::finish(EventBuffer& out) {
  run([](auto& decoder, EventBuffer& events) { decoder.finish(events); }, out);
}

const DecoderStats& AutoDecoder::stats() const {
  switch (family_) {
    case Family::spaceball:
      return spaceball_.stats();
    case Family::magellan:
      return magellan_.stats();
    case Family::spaceorb:
      return spaceorb_.stats();
    case Family::unknown:
      break;
  }
  return undecided_stats_;
}

}  // namespace ballmouse
