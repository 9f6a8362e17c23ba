// One of the family decoders, or the auto-detector, chosen by name at run time.
#pragma once

#include <string_view>
#include <variant>

#include "protocol/auto_decoder.h"

namespace ballmouse {

class StreamDecoder {
 public:
  // "auto", "spaceball", "magellan" or "spaceorb"; anything else throws std::invalid_argument.
  explicit StreamDecoder(std::string_view protocol);

  void feed(uint8_t byte, EventBuffer& out);
  void finish(EventBuffer& out);
  const DecoderStats& stats() const;

 private:
  std::variant<AutoDecoder, SpaceballDecoder, MagellanDecoder, SpaceOrbDecoder> decoder_;
};

}  // namespace ballmouse
