// `--protocol auto`: runs every family's decoder (protocol/families.h) side by side until one
// completes a signature packet (docs/protocols.md §8.3), then follows that family alone.
#pragma once

#include "families.h"

namespace ballmouse {

class AutoDecoder {
 public:
  void reset();
  // Nothing is emitted before the decision; from the signature packet on, the winner's events.
  void feed(uint8_t byte, EventBuffer& out);
  void finish(EventBuffer& out);

  Family family() const { return family_; }  // Family::unknown until decided
  const DecoderStats& stats() const;

 private:
  // Applies step(row, events) to the winner's row, or to every row while undecided; a step
  // returns true when its decoder completed a signature packet.
  template <typename Step>
  void run(Step step, EventBuffer& out);

  FamilyDecoders decoders_;
  const FamilyRow* row_ = nullptr;  // of the winner
  Family family_ = Family::unknown;
  DecoderStats undecided_stats_ = {};
};

}  // namespace ballmouse
