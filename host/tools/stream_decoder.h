// One family's decoder (protocol/families.h), or the auto-detector, chosen by name at run time.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "protocol/auto_decoder.h"

namespace ballmouse {

class StreamDecoder {
 public:
  // One of protocol_names(); anything else throws std::invalid_argument.
  explicit StreamDecoder(std::string_view protocol);

  // "auto", then each family's name.
  static std::vector<std::string> protocol_names();

  void feed(uint8_t byte, EventBuffer& out);
  void finish(EventBuffer& out);
  const DecoderStats& stats() const;

 private:
  const FamilyRow* row_ = nullptr;  // null: auto-detect
  AutoDecoder auto_;
  FamilyDecoders decoders_;
};

}  // namespace ballmouse
