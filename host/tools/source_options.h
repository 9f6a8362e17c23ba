// The options of every command that reads a device: `--hid PATH | --serial PORT | --spacenav |
// --replay FILE`, at most one of them (none: the first HID 6-DOF device, else spacenavd).
#pragma once

#include <CLI/CLI.hpp>

#include "host/input/open_source.h"

namespace ballmouse {

void add_source_options(CLI::App& command, input::SourceChoice& choice);

}  // namespace ballmouse
