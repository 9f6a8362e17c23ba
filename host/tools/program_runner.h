// Runs one of the Debian programs that write firmware (avrdude, teensy_loader_cli,
// dfu-programmer), found on PATH: its output goes on to our stderr as it comes, and is kept
// for the messages that explain a failure. A program that prints nothing for too long is
// stopped: avrdude, for one, spins for ever on a serial port that hung up mid-write.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace ballmouse {

// The program's full path, or nothing when PATH has none of that name.
std::optional<std::string> find_program(const std::string& name);

struct ProgramResult {
  int exit_status = -1;  // -1: it did not start or was killed by a signal
  bool stalled = false;  // stopped after `stall_limit` without output
  std::string output;    // stdout and stderr together
};

ProgramResult run_program(const std::string& path, const std::vector<std::string>& arguments,
                          std::chrono::milliseconds stall_limit);

}  // namespace ballmouse
