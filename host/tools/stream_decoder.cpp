#include "stream_decoder.h"

#include <stdexcept>
#include <string>

namespace ballmouse {

namespace {

std::variant<AutoDecoder, SpaceballDecoder, MagellanDecoder, SpaceOrbDecoder> make_decoder(
    std::string_view protocol) {
  if (protocol == "auto") return AutoDecoder{};
  if (protocol == "spaceball") return SpaceballDecoder{};
  if (protocol == "magellan") return MagellanDecoder{};
  if (protocol == "spaceorb") return SpaceOrbDecoder{};
  throw std::invalid_argument("unknown protocol \"" + std::string(protocol) +
                              "\" (expected auto, spaceball, magellan or spaceorb)");
}

}  // namespace

StreamDecoder::StreamDecoder(std::string_view protocol) : decoder_(make_decoder(protocol)) {}

void StreamDecoder::feed(uint8_t byte, EventBuffer& out) {
  std::visit([&](auto& decoder) { decoder.feed(byte, out); }, decoder_);
}

void StreamDecoder::finish(EventBuffer& out) {
  std::visit([&](auto& decoder) { decoder.finish(out); }, decoder_);
}

const DecoderStats& StreamDecoder::stats() const {
  return std::visit([](const auto& decoder) -> const DecoderStats& { return decoder.stats(); },
                    decoder_);
}

}  // namespace ballmouse
