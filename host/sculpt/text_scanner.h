// Line-by-line scanning of the text mesh formats (OBJ, OFF, ASCII PLY and STL) with exact
// float parsing and line numbers for the error messages.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ballmouse::sculpt {

class TextScanner {
 public:
  explicit TextScanner(std::string_view text) : text_(text) {}

  // The next line without its end-of-line characters; false at the end of the text.
  bool next_line(std::string_view& line);
  size_t line_number() const { return line_number_; }
  size_t position() const { return position_; }  // where the next line starts

  // "line 12: " + message
  std::string error(const std::string& message) const;

 private:
  std::string_view text_;
  size_t position_ = 0;
  size_t line_number_ = 0;
};

// Splits a line into whitespace-separated tokens, front to back.
class Tokens {
 public:
  explicit Tokens(std::string_view line) : rest_(line) {}

  std::optional<std::string_view> next();
  bool empty();  // no tokens left
  std::string_view rest() const { return rest_; }

 private:
  std::string_view rest_;
};

// The whole token as a number, or nothing (partial parses, NaN and infinities are refused).
std::optional<float> parse_float(std::string_view token);
std::optional<double> parse_double(std::string_view token);
std::optional<int64_t> parse_integer(std::string_view token);

// Drops a '#' comment and surrounding whitespace.
std::string_view strip_comment(std::string_view line);

}  // namespace ballmouse::sculpt
