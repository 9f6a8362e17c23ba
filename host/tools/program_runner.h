// Runs one of the Debian programs that write firmware (avrdude, teensy_loader_cli,
// dfu-programmer), found on PATH: its output goes on to our stderr as it comes, and is kept
// for the messages that explain a failure.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace ballmouse {

// The program's full path, or nothing when PATH has none of that name.
std::optional<std::string> find_program(const std::string& name);

struct ProgramResult {
  int exit_status = -1;  // -1: it did not start or was killed by a signal
  std::string output;    // stdout and stderr together
};

ProgramResult run_program(const std::string& path, const std::vector<std::string>& arguments);

}  // namespace ballmouse
