// The user's input mapping file: JSON at $XDG_CONFIG_HOME/ballmouse/input.json, or
// ~/.config/ballmouse/input.json when XDG_CONFIG_HOME is unset. Every key is optional; a key
// left out keeps its default (mapping.h):
//
//   {
//     "axes": {
//       "tx": {"source": "tx", "invert": false, "sensitivity": 1.0},
//       "ty": {"source": "tz", "invert": true},           // ty reads -tz: a swap with a sign
//       ...                                               // tz, rx, ry, rz likewise
//     },
//     "sensitivity": 1.0,      // 0 to 100, times every axis
//     "dead_zone": 0,          // 0 to 32767, device units
//     "lock": "none",          // "none", "translation" or "rotation"
//     "dominant_axis": false,
//     "smoothing": 0.0         // 0 (off) to below 1
//   }
//
// Comments (// and /* */) are allowed. An unknown key, a value of the wrong type or out of range
// is an error that names the key. The file is read, never written, except
// by save_mapping() when the user asks for it.
#pragma once

#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "host/input/mapping.h"

namespace ballmouse::input {

struct MappingError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

nlohmann::ordered_json mapping_to_json(const InputMapping& mapping);
// Throws MappingError "KEY: what is wrong", e.g. "axes.ty.sensitivity: expected a number from
// 0 to 100, got \"fast\"".
InputMapping mapping_from_json(const nlohmann::json& json);

// Where the user's file lives; empty when neither XDG_CONFIG_HOME nor HOME is set.
std::filesystem::path default_mapping_path();

// Throws MappingError "PATH: KEY: what is wrong" (or "PATH: cannot read ...").
InputMapping load_mapping(const std::filesystem::path& path);
// The user's file when there is one, else the defaults. A bad file throws, as above.
InputMapping load_user_mapping();
// Writes `mapping` to `path`, creating its folder. Throws MappingError on failure.
void save_mapping(const InputMapping& mapping, const std::filesystem::path& path);

}  // namespace ballmouse::input
