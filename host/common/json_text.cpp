#include "json_text.h"

#include <algorithm>
#include <type_traits>

namespace ballmouse {

namespace {

// With ensure_ascii, nlohmann escapes everything below U+0020 and above U+007E except DEL, which
// can only stand inside a string there.
std::string escape_delete(std::string text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '\x7f') {
      out += "\\u007f";
    } else {
      out += c;
    }
  }
  return out;
}

// nlohmann's what() reads "[json.exception.parse_error.101] parse error at line 1, column 2:
// REASON"; the reason is the part worth showing.
std::string reason_of(const nlohmann::json::parse_error& error) {
  const std::string what = error.what();
  const std::size_t colon = what.find(": ");
  const bool tagged = what.rfind("[json.exception.", 0) == 0 && colon != std::string::npos;
  return tagged ? what.substr(colon + 2) : what;
}

// nlohmann's own tree builder, but its faults all become parse errors at the byte the parser
// reached (for an overflow, just past the number).
class PlacedFaults : public nlohmann::detail::json_sax_dom_parser<nlohmann::json> {
 public:
  explicit PlacedFaults(nlohmann::json& result) : json_sax_dom_parser(result, true) {}

  template <typename Exception>
  bool parse_error(std::size_t position, const std::string&, const Exception& error) {
    if constexpr (std::is_same_v<Exception, nlohmann::json::parse_error>) {
      throw error;
    } else {
      const std::string what = error.what();
      const std::size_t tag_end = what.find("] ");
      throw nlohmann::json::parse_error::create(
          error.id, position, tag_end == std::string::npos ? what : what.substr(tag_end + 2),
          nullptr);
    }
  }
};

}  // namespace

nlohmann::json parse_json(std::string_view text, bool ignore_comments) {
  nlohmann::json result;
  PlacedFaults builder(result);
  nlohmann::json::sax_parse(text, &builder, nlohmann::json::input_format_t::json, true,
                            ignore_comments);
  return result;
}

std::string to_json_line(const nlohmann::ordered_json& value) {
  return escape_delete(value.dump(-1, ' ', true, nlohmann::json::error_handler_t::replace));
}

std::string to_json_line(const nlohmann::json& value) {
  return escape_delete(value.dump(-1, ' ', true, nlohmann::json::error_handler_t::replace));
}

std::string describe_json_syntax_error(const nlohmann::json::parse_error& error,
                                       std::string_view text, int first_line) {
  // error.byte counts from 1 and points at the character the parser stopped on.
  const std::size_t end = std::min<std::size_t>(error.byte == 0 ? 0 : error.byte - 1, text.size());
  const std::string_view before = text.substr(0, end);
  const auto line = first_line + static_cast<int>(std::count(before.begin(), before.end(), '\n'));
  const std::size_t line_start = before.rfind('\n');
  const std::size_t column = line_start == std::string_view::npos ? end + 1 : end - line_start;
  return std::to_string(line) + ":" + std::to_string(column) + ": " + reason_of(error);
}

}  // namespace ballmouse
