// The arguments of a session-log command: what each command accepts (ArgumentSpec, one row per
// argument in the command table of session_commands.cpp) and the reader that checks a command's
// arguments against those rows, so that every error text and the reference listing
// (--list-session-commands) come from the same rows.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "host/sculpt/session_event.h"

namespace ballmouse::sculpt {

enum class ArgumentKind {
  integer,       // from lo to hi
  number,        // from lo to hi
  boolean,       // true or false
  text,          // any string (a path)
  choice,        // one of choices
  point,         // [x, y, z], finite numbers
  vertices,      // a list of vertex indices
  faces,         // a list of face indices
  vertex_pairs,  // a list of [a, b] vertex pairs
};

// How the refusal of a value outside a choice reads: the wordings users and tests know.
enum class ChoiceWording {
  listed,         // "x" must be a, b or c (not "d")
  one_of,         // "x" must be one of a, b, c (not "d")
  unknown_value,  // unknown x "d" (a, b, c)
};

struct ArgumentSpec {
  std::string_view name;
  ArgumentKind kind = ArgumentKind::text;
  bool required = false;
  double lo = 0.0;  // integer, number
  double hi = 0.0;
  std::vector<std::string> choices;  // choice
  ChoiceWording wording = ChoiceWording::listed;
};

/// The listing of one argument: {"name", "kind", "required", and "min"/"max" or "choices"}.
nlohmann::json argument_listing(const ArgumentSpec& spec);

// A command's arguments, each read once and checked against its spec; done() fails on any
// argument nobody read (one the command does not take, or one the other arguments rule out).
class Arguments {
 public:
  Arguments(const CommandEvent& command, const std::vector<ArgumentSpec>& specs)
      : command_(command), specs_(specs) {}

  bool has(std::string_view name) const;

  int64_t integer(std::string_view name);
  // Within a narrower range than the spec's, where another argument decides it.
  int64_t integer(std::string_view name, int64_t lo, int64_t hi);
  int64_t integer_or(std::string_view name, int64_t fallback);
  int64_t integer_or(std::string_view name, int64_t lo, int64_t hi, int64_t fallback);
  double number_or(std::string_view name, double fallback);
  bool boolean_or(std::string_view name, bool fallback);
  std::string text(std::string_view name);
  std::string text_or(std::string_view name, const std::string& fallback);
  // One of the spec's choices.
  std::string choice(std::string_view name);
  std::string choice_or(std::string_view name, const std::string& fallback);
  // The meaning of the spelling given, from a table of {spelling, meaning} rows.
  template <typename T, typename Table>
  T choice(std::string_view name, const Table& meanings) {
    const std::string spelling = choice(name);
    for (const auto& [listed, meaning] : meanings)
      if (listed == spelling) return meaning;
    fail("\"" + std::string(name) + "\" has no meaning for \"" + spelling + "\"");
  }
  glm::dvec3 point(std::string_view name);
  // Indices below count (vertices or faces, by the spec's kind).
  std::vector<uint32_t> indices(std::string_view name, size_t count);
  std::vector<std::pair<uint32_t, uint32_t>> vertex_pairs(std::string_view name, size_t count);

  void done() const;
  [[noreturn]] void fail(const std::string& message) const;

 private:
  const ArgumentSpec& spec(std::string_view name) const;
  const nlohmann::json& required(std::string_view name);

  const CommandEvent& command_;
  const std::vector<ArgumentSpec>& specs_;
  std::set<std::string, std::less<>> read_;
};

}  // namespace ballmouse::sculpt
