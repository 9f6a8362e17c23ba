#include "stream_decoder.h"

#include <stdexcept>

namespace ballmouse {

namespace {

constexpr std::string_view kAuto = "auto";

// "a, b, c or d".
std::string listed(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? " or " : ", ";
    text += names[i];
  }
  return text;
}

}  // namespace

std::vector<std::string> StreamDecoder::protocol_names() {
  std::vector<std::string> names{std::string(kAuto)};
  for (const FamilyRow& row : kFamilies)
    names.emplace_back(row.name);
  return names;
}

StreamDecoder::StreamDecoder(std::string_view protocol) {
  if (protocol == kAuto) return;
  for (const FamilyRow& row : kFamilies) {
    if (protocol == row.name) row_ = &row;
  }
  if (row_ == nullptr) {
    throw std::invalid_argument("unknown protocol \"" + std::string(protocol) + "\" (expected " +
                                listed(protocol_names()) + ")");
  }
}

void StreamDecoder::feed(uint8_t byte, EventBuffer& out) {
  if (row_ == nullptr) {
    auto_.feed(byte, out);
  } else {
    row_->decoder.feed(decoders_, byte, out);
  }
}

void StreamDecoder::finish(EventBuffer& out) {
  if (row_ == nullptr) {
    auto_.finish(out);
  } else {
    row_->decoder.finish(decoders_, out);
  }
}

const DecoderStats& StreamDecoder::stats() const {
  return row_ == nullptr ? auto_.stats() : row_->decoder.stats(decoders_);
}

}  // namespace ballmouse
