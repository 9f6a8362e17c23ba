// `--protocol auto`: runs the three family decoders side by side until one completes a
// signature packet (docs/protocols.md §8.3), then follows that family alone.
#pragma once

#include "magellan_decoder.h"
#include "spaceball_decoder.h"
#include "spaceorb_decoder.h"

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
  // Applies step(decoder, events) to the winner, or to all three while undecided.
  template <typename Step>
  void run(Step step, EventBuffer& out);

  SpaceballDecoder spaceball_;
  MagellanDecoder magellan_;
  SpaceOrbDecoder spaceorb_;
  Family family_ = Family::unknown;
  DecoderStats undecided_stats_ = {};
};

}  // namespace ballmouse
