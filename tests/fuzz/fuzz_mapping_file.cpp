// libFuzzer target: the input mapping file as load_mapping reads it from disk. A file it refuses
// gets a message that starts with the path and then places the fault: LINE:COL of a syntax error
// on a line of the file, or the key. A file it accepts holds a mapping that survives the trip
// through save_mapping and load_mapping unchanged.
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>

#include "host/input/mapping_file.h"

namespace {

using namespace ballmouse::input;

void check(bool condition) {
  if (!condition) __builtin_trap();
}

const std::filesystem::path& scratch() {
  static const std::filesystem::path folder = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "fuzz_mapping_XXXXXX").string();
    check(mkdtemp(pattern.data()) != nullptr);
    return std::filesystem::path(pattern);
  }();
  return folder;
}

// After "PATH:": "LINE:COL: reason" with LINE a line of the file, " KEY: reason", or the
// whole file's fault (not an object).
void check_placed(const std::string& message, const std::string& path, const std::string& text) {
  check(message.compare(0, path.size() + 1, path + ":") == 0);
  const std::string where = message.substr(path.size() + 1);
  if (!where.empty() && std::isdigit(static_cast<unsigned char>(where[0]))) {
    const size_t line = std::stoul(where);
    const size_t lines = static_cast<size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
    check(line >= 1 && line <= lines);
    check(where.find(':') != std::string::npos);
  } else {
    const bool whole_file = where.rfind(" expected a JSON object", 0) == 0;
    check(whole_file ||
          (where.size() > 2 && where[0] == ' ' && where.find(": ", 1) != std::string::npos));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path file = scratch() / "input.json";
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
  InputMapping mapping;
  try {
    mapping = load_mapping(file);
  } catch (const MappingError& error) {
    check_placed(error.what(), file.string(), text);
    return 0;
  }
  const std::filesystem::path saved = scratch() / "saved.json";
  save_mapping(mapping, saved);
  check(mapping_to_json(load_mapping(saved)) == mapping_to_json(mapping));
  return 0;
}
