// JSON as every host program writes and reads it: one value a line in pure printable ASCII, and
// a syntax error placed as FILE:LINE:COL.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace ballmouse {

/// The value on one line, without the newline. Every character outside printable ASCII inside
/// a string is escaped (U+0085 and U+2028 would split the line for some line readers, DEL and
/// raw control bytes confuse terminals); text that is not UTF-8 never throws.
std::string to_json_line(const nlohmann::ordered_json& value);
std::string to_json_line(const nlohmann::json& value);

/// nlohmann::json::parse of the whole text, except that every fault throws a parse_error that
/// places it: a number too large for a double too, which nlohmann reports as an out_of_range
/// error with no place.
nlohmann::json parse_json(std::string_view text, bool ignore_comments = false);

/// Where a syntax error lies in `text`, as "LINE:COL: reason" with LINE counted from
/// `first_line` (for a line of a JSON-lines file, its number in the file); the reason without
/// the library's exception tag.
std::string describe_json_syntax_error(const nlohmann::json::parse_error& error,
                                       std::string_view text, int first_line = 1);

}  // namespace ballmouse
