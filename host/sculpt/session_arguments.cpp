#include "host/sculpt/session_arguments.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "host/sculpt/session_outcome.h"

namespace ballmouse::sculpt {
namespace {

using nlohmann::json;

std::string in_quotes(std::string_view name) {
  return "\"" + std::string(name) + "\"";
}

std::string_view kind_name(ArgumentKind kind) {
  switch (kind) {
    case ArgumentKind::integer:
      return "integer";
    case ArgumentKind::number:
      return "number";
    case ArgumentKind::boolean:
      return "boolean";
    case ArgumentKind::text:
      return "text";
    case ArgumentKind::choice:
      return "choice";
    case ArgumentKind::point:
      return "point";
    case ArgumentKind::vertices:
      return "vertices";
    case ArgumentKind::faces:
      return "faces";
    case ArgumentKind::vertex_pairs:
      return "vertex-pairs";
  }
  return "";
}

// "a, b or c" (listed) or "a, b, c" (the other wordings).
std::string listing(const std::vector<std::string>& choices, ChoiceWording wording) {
  std::string text;
  for (size_t i = 0; i < choices.size(); ++i) {
    if (i > 0) text += wording == ChoiceWording::listed && i + 1 == choices.size() ? " or " : ", ";
    text += choices[i];
  }
  return text;
}

std::string choice_refusal(const ArgumentSpec& spec, const std::string& value) {
  const std::string choices = listing(spec.choices, spec.wording);
  switch (spec.wording) {
    case ChoiceWording::listed:
      return in_quotes(spec.name) + " must be " + choices + " (not \"" + value + "\")";
    case ChoiceWording::one_of:
      return in_quotes(spec.name) + " must be one of " + choices + " (not \"" + value + "\")";
    case ChoiceWording::unknown_value:
      return "unknown " + std::string(spec.name) + " \"" + value + "\" (" + choices + ")";
  }
  return "";
}

std::string_view element_word(ArgumentKind kind) {
  return kind == ArgumentKind::faces ? "face" : "vertex";
}

}  // namespace

json argument_listing(const ArgumentSpec& spec) {
  json listed = {{"name", spec.name}, {"kind", kind_name(spec.kind)}, {"required", spec.required}};
  if (spec.kind == ArgumentKind::integer) {
    listed["min"] = static_cast<int64_t>(spec.lo);
    listed["max"] = static_cast<int64_t>(spec.hi);
  } else if (spec.kind == ArgumentKind::number) {
    listed["min"] = spec.lo;
    listed["max"] = spec.hi;
  } else if (spec.kind == ArgumentKind::choice) {
    listed["choices"] = spec.choices;
  }
  return listed;
}

bool Arguments::has(std::string_view name) const {
  spec(name);
  return command_.arguments.contains(name);
}

int64_t Arguments::integer(std::string_view name) {
  const ArgumentSpec& row = spec(name);
  return integer(name, static_cast<int64_t>(row.lo), static_cast<int64_t>(row.hi));
}

int64_t Arguments::integer(std::string_view name, int64_t lo, int64_t hi) {
  const json& value = required(name);
  if (!value.is_number_integer() || value.get<int64_t>() < lo || value.get<int64_t>() > hi)
    fail(in_quotes(name) + " must be an integer from " + std::to_string(lo) + " to " +
         std::to_string(hi));
  return value.get<int64_t>();
}

int64_t Arguments::integer_or(std::string_view name, int64_t fallback) {
  return has(name) ? integer(name) : fallback;
}

int64_t Arguments::integer_or(std::string_view name, int64_t lo, int64_t hi, int64_t fallback) {
  return has(name) ? integer(name, lo, hi) : fallback;
}

double Arguments::number_or(std::string_view name, double fallback) {
  if (!has(name)) return fallback;
  const ArgumentSpec& row = spec(name);
  const json& value = required(name);
  if (!value.is_number() || !(value.get<double>() >= row.lo && value.get<double>() <= row.hi))
    fail(in_quotes(name) + " must be a number from " + std::to_string(row.lo) + " to " +
         std::to_string(row.hi));
  return value.get<double>();
}

bool Arguments::boolean_or(std::string_view name, bool fallback) {
  if (!has(name)) return fallback;
  const json& value = required(name);
  if (!value.is_boolean()) fail(in_quotes(name) + " must be true or false");
  return value.get<bool>();
}

std::string Arguments::text(std::string_view name) {
  const json& value = required(name);
  if (!value.is_string()) fail(in_quotes(name) + " must be a string");
  return value.get<std::string>();
}

std::string Arguments::text_or(std::string_view name, const std::string& fallback) {
  return has(name) ? text(name) : fallback;
}

std::string Arguments::choice(std::string_view name) {
  const ArgumentSpec& row = spec(name);
  const std::string value = text(name);
  if (std::find(row.choices.begin(), row.choices.end(), value) == row.choices.end())
    fail(choice_refusal(row, value));
  return value;
}

std::string Arguments::choice_or(std::string_view name, const std::string& fallback) {
  return has(name) ? choice(name) : fallback;
}

glm::dvec3 Arguments::point(std::string_view name) {
  const json& value = required(name);
  bool valid = value.is_array() && value.size() == 3;
  glm::dvec3 result(0.0);
  for (size_t i = 0; valid && i < 3; ++i) {
    valid = value[i].is_number() && std::isfinite(value[i].get<double>());
    if (valid) result[static_cast<int>(i)] = value[i].get<double>();
  }
  if (!valid) fail(in_quotes(name) + " must be three finite numbers [x, y, z]");
  return result;
}

std::vector<uint32_t> Arguments::indices(std::string_view name, size_t count) {
  const std::string what(element_word(spec(name).kind));
  const json& value = required(name);
  if (!value.is_array()) fail(in_quotes(name) + " must be a list of " + what + " indices");
  std::vector<uint32_t> result;
  for (const json& item : value) {
    if (!item.is_number_integer() || item.get<int64_t>() < 0)
      fail(in_quotes(name) + " must be a list of " + what + " indices (0-based integers)");
    if (static_cast<uint64_t>(item.get<int64_t>()) >= count)
      fail(in_quotes(name) + ": there is no " + what + " " + std::to_string(item.get<int64_t>()) +
           " (the mesh has " + std::to_string(count) + ")");
    result.push_back(static_cast<uint32_t>(item.get<int64_t>()));
  }
  return result;
}

std::vector<std::pair<uint32_t, uint32_t>> Arguments::vertex_pairs(std::string_view name,
                                                                   size_t count) {
  const json& value = required(name);
  const std::string shape = in_quotes(name) + " must be a list of [a, b] vertex pairs";
  if (!value.is_array()) fail(shape);
  std::vector<std::pair<uint32_t, uint32_t>> result;
  for (const json& item : value) {
    if (!item.is_array() || item.size() != 2) fail(shape);
    uint32_t ends[2];
    for (size_t i = 0; i < 2; ++i) {
      if (!item[i].is_number_integer() || item[i].get<int64_t>() < 0 ||
          static_cast<uint64_t>(item[i].get<int64_t>()) >= count)
        fail(shape + " of existing vertices (the mesh has " + std::to_string(count) + ")");
      ends[i] = static_cast<uint32_t>(item[i].get<int64_t>());
    }
    result.emplace_back(ends[0], ends[1]);
  }
  return result;
}

void Arguments::done() const {
  for (const auto& [key, value] : command_.arguments.items())
    if (read_.count(key) == 0) fail("unknown argument " + in_quotes(key));
}

void Arguments::fail(const std::string& message) const {
  throw Failure{"cmd " + command_.name + ": " + message};
}

const ArgumentSpec& Arguments::spec(std::string_view name) const {
  for (const ArgumentSpec& row : specs_)
    if (row.name == name) return row;
  // A handler reading an argument its table row does not list: the table is wrong.
  throw std::logic_error("cmd " + command_.name + " reads " + in_quotes(name) +
                         ", which its argument spec does not list");
}

const json& Arguments::required(std::string_view name) {
  spec(name);
  read_.emplace(name);
  const auto it = command_.arguments.find(name);
  if (it == command_.arguments.end()) fail("missing argument " + in_quotes(name));
  return *it;
}

}  // namespace ballmouse::sculpt
