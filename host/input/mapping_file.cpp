#include "mapping_file.h"

#include "host/common/json_text.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>

namespace ballmouse::input {

namespace {

constexpr const char* kAxisNames[kAxisCount] = {"tx", "ty", "tz", "rx", "ry", "rz"};
constexpr double kMaxSensitivity = 100;
constexpr int kMaxDeadZone = 32767;

[[noreturn]] void reject(const std::string& key, const std::string& expected,
                         const nlohmann::json& value) {
  throw MappingError(key + ": expected " + expected + ", got " + value.dump());
}

double number_from(const nlohmann::json& value, const std::string& key, double low, double high,
                   bool high_included, const std::string& expected) {
  if (!value.is_number()) reject(key, expected, value);
  const double number = value.get<double>();
  const bool below_high = high_included ? number <= high : number < high;
  if (!std::isfinite(number) || number < low || !below_high) reject(key, expected, value);
  return number;
}

bool boolean_from(const nlohmann::json& value, const std::string& key) {
  if (!value.is_boolean()) reject(key, "true or false", value);
  return value.get<bool>();
}

int axis_from(const nlohmann::json& value, const std::string& key) {
  if (value.is_string()) {
    for (int i = 0; i < kAxisCount; ++i) {
      if (value.get<std::string>() == kAxisNames[i]) return i;
    }
  }
  reject(key, "one of \"tx\", \"ty\", \"tz\", \"rx\", \"ry\", \"rz\"", value);
}

MotionLock lock_from(const nlohmann::json& value, const std::string& key) {
  if (value == "none") return MotionLock::none;
  if (value == "translation") return MotionLock::translation;
  if (value == "rotation") return MotionLock::rotation;
  reject(key, "\"none\", \"translation\" or \"rotation\"", value);
}

const char* lock_name(MotionLock lock) {
  switch (lock) {
    case MotionLock::translation:
      return "translation";
    case MotionLock::rotation:
      return "rotation";
    case MotionLock::none:
      break;
  }
  return "none";
}

void require_object(const nlohmann::json& value, const std::string& key) {
  if (!value.is_object()) reject(key, "an object", value);
}

[[noreturn]] void unknown_key(const std::string& key, const std::string& known) {
  throw MappingError(key + ": unknown key (known keys: " + known + ")");
}

std::string sensitivity_range() {
  return "a number from 0 to " + std::to_string(static_cast<int>(kMaxSensitivity));
}

AxisMapping axis_mapping_from(const nlohmann::json& json, const std::string& prefix,
                              AxisMapping axis) {
  require_object(json, prefix);
  for (const auto& [name, value] : json.items()) {
    const std::string key = prefix + "." + name;
    if (name == "source") {
      axis.source = axis_from(value, key);
    } else if (name == "invert") {
      axis.invert = boolean_from(value, key);
    } else if (name == "sensitivity") {
      axis.sensitivity = number_from(value, key, 0, kMaxSensitivity, true, sensitivity_range());
    } else {
      unknown_key(key, "source, invert, sensitivity");
    }
  }
  return axis;
}

}  // namespace

nlohmann::ordered_json mapping_to_json(const InputMapping& mapping) {
  nlohmann::ordered_json json;
  nlohmann::ordered_json axes = nlohmann::ordered_json::object();
  for (int i = 0; i < kAxisCount; ++i) {
    const AxisMapping& axis = mapping.axes[i];
    axes[kAxisNames[i]] = {{"source", kAxisNames[axis.source]},
                           {"invert", axis.invert},
                           {"sensitivity", axis.sensitivity}};
  }
  json["axes"] = axes;
  json["sensitivity"] = mapping.sensitivity;
  json["dead_zone"] = mapping.dead_zone;
  json["lock"] = lock_name(mapping.lock);
  json["dominant_axis"] = mapping.dominant_axis;
  json["smoothing"] = mapping.smoothing;
  return json;
}

InputMapping mapping_from_json(const nlohmann::json& json) {
  if (!json.is_object()) throw MappingError("expected a JSON object, got " + json.dump());
  InputMapping mapping;
  for (const auto& [key, value] : json.items()) {
    if (key == "axes") {
      require_object(value, key);
      for (const auto& [name, axis] : value.items()) {
        int index = -1;
        for (int i = 0; i < kAxisCount; ++i) {
          if (name == kAxisNames[i]) index = i;
        }
        if (index < 0) unknown_key("axes." + name, "tx, ty, tz, rx, ry, rz");
        mapping.axes[index] = axis_mapping_from(axis, "axes." + name, mapping.axes[index]);
      }
    } else if (key == "sensitivity") {
      mapping.sensitivity = number_from(value, key, 0, kMaxSensitivity, true, sensitivity_range());
    } else if (key == "dead_zone") {
      const std::string expected = "an integer from 0 to " + std::to_string(kMaxDeadZone);
      if (!value.is_number_integer()) reject(key, expected, value);
      mapping.dead_zone =
          static_cast<int>(number_from(value, key, 0, kMaxDeadZone, true, expected));
    } else if (key == "lock") {
      mapping.lock = lock_from(value, key);
    } else if (key == "dominant_axis") {
      mapping.dominant_axis = boolean_from(value, key);
    } else if (key == "smoothing") {
      mapping.smoothing = number_from(value, key, 0, 1, false, "a number from 0 to below 1");
    } else {
      unknown_key(key, "axes, sensitivity, dead_zone, lock, dominant_axis, smoothing");
    }
  }
  return mapping;
}

std::filesystem::path default_mapping_path() {
  // XDG Base Directory: a relative XDG_CONFIG_HOME is to be ignored.
  const char* config_home = std::getenv("XDG_CONFIG_HOME");
  if (config_home != nullptr && config_home[0] == '/') {
    return std::filesystem::path(config_home) / "ballmouse" / "input.json";
  }
  const char* home = std::getenv("HOME");
  if (home != nullptr && home[0] != '\0') {
    return std::filesystem::path(home) / ".config" / "ballmouse" / "input.json";
  }
  return {};
}

InputMapping load_mapping(const std::filesystem::path& path) {
  std::ifstream file(path);
  if (!file) {
    throw MappingError(path.string() + ": cannot read: " + std::system_category().message(errno));
  }
  const std::string text(std::istreambuf_iterator<char>(file), {});
  nlohmann::json json;
  try {
    json = parse_json(text, /*ignore_comments=*/true);
  } catch (const nlohmann::json::parse_error& error) {
    throw MappingError(path.string() + ":" + describe_json_syntax_error(error, text));
  }
  try {
    return mapping_from_json(json);
  } catch (const MappingError& error) {
    throw MappingError(path.string() + ": " + error.what());
  }
}

InputMapping load_user_mapping() {
  const std::filesystem::path path = default_mapping_path();
  std::error_code error;
  if (path.empty() || !std::filesystem::exists(path, error)) return {};
  return load_mapping(path);
}

void save_mapping(const InputMapping& mapping, const std::filesystem::path& path) {
  std::error_code error;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), error);
  if (error) {
    throw MappingError(path.parent_path().string() + ": cannot create: " + error.message());
  }
  // Written beside it and renamed over it, so a full disk never leaves half a file.
  std::filesystem::path partial = path;
  partial += ".partial";
  {
    std::ofstream file(partial, std::ios::trunc);
    file << mapping_to_json(mapping).dump(2) << '\n';
    if (!file.flush()) {
      throw MappingError(partial.string() +
                         ": cannot write: " + std::system_category().message(errno));
    }
  }
  std::filesystem::rename(partial, path, error);
  if (error) throw MappingError(path.string() + ": cannot write: " + error.message());
}

}  // namespace ballmouse::input
