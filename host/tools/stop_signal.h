// Ctrl-C, SIGTERM and SIGHUP end a command's loop instead of the process, so it can restore the
// terminal and close its files.
#pragma once

#include <chrono>
#include <optional>

#include "host/input/source.h"

namespace ballmouse {

void install_stop_handlers();
bool stop_requested();

/// When a loop started at `start` with `--duration seconds` ends; nothing without a duration.
inline std::optional<input::Clock::time_point> stop_deadline(input::Clock::time_point start,
                                                             std::optional<double> seconds) {
  if (!seconds) return std::nullopt;
  return start + std::chrono::duration_cast<input::Clock::duration>(
                     std::chrono::duration<double>(*seconds));
}

}  // namespace ballmouse
