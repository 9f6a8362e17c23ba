#include "auto_decoder.h"

namespace ballmouse {

void AutoDecoder::reset() {
  for (const FamilyRow& row : kFamilies)
    flash_read (&row.decoder.reset)(decoders_);
  row_ = nullptr;
  family_ = Family::unknown;
}

template <typename Step>
void AutoDecoder::run(Step step, EventBuffer& out) {
  if (row_ != nullptr) {
    step(*row_, out);
    return;
  }
  // On a tie the order of 8.3, the table's, decides.
  const FamilyRow* winner = nullptr;
  EventBuffer winner_events;
  for (const FamilyRow& row : kFamilies) {
    EventBuffer events;
    if (step(row, events) && winner == nullptr) {
      winner = &row;
      winner_events = events;
    }
  }
  if (winner == nullptr) return;
  row_ = winner;
  family_ = flash_read(&winner->family);
  for (uint8_t i = 0; i < winner_events.count; ++i)
    out.add(winner_events.events[i].type) = winner_events.events[i];
}

void AutoDecoder::feed(uint8_t byte, EventBuffer& out) {
  run(
      [this, byte](const FamilyRow& row, EventBuffer& events) {
        return flash_read(&row.decoder.feed)(decoders_, byte, events);
      },
      out);
}

void AutoDecoder::finish(EventBuffer& out) {
  run([this](const FamilyRow& row,
             EventBuffer& events) { return flash_read(&row.decoder.finish)(decoders_, events); },
      out);
}

const DecoderStats& AutoDecoder::stats() const {
  if (row_ == nullptr) return undecided_stats_;
  return flash_read(&row_->decoder.stats)(decoders_);
}

}  // namespace ballmouse
