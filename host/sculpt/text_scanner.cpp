#include "host/sculpt/text_scanner.h"

#include <charconv>
#include <cmath>
#include <limits>

namespace ballmouse::sculpt {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && is_space(text.front()))
    text.remove_prefix(1);
  while (!text.empty() && is_space(text.back()))
    text.remove_suffix(1);
  return text;
}

template <typename T>
std::optional<T> parse_whole(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  T value{};
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return value;
}

}  // namespace

bool TextScanner::next_line(std::string_view& line) {
  if (position_ >= text_.size()) return false;
  size_t end = text_.find('\n', position_);
  if (end == std::string_view::npos) end = text_.size();
  line = text_.substr(position_, end - position_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  position_ = end == text_.size() ? end : end + 1;  // never past the end: a body starts here
  ++line_number_;
  return true;
}

std::string TextScanner::error(const std::string& message) const {
  return "line " + std::to_string(line_number_) + ": " + message;
}

std::optional<std::string_view> Tokens::next() {
  while (!rest_.empty() && is_space(rest_.front()))
    rest_.remove_prefix(1);
  if (rest_.empty()) return std::nullopt;
  size_t length = 0;
  while (length < rest_.size() && !is_space(rest_[length]))
    ++length;
  const std::string_view token = rest_.substr(0, length);
  rest_.remove_prefix(length);
  return token;
}

bool Tokens::empty() {
  while (!rest_.empty() && is_space(rest_.front()))
    rest_.remove_prefix(1);
  return rest_.empty();
}

std::optional<float> parse_float(std::string_view token) {
  if (const auto value = parse_whole<float>(token)) {
    if (!std::isfinite(*value)) return std::nullopt;
    return value;
  }
  // Values below float's range are refused by from_chars<float>; they are zero or subnormal.
  const auto wide = parse_double(token);
  if (!wide || std::fabs(*wide) > std::numeric_limits<float>::max()) return std::nullopt;
  return static_cast<float>(*wide);
}

std::optional<double> parse_double(std::string_view token) {
  const auto value = parse_whole<double>(token);
  if (!value || !std::isfinite(*value)) return std::nullopt;
  return value;
}

std::optional<int64_t> parse_integer(std::string_view token) {
  return parse_whole<int64_t>(token);
}

std::string_view strip_comment(std::string_view line) {
  const size_t hash = line.find('#');
  if (hash != std::string_view::npos) line = line.substr(0, hash);
  return trim(line);
}

}  // namespace ballmouse::sculpt
