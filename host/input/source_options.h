// The options of every program that reads a device: `--hid PATH | --serial PORT | --spacenav |
// --replay FILE`, at most one of them (none: the first HID 6-DOF device, else spacenavd).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "host/input/open_source.h"

namespace ballmouse::input {

/// Declares the device options on the command.
///
/// @param recording_option  the name of the option that plays a `ballmouse record` file
///                          (the sculptor's --replay is its session log)
/// @return the options that name a device, for a program's own options to exclude
std::vector<CLI::Option*> add_source_options(CLI::App& command, SourceChoice& choice,
                                             const std::string& recording_option = "--replay");

}  // namespace ballmouse::input
